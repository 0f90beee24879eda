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
 *
 * Smooth solutions, symmetry, continuity, locks and extra linear rows (docs/mathematics.md#smooth-direct-manipulation):
 * continuity pins rings (pins.ts); any other option switches to the weighted solve of smooth-solve.ts, which
 * minimises ‖ΔP‖²_W (energy.ts) over the allowed displacements ΔP = T y (reduced-unknowns.ts: pins, locks.ts,
 * symmetry.ts) subject to the point rows and the rows of linear-constraints.ts. Without them (energy 'norm') the
 * min-norm path above runs unchanged, bit for bit.
 */
import { FfdError } from '../errors';
import { evaluateAtKnotParameters } from '../lattice/eval-pointwise';
import { evaluationControl, knotParameter } from '../lattice/grid';
import { controlCount, type Lattice } from '../lattice/lattice';
import { matrix, multiply } from '../linalg/matrix';
import { defaultRankTol, pinvOfSvd, rankOfSingularValues } from '../linalg/pinv';
import { svd } from '../linalg/svd';
import { latticeSpacing, maxDisplacement, type MaxDisplacement } from '../check/spacing';
import { constraintRows, validateParameters, type ConstraintRows } from './basis-row';
import { findConflicts, type ConstraintConflict } from './conflicts';
import { applyLimit, type ManipLimitReport } from './limit';
import { validateEnergy, energyMatrix, type EnergySpec } from './energy';
import { areaRow, barycentreRows, measureChange, volumeRow, type LinearRow, type MeasureChange } from './linear-constraints';
import { lockMask, type LockSpec } from './locks';
import { borderControlMask, continuityMask, pinMask, type ContinuitySpec, type PinSpec } from './pins';
import { expandReduced, reducedUnknowns } from './reduced-unknowns';
import { solveWeighted } from './smooth-solve';
import { mirrorOf, type SymmetrySpec } from './symmetry';
import type { Mesh } from '../mesh/mesh';
import { restrictToFoldFree, type NoFoldOptions, type NoFoldReport } from './no-fold';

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
  /** The energy ΔP minimises: 'norm' (default, ‖ΔP‖₂), 'membrane' or 'bending' mixed with λ·I (energy.ts). */
  energy?: EnergySpec;
  /** A mirror plane: mirrored control points move mirrored, points on it within it (symmetry.ts). */
  symmetry?: SymmetrySpec;
  /** C⁰/C¹/C² continuity with the undeformed space outside the frame, on every side or per side (pins.ts). */
  continuity?: ContinuitySpec;
  /** The axes control points may move along, for all or per point (locks.ts). */
  lock?: LockSpec;
  /** Embedded world points (flat, dim each) whose deformed barycentre stays put. */
  fixBarycentre?: ArrayLike<number>;
  /** 2D: a closed polygon of embedded world points (flat) whose area is preserved to first order. */
  preserveArea?: ArrayLike<number>;
  /** 3D: a closed triangle mesh of embedded world points whose volume is preserved to first order. */
  preserveVolume?: Mesh;
  /**
   * Fold-free: apply only the largest fraction of ΔP (after `limit` scaling) whose result is proven injective
   * (no-fold.ts; docs/mathematics.md#fold-free-direct-manipulation); true, or the certified test's options.
   */
  noFold?: boolean | NoFoldOptions;
}

/** The residual cᵀΔP of one extra linear row (0 is met). */
export interface LinearRowResidual {
  label: string;
  residual: number;
}

export interface ManipResult {
  /** The new control displacements ΔP (N·dim, zero at pinned and untouched points). */
  delta: Float64Array;
  /** lattice.displacements + delta (a new array). */
  displacements: Float64Array;
  constraints: number;
  /**
   * Free control points that influence some constraint (the unknowns; dim coordinates each); with the weighted
   * solve, every free control point (the energy couples them all).
   */
  unknowns: number;
  /** Columns of the reduced system: unknowns·dim for the min-norm path, fewer with locks or symmetry. */
  reducedUnknowns: number;
  /** Pinned control points (pins, border and continuity rings). */
  pinned: number;
  /** Rank of the k × unknowns matrix B, or with the weighted solve of its (k·dim + extra rows) × reduced matrix. */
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
  /** The energy used and its λ (0 for norm). */
  energy: { kind: EnergySpec['kind']; lambda: number };
  /** The extra linear rows (barycentre, area, volume) and their residuals cᵀΔP after the step. */
  linear: LinearRowResidual[];
  /** The exact area (2D) or volume (3D) change of the preserved shape after the step; null without one. */
  measure: MeasureChange | null;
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
  if (options.continuity !== undefined) {
    const rings = continuityMask(lattice, options.continuity);
    for (let i = 0; i < N; i++) pinned[i] |= rings[i];
  }
  let nPinned = 0;
  for (let i = 0; i < N; i++) nPinned += pinned[i];
  if (nPinned === N) throw new FfdError('pin', `${nPinned} of ${N} control points`, 'leaves no free control point to move');

  const energy = validateEnergy(options.energy);
  const mirror = options.symmetry === undefined ? null : mirrorOf(lattice, options.symmetry);
  const lock = lockMask(lattice, options.lock);
  const extra = linearRows(lattice, options);
  const rows = constraintRows(lattice, params, k);
  const delta = new Float64Array(N * dim);
  let solved: { unknowns: number; reduced: number; rank: number; singularValues: Float64Array; rankNote: string };
  if (energy.kind === 'norm' && !mirror && !lock && extra.length === 0) solved = solveMinNorm(lattice, rows, dq, pinned, tolOpt, delta);
  else {
    const T = reducedUnknowns(lattice, pinned, lock, mirror);
    if (T.count === 0) throw new FfdError('lock', options.lock ?? options.symmetry, 'leaves no control point free to move (with the pins and the mirror plane)');
    const w = solveWeighted(lattice, rows, dq, extra, energyMatrix(lattice, energy.kind, energy.lambda), T, tolOpt);
    expandReduced(T, w.y, dim, lock, mirror, delta);
    solved = { unknowns: T.freePoints, reduced: T.count, rank: w.rank, singularValues: w.singularValues, rankNote: `rank ${w.rank} of ${w.rows} rows` };
  }

  // Limit: check, prove infeasibility per constraint, optionally scale.
  const spacing = latticeSpacing(lattice);
  const { limit, scale } = limitValue === undefined ? { limit: null, scale: 1 } : applyLimit(lattice, spacing, limitValue, onLimit, delta, dq, rows, pinned);

  // Achieved B ΔP and residuals against the request.
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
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
  const linear = extra.map((row) => {
    let s = 0;
    for (let e = 0; e < delta.length; e++) s += row.coef[e] * delta[e];
    return { label: row.label, residual: s };
  });
  const displacements = new Float64Array(N * dim);
  for (let i = 0; i < displacements.length; i++) displacements[i] = lattice.displacements[i] + delta[i];
  const maxDisp = maxDisplacement(lattice, spacing, displacements);
  if (limit) limit.max = maxDisp.value;
  const shape = options.preserveArea !== undefined ? { polygon: options.preserveArea } : options.preserveVolume !== undefined ? { mesh: options.preserveVolume } : null;

  const conflicts = findConflicts(lattice, params, dq, rows, pinned, residuals, exactTol, solved.rankNote, scale);
  const result: ManipResult = {
    delta,
    displacements,
    constraints: k,
    unknowns: solved.unknowns,
    reducedUnknowns: solved.reduced,
    pinned: nPinned,
    rank: solved.rank,
    singularValues: solved.singularValues,
    requested: dq,
    achieved,
    residual: Math.sqrt(res2),
    residuals,
    exact: scale === 1 && residuals.every((r) => r <= exactTol) && linear.every((l) => Math.abs(l.residual) <= exactTol),
    conflicts,
    maxDisplacement: maxDisp,
    limit,
    energy,
    linear,
    measure: null,
    fold: null,
  };
  const noFold = options.noFold;
  if (noFold !== undefined && typeof noFold !== 'boolean' && (typeof noFold !== 'object' || noFold === null))
    throw new FfdError('noFold', noFold, 'must be true, false or the options {maxSubdivisions, maxPatches}');
  if (noFold) {
    restrictToFoldFree(lattice, result, noFold === true ? {} : noFold);
    // The extra rows are linear in ΔP: their residuals scale with the applied fraction.
    const s = result.fold!.fraction;
    for (const l of linear) l.residual *= s;
  }
  if (shape) result.measure = measureChange(lattice, result.displacements, shape);
  return result;
}

/** The extra linear rows the options ask for (barycentre, area, volume). Allocates. */
function linearRows(lattice: Lattice, options: ManipOptions): LinearRow[] {
  const rows: LinearRow[] = [];
  if (options.fixBarycentre !== undefined) rows.push(...barycentreRows(lattice, options.fixBarycentre));
  if (options.preserveArea !== undefined) rows.push(areaRow(lattice, options.preserveArea));
  if (options.preserveVolume !== undefined) rows.push(volumeRow(lattice, options.preserveVolume));
  return rows;
}

/**
 * The minimum-norm path (thesis eq. 3.14 generalised): ΔP = B⁺ΔQ over the free control points some constraint
 * touches (zero columns get zero displacement in the min-norm solution anyway). Writes delta. Allocates.
 */
function solveMinNorm(
  lattice: Lattice,
  rows: ConstraintRows,
  dq: Float64Array,
  pinned: Uint8Array,
  tolOpt: number | undefined,
  delta: Float64Array,
): { unknowns: number; reduced: number; rank: number; singularValues: Float64Array; rankNote: string } {
  const dim = lattice.dim;
  const N = controlCount(lattice);
  const k = rows.len.length;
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
  for (let j = 0; j < n; j++) for (let a = 0; a < dim; a++) delta[cols[j] * dim + a] = X.data[j * dim + a];
  return { unknowns: n, reduced: n * dim, rank, singularValues: sv, rankNote: `rank ${rank} < ${k} constraints` };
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
