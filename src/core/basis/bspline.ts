/**
 * B-spline basis functions (thesis Def. 1, eq. 2.12; The NURBS Book ch. 2).
 *
 * Conventions (NURBS Book): `n` is the number of control points, so valid spans are p .. n−1, the knot vector has
 * n + p + 1 entries and the parameter domain is [U[p], U[n]]. The right end u = U[n] belongs to the last
 * non-empty span, so the basis there is not all zero.
 */
import { BASIS_SCRATCH_DEGREE } from '../limits';

const left = new Float64Array(BASIS_SCRATCH_DEGREE + 1);
const right = new Float64Array(BASIS_SCRATCH_DEGREE + 1);
const lower = new Float64Array(BASIS_SCRATCH_DEGREE + 1);

/** Index of the last non-empty span at or below n−1 (the span that owns the domain's right end). */
export function lastSpan(knots: ArrayLike<number>, p: number, n: number): number {
  let k = n - 1;
  while (k > p && knots[k] === knots[k + 1]) k--;
  return k;
}

/**
 * Knot span index k with U[k] ≤ u < U[k+1], by binary search (NURBS Book A2.1). u is clamped to the domain;
 * u ≥ U[n] gives the last non-empty span. Allocates nothing.
 */
export function findSpan(knots: ArrayLike<number>, p: number, n: number, u: number): number {
  if (u >= knots[n]) return lastSpan(knots, p, n);
  if (u <= knots[p]) {
    let k = p;
    while (k < n - 1 && knots[k + 1] <= u) k++;
    return k;
  }
  let low = p;
  let high = n;
  let mid = (low + high) >> 1;
  while (u < knots[mid] || u >= knots[mid + 1]) {
    if (u < knots[mid]) high = mid;
    else low = mid;
    mid = (low + high) >> 1;
  }
  return mid;
}

/**
 * The multiplicity s of u as a knot of its span k (the times u = U[k] = U[k−1] = …; 0 when u ≠ U[k]), at most p:
 * de Boor's algorithm inserts u p − s times. Allocates nothing.
 */
export function spanMultiplicity(knots: ArrayLike<number>, p: number, k: number, u: number): number {
  let s = 0;
  if (u === knots[k]) for (let i = k; i >= 0 && knots[i] === u; i--) s++;
  return s > p ? p : s;
}

/**
 * Knot span for a vector whose domain knots U[p] .. U[n] are equally spaced (clamped uniform or uniform):
 * computed directly, then corrected by one step against the stored knots so that floating-point rounding at a
 * knot never picks the wrong span. Allocates nothing.
 */
export function findSpanUniform(knots: ArrayLike<number>, p: number, n: number, u: number): number {
  const a = knots[p];
  const b = knots[n];
  if (u >= b) return lastSpan(knots, p, n);
  if (u <= a) return p;
  let k = p + Math.floor(((u - a) / (b - a)) * (n - p));
  if (k > n - 1) k = n - 1;
  if (u < knots[k]) k--;
  else if (u >= knots[k + 1]) k++;
  return k;
}

/**
 * The p+1 non-zero basis functions N_(span−p) .. N_span of degree p at u, by the triangular scheme
 * (NURBS Book A2.2; thesis p. 14). Writes out[offset .. offset+p]; returns out. Allocates nothing.
 */
export function basisFuns(
  span: number,
  u: number,
  p: number,
  knots: ArrayLike<number>,
  out: Float64Array,
  offset = 0,
): Float64Array {
  out[offset] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      // Ratios first: N/den would overflow for subnormal span widths.
      const den = right[r + 1] + left[j - r];
      const n = out[offset + r];
      out[offset + r] = saved + (right[r + 1] / den) * n;
      saved = (left[j - r] / den) * n;
    }
    out[offset + j] = saved;
  }
  return out;
}

/**
 * Values and first derivatives of the p+1 non-zero basis functions at u:
 * N'_(i,p) = p/(U[i+p]−U[i]) N_(i,p−1) − p/(U[i+p+1]−U[i+1]) N_(i+1,p−1), with 0/0 := 0 (NURBS Book eq. 2.7).
 * Writes `values` and `derivs` from offset. Allocates nothing.
 */
export function basisFunsDeriv(
  span: number,
  u: number,
  p: number,
  knots: ArrayLike<number>,
  values: Float64Array,
  derivs: Float64Array,
  offset = 0,
): void {
  if (p === 0) {
    values[offset] = 1;
    derivs[offset] = 0;
    return;
  }
  basisFuns(span, u, p - 1, knots, lower, 0);
  for (let r = 0; r <= p; r++) {
    const i = span - p + r;
    let d = 0;
    if (r > 0) {
      const den = knots[i + p] - knots[i];
      if (den !== 0) d += lower[r - 1] / den;
    }
    if (r < p) {
      const den = knots[i + p + 1] - knots[i + 1];
      if (den !== 0) d -= lower[r] / den;
    }
    derivs[offset + r] = p * d;
  }
  basisFuns(span, u, p, knots, values, offset);
}

/**
 * One basis function N_i^p(u) by the Cox–de Boor recursion (thesis eq. 2.12) with 0/0 := 0. Exponential in p:
 * the definition, kept as a reference for tests and teaching. `n` (number of control points) fixes the domain's
 * right end, which belongs to the last non-empty span; without `n` every span is the half-open [t_i, t_(i+1)) of
 * the textbook definition, so all N are 0 at the last knot.
 */
export function coxDeBoor(knots: ArrayLike<number>, i: number, p: number, u: number, n?: number): number {
  const owner = n !== undefined && u >= knots[n] ? lastSpan(knots, p, n) : -1;
  return coxRec(knots, i, p, u, owner);
}

function coxRec(knots: ArrayLike<number>, i: number, k: number, u: number, owner: number): number {
  if (k === 0) {
    if (owner >= 0) return i === owner ? 1 : 0;
    return knots[i] <= u && u < knots[i + 1] ? 1 : 0;
  }
  let value = 0;
  const d1 = knots[i + k] - knots[i];
  if (d1 !== 0) value += ((u - knots[i]) / d1) * coxRec(knots, i, k - 1, u, owner);
  const d2 = knots[i + k + 1] - knots[i + 1];
  if (d2 !== 0) value += ((knots[i + k + 1] - u) / d2) * coxRec(knots, i + 1, k - 1, u, owner);
  return value;
}
