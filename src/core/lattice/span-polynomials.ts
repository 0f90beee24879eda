/**
 * The B-spline basis on each knot span as polynomials (docs/mathematics.md#point-mapping-by-cells): on span k
 * (U_k ≤ u < U_{k+1}, h = U_{k+1} − U_k > 0) with local t = (u − U_k)/h ∈ [0, 1], the p + 1 functions that do not
 * vanish there are N_{k−p+r,p}(U_k + h t) = Σ_e M_k[r][e] t^e. The coefficients come from the Cox–de Boor
 * recursion run on polynomials in t (each factor (u − U_i)/(U_{i+j} − U_i) is linear in t; 0/0 = 0), so nothing
 * is fitted. Layout: coeffs[((k − p)·(p + 1) + r)·(p + 1) + e]; empty spans (h = 0) hold zeros.
 */
import { MAX_DEGREE } from '../limits';

export interface SpanPolynomials {
  readonly degree: number;
  /** Spans p … n − 1 (n control points). */
  readonly spanCount: number;
  readonly coeffs: Float64Array;
}

const P1 = MAX_DEGREE + 1;

/** Allocates and fills the table of one axis: knots U (n + p + 1 of them), degree p, n control points. */
export function spanPolynomials(knots: ArrayLike<number>, p: number, n: number): SpanPolynomials {
  const w = p + 1;
  const spanCount = n - p;
  const coeffs = new Float64Array(spanCount * w * w);
  let cur = new Float64Array(P1 * P1);
  let next = new Float64Array(P1 * P1);
  for (let k = p; k < n; k++) {
    const uk = knots[k];
    const h = knots[k + 1] - uk;
    if (!(h > 0)) continue;
    // Level 0: N_{k,0} = 1. Level j: row r is N_{k−j+r, j}, a polynomial of degree j (P1 coefficients per row).
    cur.fill(0);
    cur[0] = 1;
    for (let j = 1; j <= p; j++) {
      next.fill(0);
      for (let r = 0; r <= j; r++) {
        const i = k - j + r;
        if (r >= 1) {
          // α = (u − U_i)/(U_{i+j} − U_i) = (a + h t)/d times N_{i,j−1} = row r − 1 of the level below.
          const d = knots[i + j] - knots[i];
          if (d > 0) mulLinear(cur, (r - 1) * P1, (uk - knots[i]) / d, h / d, j - 1, next, r * P1);
        }
        if (r <= j - 1) {
          // β = (U_{i+j+1} − u)/(U_{i+j+1} − U_{i+1}) times N_{i+1,j−1} = row r of the level below.
          const d = knots[i + j + 1] - knots[i + 1];
          if (d > 0) mulLinear(cur, r * P1, (knots[i + j + 1] - uk) / d, -h / d, j - 1, next, r * P1);
        }
      }
      const t = cur;
      cur = next;
      next = t;
    }
    const base = (k - p) * w * w;
    for (let r = 0; r <= p; r++) for (let e = 0; e <= p; e++) coeffs[base + r * w + e] = cur[r * P1 + e];
  }
  return { degree: p, spanCount, coeffs };
}

/** dst[d ..] += (a + b t) · src[s ..] for a polynomial src of degree deg. */
function mulLinear(src: Float64Array, s: number, a: number, b: number, deg: number, dst: Float64Array, d: number): void {
  for (let e = 0; e <= deg; e++) {
    dst[d + e] += a * src[s + e];
    dst[d + e + 1] += b * src[s + e];
  }
}
