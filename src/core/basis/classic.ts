/**
 * The classic cubic bases of thesis §2.1.1, with the thesis's typos corrected (docs/thesis.md#corrected-typos).
 * Each writes four values into out[offset..offset+3] and returns out; nothing is allocated.
 */

/**
 * Ferguson basis for the point form Q(t) = Σ P_i F_i(t), where P0, P2 are the end points and P1, P3 the tips of
 * the tangent vectors P0→P1 and P2→P3 (thesis eq. 2.1; Hermite functions rewritten for tangent points).
 */
export function fergusonBasis(t: number, out: Float64Array, offset = 0): Float64Array {
  const t2 = t * t;
  const t3 = t2 * t;
  out[offset] = t3 - t2 - t + 1;
  out[offset + 1] = t3 - 2 * t2 + t;
  out[offset + 2] = -3 * t3 + 4 * t2;
  out[offset + 3] = t3 - t2;
  return out;
}

/** Cubic Bézier basis: the Bernstein polynomials of degree 3. */
export function bezierCubicBasis(t: number, out: Float64Array, offset = 0): Float64Array {
  const s = 1 - t;
  out[offset] = s * s * s;
  out[offset + 1] = 3 * t * s * s;
  out[offset + 2] = 3 * t * t * s;
  out[offset + 3] = t * t * t;
  return out;
}

/**
 * Coons cubic basis = uniform cubic B-spline on one span, t ∈ [0,1] (thesis eqs. 2.9, 2.76–2.79;
 * eq. 2.77 printed "+6t²", the correct sign is −6t²).
 */
export function coonsBasis(t: number, out: Float64Array, offset = 0): Float64Array {
  const t2 = t * t;
  const t3 = t2 * t;
  const s = 1 - t;
  out[offset] = (s * s * s) / 6;
  out[offset + 1] = (3 * t3 - 6 * t2 + 4) / 6;
  out[offset + 2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
  out[offset + 3] = t3 / 6;
  return out;
}

/** First derivatives of the Coons basis with respect to t. */
export function coonsBasisDeriv(t: number, out: Float64Array, offset = 0): Float64Array {
  const s = 1 - t;
  out[offset] = (-s * s) / 2;
  out[offset + 1] = (3 * t * t - 4 * t) / 2;
  out[offset + 2] = (-3 * t * t + 2 * t + 1) / 2;
  out[offset + 3] = (t * t) / 2;
  return out;
}
