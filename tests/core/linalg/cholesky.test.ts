import { describe, expect, it } from 'vitest';
import { backSubstituteTransposed, cholesky, forwardSubstitute, matrix } from '../../../src/core/linalg/index';
import { mulberry32 } from '../../util/random-lattice';

/** A symmetric positive definite n×n matrix with bandwidth b (b ≥ n: dense): M Mᵀ + n I of a banded M. */
function spd(n: number, b: number, seed: number) {
  const rand = mulberry32(seed);
  const m = new Float64Array(n * n);
  for (let i = 0; i < n; i++) for (let j = Math.max(0, i - b); j <= i; j++) m[i * n + j] = rand() - 0.5;
  const w = matrix(n, n);
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      let s = i === j ? n : 0;
      for (let k = 0; k < n; k++) s += m[i * n + k] * m[j * n + k];
      w.data[i * n + j] = s;
    }
  return w;
}

describe('cholesky (envelope form)', () => {
  for (const [n, b] of [[12, 2], [30, 5], [20, 40]] as const)
    it(`L Lᵀ = W and the two solves invert W (n = ${n}, bandwidth ${b})`, () => {
      const w = spd(n, b, n + b);
      const c = cholesky(w);
      const L = c.L.data;
      for (let i = 0; i < n; i++)
        for (let j = 0; j < n; j++) {
          if (j > i) expect(L[i * n + j]).toBe(0);
          let s = 0;
          for (let k = 0; k < n; k++) s += L[i * n + k] * L[j * n + k];
          expect(Math.abs(s - w.data[i * n + j])).toBeLessThanOrEqual(1e-12 * n * n);
        }
      const x = Float64Array.from({ length: n }, (_, i) => Math.sin(i + 1));
      const bvec = new Float64Array(n);
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) bvec[i] += w.data[i * n + j] * x[j];
      backSubstituteTransposed(c, forwardSubstitute(c, bvec));
      for (let i = 0; i < n; i++) expect(Math.abs(bvec[i] - x[i])).toBeLessThanOrEqual(1e-10);
    });

  it('refuses a singular or non-square matrix, naming the field and the column', () => {
    const w = matrix(3, 3, [1, 1, 0, 1, 1, 0, 0, 0, 1]);
    expect(() => cholesky(w, 'energy')).toThrow(/energy must be positive definite: the pivot of column 1/);
    expect(() => cholesky(matrix(2, 3))).toThrow(/W must be square/);
  });
});
