import { describe, expect } from 'vitest';
import { test, fc } from '@fast-check/vitest';
import { bezierCubicBasis, coonsBasis, coonsBasisDeriv, fergusonBasis } from '../../../src/core/basis/classic';
import { bernsteinAll } from '../../../src/core/basis/bernstein';
import { basisFuns, coxDeBoor, findSpan } from '../../../src/core/basis/bspline';

const SEED = 2017;
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const coord = fc.double({ min: -10, max: 10, noNaN: true }).map((x) => x + 0);
const point2 = fc.tuple(coord, coord);

/** Q(t) = Σ P_i F_i(t) for 2D points P0..P3 (thesis eq. 2.1; docs/mathematics.md#classic-cubic-bases). */
function ferguson(P: [number, number][], t: number): [number, number] {
  const F = fergusonBasis(t, new Float64Array(4));
  let x = 0;
  let y = 0;
  for (let i = 0; i < 4; i++) {
    x += F[i] * P[i][0];
    y += F[i] * P[i][1];
  }
  return [x, y];
}

describe('Ferguson cubic (thesis eq. 2.1, corrected)', () => {
  test('basis polynomials as in docs/mathematics.md#classic-cubic-bases at t = 0.5', () => {
    const F = fergusonBasis(0.5, new Float64Array(4));
    expect(Array.from(F)).toEqual([0.125 - 0.25 - 0.5 + 1, 0.125 - 0.5 + 0.5, -0.375 + 1, 0.125 - 0.25]);
  });

  test('basis at t = 0 is (1, 0, 0, 0) and at t = 1 is (0, 0, 1, 0), exactly', () => {
    expect(Array.from(fergusonBasis(0, new Float64Array(4)))).toEqual([1, 0, 0, 0]);
    expect(Array.from(fergusonBasis(1, new Float64Array(4)))).toEqual([0, 0, 1, 0]);
  });

  test.prop([fc.array(point2, { minLength: 4, maxLength: 4 })], { seed: SEED, numRuns: 200 })(
    'interpolates P0 at t = 0 and P2 at t = 1; tangents are 1·(P1 − P0) and 1·(P3 − P2)',
    (P) => {
      expect(ferguson(P, 0)).toEqual(P[0]);
      expect(ferguson(P, 1)).toEqual(P[2]);
      const h = 1e-5;
      const d0 = ferguson(P, h).map((v, c) => (v - ferguson(P, -h)[c]) / (2 * h));
      const d1 = ferguson(P, 1 + h).map((v, c) => (v - ferguson(P, 1 - h)[c]) / (2 * h));
      for (let c = 0; c < 2; c++) {
        expect(Math.abs(d0[c] - (P[1][c] - P[0][c]))).toBeLessThan(1e-6);
        expect(Math.abs(d1[c] - (P[3][c] - P[2][c]))).toBeLessThan(1e-6);
      }
    },
  );

  test('tangents from the definition: F′(0) = (−1, 1, 0, 0), F′(1) = (0, 0, −1, 1)', () => {
    // F0′ = 3t² − 2t − 1, F1′ = 3t² − 4t + 1, F2′ = −9t² + 8t, F3′ = 3t² − 2t; a cubic's central difference
    // has error h²·F‴/6 = h² at most, so h = 1e-4 leaves 1e-8.
    const h = 1e-4;
    const a = fergusonBasis(h, new Float64Array(4));
    const b = fergusonBasis(-h, new Float64Array(4));
    const c = fergusonBasis(1 + h, new Float64Array(4));
    const d = fergusonBasis(1 - h, new Float64Array(4));
    const at0 = [-1, 1, 0, 0];
    const at1 = [0, 0, -1, 1];
    for (let i = 0; i < 4; i++) {
      expect((a[i] - b[i]) / (2 * h)).toBeCloseTo(at0[i], 7);
      expect((c[i] - d[i]) / (2 * h)).toBeCloseTo(at1[i], 7);
    }
  });
});

describe('cubic Bézier basis', () => {
  test.prop([unit], { seed: SEED, numRuns: 200 })('equals the Bernstein polynomials of degree 3', (t) => {
    const a = bezierCubicBasis(t, new Float64Array(5), 1);
    const b = bernsteinAll(3, t, new Float64Array(4));
    for (let i = 0; i < 4; i++) expect(a[1 + i]).toBeCloseTo(b[i], 15);
  });
});

describe('Coons cubic = uniform cubic B-spline (thesis eqs. 2.9, 2.76–2.79, corrected)', () => {
  const knots = [0, 1, 2, 3, 4, 5, 6, 7];

  test('values at t = 0: 1/6, 4/6, 1/6, 0', () => {
    expect(Array.from(coonsBasis(0, new Float64Array(4)))).toEqual([1 / 6, 4 / 6, 1 / 6, 0]);
  });

  test('values at t = 1: 0, 1/6, 4/6, 1/6 (the printed "+6t²" of eq. 2.77 would give C1(1) = 13/6)', () => {
    const C = coonsBasis(1, new Float64Array(4));
    expect(C[0]).toBe(0);
    expect(C[1]).toBeCloseTo(1 / 6, 15);
    expect(C[2]).toBeCloseTo(4 / 6, 15);
    expect(C[3]).toBeCloseTo(1 / 6, 15);
  });

  test('values at t = 1/2: 1/48, 23/48, 23/48, 1/48', () => {
    const C = coonsBasis(0.5, new Float64Array(4));
    [1 / 48, 23 / 48, 23 / 48, 1 / 48].forEach((v, i) => expect(C[i]).toBeCloseTo(v, 15));
  });

  test.prop([unit], { seed: SEED, numRuns: 200 })('C_k(t) = N_k^3(3 + t) on the knots 0..7 (A2.2 and Cox–de Boor)', (t) => {
    const C = coonsBasis(t, new Float64Array(4));
    const u = 3 + t;
    const span = findSpan(knots, 3, 4, u);
    const N = basisFuns(span, u, 3, knots, new Float64Array(4));
    if (t < 1) expect(span).toBe(3);
    for (let k = 0; k < 4; k++) {
      const i = span - 3 + k;
      expect(C[i]).toBeCloseTo(N[k], 14);
      expect(C[k]).toBeCloseTo(coxDeBoor(knots, k, 3, u, 4), 14);
    }
  });

  test.prop([unit], { seed: SEED, numRuns: 200 })('partition of unity and non-negativity', (t) => {
    const C = coonsBasis(t, new Float64Array(4));
    expect(Math.abs(C[0] + C[1] + C[2] + C[3] - 1)).toBeLessThan(1e-15);
    for (let k = 0; k < 4; k++) expect(C[k]).toBeGreaterThanOrEqual(0);
  });

  test.prop([fc.double({ min: 0, max: 1, noNaN: true })], { seed: SEED, numRuns: 200 })(
    'derivative vs central finite difference',
    (t) => {
      const d = coonsBasisDeriv(t, new Float64Array(4));
      const h = 1e-5;
      const a = coonsBasis(t + h, new Float64Array(4));
      const b = coonsBasis(t - h, new Float64Array(4));
      for (let k = 0; k < 4; k++) expect(Math.abs(d[k] - (a[k] - b[k]) / (2 * h))).toBeLessThan(1e-9);
    },
  );

  test('derivative at t = 0: −1/2, 0, 1/2, 0; the derivatives sum to 0', () => {
    expect(Array.from(coonsBasisDeriv(0, new Float64Array(4)))).toEqual([-0.5, 0, 0.5, 0]);
    const d = coonsBasisDeriv(0.3, new Float64Array(4));
    expect(Math.abs(d[0] + d[1] + d[2] + d[3])).toBeLessThan(1e-15);
  });

  test('writes at the offset and returns out', () => {
    const out = new Float64Array(6).fill(9);
    expect(coonsBasis(0, out, 2)).toBe(out);
    expect(Array.from(out)).toEqual([9, 9, 1 / 6, 4 / 6, 1 / 6, 0]);
  });
});
