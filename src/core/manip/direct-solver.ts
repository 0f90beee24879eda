/**
 * The direct-manipulation solver of direct.ts (docs/mathematics.md#direct-manipulation), bound to one lattice, its
 * start displacements and the options, so that the solves of one drag share what depends on those only: the pin
 * mask, the mirror, the locks and extra rows, the reduced unknowns and energy of the weighted solve, the spacing,
 * the limit's verdict on the start and the per-point maxima of the start (step-max.ts), the result buffers.
 *
 * The minimum-norm path then costs what the constraints touch, not the lattice size: ΔP is non-zero only on the
 * free control points of the constraints' supports (Π (p_a + 1) per constraint for a B-spline or NURBS lattice;
 * every control point for Bernstein, whose basis functions are non-zero everywhere), so a solve writes those into
 * buffers that are zero (delta) and the start (displacements) elsewhere, checks the limit on those points only and
 * finds the largest displacement from the moved points and the start's maxima. The weighted solve (energies,
 * mirror, locks, extra rows) couples every free control point through the energy or T, so it stays O(N) and more.
 * The noFold step certifies the start once per drag and, on each solve, only the cells whose control points move
 * (no-fold.ts).
 */
import { FfdError } from '../errors';
import { evaluateAtKnotParameters } from '../lattice/eval-pointwise';
import { evaluationControl, knotParameter } from '../lattice/grid';
import { controlCount, type Lattice } from '../lattice/lattice';
import { matrix, multiply } from '../linalg/matrix';
import { defaultRankTol, pinvOfSvd, rankOfSingularValues } from '../linalg/pinv';
import { svd } from '../linalg/svd';
import { latticeSpacing, maxDisplacement, type LatticeSpacing } from '../check/spacing';
import { constraintRows, validateParameters, type ConstraintRows } from './basis-row';
import { findConflicts } from './conflicts';
import type { ManipConstraint, ManipOptions, ManipResult } from './direct';
import { validateEnergy, energyMatrix } from './energy';
import { applyLimit, limitStart, type LimitStart } from './limit';
import { areaRow, barycentreRows, measureChange, volumeRow, type LinearRow } from './linear-constraints';
import { lockMask } from './locks';
import { restrictToFoldFree, type NoFoldContext } from './no-fold';
import { borderControlMask, continuityMask, pinMask } from './pins';
import { expandReduced, reducedUnknowns, type ReducedUnknowns } from './reduced-unknowns';
import { solveWeighted } from './smooth-solve';
import { stepMaxDisplacement, startMaxima, type StartMaxima } from './step-max';
import { mirrorOf, type Mirror } from './symmetry';

/** Solves direct-manipulation requests on one lattice with fixed options (directManipulationSolver). */
export interface DirectManipulationSolver {
  /** The lattice every solve starts from; its displacements must not change while the solver is used. */
  readonly lattice: Lattice;
  /**
   * solveDirectManipulation(lattice, constraints, options). The result's `delta` and `displacements` are this
   * solver's buffers: the next solve overwrites them.
   */
  solve(constraints: readonly ManipConstraint[]): ManipResult;
}

/** A constraint counts as met when its residual is ≤ EXACT_TOLERANCE·max(1, max |ΔQ|). */
const EXACT_TOLERANCE = 1e-10;

/** What depends on the lattice, its start and the options only. */
export interface SolverState {
  readonly lattice: Lattice;
  readonly options: ManipOptions;
  readonly limitValue: number | undefined;
  readonly onLimit: 'report' | 'scale';
  readonly tolOpt: number | undefined;
  readonly pinned: Uint8Array;
  readonly nPinned: number;
  readonly energy: ReturnType<typeof validateEnergy>;
  readonly mirror: Mirror | null;
  readonly lock: Uint8Array | null;
  readonly extra: LinearRow[];
  /** The weighted solve's reduced unknowns and energy matrix; null on the minimum-norm path. */
  readonly weighted: { T: ReducedUnknowns; W: Float64Array } | null;
  readonly spacing: LatticeSpacing;
  /** Result buffers: delta is zero and displacements the start (+ 0) outside the last solve's `moved` points. */
  readonly delta: Float64Array;
  readonly displacements: Float64Array;
  /** −1 everywhere between solves (the minimum-norm path's column map). */
  readonly col: Int32Array;
  moved: Int32Array;
  /** Solves so far. */
  solves: number;
  control: { ctrl: Float64Array; comps: number } | null;
  limitStart: LimitStart | null;
  maxima: StartMaxima | null;
  /** noFold's start certificate, shared by the solves of one drag (a drag's solver only; a single solve: undefined). */
  readonly foldContext: NoFoldContext | undefined;
}

/** A request's validated displacements ΔQ (k·dim) and parameters (k·dim). */
export interface Prepared {
  k: number;
  dq: Float64Array;
  params: Float64Array;
}

/** Validates the constraints and finds ΔQ (`to`: X − F(at), F of the start). Allocates. */
export function prepareConstraints(lattice: Lattice, constraints: readonly ManipConstraint[], state: SolverState | null): Prepared {
  const dim = lattice.dim;
  if (!Array.isArray(constraints)) throw new FfdError('constraints', constraints, 'must be a list of {at, by | to}');
  const k = constraints.length;
  if (k === 0) throw new FfdError('constraints', 0, 'must list at least one constraint');
  const dq = new Float64Array(k * dim);
  const params = new Float64Array(k * dim);
  let ctrl = state?.control ?? null;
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
      if (state) state.control = ctrl;
      for (let a = 0; a < dim; a++) knotPar[a] = knotParameter(lattice, a, con.at[a]);
      evaluateAtKnotParameters(lattice, ctrl.ctrl, ctrl.comps, knotPar, 0, cur, 0);
      for (let a = 0; a < dim; a++) dq[c * dim + a] = v[a] - cur[a];
    }
  }
  return { k, dq, params };
}

/** Validates the options and computes what every solve shares. Throws FfdError naming the option. Allocates; O(N) and more. */
export function solverState(lattice: Lattice, options: ManipOptions, forDrag = false): SolverState {
  const dim = lattice.dim;
  const N = controlCount(lattice);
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
  let weighted: SolverState['weighted'] = null;
  if (energy.kind !== 'norm' || mirror || lock || extra.length > 0) {
    const T = reducedUnknowns(lattice, pinned, lock, mirror);
    if (T.count === 0) throw new FfdError('lock', options.lock ?? options.symmetry, 'leaves no control point free to move (with the pins and the mirror plane)');
    weighted = { T, W: energyMatrix(lattice, energy.kind, energy.lambda) };
  }
  const d0 = lattice.displacements;
  const displacements = new Float64Array(N * dim);
  for (let i = 0; i < displacements.length; i++) displacements[i] = d0[i] + 0;
  return {
    lattice, options, limitValue, onLimit, tolOpt, pinned, nPinned, energy, mirror, lock, extra, weighted,
    spacing: latticeSpacing(lattice),
    delta: new Float64Array(N * dim),
    displacements,
    col: new Int32Array(N).fill(-1),
    moved: new Int32Array(0),
    solves: 0,
    control: null,
    limitStart: null,
    maxima: null,
    foldContext: forDrag ? {} : undefined,
  };
}

/** The extra linear rows the options ask for (barycentre, area, volume). Allocates. */
function linearRows(lattice: Lattice, options: ManipOptions): LinearRow[] {
  const rows: LinearRow[] = [];
  if (options.fixBarycentre !== undefined) rows.push(...barycentreRows(lattice, options.fixBarycentre));
  if (options.preserveArea !== undefined) rows.push(areaRow(lattice, options.preserveArea));
  if (options.preserveVolume !== undefined) rows.push(volumeRow(lattice, options.preserveVolume));
  return rows;
}

/** One solve from the start (see solveDirectManipulation): writes the state's buffers. Allocates the result. */
export function solvePrepared(state: SolverState, { k, dq, params }: Prepared): ManipResult {
  const { lattice, options, pinned, spacing, delta, displacements, weighted } = state;
  const dim = lattice.dim;
  const d0 = lattice.displacements;
  // Back to the start where the last solve moved points (the weighted path writes every point anyway).
  for (const i of state.moved)
    for (let a = 0; a < dim; a++) {
      delta[i * dim + a] = 0;
      displacements[i * dim + a] = d0[i * dim + a] + 0;
    }
  const rows = constraintRows(lattice, params, k);
  let solved: { unknowns: number; reduced: number; rank: number; singularValues: Float64Array; rankNote: string };
  let moved: Int32Array | null = null;
  if (!weighted) {
    const m = solveMinNorm(lattice, rows, dq, pinned, state.tolOpt, delta, state.col);
    moved = m.cols.sort();
    solved = m;
  } else {
    const w = solveWeighted(lattice, rows, dq, state.extra, weighted.W, weighted.T, state.tolOpt);
    expandReduced(weighted.T, w.y, dim, state.lock, state.mirror, delta);
    solved = { unknowns: weighted.T.freePoints, reduced: weighted.T.count, rank: w.rank, singularValues: w.singularValues, rankNote: `rank ${w.rank} of ${w.rows} rows` };
  }
  state.moved = moved ?? state.moved;
  // The first solve from a start scans every control point (as cheap as measuring the start would be); later
  // ones measure the moved points against the start's verdicts, computed once.
  const local = moved !== null && state.solves > 0;
  state.solves++;

  // Limit: check, prove infeasibility per constraint, optionally scale.
  let limitReport = null, scale = 1;
  if (state.limitValue !== undefined) {
    if (local) state.limitStart ??= limitStart(lattice, spacing, state.limitValue);
    ({ limit: limitReport, scale } = local
      ? applyLimit(lattice, spacing, state.limitValue, state.onLimit, delta, dq, rows, pinned, moved, moved!.length, state.limitStart)
      : applyLimit(lattice, spacing, state.limitValue, state.onLimit, delta, dq, rows, pinned, null, 0, null));
  }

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
  const linear = state.extra.map((row) => {
    let s = 0;
    for (let e = 0; e < delta.length; e++) s += row.coef[e] * delta[e];
    return { label: row.label, residual: s };
  });
  if (moved) for (const i of moved) for (let a = 0; a < dim; a++) displacements[i * dim + a] = d0[i * dim + a] + delta[i * dim + a];
  else for (let i = 0; i < displacements.length; i++) displacements[i] = d0[i] + delta[i];
  if (local) state.maxima ??= startMaxima(lattice, spacing);
  const maxDisp = local ? stepMaxDisplacement(lattice, spacing, state.maxima!, displacements, moved!, moved!.length) : maxDisplacement(lattice, spacing, displacements);
  if (limitReport) limitReport.max = maxDisp.value;
  const shape = options.preserveArea !== undefined ? { polygon: options.preserveArea } : options.preserveVolume !== undefined ? { mesh: options.preserveVolume } : null;

  const conflicts = findConflicts(lattice, params, dq, rows, pinned, residuals, exactTol, solved.rankNote, scale);
  const result: ManipResult = {
    delta,
    displacements,
    constraints: k,
    unknowns: solved.unknowns,
    reducedUnknowns: solved.reduced,
    pinned: state.nPinned,
    rank: solved.rank,
    singularValues: solved.singularValues,
    requested: dq,
    achieved,
    residual: Math.sqrt(res2),
    residuals,
    exact: scale === 1 && residuals.every((r) => r <= exactTol) && linear.every((l) => Math.abs(l.residual) <= exactTol),
    conflicts,
    maxDisplacement: maxDisp,
    limit: limitReport,
    energy: state.energy,
    linear,
    measure: null,
    fold: null,
  };
  const noFold = options.noFold;
  if (noFold !== undefined && typeof noFold !== 'boolean' && (typeof noFold !== 'object' || noFold === null))
    throw new FfdError('noFold', noFold, 'must be true, false or the options {maxSubdivisions, maxPatches}');
  if (noFold) {
    restrictToFoldFree(lattice, result, noFold === true ? {} : noFold, state.foldContext);
    // The extra rows are linear in ΔP: their residuals scale with the applied fraction.
    const s = result.fold!.fraction;
    for (const l of linear) l.residual *= s;
  }
  if (shape) result.measure = measureChange(lattice, result.displacements, shape);
  return result;
}

/**
 * The minimum-norm path (thesis eq. 3.14 generalised): ΔP = B⁺ΔQ over the free control points some constraint
 * touches (zero columns get zero displacement in the min-norm solution anyway). Writes delta at those points
 * (`cols`, in column order); `col` is −1 everywhere on entry and on return. Allocates O(k · support).
 */
function solveMinNorm(
  lattice: Lattice,
  rows: ConstraintRows,
  dq: Float64Array,
  pinned: Uint8Array,
  tolOpt: number | undefined,
  delta: Float64Array,
  col: Int32Array,
): { unknowns: number; reduced: number; rank: number; singularValues: Float64Array; rankNote: string; cols: Int32Array } {
  const dim = lattice.dim;
  const k = rows.len.length;
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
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
  for (const i of cols) col[i] = -1;
  const Q = matrix(k, dim, dq.slice());
  const dec = svd(B);
  const sv = dec.S;
  const tol = tolOpt ?? defaultRankTol(k, n, sv.length > 0 ? sv[0] : 0);
  const rank = rankOfSingularValues(sv, tol);
  const X = multiply(pinvOfSvd(dec, k, n, tol), Q); // n × dim
  for (let j = 0; j < n; j++) for (let a = 0; a < dim; a++) delta[cols[j] * dim + a] = X.data[j * dim + a];
  return { unknowns: n, reduced: n * dim, rank, singularValues: sv, rankNote: `rank ${rank} < ${k} constraints`, cols: Int32Array.from(cols) };
}

/**
 * A solver for many requests on one lattice and its current displacements with the same options (one drag):
 * validates the options once (FfdError naming the option) and keeps what the solves share. Allocates; O(N).
 */
export function directManipulationSolver(lattice: Lattice, options: ManipOptions = {}): DirectManipulationSolver {
  const state = solverState(lattice, options, true);
  return { lattice, solve: (constraints) => solvePrepared(state, prepareConstraints(lattice, constraints, state)) };
}
