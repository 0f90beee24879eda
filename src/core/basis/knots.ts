/**
 * Knot vectors: generators, validation, domain, Greville abscissae (thesis §2.1.2, `uzlovyVek` of §3.4.1).
 * A knot vector for n control points of degree p has n + p + 1 entries; the parameter domain is [U[p], U[n]].
 */
import { FfdError } from '../errors';
import { MAX_DEGREE } from '../limits';


/**
 * Clamped uniform knots (the thesis's generator): p+1 zeros, n−p−1 equidistant interior knots j/(n−p), p+1 ones.
 * With n = p + 1 the B-spline is the Bézier curve of degree p. Allocates the result.
 */
export function clampedUniformKnots(n: number, p: number): Float64Array {
  const knots = new Float64Array(n + p + 1);
  const spans = n - p;
  for (let i = 0; i < knots.length; i++) {
    if (i <= p) knots[i] = 0;
    else if (i >= n) knots[i] = 1;
    else knots[i] = (i - p) / spans;
  }
  return knots;
}

/**
 * Unclamped uniform knots t_i = (i − p)/(n − p), i = 0 .. n+p (Lee et al.): equally spaced, domain [0, 1], every
 * span of the domain covered by p+1 control points. Allocates the result.
 */
export function uniformKnots(n: number, p: number): Float64Array {
  const knots = new Float64Array(n + p + 1);
  for (let i = 0; i < knots.length; i++) knots[i] = (i - p) / (n - p);
  return knots;
}

/** Throws unless p is an integer degree in 1..MAX_DEGREE and n ≥ p + 1. `field` names the axis in messages. */
export function validateDegreeAndSize(n: number, p: number, field: string): void {
  if (!Number.isInteger(p) || p < 1 || p > MAX_DEGREE)
    throw new FfdError(`degree${field}`, p, `must be an integer from 1 to ${MAX_DEGREE}`);
  if (!Number.isInteger(n) || n < p + 1)
    throw new FfdError(`size${field}`, n, `must be an integer of at least degree + 1 = ${p + 1}`);
}

/**
 * Validates an explicit knot vector for n control points of degree p. Rules: every knot finite; length n + p + 1;
 * non-decreasing; the first and last value at most p+1 times, any other value at most p times; a non-empty
 * domain U[p] < U[n]. `field` is how the message names the vector, e.g. "knots[u]".
 */
export function validateKnots(knots: ArrayLike<number>, n: number, p: number, field: string): void {
  const expected = n + p + 1;
  if (knots.length !== expected)
    throw new FfdError(field, knots.length, `must have size + degree + 1 = ${n} + ${p} + 1 = ${expected} entries`);
  for (let i = 0; i < knots.length; i++) {
    if (typeof knots[i] !== 'number' || !Number.isFinite(knots[i]))
      throw new FfdError(`${field}[${i}]`, knots[i], 'must be a finite number');
  }
  for (let i = 1; i < knots.length; i++) {
    if (knots[i] < knots[i - 1])
      throw new FfdError(field, Array.from(knots), `must be non-decreasing: ${knots[i - 1]} > ${knots[i]} at index ${i}`);
  }
  let i = 0;
  while (i < knots.length) {
    let j = i;
    while (j + 1 < knots.length && knots[j + 1] === knots[i]) j++;
    const mult = j - i + 1;
    const atEnd = i === 0 || j === knots.length - 1;
    const limit = atEnd ? p + 1 : p;
    if (mult > limit)
      throw new FfdError(
        field,
        Array.from(knots),
        atEnd
          ? `may repeat an end knot at most ${limit} times (degree ${p} + 1): ${knots[i]} appears ${mult} times`
          : `may repeat an interior knot at most ${limit} times (degree ${p}): ${knots[i]} appears ${mult} times`,
      );
    i = j + 1;
  }
  if (!(knots[p] < knots[n]))
    throw new FfdError(field, Array.from(knots), `must have a non-empty domain U[${p}] < U[${n}]: ${knots[p]} = ${knots[n]}`);
}

/** The parameter domain [U[p], U[n]] as a pair. */
export function knotDomain(knots: ArrayLike<number>, p: number, n: number): [number, number] {
  return [knots[p], knots[n]];
}

/** Multiplicity of the value u in the knot vector (0 if absent). */
export function knotMultiplicity(knots: ArrayLike<number>, u: number): number {
  let s = 0;
  for (let i = 0; i < knots.length; i++) if (knots[i] === u) s++;
  return s;
}

/**
 * Greville abscissae ξ_i = (U[i+1] + … + U[i+p]) / p, i = 0 .. n−1: control points placed at ξ give the identity
 * map (linear precision, Σ N_i(u) ξ_i = u). Writes out[0 .. n−1]; returns out.
 */
export function grevilleAbscissae(knots: ArrayLike<number>, p: number, n: number, out = new Float64Array(n)): Float64Array {
  for (let i = 0; i < n; i++) {
    let s = 0;
    for (let k = 1; k <= p; k++) s += knots[i + k];
    out[i] = s / p;
  }
  return out;
}

/** True when the domain knots U[p] .. U[n] are equally spaced (to 1e-12 of the domain), so spans can be found directly. */
export function hasUniformDomain(knots: ArrayLike<number>, p: number, n: number): boolean {
  const a = knots[p];
  const b = knots[n];
  const h = (b - a) / (n - p);
  for (let k = p; k <= n; k++) if (Math.abs(knots[k] - (a + (k - p) * h)) > 1e-12 * (b - a)) return false;
  return true;
}

/** True when two knot vectors hold the same values (the key of the caches of per-axis tables). */
export function sameKnots(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
