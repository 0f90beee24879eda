/**
 * Knot insertion (Boehm; thesis eqs. 2.25–2.29, fig. 2.10; The NURBS Book §5.2, A5.1) and the triangular scheme of
 * de Boor's algorithm, which is knot insertion repeated until the multiplicity of u equals the degree.
 */
import { findSpan, spanMultiplicity } from '../basis/bspline';
import { knotMultiplicity } from '../basis/knots';
import { FfdError } from '../errors';
import type { BSplineCurve } from './bspline-curve';

/** Control points as homogeneous rows (wP, w) for NURBS, plain rows otherwise. Allocates the result. */
function toHomogeneous(curve: BSplineCurve): { data: Float64Array; comps: number } {
  const { dim, points, weights } = curve;
  if (weights === null) return { data: Float64Array.from(points), comps: dim };
  const n = weights.length;
  const comps = dim + 1;
  const data = new Float64Array(n * comps);
  for (let i = 0; i < n; i++) {
    const w = weights[i];
    for (let c = 0; c < dim; c++) data[i * comps + c] = w * points[i * dim + c];
    data[i * comps + dim] = w;
  }
  return { data, comps };
}

/**
 * Inserts the knot u `times` times (NURBS Book A5.1; one insertion is Boehm's
 * Q_i = (1−α_i) P_(i−1) + α_i P_i, α_i = (u − t_i)/(t_(i+p) − t_i), thesis eqs. 2.25–2.29). NURBS are processed in
 * homogeneous coordinates, so the weights change too. The new curve has n + times control points and is the same
 * curve on the whole domain. Throws FfdError for u outside the domain [U[p], U[n]], for `times` not a positive
 * integer, and (naming `times`) when the multiplicity of u would exceed the degree. Returns a new curve; the input
 * is not modified.
 */
export function insertKnot(curve: BSplineCurve, u: number, times = 1): BSplineCurve {
  const { dim, degree: p, knots: UP } = curve;
  const n = curve.points.length / dim;
  const a = UP[p];
  const b = UP[n];
  if (typeof u !== 'number' || !(u >= a && u <= b))
    throw new FfdError('u', u, `must lie in the domain [${a}, ${b}]`);
  if (!Number.isInteger(times) || times < 1) throw new FfdError('times', times, 'must be a positive integer');
  const s = knotMultiplicity(UP, u);
  if (s + times > p)
    throw new FfdError(
      'times',
      times,
      `would raise the multiplicity of u = ${u} from ${s} to ${s + times}, above the degree ${p}`,
    );
  // k: the last index with U[k] ≤ u (over the whole vector, so that the right end of an unclamped domain works).
  // s + times ≤ p rules out the clamped ends, so U[k+1] > u exists.
  let k = p;
  while (UP[k + 1] <= u) k++;
  const r = times;
  const { data: Pw, comps } = toHomogeneous(curve);
  const mp = UP.length - 1;
  const UQ = new Float64Array(UP.length + r);
  for (let i = 0; i <= k; i++) UQ[i] = UP[i];
  for (let i = 1; i <= r; i++) UQ[k + i] = u;
  for (let i = k + 1; i <= mp; i++) UQ[i + r] = UP[i];
  const Qw = new Float64Array((n + r) * comps);
  const copy = (dst: number, src: Float64Array, from: number): void => {
    for (let c = 0; c < comps; c++) Qw[dst * comps + c] = src[from * comps + c];
  };
  for (let i = 0; i <= k - p; i++) copy(i, Pw, i);
  for (let i = k - s; i < n; i++) copy(i + r, Pw, i);
  const Rw = new Float64Array((p - s + 1) * comps);
  for (let i = 0; i <= p - s; i++)
    for (let c = 0; c < comps; c++) Rw[i * comps + c] = Pw[(k - p + i) * comps + c];
  let L = k - p;
  for (let j = 1; j <= r; j++) {
    L = k - p + j;
    for (let i = 0; i <= p - j - s; i++) {
      const alpha = (u - UP[L + i]) / (UP[i + k + 1] - UP[L + i]);
      for (let c = 0; c < comps; c++)
        Rw[i * comps + c] = alpha * Rw[(i + 1) * comps + c] + (1 - alpha) * Rw[i * comps + c];
    }
    copy(L, Rw, 0);
    copy(k + r - j - s, Rw, p - j - s);
  }
  for (let i = L + 1; i < k - s; i++) copy(i, Rw, i - L);
  if (curve.weights === null) return { dim, degree: p, knots: UQ, points: Qw, weights: null };
  // Project back; the control points A5.1 only copies are copied from the input, not round-tripped through wP / w.
  const points = new Float64Array((n + r) * dim);
  const weights = new Float64Array(n + r);
  for (let i = 0; i < n + r; i++) {
    const w = Qw[i * comps + dim];
    weights[i] = w;
    for (let c = 0; c < dim; c++) points[i * dim + c] = Qw[i * comps + c] / w;
  }
  const keep = (dst: number, src: number): void => {
    weights[dst] = curve.weights![src];
    for (let c = 0; c < dim; c++) points[dst * dim + c] = curve.points[src * dim + c];
  };
  for (let i = 0; i <= k - p; i++) keep(i, i);
  for (let i = k - s; i < n; i++) keep(i + r, i);
  return { dim, degree: p, knots: UQ, points, weights };
}

/** The triangular scheme of de Boor's algorithm at one parameter (thesis fig. 2.10; NURBS Book eq. 5.18). */
export interface DeBoorScheme {
  /** The parameter, clamped to the domain. */
  u: number;
  /** Span k with U[k] ≤ u < U[k+1] (the last non-empty span at the domain's right end). */
  span: number;
  /** Multiplicity s of u among the knots, capped at the degree (0 when u is not a knot). */
  multiplicity: number;
  /** Index of the first control point the scheme uses: k − p. */
  first: number;
  /**
   * levels[r] (r = 0 .. p−s) holds the points P_i^r, i = first + r .. k − s, `dim` numbers each, as Cartesian
   * points: levels[0] are control points, levels[p−s] is the single curve point C(u).
   */
  levels: Float64Array[];
  /** NURBS: the weights of the points of each level (the scheme runs on (wP, w)); null for a polynomial curve. */
  weights: Float64Array[] | null;
}

/**
 * Every level of de Boor's triangular scheme at u (NURBS Book eq. 5.18, the same recurrence as the deBoorPoint
 * kernel): P_i^r = (1 − α_i^r) P_(i−1)^(r−1) + α_i^r P_i^(r−1), α_i^r = (u − U[i]) / (U[i+p−r+1] − U[i]).
 * The points of level r are the new control points that inserting u r times creates. u is clamped to the domain.
 * Allocates the result.
 */
export function deBoorLevels(curve: BSplineCurve, u: number): DeBoorScheme {
  const { dim, degree: p, knots } = curve;
  const n = curve.points.length / dim;
  const a = knots[p];
  const b = knots[n];
  if (u < a) u = a;
  else if (u > b) u = b;
  const k = findSpan(knots, p, n, u);
  const s = spanMultiplicity(knots, p, k, u);
  const h = p - s;
  const first = k - p;
  const { data: Pw, comps } = toHomogeneous(curve);
  const homogeneous: Float64Array[] = [Pw.slice(first * comps, (first + h + 1) * comps)];
  for (let r = 1; r <= h; r++) {
    const prev = homogeneous[r - 1];
    const level = new Float64Array((h + 1 - r) * comps);
    for (let j = 0; j <= h - r; j++) {
      const i = first + r + j;
      const alpha = (u - knots[i]) / (knots[i + p - r + 1] - knots[i]);
      for (let c = 0; c < comps; c++)
        level[j * comps + c] = (1 - alpha) * prev[j * comps + c] + alpha * prev[(j + 1) * comps + c];
    }
    homogeneous.push(level);
  }
  if (curve.weights === null) return { u, span: k, multiplicity: s, first, levels: homogeneous, weights: null };
  // Level 0 is copied from the input (not round-tripped through wP / w); the others are projected.
  const levels: Float64Array[] = [curve.points.slice(first * dim, (first + h + 1) * dim)];
  const weights: Float64Array[] = [curve.weights.slice(first, first + h + 1)];
  for (let r = 1; r <= h; r++) {
    const level = homogeneous[r];
    const count = level.length / comps;
    const pts = new Float64Array(count * dim);
    const ws = new Float64Array(count);
    for (let j = 0; j < count; j++) {
      const w = level[j * comps + dim];
      ws[j] = w;
      for (let c = 0; c < dim; c++) pts[j * dim + c] = level[j * comps + c] / w;
    }
    levels.push(pts);
    weights.push(ws);
  }
  return { u, span: k, multiplicity: s, first, levels, weights };
}
