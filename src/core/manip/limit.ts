/**
 * The displacement limit of direct manipulation (thesis Theorem 17's 0.48 of the spacing, or any bound): which
 * control points the min-norm ΔP pushes past it, which constraints no displacement within it can meet, and with
 * onLimit 'scale' the factor that shrinks ΔP until it fits. All in spacing units (check/spacing.ts), |·|∞ per point.
 * A step that moves a few control points is checked on those only: the others keep their start displacement, whose
 * verdict against the bound (LimitStart) is computed once per start and bound.
 */
import { AXIS_NAMES, controlMultiIndex, type Lattice } from '../lattice/lattice';
import type { LatticeSpacing } from '../check/spacing';
import type { ConstraintRows } from './basis-row';

/** Violations listed in a report at most. */
const LISTED = 50;

export interface LimitViolation {
  index: number;
  multiIndex: number[];
  /** |ΔP|∞ of this control point in spacing units (total displacement). */
  value: number;
}

export interface InfeasibleConstraint {
  constraint: number;
  axis: string;
  /** The requested displacement component in spacing units (lattice coordinates). */
  needed: number;
  /** What any displacement within the limit can achieve for it: [min, max]. */
  reachable: [number, number];
}

export interface ManipLimitReport {
  bound: number;
  /**
   * within: the min-norm solution respects the bound; exceeds: it does not (another solution with a smaller
   * max-norm may exist — minimising |ΔP|∞ is a linear program this library does not solve), or, with 'scale',
   * control points were beyond the bound before the request; scaled: onLimit 'scale' shrank ΔP by `scale` until
   * it fits (the points then move by scale·ΔQ).
   */
  status: 'within' | 'exceeds' | 'scaled';
  /** max |ΔP|∞ in spacing units after the solve (and scaling). */
  max: number;
  /** Control points above the bound before scaling (at most LISTED = 50, in index order), and how many there are. */
  violating: LimitViolation[];
  violatingCount: number;
  scale: number;
  /**
   * Constraints that NO displacement within the bound can meet (proof: b ≥ 0, so Σ b_i ΔP_i over the free points
   * lies in Σ b_i [−L − d_i, L − d_i]); empty does not prove feasibility.
   */
  infeasible: InfeasibleConstraint[];
}

/** The limit's verdict on the start displacements (lattice.displacements), for the points a step leaves. */
export interface LimitStart {
  bound: number;
  /** max over axes of |start displacement| per control point, spacing units. */
  worst: Float64Array;
  /** The control points above the bound, in index order. */
  over: Int32Array;
  /** How many are above bound·(1 + 1e-12) (still above it after any scaling of a step). */
  overScaled: number;
}

/** Component a, in spacing units, of the vector at v[o ..]. */
function loc(inv: Float64Array, dim: number, v: ArrayLike<number>, o: number, a: number): number {
  let s = 0;
  for (let c = 0; c < dim; c++) s += inv[a * dim + c] * v[o + c];
  return s;
}

/** The start's verdict against the bound L. Allocates; O(N). */
export function limitStart(lattice: Lattice, spacing: LatticeSpacing, L: number): LimitStart {
  const dim = lattice.dim;
  const d0 = lattice.displacements;
  const N = d0.length / dim;
  const worst = new Float64Array(N);
  const over: number[] = [];
  let overScaled = 0;
  for (let i = 0; i < N; i++) {
    let w = 0;
    for (let a = 0; a < dim; a++) w = Math.max(w, Math.abs(loc(spacing.inverse, dim, d0, i * dim, a)));
    worst[i] = w;
    if (w > L) over.push(i);
    if (w > L * (1 + 1e-12)) overScaled++;
  }
  return { bound: L, worst, over: Int32Array.from(over), overScaled };
}

/**
 * Checks the total displacement (old + delta) of every control point against L and, with onLimit 'scale' and a
 * violation, scales delta in place by the largest factor that fits. `moved`: the `count` control points (in index
 * order) outside which delta is zero, with `start` = limitStart(lattice, spacing, L); null: every point is checked
 * (start unused). Returns the report (its `max` is filled in by the caller, after the solve) and the factor.
 * Allocates the report.
 */
export function applyLimit(
  lattice: Lattice,
  spacing: LatticeSpacing,
  L: number,
  onLimit: 'report' | 'scale',
  delta: Float64Array,
  dq: Float64Array,
  rows: ConstraintRows,
  pinned: Uint8Array,
  moved: Int32Array | null,
  count: number,
  start: LimitStart | null,
): { limit: ManipLimitReport; scale: number } {
  const dim = lattice.dim;
  const N = delta.length / dim;
  const k = rows.len.length;
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
  let scale = 1;
  const inv = spacing.inverse;
  const d0 = lattice.displacements;
  const m = moved ? count : N;
  const outside = moved && start ? start : null;
  const movedOver: number[] = [];
  const movedValue: number[] = [];
  let violatingCount = 0;
  let wasOver = 0, wasOverScaled = 0;
  let sMax = 1;
  for (let e = 0; e < m; e++) {
    const i = moved ? moved[e] : e;
    let worst = 0;
    for (let a = 0; a < dim; a++) {
      const old = loc(inv, dim, d0, i * dim, a);
      const step = loc(inv, dim, delta, i * dim, a);
      worst = Math.max(worst, Math.abs(old + step));
      if (step !== 0) {
        const bound = Math.max(L, Math.abs(old));
        const s = ((step > 0 ? bound : -bound) - old) / step;
        if (s < sMax) sMax = Math.max(0, s);
      }
    }
    if (worst > L) {
      violatingCount++;
      movedOver.push(i);
      movedValue.push(worst);
    }
    if (outside && outside.worst[i] > L) wasOver++;
    if (outside && outside.worst[i] > L * (1 + 1e-12)) wasOverScaled++;
  }
  if (outside) violatingCount += outside.over.length - wasOver;
  const violating = listViolations(lattice, movedOver, movedValue, outside, moved, count);
  const infeasible: InfeasibleConstraint[] = [];
  for (let c = 0; c < k; c++)
    for (let a = 0; a < dim; a++) {
      const need = loc(inv, dim, dq, c * dim, a);
      let lo = 0, hi = 0;
      for (let e = 0; e < rowLen[c]; e++) {
        const i = rowIdx[c * S + e];
        if (pinned[i]) continue;
        const b = rowVal[c * S + e];
        const old = loc(inv, dim, d0, i * dim, a);
        lo += b * (-L - old);
        hi += b * (L - old);
      }
      const slack = 1e-12 * Math.max(1, Math.abs(need));
      if (need < lo - slack || need > hi + slack) infeasible.push({ constraint: c, axis: AXIS_NAMES[a], needed: need, reachable: [lo, hi] });
    }
  let stillViolating = violatingCount;
  if (onLimit === 'scale' && violatingCount > 0) {
    scale = sMax;
    // What is left above the bound after scaling: displacements that were already there before the request.
    stillViolating = outside ? outside.overScaled - wasOverScaled : 0;
    for (let e = 0; e < m; e++) {
      const i = moved ? moved[e] : e;
      for (let a = 0; a < dim; a++) delta[i * dim + a] *= scale;
      let worst = 0;
      for (let a = 0; a < dim; a++) worst = Math.max(worst, Math.abs(loc(inv, dim, d0, i * dim, a) + loc(inv, dim, delta, i * dim, a)));
      if (worst > L * (1 + 1e-12)) stillViolating++;
    }
  }
  const limit: ManipLimitReport = {
    bound: L,
    status: violatingCount === 0 ? 'within' : stillViolating === 0 ? 'scaled' : 'exceeds',
    max: 0,
    violating,
    violatingCount,
    scale,
    infeasible,
  };
  return { limit, scale };
}

/** The report's list: the first LISTED violations in index order, the moved points' and the start's others merged. */
function listViolations(
  lattice: Lattice,
  movedOver: number[],
  movedValue: number[],
  outside: LimitStart | null,
  moved: Int32Array | null,
  count: number,
): LimitViolation[] {
  const list: LimitViolation[] = [];
  const over = outside ? outside.over : null;
  let p = 0, q = 0, r = 0;
  while (list.length < LISTED) {
    // The next start violation the step leaves (moved points are measured anew).
    if (over && moved)
      while (q < over.length) {
        while (r < count && moved[r] < over[q]) r++;
        if (r < count && moved[r] === over[q]) q++;
        else break;
      }
    const fromStart = over !== null && q < over.length;
    const fromMoved = p < movedOver.length;
    if (!fromStart && !fromMoved) break;
    if (fromMoved && (!fromStart || movedOver[p] < over![q])) {
      list.push({ index: movedOver[p], multiIndex: controlMultiIndex(lattice, movedOver[p]), value: movedValue[p] });
      p++;
    } else {
      const i = over![q++];
      list.push({ index: i, multiIndex: controlMultiIndex(lattice, i), value: outside!.worst[i] });
    }
  }
  return list;
}
