/**
 * de Boor's algorithm (thesis §2.1.2, eqs. 2.25–2.29): the curve point C(u) obtained by inserting u until its
 * multiplicity equals the degree. This is the kernel every de Boor evaluation of the library runs.
 */
import { findSpan, spanMultiplicity } from '../basis/bspline';
import { DE_BOOR_SCRATCH } from '../limits';

const scratch = new Float64Array(DE_BOOR_SCRATCH);

/**
 * Point of the B-spline curve of degree p with n control points at u, by de Boor's algorithm.
 * Control point j has its `comps` coordinates at ctrl[offset + j*stride + c], c = 0 .. comps−1 (pass homogeneous
 * coordinates w·P, w for NURBS and divide afterwards). Writes `comps` numbers to out[outOffset ..]; returns out.
 * Allocates nothing (uses a module scratch buffer; comps·(p+1) ≤ DE_BOOR_SCRATCH).
 */
export function deBoorPoint(
  knots: ArrayLike<number>,
  p: number,
  n: number,
  u: number,
  ctrl: ArrayLike<number>,
  offset: number,
  stride: number,
  comps: number,
  out: Float64Array,
  outOffset = 0,
): Float64Array {
  const a = knots[p];
  const b = knots[n];
  if (u < a) u = a;
  else if (u > b) u = b;
  const k = findSpan(knots, p, n, u);
  const h = p - spanMultiplicity(knots, p, k, u);
  const first = k - p;
  for (let j = 0; j <= h; j++) {
    const src = offset + (first + j) * stride;
    for (let c = 0; c < comps; c++) scratch[j * comps + c] = ctrl[src + c];
  }
  for (let r = 1; r <= h; r++) {
    for (let j = h; j >= r; j--) {
      const i = first + j;
      const alpha = (u - knots[i]) / (knots[i + p - r + 1] - knots[i]);
      const beta = 1 - alpha;
      const dst = j * comps;
      const prev = (j - 1) * comps;
      for (let c = 0; c < comps; c++) scratch[dst + c] = beta * scratch[prev + c] + alpha * scratch[dst + c];
    }
  }
  for (let c = 0; c < comps; c++) out[outOffset + c] = scratch[h * comps + c];
  return out;
}
