/**
 * Direct manipulation edits (FFD3): surface handles at fixed parameters (u, v), dragged or nudged; the lattice
 * follows by the minimum-norm solution ΔP = B⁺ΔQ of src/core/manip (thesis eq. 3.14 for one point). The moved
 * handles get ΔQ = the drag vector, pinned handles ΔQ = 0 (they stay), other handles are free and ride along.
 * The panel's solve options (energy, mirror, continuity, lock: state/direct-options.ts) come from the store.
 * The guard (on by default) is the core's noFold step: the largest fraction of the drag proven fold-free, by the
 * displacement bound where it applies and holds, else by the certified det J test
 * (docs/mathematics.md#fold-free-direct-manipulation); the whole ΔP is scaled, so the drag keeps its direction.
 */
import { directManipulationSolver, evaluateAtNormalised, FfdError, type DirectManipulationSolver, type Lattice, type ManipResult } from '../../../core';
import { manipOptionsOf } from '../../state/direct-options';
import type { Store } from '../../state/store';
import type { DirectHandle } from '../../state/view';
import { errorText } from '../../dom';

/** Theorem 17's bound (2D, lattice steps): the panel reports the control displacements of a drag against it. */
export const GUARD = 0.48;

export interface DirectDrag {
  /** Control displacements when the drag began (every step solves from here). */
  readonly start: Float64Array;
  /** Indices of the moving handles. */
  readonly moving: number[];
  readonly constraints: { at: [number, number]; moving: boolean }[];
  /** Last applied ΔQ (after the guard), whether the guard shortened it, and the fraction applied (1: all of it). */
  delta: [number, number];
  clipped: boolean;
  scale: number;
  /** The last solve (rank, residual, the 0.48 report on the control displacements, the guard's `fold` report). */
  result: ManipResult | null;
  /** Why the last solve was refused (the lattice then stays as it was), e.g. a mirror plane it is not symmetric about. */
  error: string | null;
  /** The solver of this drag's steps (from `start`), and the options it was made for. */
  solver: { solver: DirectManipulationSolver; key: string } | null;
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
  return { start: Float64Array.from(store.lattice.displacements), moving, constraints, delta: [0, 0], clipped: false, scale: 1, result: null, error: null, solver: null };
}

/**
 * Applies the drag vector (world units). With the guard on, only the largest fraction of the solved ΔP proven
 * fold-free is applied (result.fold): the held points move by that fraction of the vector, towards the cursor.
 */
export function applyDirectDrag(store: Store, drag: DirectDrag, dx: number, dy: number): void {
  const l = store.lattice;
  const options = { limit: GUARD, ...manipOptionsOf(store.view.direct.solve), noFold: store.view.direct.guard };
  const key = JSON.stringify(options);
  let result: ManipResult;
  try {
    // One solver per drag and options: the steps share its per-lattice work (core/manip/direct-solver.ts).
    if (!drag.solver || drag.solver.key !== key || drag.solver.solver.lattice.base !== l.base) {
      const from: Lattice = { ...l, displacements: drag.start };
      drag.solver = { solver: directManipulationSolver(from, options), key };
    }
    result = drag.solver.solver.solve(drag.constraints.map((c) => ({ at: c.at, by: c.moving ? [dx, dy] : [0, 0] })));
  } catch (e) {
    if (!(e instanceof FfdError)) throw e;
    drag.error = errorText(e);
    return;
  }
  drag.error = null;
  const scale = result.fold ? result.fold.fraction : 1;
  drag.clipped = scale < 1;
  drag.scale = scale;
  drag.delta = [dx * scale, dy * scale];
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
