/**
 * The row of basis products of a lattice at one parameter point: b_i(u) with F(u) = Σ_i b_i(u) P_i over all N
 * control points (thesis §3.1.1: the 1×16 row B of FFD3 on a 4×4 lattice; 1×N in general).
 *
 * Polynomial bases: b_i = N_i(u) N_j(v) [N_k(w)] (tensor products of B-spline / Bernstein values, A2.2).
 * NURBS: b_i = R_i = N_i w_i / Σ_l N_l w_l, the rational basis. With the weights held fixed, F is LINEAR in the
 * control points, so a control displacement ΔP moves the point by exactly Σ R_i ΔP_i — nothing is linearised;
 * only changing weights would act nonlinearly, and direct manipulation never changes them.
 */
import { FfdError } from '../errors';
import { controlCount, type Lattice } from '../lattice/lattice';
import { pointBasis, POINT_BASIS_STRIDE as STRIDE } from '../lattice/point-basis';
import { powerOfTwoScale } from '../lattice/weights';

const bu = new Float64Array(3 * STRIDE);
const spans = new Int32Array(3);

/** Largest number of non-zero basis products at one point: Π (p_a + 1). */
export function supportSize(lattice: Lattice): number {
  let s = 1;
  for (let a = 0; a < lattice.dim; a++) s *= lattice.degree[a] + 1;
  return s;
}

/** Throws FfdError unless uvw holds dim numbers in [0, 1]. `field` names them in the message. */
export function validateParameters(lattice: Lattice, uvw: ArrayLike<number> | undefined, field: string): void {
  const dim = lattice.dim;
  if (!uvw || typeof uvw !== 'object' || uvw.length !== dim)
    throw new FfdError(field, uvw && typeof uvw === 'object' ? Array.from(uvw) : uvw, `must be ${dim} normalised parameters in [0, 1]`);
  for (let a = 0; a < dim; a++) {
    const s = uvw[a];
    if (typeof s !== 'number' || !(s >= 0 && s <= 1)) throw new FfdError(`${field}[${a}]`, s, 'must be a number in [0, 1]');
  }
}

/**
 * The non-zero basis products at NORMALISED parameters uvw[uOff ..] (clamped to [0, 1]): writes up to
 * supportSize(lattice) flat control indices to `indices` and their values to `values` (from 0), and returns how
 * many. Rational for NURBS. Entries are in index order; a value may be 0 (at knots). Allocates nothing.
 */
export function basisSupport(
  lattice: Lattice,
  uvw: ArrayLike<number>,
  uOff: number,
  indices: Int32Array,
  values: Float64Array,
): number {
  const dim = lattice.dim;
  const size = lattice.size;
  const deg = lattice.degree;
  pointBasis(lattice, uvw, uOff, spans, bu);
  const p = deg[0], q = deg[1], r = dim === 3 ? deg[2] : 0;
  let m = 0;
  for (let i = 0; i <= p; i++)
    for (let j = 0; j <= q; j++) {
      const b2 = bu[i] * bu[STRIDE + j];
      if (dim === 2) {
        indices[m] = (spans[0] - p + i) * size[1] + spans[1] - q + j;
        values[m++] = b2;
      } else
        for (let k = 0; k <= r; k++) {
          indices[m] = ((spans[0] - p + i) * size[1] + spans[1] - q + j) * size[2] + spans[2] - r + k;
          values[m++] = b2 * bu[2 * STRIDE + k];
        }
    }
  const w = lattice.weights;
  if (w) {
    // Scale-invariant: the support's weights times a power of two (exact), so extreme weights neither over- nor underflow.
    const s = powerOfTwoScale(w, indices, m);
    let W = 0;
    for (let e = 0; e < m; e++) W += values[e] * (w[indices[e]] * s);
    for (let e = 0; e < m; e++) values[e] = (values[e] * (w[indices[e]] * s)) / W;
  }
  return m;
}

/**
 * The full row b(u) of N basis products at normalised parameters uvw ∈ [0, 1]^dim (validated; FfdError for NaN
 * or values outside). Writes `out` (length N, allocated when omitted) and returns it. Σ b_i = 1.
 */
export function basisRow(lattice: Lattice, uvw: ArrayLike<number>, out?: Float64Array): Float64Array {
  validateParameters(lattice, uvw, 'parameters');
  const n = controlCount(lattice);
  const row = out ?? new Float64Array(n);
  if (row.length !== n) throw new FfdError('out.length', row.length, `must equal the number of control points ${n}`);
  row.fill(0);
  const s = supportSize(lattice);
  const idx = new Int32Array(s);
  const val = new Float64Array(s);
  const m = basisSupport(lattice, uvw, 0, idx, val);
  for (let e = 0; e < m; e++) row[idx[e]] = val[e];
  return row;
}

/** The sparse basis rows of k constraints: row c holds len[c] entries (control index, value) from c · stride. */
export interface ConstraintRows {
  readonly stride: number;
  readonly idx: Int32Array;
  readonly val: Float64Array;
  readonly len: Int32Array;
}

/** basisSupport at each of the k parameter points params[c · dim ..] (normalised, validated by the caller). Allocates. */
export function constraintRows(lattice: Lattice, params: Float64Array, k: number): ConstraintRows {
  const stride = supportSize(lattice);
  const idx = new Int32Array(k * stride);
  const val = new Float64Array(k * stride);
  const len = new Int32Array(k);
  for (let c = 0; c < k; c++) len[c] = basisSupport(lattice, params, c * lattice.dim, idx.subarray(c * stride), val.subarray(c * stride));
  return { stride, idx, val, len };
}
