/**
 * The sensitivity matrices of embedded points (docs/mathematics.md#sensitivities): how the deformed points X_m
 * move with the control points P_i and, for NURBS, with the weights w_i.
 *
 * ∂X/∂P is the M × N scalar matrix S of basis products, S[m, i] = b_i(u_m) (rational R_i for NURBS, weights held
 * fixed), because X_{m,d} = Σ_i b_i(u_m) P_{i,d} depends on coordinate d of the control points only:
 * ∂X_{m,d}/∂P_{i,e} = δ_de S[m, i]. The full (M·dim) × (N·dim) Jacobian is I_dim ⊗ S with the coordinates ordered
 * coordinate-major (all x, then all y …), and S ⊗ I_dim with the library's interleaved order (m·dim + d, i·dim + e).
 * ∂X/∂w is an (M·dim) × N matrix, row m·dim + d: ∂X_{m,d}/∂w_i = R_i (P_{i,d} − X_{m,d}) / w_i.
 */
import { FfdError } from '../errors';
import { MAX_SENSITIVITY_ENTRIES } from '../limits';
import { basisSupport, supportSize } from '../manip/basis-row';
import { controlCount, deformedControlPoints, type Lattice } from './lattice';
import { frameParameters } from './map';

/**
 * A sparse matrix in compressed sparse row form: row r's entries are colIdx[e], values[e] for e from rowPtr[r] to
 * rowPtr[r + 1] − 1, columns ascending; 0-based. ∂X/∂P stores no exact zeros (a basis function vanishing at a
 * knot); ∂X/∂w repeats the pattern of ∂X/∂P for each coordinate, so an entry may be 0 there (P_{i,d} = X_{m,d}).
 */
export interface CsrMatrix {
  readonly rows: number;
  readonly cols: number;
  readonly rowPtr: Int32Array;
  readonly colIdx: Int32Array;
  readonly values: Float64Array;
}

/** How the points are given: normalised parameters u ∈ [0, 1]^dim, or world points of the undeformed domain. */
export type SensitivityInput = 'parameters' | 'world';
export const SENSITIVITY_INPUTS: readonly SensitivityInput[] = ['parameters', 'world'];

export interface SensitivityOptions {
  readonly input: SensitivityInput;
  /** Also ∂X/∂w (NURBS lattices only). */
  readonly weights?: boolean;
}

export interface Sensitivity {
  readonly dim: 2 | 3;
  /** S = ∂X/∂P, M × N: rows are the points in input order, columns the flat control indices (first axis slowest). */
  readonly dXdP: CsrMatrix;
  /** ∂X/∂w, (M·dim) × N, row m·dim + d; null unless `weights` was asked for. */
  readonly dXdW: CsrMatrix | null;
  /**
   * 1 where point m lies inside the frame, 0 where it does not (world input only; parameters are always inside).
   * mapPoints leaves an outside point unchanged, whatever the lattice, so its rows are rows of zeros (empty).
   */
  readonly inside: Uint8Array;
}

/**
 * Throws FfdError unless the sensitivity matrices of `points` points fit MAX_SENSITIVITY_ENTRIES: at most
 * points · Π (p_a + 1) entries of ∂X/∂P, plus dim times as many of ∂X/∂w with `weights`. Allocates nothing.
 */
export function assertSensitivityFits(lattice: Lattice, points: number, weights = false): void {
  const entries = points * supportSize(lattice) * (weights ? 1 + lattice.dim : 1);
  if (entries > MAX_SENSITIVITY_ENTRIES)
    throw new FfdError(
      'points',
      points,
      weights
        ? `must give at most ${MAX_SENSITIVITY_ENTRIES} sensitivity entries (MAX_SENSITIVITY_ENTRIES): ${points} points × ${supportSize(lattice)} basis products × (1 + ${lattice.dim}) with the weights = ${entries}`
        : `must give at most ${MAX_SENSITIVITY_ENTRIES} sensitivity entries (MAX_SENSITIVITY_ENTRIES): ${points} points × ${supportSize(lattice)} basis products = ${entries}`,
    );
}

/** Throws FfdError unless `points` holds whole points of the input kind, and fits the limit (checked first). */
function validatePoints(lattice: Lattice, points: ArrayLike<number>, input: SensitivityInput, weights: boolean): number {
  const dim = lattice.dim;
  if (!SENSITIVITY_INPUTS.includes(input)) throw new FfdError('input', input, `must be one of ${SENSITIVITY_INPUTS.join(', ')}`);
  if (points.length % dim !== 0) throw new FfdError('points', points.length, `must hold whole points of ${dim} coordinates`);
  assertSensitivityFits(lattice, points.length / dim, weights);
  for (let e = 0; e < points.length; e++) {
    const x = points[e];
    if (input === 'parameters' ? !(x >= 0 && x <= 1) : !Number.isFinite(x))
      throw new FfdError(`points[${e}]`, x, input === 'parameters' ? 'must be a normalised parameter in [0, 1]' : 'must be a finite number');
  }
  return points.length / dim;
}

/** The first `n` entries of a (trimmed copy when shorter). */
function trimmed<T extends Int32Array | Float64Array>(a: T, n: number): T {
  return (n === a.length ? a : a.slice(0, n)) as T;
}

/**
 * ∂X/∂P (and ∂X/∂w for NURBS with `weights`) at M points given as a flat M·dim array of normalised parameters or
 * of world points (mapped to parameters as mapPoints does: the frame's local coordinates, inside within 1e-12,
 * clamped to [0, 1]). The limit is checked before anything is allocated; FfdError for a parameter outside [0, 1],
 * a non-finite coordinate or `weights` on a polynomial lattice. Allocates the result.
 */
export function sensitivityMatrix(lattice: Lattice, points: ArrayLike<number>, options: SensitivityOptions): Sensitivity {
  const { input } = options;
  const weights = options.weights === true;
  if (weights && !lattice.weights) throw new FfdError('weights', true, `needs a NURBS lattice (basis "nurbs"; got "${lattice.basis}")`);
  const dim = lattice.dim;
  const m = validatePoints(lattice, points, input, weights);
  const n = controlCount(lattice);
  const s = supportSize(lattice);
  const idx = new Int32Array(s);
  const val = new Float64Array(s);
  const params = new Float64Array(dim);
  const rowPtr = new Int32Array(m + 1);
  const colIdx = new Int32Array(m * s);
  const values = new Float64Array(m * s);
  const inside = new Uint8Array(m);
  const world = input === 'world';
  let nnz = 0;
  for (let r = 0; r < m; r++) {
    if (!world || frameParameters(lattice, points, r * dim, params, 0)) {
      inside[r] = 1;
      const count = world ? basisSupport(lattice, params, 0, idx, val) : basisSupport(lattice, points, r * dim, idx, val);
      for (let e = 0; e < count; e++)
        if (val[e] !== 0) {
          colIdx[nnz] = idx[e];
          values[nnz++] = val[e];
        }
    }
    rowPtr[r + 1] = nnz;
  }
  const dXdP: CsrMatrix = { rows: m, cols: n, rowPtr, colIdx: trimmed(colIdx, nnz), values: trimmed(values, nnz) };
  return { dim, dXdP, dXdW: weights ? weightSensitivity(lattice, dXdP) : null, inside };
}

/**
 * ∂X/∂w from S (docs/mathematics.md#sensitivities): X = Σ N_i w_i P_i / W with W = Σ N_l w_l gives
 * ∂X/∂w_i = N_i P_i / W − N_i Σ N_l w_l P_l / W² = (R_i / w_i)(P_i − X). Same columns as S, dim rows per point.
 */
function weightSensitivity(lattice: Lattice, S: CsrMatrix): CsrMatrix {
  const dim = lattice.dim;
  const w = lattice.weights!;
  const P = deformedControlPoints(lattice);
  const { rows, rowPtr, colIdx, values } = S;
  const nnz = rowPtr[rows];
  const wPtr = new Int32Array(rows * dim + 1);
  const wIdx = new Int32Array(nnz * dim);
  const wVal = new Float64Array(nnz * dim);
  const X = new Float64Array(dim);
  let at = 0;
  for (let r = 0; r < rows; r++) {
    const lo = rowPtr[r], hi = rowPtr[r + 1];
    X.fill(0);
    for (let e = lo; e < hi; e++) for (let d = 0; d < dim; d++) X[d] += values[e] * P[colIdx[e] * dim + d];
    for (let d = 0; d < dim; d++) {
      for (let e = lo; e < hi; e++) {
        const i = colIdx[e];
        wIdx[at] = i;
        wVal[at++] = (values[e] / w[i]) * (P[i * dim + d] - X[d]);
      }
      wPtr[r * dim + d + 1] = at;
    }
  }
  return { rows: rows * dim, cols: S.cols, rowPtr: wPtr, colIdx: wIdx, values: wVal };
}
