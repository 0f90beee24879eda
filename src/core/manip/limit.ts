/**
 * The displacement limit of direct manipulation (thesis Theorem 17's 0.48 of the spacing, or any bound): which
 * control points the min-norm ΔP pushes past it, which constraints no displacement within it can meet, and with
 * onLimit 'scale' the factor that shrinks ΔP until it fits. All in spacing units (check/spacing.ts), |·|∞ per point.
 */
import { AXIS_NAMES, controlMultiIndex, type Lattice } from '../lattice/lattice';
import type { LatticeSpacing } from '../check/spacing';
import type { ConstraintRows } from './basis-row';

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
  /** Control points above the bound before scaling (at most 50 listed), and how many there are. */
  violating: LimitViolation[];
  violatingCount: number;
  scale: number;
  /**
   * Constraints that NO displacement within the bound can meet (proof: b ≥ 0, so Σ b_i ΔP_i over the free points
   * lies in Σ b_i [−L − d_i, L − d_i]); empty does not prove feasibility.
   */
  infeasible: InfeasibleConstraint[];
}

/**
 * Checks the total displacement (old + delta) of every control point against L and, with onLimit 'scale' and a
 * violation, scales delta in place by the largest factor that fits. Returns the report (its `max` is filled in by
 * the caller, after the solve) and the factor. Allocates the report.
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
): { limit: ManipLimitReport; scale: number } {
  const dim = lattice.dim;
  const N = delta.length / dim;
  const k = rows.len.length;
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
  let scale = 1;
  const inv = spacing.inverse;
  const d0 = lattice.displacements;
  const loc = (v: ArrayLike<number>, o: number, a: number): number => {
    let s = 0;
    for (let c = 0; c < dim; c++) s += inv[a * dim + c] * v[o + c];
    return s;
  };
  const violating: LimitViolation[] = [];
  let violatingCount = 0;
  let sMax = 1;
  for (let i = 0; i < N; i++) {
    let worst = 0;
    for (let a = 0; a < dim; a++) {
      const old = loc(d0, i * dim, a);
      const step = loc(delta, i * dim, a);
      worst = Math.max(worst, Math.abs(old + step));
      if (step !== 0) {
        const bound = Math.max(L, Math.abs(old));
        const s = ((step > 0 ? bound : -bound) - old) / step;
        if (s < sMax) sMax = Math.max(0, s);
      }
    }
    if (worst > L) {
      violatingCount++;
      if (violating.length < 50) violating.push({ index: i, multiIndex: controlMultiIndex(lattice, i), value: worst });
    }
  }
  const infeasible: InfeasibleConstraint[] = [];
  for (let c = 0; c < k; c++)
    for (let a = 0; a < dim; a++) {
      const need = loc(dq, c * dim, a);
      let lo = 0, hi = 0;
      for (let e = 0; e < rowLen[c]; e++) {
        const i = rowIdx[c * S + e];
        if (pinned[i]) continue;
        const b = rowVal[c * S + e];
        const old = loc(d0, i * dim, a);
        lo += b * (-L - old);
        hi += b * (L - old);
      }
      const slack = 1e-12 * Math.max(1, Math.abs(need));
      if (need < lo - slack || need > hi + slack) infeasible.push({ constraint: c, axis: AXIS_NAMES[a], needed: need, reachable: [lo, hi] });
    }
  let stillViolating = violatingCount;
  if (onLimit === 'scale' && violatingCount > 0) {
    scale = sMax;
    for (let i = 0; i < delta.length; i++) delta[i] *= scale;
    // What is left above the bound after scaling: displacements that were already there before the request.
    stillViolating = 0;
    for (let i = 0; i < N; i++) {
      let worst = 0;
      for (let a = 0; a < dim; a++) worst = Math.max(worst, Math.abs(loc(d0, i * dim, a) + loc(delta, i * dim, a)));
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
