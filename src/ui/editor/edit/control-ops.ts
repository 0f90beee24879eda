/** Edits of control points, shared by the pointer, the keyboard and the numeric entry (each call site decides the undo step). */
import { controlCount, createLattice, type Lattice } from '../../../core';
import type { Store } from '../../state/store';
import { carryDisplacements } from './resize';

/** The thesis's displacement step (FFD1 sets displacements in hundredths) and the Shift step. */
export const NUDGE_STEP = 0.01;
export const NUDGE_STEP_LARGE = 0.1;

/** Deformed position of control point k. */
export function controlPosition(l: Lattice, k: number): [number, number] {
  return [l.base[2 * k] + l.displacements[2 * k], l.base[2 * k + 1] + l.displacements[2 * k + 1]];
}

/**
 * Sets the displacement of control point k so that it sits at (x, y). Values are rounded to 1e-12 so that
 * nudges by 0.01 stay 0.01-exact in the table and the URL (1.3 + 0.01 = 1.31, not 1.3100000000000001).
 */
export function setControlPosition(l: Lattice, k: number, x: number, y: number): void {
  l.displacements[2 * k] = clean(x - l.base[2 * k]);
  l.displacements[2 * k + 1] = clean(y - l.base[2 * k + 1]);
}

export function setControlDisplacement(l: Lattice, k: number, dx: number, dy: number): void {
  l.displacements[2 * k] = dx;
  l.displacements[2 * k + 1] = dy;
}

/** Adds (dx, dy) to the displacement of control point k (one keyboard nudge). */
export function nudgeControl(l: Lattice, k: number, dx: number, dy: number): void {
  l.displacements[2 * k] = clean(l.displacements[2 * k] + dx);
  l.displacements[2 * k + 1] = clean(l.displacements[2 * k + 1] + dy);
}

/** Rounds to 12 decimals: removes the binary noise of decimal steps without changing any value a user typed. */
export function clean(x: number): number {
  const r = Math.round(x * 1e12) / 1e12;
  return Object.is(r, -0) ? 0 : r;
}

/** The undeformed lattice of the same structure (the "reset lattice" button). */
export function resetLattice(store: Store): void {
  store.edit(() => {
    store.lattice.displacements.fill(0);
    if (store.lattice.weights) store.lattice.weights.fill(1);
    store.setHandles([]);
  }, ['values', 'view']);
}

export function resetPoint(store: Store, k: number): void {
  if (k < 0 || k >= controlCount(store.lattice)) return;
  store.edit(() => {
    setControlDisplacement(store.lattice, k, 0, 0);
    if (store.lattice.weights) store.lattice.weights[k] = 1;
  });
}

/**
 * A new lattice with other options but the same frame, keeping the displacements (and weights) when the control
 * point count is unchanged; a resize keeps those of the points [i;j] that still exist (carryDisplacements, in the
 * thesis's frame of the new size). Throws FfdError from createLattice on invalid options.
 */
export function rebuildLattice(
  l: Lattice,
  options: Partial<{
    size: number[];
    degree: number[];
    basis: Lattice['basis'];
    knots: 'clamped' | 'uniform' | number[][];
    placement: Lattice['placement'];
  }>,
): Lattice {
  const size = options.size ?? [...l.size];
  const sameCount = size[0] * size[1] === l.size[0] * l.size[1] && size[0] === l.size[0];
  const basis = options.basis ?? l.basis;
  const knots = options.knots ?? (l.knotKind === 'explicit' ? l.knots.map((k) => Array.from(k)) : l.knotKind);
  const resized = options.size !== undefined && (size[0] !== l.size[0] || size[1] !== l.size[1]);
  const frame = resized
    ? undefined
    : { origin: l.frame.origin, axes: [l.frame.axes.subarray(0, 2), l.frame.axes.subarray(2, 4)] };
  const next = createLattice({
    size,
    degree: options.degree ?? (basis === 'bernstein' ? undefined : [...l.degree]),
    basis,
    knots: basis === 'bernstein' ? 'clamped' : knots,
    frame,
    placement: options.placement ?? l.placement,
    displacements: sameCount ? l.displacements : undefined,
    weights: basis === 'nurbs' && l.weights && sameCount ? l.weights : undefined,
  });
  if (resized) carryDisplacements(l, next);
  return next;
}
