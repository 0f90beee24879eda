/**
 * The basis of a lattice at one point, per axis: the knot span and the p + 1 non-zero basis values (A2.1, A2.2),
 * optionally with their derivatives. The per-point setup of the Jacobian (check/jacobian.ts) and of the basis row
 * (manip/basis-row.ts). Buffers hold POINT_BASIS_STRIDE slots per axis: axis a's values N_(span−p) .. N_span start
 * at a · POINT_BASIS_STRIDE.
 */
import { basisFuns, basisFunsDeriv, findSpan } from '../basis/bspline';
import { MAX_DEGREE } from '../limits';
import { knotParameter } from './grid';
import type { Lattice } from './lattice';

/** Slots per axis in the value and derivative buffers of pointBasis: MAX_DEGREE + 1. */
export const POINT_BASIS_STRIDE = MAX_DEGREE + 1;

/**
 * The basis at NORMALISED parameters uvw[uOff ..] (clamped to [0, 1]): writes axis a's span to spans[a] and its
 * p_a + 1 basis values to values[a · POINT_BASIS_STRIDE ..]. With `derivs`, also their first derivatives with
 * respect to the normalised parameter, (U[n] − U[p]) · dN/du (eq. 2.7; as in axisBasisTable), at the same
 * offsets. Allocates nothing.
 */
export function pointBasis(
  lattice: Lattice,
  uvw: ArrayLike<number>,
  uOff: number,
  spans: Int32Array,
  values: Float64Array,
  derivs?: Float64Array,
): void {
  for (let a = 0; a < lattice.dim; a++) {
    const k = lattice.knots[a];
    const p = lattice.degree[a];
    const n = lattice.size[a];
    const t = knotParameter(lattice, a, uvw[uOff + a]);
    const span = findSpan(k, p, n, t);
    const o = a * POINT_BASIS_STRIDE;
    spans[a] = span;
    if (derivs) {
      basisFunsDeriv(span, t, p, k, values, derivs, o);
      const scale = k[n] - k[p];
      for (let r = 0; r <= p; r++) derivs[o + r] *= scale;
    } else basisFuns(span, t, p, k, values, o);
  }
}
