/**
 * Direct manipulation — inverse FFD (thesis §2.3.3, §3.1.1; Hsu, Hughes, Kaufman 1992; SPEC §2).
 *
 * k constraints "the point at normalised parameters u_c moves by ΔQ_c" (or "moves to X_c", ΔQ_c = X_c − F(u_c))
 * give the linear system B ΔP = ΔQ, B the k×N matrix of basis products (basis-row.ts), ΔP the N×dim control
 * displacements, ΔQ k×dim. Pinned control points are removed from the unknowns (their columns dropped), and so
 * are control points no constraint touches (zero columns get zero displacement in the min-norm solution anyway).
 * The solution is the minimum-Frobenius-norm least-squares one, ΔP = B⁺ΔQ (thesis §2.2.5), B⁺ from the SVD
 * (linalg/pinv.ts). For one constraint B⁺ = Bᵀ/(BBᵀ), i.e. thesis eq. 3.14: ΔP_i = b_i ΔQ / Σ_l b_l².
 *
 * Any basis: with fixed weights a NURBS map is linear in the control points, so the same holds exactly with the
 * rational basis R_i (see basis-row.ts); nothing is linearised.
 */
import { FfdError } from '../errors';
import { evaluateAtKnotParameters } from '../lattice/eval-pointwise';
import { evaluationControl, knotParameter } from '../lattice/grid';
import { AXIS_NAMES, controlCount, controlMultiIndex, type Lattice } from '../lattice/lattice';
import { matrix, multiply } from '../linalg/matrix';
import { defaultRankTol, pinvOfSvd, rankOfSingularValues } from '../linalg/pinv';
import { svd } from '../linalg/svd';
import { latticeSpacing, maxDisplacement, type MaxDisplacement } from '../check/spacing';
import { basisSupport, supportSize, validateParameters } from './basis-row';
import { borderControlMask, pinMask, type PinSpec } from './pins';

export interface ManipConstraint {
  /** Normalised parameters (u, v[, w]) ∈ [0, 1]^dim of the point on the deformed surface. */
  at: ArrayLike<number>;
  /** Its displacement ΔQ (dim numbers) … */
  by?: ArrayLike<number>;
  /** … or its target position X: ΔQ = X − F(at). Give exactly one of `by` and `to`. */
  to?: ArrayLike<number>;
}

export interface ManipOptions {
  /** Pinned control points (excluded from the unknowns): 'border', 'boundary' (pins.ts) or a list of indices. */
  pin?: PinSpec;
  /** Also pin the lattice border (shortcut; combines with `pin`). */
  pinBorder?: boolean;
  /**
   * Upper bound on the TOTAL displacement (old + new) of every control point, |ΔP|∞ in spacing units
   * (check/spacing.ts), e.g. 0.48 (Theorem 17). Checked on the min-norm solution; see ManipLimitReport.
   */
  limit?: number;
  /** 'report' (default): keep the min-norm solution and report violations; 'scale': shrink it to fit. */
  onLimit?: 'report' | 'scale';
  /** Singular values ≤ this count as zero (default max(k, n)·ε·σ₁, linalg/pinv.ts). */
  rankTolerance?: number;
}

export interface ConstraintConflict {
  /** Constraint indices (in the order given). */
  constraints: number[];
  reason: string;
}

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

export interface ManipResult {
  /** The new control displacements ΔP (N·dim, zero at pinned and untouched points). */
  delta: Float64Array;
  /** lattice.displacements + delta (a new array). */
  displacements: Float64Array;
  constraints: number;
  /** Free control points that influence some constraint (the unknowns; dim coordinates each). */
  unknowns: number;
  pinned: number;
  /** Rank of the k × unknowns matrix B. */
  rank: number;
  singularValues: Float64Array;
  /** Requested ΔQ, k·dim. */
  requested: Float64Array;
  /** Achieved B ΔP, k·dim. */
  achieved: Float64Array;
  /** ‖B ΔP − ΔQ‖_F against the request. */
  residual: number;
  /** Per constraint ‖(B ΔP − ΔQ)_c‖₂. */
  residuals: Float64Array;
  /** Every constraint met: residual ≤ EXACT_TOLERANCE·max(1, max |ΔQ|) = 1e-10·max(1, max |ΔQ|). */
  exact: boolean;
  conflicts: ConstraintConflict[];
  /** Largest total control displacement in spacing units (after the solve). */
  maxDisplacement: MaxDisplacement;
  limit: ManipLimitReport | null;
}

/** A constraint counts as met when its residual is ≤ EXACT_TOLERANCE·max(1, max |ΔQ|). */
const EXACT_TOLERANCE = 1e-10;

interface Prepared {
  k: number;
  dq: Float64Array;
  params: Float64Array;
}

function prepare(lattice: Lattice, constraints: readonly ManipConstraint[]): Prepared {
  const dim = lattice.dim;
  if (!Array.isArray(constraints)) throw new FfdError('constraints', constraints, 'must be a list of {at, by | to}');
  const k = constraints.length;
  if (k === 0) throw new FfdError('constraints', 0, 'must list at least one constraint');
  const dq = new Float64Array(k * dim);
  const params = new Float64Array(k * dim);
  let ctrl: { ctrl: Float64Array; comps: number } | null = null;
  const knotPar = new Float64Array(3);
  const cur = new Float64Array(3);
  for (let c = 0; c < k; c++) {
    const con = constraints[c];
    const f = `constraints[${c}]`;
    if (!con || typeof con !== 'object') throw new FfdError(f, con, 'must be an object {at, by | to}');
    validateParameters(lattice, con.at, `${f}.at`);
    for (let a = 0; a < dim; a++) params[c * dim + a] = con.at[a];
    const hasBy = con.by !== undefined, hasTo = con.to !== undefined;
    if (hasBy === hasTo) throw new FfdError(f, Object.keys(con), 'must give exactly one of "by" (a displacement) and "to" (a target point)');
    const v = (hasBy ? con.by : con.to)!;
    const vf = `${f}.${hasBy ? 'by' : 'to'}`;
    if (typeof v !== 'object' || v.length !== dim) throw new FfdError(vf, v, `must be ${dim} numbers`);
    for (let a = 0; a < dim; a++)
      if (typeof v[a] !== 'number' || !Number.isFinite(v[a])) throw new FfdError(`${vf}[${a}]`, v[a], 'must be a finite number');
    if (hasBy) for (let a = 0; a < dim; a++) dq[c * dim + a] = v[a];
    else {
      ctrl ??= evaluationControl(lattice, 'deformed');
      for (let a = 0; a < dim; a++) knotPar[a] = knotParameter(lattice, a, con.at[a]);
      evaluateAtKnotParameters(lattice, ctrl.ctrl, ctrl.comps, knotPar, 0, cur, 0);
      for (let a = 0; a < dim; a++) dq[c * dim + a] = v[a] - cur[a];
    }
  }
  return { k, dq, params };
}

/**
 * Solves the direct-manipulation problem (see the module doc). Does NOT modify the lattice: the result carries
 * `delta` and the new `displacements`; applyDirectManipulation writes them. Throws FfdError for malformed
 * constraints (NaN, parameters outside [0, 1], both or neither of by/to), bad options, and when every control
 * point is pinned. Conflicting or unreachable constraints are not errors: they are reported (`exact`, `conflicts`,
 * `residuals`) with the least-squares answer. Allocates.
 */
export function solveDirectManipulation(
  lattice: Lattice,
  constraints: readonly ManipConstraint[],
  options: ManipOptions = {},
): ManipResult {
  const dim = lattice.dim;
  const N = controlCount(lattice);
  const { k, dq, params } = prepare(lattice, constraints);
  const limitValue = options.limit;
  if (limitValue !== undefined && (typeof limitValue !== 'number' || !(limitValue > 0) || !Number.isFinite(limitValue)))
    throw new FfdError('limit', limitValue, 'must be a positive number (spacing units)');
  const onLimit = options.onLimit ?? 'report';
  if (onLimit !== 'report' && onLimit !== 'scale') throw new FfdError('onLimit', onLimit, 'must be "report" or "scale"');
  const tolOpt = options.rankTolerance;
  if (tolOpt !== undefined && (typeof tolOpt !== 'number' || !(tolOpt >= 0) || !Number.isFinite(tolOpt)))
    throw new FfdError('rankTolerance', tolOpt, 'must be a finite non-negative number');

  const pinned = pinMask(lattice, options.pin);
  if (options.pinBorder) {
    const border = borderControlMask(lattice);
    for (let i = 0; i < N; i++) pinned[i] |= border[i];
  }
  let nPinned = 0;
  for (let i = 0; i < N; i++) nPinned += pinned[i];
  if (nPinned === N) throw new FfdError('pin', `${nPinned} of ${N} control points`, 'leaves no free control point to move');

  // Sparse rows, then the column map of free control points in the union of supports.
  const S = supportSize(lattice);
  const rowIdx = new Int32Array(k * S);
  const rowVal = new Float64Array(k * S);
  const rowLen = new Int32Array(k);
  const col = new Int32Array(N).fill(-1);
  const cols: number[] = [];
  for (let c = 0; c < k; c++) {
    const m = basisSupport(lattice, params, c * dim, rowIdx.subarray(c * S), rowVal.subarray(c * S));
    rowLen[c] = m;
    for (let e = 0; e < m; e++) {
      const i = rowIdx[c * S + e];
      if (!pinned[i] && rowVal[c * S + e] !== 0 && col[i] < 0) {
        col[i] = cols.length;
        cols.push(i);
      }
    }
  }
  const n = cols.length;
  const B = matrix(k, n);
  for (let c = 0; c < k; c++)
    for (let e = 0; e < rowLen[c]; e++) {
      const j = col[rowIdx[c * S + e]];
      if (j >= 0) B.data[c * n + j] += rowVal[c * S + e];
    }
  const Q = matrix(k, dim, dq.slice());
  const dec = svd(B);
  const sv = dec.S;
  const tol = tolOpt ?? defaultRankTol(k, n, sv.length > 0 ? sv[0] : 0);
  const rank = rankOfSingularValues(sv, tol);
  const X = multiply(pinvOfSvd(dec, k, n, tol), Q); // n × dim

  const delta = new Float64Array(N * dim);
  for (let j = 0; j < n; j++) for (let a = 0; a < dim; a++) delta[cols[j] * dim + a] = X.data[j * dim + a];

  // Limit: check, prove infeasibility per constraint, optionally scale.
  const spacing = latticeSpacing(lattice);
  let limit: ManipLimitReport | null = null;
  let scale = 1;
  if (limitValue !== undefined) {
    const L = limitValue;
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
    limit = {
      bound: L,
      status: violatingCount === 0 ? 'within' : stillViolating === 0 ? 'scaled' : 'exceeds',
      max: 0,
      violating,
      violatingCount,
      scale,
      infeasible,
    };
  }

  // Achieved B ΔP and residuals against the request.
  const achieved = new Float64Array(k * dim);
  for (let c = 0; c < k; c++)
    for (let e = 0; e < rowLen[c]; e++) {
      const i = rowIdx[c * S + e];
      const b = rowVal[c * S + e];
      for (let a = 0; a < dim; a++) achieved[c * dim + a] += b * delta[i * dim + a];
    }
  const residuals = new Float64Array(k);
  let res2 = 0, qmax = 0;
  for (let c = 0; c < k; c++) {
    let r2 = 0;
    for (let a = 0; a < dim; a++) {
      const r = achieved[c * dim + a] - dq[c * dim + a];
      r2 += r * r;
      qmax = Math.max(qmax, Math.abs(dq[c * dim + a]));
    }
    residuals[c] = Math.sqrt(r2);
    res2 += r2;
  }
  const exactTol = EXACT_TOLERANCE * Math.max(1, qmax);
  const displacements = new Float64Array(N * dim);
  for (let i = 0; i < displacements.length; i++) displacements[i] = lattice.displacements[i] + delta[i];
  const maxDisp = maxDisplacement(lattice, spacing, displacements);
  if (limit) limit.max = maxDisp.value;

  const conflicts = findConflicts(lattice, constraints, params, dq, rowIdx, rowVal, rowLen, S, pinned, residuals, exactTol, rank, scale);
  return {
    delta,
    displacements,
    constraints: k,
    unknowns: n,
    pinned: nPinned,
    rank,
    singularValues: sv,
    requested: dq,
    achieved,
    residual: Math.sqrt(res2),
    residuals,
    exact: scale === 1 && residuals.every((r) => r <= exactTol),
    conflicts,
    maxDisplacement: maxDisp,
    limit,
  };
}

function findConflicts(
  lattice: Lattice,
  constraints: readonly ManipConstraint[],
  params: Float64Array,
  dq: Float64Array,
  rowIdx: Int32Array,
  rowVal: Float64Array,
  rowLen: Int32Array,
  S: number,
  pinned: Uint8Array,
  residuals: Float64Array,
  tol: number,
  rank: number,
  scale: number,
): ConstraintConflict[] {
  const dim = lattice.dim;
  const k = constraints.length;
  const conflicts: ConstraintConflict[] = [];
  const covered = new Uint8Array(k);
  const fmt = (c: number) => Array.from(params.subarray(c * dim, (c + 1) * dim)).join(', ');
  // The same parameters asked to move differently.
  for (let c = 0; c < k; c++) {
    if (covered[c]) continue;
    const group = [c];
    for (let d = c + 1; d < k; d++) {
      let same = true;
      for (let a = 0; a < dim && same; a++) same = params[c * dim + a] === params[d * dim + a];
      if (same) group.push(d);
    }
    if (group.length < 2) continue;
    let differ = false;
    for (const d of group)
      for (let a = 0; a < dim; a++) if (Math.abs(dq[d * dim + a] - dq[c * dim + a]) > tol) differ = true;
    if (differ) {
      group.forEach((d) => (covered[d] = 1));
      conflicts.push({
        constraints: group,
        reason: `the same point (${fmt(c)}) is asked to move by different displacements; the least-squares answer moves it by their mean`,
      });
    }
  }
  for (let c = 0; c < k; c++) {
    if (covered[c]) continue;
    let free = 0;
    for (let e = 0; e < rowLen[c]; e++) if (!pinned[rowIdx[c * S + e]] && rowVal[c * S + e] !== 0) free++;
    let moving = false;
    for (let a = 0; a < dim; a++) if (dq[c * dim + a] !== 0) moving = true;
    if (free === 0 && moving) {
      covered[c] = 1;
      conflicts.push({
        constraints: [c],
        reason: `no free control point influences the point at (${fmt(c)}): every control point of its support is pinned`,
      });
    }
  }
  if (scale === 1) {
    const rest: number[] = [];
    for (let c = 0; c < k; c++) if (!covered[c] && residuals[c] > tol) rest.push(c);
    if (rest.length > 0)
      conflicts.push({
        constraints: rest,
        reason: `these constraints are linearly dependent (rank ${rank} < ${k} constraints) with inconsistent targets; the least-squares answer misses them`,
      });
  }
  return conflicts;
}

/**
 * Solves like solveDirectManipulation and ADDS the result to lattice.displacements in place (mutates the
 * lattice; nothing else changes). Returns the result.
 */
export function applyDirectManipulation(
  lattice: Lattice,
  constraints: readonly ManipConstraint[],
  options: ManipOptions = {},
): ManipResult {
  const r = solveDirectManipulation(lattice, constraints, options);
  lattice.displacements.set(r.displacements);
  return r;
}
