/**
 * Direct manipulation edits (FFD3): surface handles at fixed parameters (u, v), dragged or nudged; the lattice
 * follows by the minimum-norm solution ΔP = B⁺ΔQ of src/core/manip (thesis eq. 3.14 for one point). The moved
 * handles get ΔQ = the drag vector, pinned handles ΔQ = 0 (they stay), other handles are free and ride along.
 * The panel's solve options (energy, mirror, continuity, lock: state/direct-options.ts) come from the store.
 */
import { evaluateAtNormalised, FfdError, solveDirectManipulation, type Lattice, type ManipResult } from '../../../core';
import { manipOptionsOf } from '../../state/direct-options';
import type { Store } from '../../state/store';
import type { DirectHandle } from '../../state/view';

/** The thesis's bound on the surface point's displacement (FFD3 accepts ΔQ ∈ [−0.48, 0.48]², §3.3.3). */
export const GUARD = 0.48;

/** World length of one lattice step along axis a (the unit of the 0.48 guard). */
export function spacing(l: Lattice, a: number): number {
  const ax = l.frame.axes;
  return Math.hypot(ax[a * 2], ax[a * 2 + 1]) / (l.size[a] - 1);
}

export interface DirectDrag {
  /** Control displacements when the drag began (every step solves from here). */
  readonly start: Float64Array;
  /** Indices of the moving handles. */
  readonly moving: number[];
  readonly constraints: { at: [number, number]; moving: boolean }[];
  /** Last applied ΔQ (after the guard), whether the guard shortened it, and by which factor (1: not). */
  delta: [number, number];
  clipped: boolean;
  scale: number;
  /** The last solve (rank, residual, the 0.48 report on the control displacements). */
  result: ManipResult | null;
  /** Why the last solve was refused (the lattice then stays as it was), e.g. a mirror plane it is not symmetric about. */
  error: string | null;
}

export function handlePosition(l: Lattice, hd: DirectHandle): Float64Array {
  return evaluateAtNormalised(l, [hd.u, hd.v]);
}

/** Starts moving handles `moving` while the pinned ones stay. */
export function beginDirectDrag(store: Store, moving: number[]): DirectDrag {
  const moveSet = new Set(moving);
  const constraints: DirectDrag['constraints'] = [];
  store.view.direct.handles.forEach((hd, k) => {
    if (moveSet.has(k)) constraints.push({ at: [hd.u, hd.v], moving: true });
    else if (hd.pinned) constraints.push({ at: [hd.u, hd.v], moving: false });
  });
  return { start: Float64Array.from(store.lattice.displacements), moving, constraints, delta: [0, 0], clipped: false, scale: 1, result: null, error: null };
}

/**
 * The factor in (0, 1] that brings the drag vector (dx, dy) within the guard box ±gx × ±gy: the whole vector is
 * shortened, so ΔQ keeps the cursor's direction and ends on the box's edge.
 */
export function guardScale(dx: number, dy: number, gx: number, gy: number): number {
  return Math.min(1, Math.abs(dx) > gx ? gx / Math.abs(dx) : 1, Math.abs(dy) > gy ? gy / Math.abs(dy) : 1);
}

/**
 * Applies the drag vector (world units). With the guard on, a vector beyond ±0.48 lattice steps on an axis is
 * scaled as a whole (guardScale) to the box's edge: the point stays on the line towards the cursor.
 */
export function applyDirectDrag(store: Store, drag: DirectDrag, dx: number, dy: number): void {
  const l = store.lattice;
  const scale = store.view.direct.guard ? guardScale(dx, dy, GUARD * spacing(l, 0), GUARD * spacing(l, 1)) : 1;
  const cx = dx * scale;
  const cy = dy * scale;
  drag.clipped = scale < 1;
  drag.scale = scale;
  drag.delta = [cx, cy];
  const from: Lattice = { ...l, displacements: drag.start };
  let result: ManipResult;
  try {
    result = solveDirectManipulation(
      from,
      drag.constraints.map((c) => ({ at: c.at, by: c.moving ? [cx, cy] : [0, 0] })),
      { limit: GUARD, ...manipOptionsOf(store.view.direct.solve) },
    );
  } catch (e) {
    if (!(e instanceof FfdError)) throw e;
    drag.error = e.message;
    return;
  }
  drag.error = null;
  drag.result = result;
  l.displacements.set(result.displacements);
}

/** One keyboard nudge (or typed move) of the selected handles: one undo step. */
export function nudgeHandles(store: Store, moving: number[], dx: number, dy: number): DirectDrag | null {
  if (moving.length === 0) return null;
  let drag: DirectDrag | null = null;
  store.edit(() => {
    drag = beginDirectDrag(store, moving);
    applyDirectDrag(store, drag, dx, dy);
  });
  return drag;
}

export function addHandle(store: Store, u: number, v: number): number {
  const handles = [...store.view.direct.handles, { u, v, pinned: false }];
  store.setHandles(handles);
  return handles.length - 1;
}

export function removeHandles(store: Store, indices: number[]): void {
  const drop = new Set(indices);
  store.edit(() => {
    store.setHandles(store.view.direct.handles.filter((_, k) => !drop.has(k)));
    store.selectHandles([]);
  }, ['view']);
}

export function togglePins(store: Store, indices: number[]): void {
  if (indices.length === 0) return;
  const set = new Set(indices);
  const allPinned = indices.every((k) => store.view.direct.handles[k]?.pinned);
  store.edit(() => {
    store.setHandles(store.view.direct.handles.map((hd, k) => (set.has(k) ? { ...hd, pinned: !allPinned } : hd)));
  }, ['view']);
}
