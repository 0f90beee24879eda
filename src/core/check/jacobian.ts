/**
 * The Jacobian of the deformation F(u, v[, w]) = Σ N_i(u) N_j(v) [N_k(w)] P_ij[k] with respect to the NORMALISED
 * parameters (u ∈ [0, 1] per axis, see lattice/grid.ts), from the analytic basis derivatives (NURBS Book eq. 2.7,
 * A2.3 for first derivatives). NURBS by the quotient rule: with A = Σ N w P, W = Σ N w, x = A/W,
 * ∂x/∂u = (A_u − x W_u)/W (NURBS Book eq. 4.8).
 *
 * Layout of a Jacobian: row-major dim×dim, jac[c*dim + a] = ∂x_c/∂u_a (row = coordinate, column = parameter).
 * "Folded" means σ·det J ≤ 0, with σ = the orientation (mapOrientation unless given: the frame's, the orientation
 * of the undeformed map of a placed lattice, or its opposite for a mirrored lattice).
 * This file: J at one point; det J on a grid is jacobian-grid.ts.
 */
import { FfdError } from '../errors';
import type { AxisBasisTable } from '../lattice/basis-table';
import { frameDeterminant } from '../lattice/frame';
import { evaluationControl } from '../lattice/grid';
import type { Lattice } from '../lattice/lattice';
import { pointBasis, POINT_BASIS_STRIDE as STRIDE } from '../lattice/point-basis';

/** The basis at the current point, in the layout of pointBasis (derivatives d/ds, normalised parameters). */
const spans = new Int32Array(3);
const nu = new Float64Array(3 * STRIDE);
const du = new Float64Array(3 * STRIDE);
/** Homogeneous accumulators: acc[0..comps) the point, acc[(1 + a)·4 ..] its derivative along axis a. */
const acc = new Float64Array(16);

/** det of a row-major 2×2 or 3×3 block at m[o ..]. Allocates nothing. */
function det(m: ArrayLike<number>, dim: number, o = 0): number {
  if (dim === 2) return m[o] * m[o + 3] - m[o + 1] * m[o + 2];
  return (
    m[o] * (m[o + 4] * m[o + 8] - m[o + 5] * m[o + 7]) -
    m[o + 1] * (m[o + 3] * m[o + 8] - m[o + 5] * m[o + 6]) +
    m[o + 2] * (m[o + 3] * m[o + 7] - m[o + 4] * m[o + 6])
  );
}

/**
 * The deformed point and its Jacobian at NORMALISED parameters uvw[uOff ..] ∈ [0, 1]^dim (clamped), from the
 * control data of `evaluationControl(lattice, …)` (`comps` = dim, or dim + 1 homogeneous for NURBS). Writes dim
 * numbers to point[pOff ..] and dim² to jac[jOff ..]; returns det J. Allocates nothing.
 */
export function evaluateJacobian(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  uvw: ArrayLike<number>,
  uOff: number,
  point: Float64Array,
  pOff: number,
  jac: Float64Array,
  jOff: number,
): number {
  pointBasis(lattice, uvw, uOff, spans, nu, du);
  return jacobianOfLoadedBasis(lattice, ctrl, comps, point, pOff, jac, jOff);
}

/**
 * evaluateJacobian from the basis already loaded (loadTableSample, one sample per axis): writes dim numbers to
 * point[pOff ..] and dim² to jac[jOff ..]; returns det J. Allocates nothing.
 */
export function jacobianOfLoadedBasis(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  point: Float64Array,
  pOff: number,
  jac: Float64Array,
  jOff: number,
): number {
  const dim = lattice.dim;
  const size = lattice.size;
  const deg = lattice.degree;
  acc.fill(0, 0, 4 * (dim + 1));
  const p = deg[0], q = deg[1];
  if (dim === 2) {
    for (let r = 0; r <= p; r++) {
      const row = (spans[0] - p + r) * size[1] + spans[1] - q;
      const nr = nu[r], dr = du[r];
      for (let s = 0; s <= q; s++) {
        const ns = nu[STRIDE + s], ds = du[STRIDE + s];
        const w0 = nr * ns, wu = dr * ns, wv = nr * ds;
        const idx = (row + s) * comps;
        for (let c = 0; c < comps; c++) {
          const v = ctrl[idx + c];
          acc[c] += w0 * v;
          acc[4 + c] += wu * v;
          acc[8 + c] += wv * v;
        }
      }
    }
  } else {
    const rr = deg[2];
    for (let r = 0; r <= p; r++) {
      const nr = nu[r], dr = du[r];
      for (let s = 0; s <= q; s++) {
        const ns = nu[STRIDE + s], ds = du[STRIDE + s];
        const line = ((spans[0] - p + r) * size[1] + spans[1] - q + s) * size[2] + spans[2] - rr;
        for (let t = 0; t <= rr; t++) {
          const nt = nu[2 * STRIDE + t], dt = du[2 * STRIDE + t];
          const w0 = nr * ns * nt, wu = dr * ns * nt, wv = nr * ds * nt, ww = nr * ns * dt;
          const idx = (line + t) * comps;
          for (let c = 0; c < comps; c++) {
            const v = ctrl[idx + c];
            acc[c] += w0 * v;
            acc[4 + c] += wu * v;
            acc[8 + c] += wv * v;
            acc[12 + c] += ww * v;
          }
        }
      }
    }
  }
  if (comps === dim) {
    for (let c = 0; c < dim; c++) {
      point[pOff + c] = acc[c];
      for (let a = 0; a < dim; a++) jac[jOff + c * dim + a] = acc[4 * (1 + a) + c];
    }
  } else {
    const W = acc[dim];
    for (let c = 0; c < dim; c++) {
      const x = acc[c] / W;
      point[pOff + c] = x;
      for (let a = 0; a < dim; a++) jac[jOff + c * dim + a] = (acc[4 * (1 + a) + c] - x * acc[4 * (1 + a) + dim]) / W;
    }
  }
  return det(jac, dim, jOff);
}

/**
 * Loads sample i of an axis's basis table (derivatives included) as axis a of the basis jacobianOfLoadedBasis
 * reads. Allocates nothing.
 */
export function loadTableSample(table: AxisBasisTable, i: number, a: number): void {
  const p1 = table.degree + 1;
  spans[a] = table.spans[i];
  for (let r = 0; r < p1; r++) {
    nu[a * STRIDE + r] = table.values[i * p1 + r];
    du[a * STRIDE + r] = table.derivs![i * p1 + r];
  }
}

export interface JacobianAt {
  point: Float64Array;
  /** Row-major dim×dim, jacobian[c*dim + a] = ∂x_c/∂u_a. */
  jacobian: Float64Array;
  det: number;
}

/** Point, Jacobian and det J at normalised parameters uvw ∈ [0, 1]^dim (validated). Allocates the result. */
export function jacobianAt(lattice: Lattice, uvw: ArrayLike<number>): JacobianAt {
  const dim = lattice.dim;
  if (!uvw || uvw.length !== dim) throw new FfdError('parameters', uvw ? Array.from(uvw) : uvw, `must have ${dim} entries`);
  for (let a = 0; a < dim; a++)
    if (!(uvw[a] >= 0 && uvw[a] <= 1)) throw new FfdError(`parameters[${a}]`, uvw[a], 'must be a number in [0, 1]');
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  const point = new Float64Array(dim);
  const jacobian = new Float64Array(dim * dim);
  const d = evaluateJacobian(lattice, ctrl, comps, uvw, 0, point, 0, jacobian, 0);
  return { point, jacobian, det: d };
}

/** The frame's orientation: sign(det frame) ∈ {1, −1}. */
export function frameOrientation(lattice: Lattice): 1 | -1 {
  return frameDeterminant(lattice.frame) < 0 ? -1 : 1;
}

/**
 * The orientation σ ∈ {1, −1} the injectivity tests hold det J to: the frame's orientation (that of the undeformed
 * map of a placed lattice), unless det J has the opposite sign at the centre and at every corner of the domain —
 * a mirrored lattice (explicit points listed right to left, or every control point moved across): such a map
 * reverses the frame's orientation without folding, and σ = −frameOrientation. A fold is where σ·det J ≤ 0.
 * Allocates (the control data once).
 */
export function mapOrientation(lattice: Lattice): 1 | -1 {
  const dim = lattice.dim;
  const frame = frameOrientation(lattice);
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  const uvw = new Float64Array(3);
  const point = new Float64Array(3);
  const jac = new Float64Array(9);
  for (let k = 0; k <= 1 << dim; k++) {
    for (let a = 0; a < dim; a++) uvw[a] = k === 1 << dim ? 0.5 : (k >> a) & 1;
    if (!(frame * evaluateJacobian(lattice, ctrl, comps, uvw, 0, point, 0, jac, 0) < 0)) return frame;
  }
  return frame === 1 ? -1 : 1;
}
