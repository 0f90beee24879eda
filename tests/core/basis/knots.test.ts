import { describe, expect } from 'vitest';
import { test, fc } from '@fast-check/vitest';
import { FfdError } from '../../../src/core/errors';
import { basisFuns, findSpan } from '../../../src/core/basis/bspline';
import {
  clampedUniformKnots,
  grevilleAbscissae,
  hasUniformDomain,
  knotDomain,
  knotMultiplicity,
  uniformKnots,
  validateDegreeAndSize,
  validateKnots,
} from '../../../src/core/basis/knots';
import { MAX_DEGREE } from '../../../src/core/limits';
import { knotVectorArb } from '../../util/knot-arbitrary';

const SEED = 2017;

/** Runs fn, expects an FfdError, and returns it. */
function thrown(fn: () => void): FfdError {
  try {
    fn();
  } catch (e) {
    expect(e).toBeInstanceOf(FfdError);
    expect(e).toBeInstanceOf(RangeError);
    return e as FfdError;
  }
  throw new Error('expected an FfdError, nothing was thrown');
}

const knotVector = knotVectorArb({ origin: false });

describe('generators', () => {
  test('clampedUniformKnots(4, 3) = 0,0,0,0,1,1,1,1 (the Bézier case)', () => {
    expect(Array.from(clampedUniformKnots(4, 3))).toEqual([0, 0, 0, 0, 1, 1, 1, 1]);
  });

  test('clampedUniformKnots(6, 3) = 0,0,0,0,1/3,2/3,1,1,1,1', () => {
    expect(Array.from(clampedUniformKnots(6, 3))).toEqual([0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1]);
  });

  test('clampedUniformKnots(7, 2) has interior knots j/5', () => {
    expect(Array.from(clampedUniformKnots(7, 2))).toEqual([0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1]);
  });

  test('uniformKnots: equally spaced, domain [U[p], U[n]] = [0, 1]', () => {
    for (let p = 1; p <= 5; p++)
      for (let n = p + 1; n <= p + 8; n++) {
        const U = uniformKnots(n, p);
        expect(U.length).toBe(n + p + 1);
        expect(knotDomain(U, p, n)).toEqual([0, 1]);
        for (let i = 1; i < U.length; i++) expect(U[i] - U[i - 1]).toBeCloseTo(1 / (n - p), 14);
        expect(hasUniformDomain(U, p, n)).toBe(true);
        expect(() => validateKnots(U, n, p, 'knots')).not.toThrow();
      }
    expect(Array.from(uniformKnots(4, 2))).toEqual([-1, -0.5, 0, 0.5, 1, 1.5, 2]);
  });

  test('every generated vector validates, with domain [0, 1]', () => {
    for (let p = 1; p <= MAX_DEGREE; p++)
      for (let n = p + 1; n <= p + 10; n++) {
        const U = clampedUniformKnots(n, p);
        expect(() => validateKnots(U, n, p, 'knots')).not.toThrow();
        expect(knotDomain(U, p, n)).toEqual([0, 1]);
        expect(knotMultiplicity(U, 0)).toBe(p + 1);
        expect(knotMultiplicity(U, 1)).toBe(p + 1);
        expect(hasUniformDomain(U, p, n)).toBe(true);
      }
  });

  test('knotMultiplicity and hasUniformDomain on a non-uniform vector', () => {
    const U = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5];
    expect(knotMultiplicity(U, 4)).toBe(2);
    expect(knotMultiplicity(U, 5)).toBe(3);
    expect(knotMultiplicity(U, 2.5)).toBe(0);
    expect(hasUniformDomain(U, 2, 8)).toBe(false);
  });
});

describe('validation: each rule rejects its input, naming the field, the value and the rule', () => {
  test('wrong length', () => {
    const e = thrown(() => validateKnots([0, 0, 0, 1, 1, 1], 4, 2, 'knots[u]'));
    expect(e.field).toBe('knots[u]');
    expect(e.value).toBe(6);
    expect(e.message).toBe('knots[u] must have size + degree + 1 = 4 + 2 + 1 = 7 entries (got 6)');
  });

  test('non-finite entries (NaN, Infinity, a non-number)', () => {
    let e = thrown(() => validateKnots([0, 0, 0, NaN, 1, 1, 1], 4, 2, 'knots[v]'));
    expect(e.field).toBe('knots[v][3]');
    expect(e.message).toBe('knots[v][3] must be a finite number (got NaN)');
    e = thrown(() => validateKnots([0, 0, 0, 0.5, 1, 1, Infinity], 4, 2, 'knots'));
    expect(e.message).toBe('knots[6] must be a finite number (got Infinity)');
    e = thrown(() => validateKnots([0, 0, '0', 0.5, 1, 1, 1] as unknown as number[], 4, 2, 'knots'));
    expect(e.message).toBe('knots[2] must be a finite number (got "0")');
  });

  test('decreasing: "must be non-decreasing: 0.5 > 0.3 at index 6"', () => {
    const knots = [0, 0, 0, 0.1, 0.2, 0.5, 0.3, 1, 1];
    const e = thrown(() => validateKnots(knots, 6, 2, 'knots[u]'));
    expect(e.field).toBe('knots[u]');
    expect(e.rule).toBe('must be non-decreasing: 0.5 > 0.3 at index 6');
    expect(e.message).toBe(`knots[u] must be non-decreasing: 0.5 > 0.3 at index 6 (got ${JSON.stringify(knots)})`);
  });

  test('interior multiplicity > p', () => {
    const e = thrown(() => validateKnots([0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1], 6, 2, 'knots'));
    expect(e.rule).toBe('may repeat an interior knot at most 2 times (degree 2): 0.5 appears 3 times');
    expect(e.message).toContain('knots may repeat an interior knot');
    expect(e.message).toContain('(got [0,0,0,0.5,0.5,0.5,1,1,1])');
    // multiplicity p is fine
    expect(() => validateKnots([0, 0, 0, 0.5, 0.5, 1, 1, 1], 5, 2, 'knots')).not.toThrow();
  });

  test('end multiplicity > p + 1', () => {
    let e = thrown(() => validateKnots([0, 0, 0, 0, 0.5, 1, 1], 4, 2, 'knots'));
    expect(e.rule).toBe('may repeat an end knot at most 3 times (degree 2 + 1): 0 appears 4 times');
    e = thrown(() => validateKnots([0, 0, 0, 0.5, 1, 1, 1, 1], 5, 2, 'knots'));
    expect(e.rule).toBe('may repeat an end knot at most 3 times (degree 2 + 1): 1 appears 4 times');
    expect(e.value).toEqual([0, 0, 0, 0.5, 1, 1, 1, 1]);
  });

  test('empty domain U[p] = U[n]', () => {
    const e = thrown(() => validateKnots([0, 1, 2, 3, 3, 4, 5, 6], 4, 3, 'knots'));
    expect(e.rule).toBe('must have a non-empty domain U[3] < U[4]: 3 = 3');
    expect(e.message).toContain('knots must have a non-empty domain');
  });

  test('degree 0, 11, 2.5, NaN', () => {
    for (const p of [0, 11, 2.5, NaN]) {
      const e = thrown(() => validateDegreeAndSize(6, p, '[u]'));
      expect(e.field).toBe('degree[u]');
      expect(e.message).toBe(`degree[u] must be an integer from 1 to 10 (got ${p})`);
    }
    expect(() => validateDegreeAndSize(11, 10, '[u]')).not.toThrow();
    expect(() => validateDegreeAndSize(2, 1, '')).not.toThrow();
  });

  test('size < degree + 1 and non-integer size', () => {
    let e = thrown(() => validateDegreeAndSize(3, 3, '[v]'));
    expect(e.field).toBe('size[v]');
    expect(e.message).toBe('size[v] must be an integer of at least degree + 1 = 4 (got 3)');
    e = thrown(() => validateDegreeAndSize(4.5, 3, ''));
    expect(e.message).toBe('size must be an integer of at least degree + 1 = 4 (got 4.5)');
  });

  test.prop([knotVector], { seed: SEED, numRuns: 200 })('random valid vectors pass', ({ p, n, knots }) => {
    validateKnots(knots, n, p, 'knots');
    validateKnots(Float64Array.from(knots), n, p, 'knots');
    expect(knots.length).toBe(n + p + 1);
  });
});

describe('Greville abscissae', () => {
  test('clamped cubic with 6 points: ξ = 0, 1/9, 1/3, 2/3, 8/9, 1', () => {
    const xi = grevilleAbscissae(clampedUniformKnots(6, 3), 3, 6);
    [0, 1 / 9, 1 / 3, 2 / 3, 8 / 9, 1].forEach((v, i) => expect(xi[i]).toBeCloseTo(v, 15));
  });

  test.prop([knotVector, fc.double({ min: 0, max: 1, noNaN: true })], { seed: SEED, numRuns: 300 })(
    'linear precision Σ N_i(u) ξ_i = u',
    ({ p, n, knots }, f) => {
      const a = knots[p];
      const b = knots[n];
      const xi = grevilleAbscissae(knots, p, n);
      expect(xi.length).toBe(n);
      for (const u of [a + f * (b - a), a, b, ...knots.slice(p, n + 1)]) {
        const k = findSpan(knots, p, n, u);
        const N = basisFuns(k, u, p, knots, new Float64Array(p + 1));
        let x = 0;
        for (let j = 0; j <= p; j++) x += N[j] * xi[k - p + j];
        expect(Math.abs(x - u)).toBeLessThan(1e-13 * (1 + Math.abs(b)));
      }
    },
  );

  test('writes into a given out', () => {
    const out = new Float64Array(4);
    expect(grevilleAbscissae([0, 0, 0, 0, 1, 1, 1, 1], 3, 4, out)).toBe(out);
    expect(Array.from(out)).toEqual([0, 1 / 3, 2 / 3, 1]);
  });
});
