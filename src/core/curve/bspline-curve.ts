/**
 * B-spline and NURBS curves (thesis Def. 4 and 7, eqs. 2.21, 2.23; The NURBS Book ch. 3–4).
 * C(u) = Σ N_i^p(u) P_i, and for NURBS C(u) = Σ N_i^p(u) w_i P_i / Σ N_i^p(u) w_i, on the domain [U[p], U[n]].
 */
import { basisFuns, basisFunsDeriv, findSpan } from '../basis/bspline';
import { clampedUniformKnots, validateDegreeAndSize, validateKnots } from '../basis/knots';
import { FfdError } from '../errors';
import { MAX_CURVE_DIM, MAX_DEGREE } from '../limits';
import { deBoorPoint } from './deboor';

/** Largest number of coordinates per control point (the evaluators' scratch buffers are sized for it). */

/**
 * A B-spline curve of `degree` p with n = points.length/dim control points; point i is points[i*dim .. i*dim+dim−1].
 * `knots` has n + p + 1 entries; `weights` (n positive numbers) makes it a NURBS curve, null a polynomial one.
 * Build it with createBSplineCurve: the evaluators trust these invariants and do not check them.
 */
export interface BSplineCurve {
  dim: number;
  degree: number;
  knots: Float64Array;
  points: Float64Array;
  weights: Float64Array | null;
}

/** What createBSplineCurve accepts; arrays are copied. */
export interface BSplineCurveInit {
  dim: number;
  degree: number;
  /** Default: clamped uniform on [0, 1] (the curve interpolates its end control points). */
  knots?: ArrayLike<number>;
  points: ArrayLike<number>;
  weights?: ArrayLike<number> | null;
}

/**
 * Validates and copies a curve description. Throws FfdError naming the field, the value and the rule:
 * dim an integer 1..MAX_CURVE_DIM; points a non-empty whole number of finite points; degree 1..MAX_DEGREE with
 * at least degree + 1 points; knots by validateKnots; weights one finite positive number per point.
 */
export function createBSplineCurve(init: BSplineCurveInit): BSplineCurve {
  const { dim, degree } = init;
  if (!Number.isInteger(dim) || dim < 1 || dim > MAX_CURVE_DIM)
    throw new FfdError('dim', dim, `must be an integer from 1 to ${MAX_CURVE_DIM}`);
  const src = init.points;
  if (src.length === 0 || src.length % dim !== 0)
    throw new FfdError('points', src.length, `must hold a whole, non-zero number of points of dim = ${dim} coordinates`);
  const points = new Float64Array(src.length);
  for (let i = 0; i < src.length; i++) {
    if (typeof src[i] !== 'number' || !Number.isFinite(src[i]))
      throw new FfdError(`points[${i}]`, src[i], 'must be a finite number');
    points[i] = src[i];
  }
  const n = src.length / dim;
  validateDegreeAndSize(n, degree, '');
  let knots: Float64Array;
  if (init.knots === undefined) knots = clampedUniformKnots(n, degree);
  else {
    validateKnots(init.knots, n, degree, 'knots');
    knots = Float64Array.from(init.knots);
  }
  let weights: Float64Array | null = null;
  if (init.weights !== undefined && init.weights !== null) {
    const w = init.weights;
    if (w.length !== n) throw new FfdError('weights', w.length, `must have one entry per control point (${n})`);
    weights = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      if (typeof w[i] !== 'number' || !Number.isFinite(w[i]) || !(w[i] > 0))
        throw new FfdError(`weights[${i}]`, w[i], 'must be a finite positive number');
      weights[i] = w[i];
    }
  }
  return { dim, degree, knots, points, weights };
}

/** Number of control points n. */
export function curveSize(curve: BSplineCurve): number {
  return curve.points.length / curve.dim;
}

/** The parameter domain [U[p], U[n]]. */
export function curveDomain(curve: BSplineCurve): [number, number] {
  return [curve.knots[curve.degree], curve.knots[curveSize(curve)]];
}

const basis = new Float64Array(MAX_DEGREE + 1);
const dbasis = new Float64Array(MAX_DEGREE + 1);
const acc = new Float64Array(2 * (MAX_CURVE_DIM + 1));
const homog = new Float64Array((MAX_DEGREE + 1) * (MAX_CURVE_DIM + 1));

function clampToDomain(knots: Float64Array, p: number, n: number, u: number): number {
  const a = knots[p];
  const b = knots[n];
  return u < a ? a : u > b ? b : u;
}

/**
 * Curve point by the basis functions: span by A2.1, the p+1 non-zero N by A2.2, then the sum (NURBS Book A3.1;
 * NURBS: A4.1, the sum in homogeneous coordinates (wP, w) and one division). u is clamped to the domain; the right
 * end belongs to the last non-empty span. Writes `dim` numbers to out[outOffset ..]; returns out; allocates nothing;
 * correct when out aliases the control points.
 */
export function curvePoint(curve: BSplineCurve, u: number, out: Float64Array, outOffset = 0): Float64Array {
  const { dim, degree: p, knots, points, weights } = curve;
  const n = points.length / dim;
  u = clampToDomain(knots, p, n, u);
  const span = findSpan(knots, p, n, u);
  basisFuns(span, u, p, knots, basis, 0);
  const first = span - p;
  for (let c = 0; c <= dim; c++) acc[c] = 0;
  if (weights === null) {
    for (let j = 0; j <= p; j++) {
      const src = (first + j) * dim;
      for (let c = 0; c < dim; c++) acc[c] += basis[j] * points[src + c];
    }
    for (let c = 0; c < dim; c++) out[outOffset + c] = acc[c];
  } else {
    for (let j = 0; j <= p; j++) {
      const nw = basis[j] * weights[first + j];
      const src = (first + j) * dim;
      for (let c = 0; c < dim; c++) acc[c] += nw * points[src + c];
      acc[dim] += nw;
    }
    for (let c = 0; c < dim; c++) out[outOffset + c] = acc[c] / acc[dim];
  }
  return out;
}

/**
 * Curve point by de Boor's algorithm (thesis eqs. 2.25–2.29: insert u until its multiplicity is p), through the
 * shared deBoorPoint kernel; NURBS run it on the homogeneous points (wP, w) of the span's p+1 control points and
 * divide at the end. Same clamping, output and aliasing contract as curvePoint; allocates nothing.
 */
export function curvePointDeBoor(curve: BSplineCurve, u: number, out: Float64Array, outOffset = 0): Float64Array {
  const { dim, degree: p, knots, points, weights } = curve;
  const n = points.length / dim;
  if (weights === null) return deBoorPoint(knots, p, n, u, points, 0, dim, dim, out, outOffset);
  u = clampToDomain(knots, p, n, u);
  const first = findSpan(knots, p, n, u) - p;
  const comps = dim + 1;
  for (let j = 0; j <= p; j++) {
    const w = weights[first + j];
    const src = (first + j) * dim;
    const dst = j * comps;
    for (let c = 0; c < dim; c++) homog[dst + c] = w * points[src + c];
    homog[dst + dim] = w;
  }
  // The kernel reads control point i at offset + i*stride: a negative offset maps P_first to homog[0].
  deBoorPoint(knots, p, n, u, homog, -first * comps, comps, comps, acc, 0);
  for (let c = 0; c < dim; c++) out[outOffset + c] = acc[c] / acc[dim];
  return out;
}

/**
 * First derivative C'(u) = Σ N_i'(u) P_i (NURBS Book eq. 3.3 via eq. 2.7); NURBS: C' = (A' − W' C) / W with
 * A = Σ N_i w_i P_i, W = Σ N_i w_i (NURBS Book eq. 4.8). At a knot of reduced continuity the derivative is the
 * one from the right (the span findSpan picks), at the domain's right end the one from the left.
 * u is clamped to the domain. Writes `dim` numbers to out[outOffset ..]; returns out; allocates nothing.
 */
export function curveDerivative(curve: BSplineCurve, u: number, out: Float64Array, outOffset = 0): Float64Array {
  const { dim, degree: p, knots, points, weights } = curve;
  const n = points.length / dim;
  u = clampToDomain(knots, p, n, u);
  const span = findSpan(knots, p, n, u);
  basisFunsDeriv(span, u, p, knots, basis, dbasis, 0);
  const first = span - p;
  const d = dim + 1;
  for (let c = 0; c < 2 * d; c++) acc[c] = 0;
  if (weights === null) {
    for (let j = 0; j <= p; j++) {
      const src = (first + j) * dim;
      for (let c = 0; c < dim; c++) acc[c] += dbasis[j] * points[src + c];
    }
    for (let c = 0; c < dim; c++) out[outOffset + c] = acc[c];
  } else {
    // acc[0..dim]: A, W; acc[d..d+dim]: A', W'.
    for (let j = 0; j <= p; j++) {
      const w = weights[first + j];
      const nw = basis[j] * w;
      const dw = dbasis[j] * w;
      const src = (first + j) * dim;
      for (let c = 0; c < dim; c++) {
        acc[c] += nw * points[src + c];
        acc[d + c] += dw * points[src + c];
      }
      acc[dim] += nw;
      acc[d + dim] += dw;
    }
    const W = acc[dim];
    const dW = acc[d + dim];
    for (let c = 0; c < dim; c++) out[outOffset + c] = (acc[d + c] - (dW * acc[c]) / W) / W;
  }
  return out;
}
