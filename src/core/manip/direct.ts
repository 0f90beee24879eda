/**
 * Direct manipulation — inverse FFD (thesis §2.3.3, §3.1.1; Hsu, Hughes, Kaufman 1992; docs/mathematics.md#direct-manipulation).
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
import { controlCount, type Lattice } from '../lattice/lattice';
import { matrix, multiply } from '../linalg/matrix';
import { defaultRankTol, pinvOfSvd, rankOfSingularValues } from '../linalg/pinv';
import { svd } from '../linalg/svd';
import { latticeSpacing, maxDisplacement, type MaxDisplacement } from '../check/spacing';
import { constraintRows, validateParameters } from './basis-row';
import { findConflicts, type ConstraintConflict } from './conflicts';
import { applyLimit, type ManipLimitReport } from './limit';
import { restrictToFoldFree, type NoFoldOptions, type NoFoldReport } from './no-fold';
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
  /**
   * Fold-free: apply only the largest fraction of ΔP (after `limit` scaling) whose result is proven injective
   * (no-fold.ts; docs/mathematics.md#fold-free-direct-manipulation); true, or the certified test's options.
   */
  noFold?: boolean | NoFoldOptions;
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
  /** With `noFold`: the fraction applied, the proof and where it stopped (no-fold.ts); else null. */
  fold: NoFoldReport | null;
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
  const rows = constraintRows(lattice, params, k);
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
  const col = new Int32Array(N).fill(-1);
  const cols: number[] = [];
  for (let c = 0; c < k; c++)
    for (let e = 0; e < rowLen[c]; e++) {
      const i = rowIdx[c * S + e];
      if (!pinned[i] && rowVal[c * S + e] !== 0 && col[i] < 0) {
        col[i] = cols.length;
        cols.push(i);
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
  const { limit, scale } = limitValue === undefined ? { limit: null, scale: 1 } : applyLimit(lattice, spacing, limitValue, onLimit, delta, dq, rows, pinned);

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

  const conflicts = findConflicts(lattice, params, dq, rows, pinned, residuals, exactTol, rank, scale);
  const result: ManipResult = {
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
    fold: null,
  };
  const noFold = options.noFold;
  if (noFold !== undefined && typeof noFold !== 'boolean' && (typeof noFold !== 'object' || noFold === null))
    throw new FfdError('noFold', noFold, 'must be true, false or the options {maxSubdivisions, maxPatches}');
  return noFold ? restrictToFoldFree(lattice, result, noFold === true ? {} : noFold) : result;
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
