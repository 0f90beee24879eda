import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { FfdError } from '../../../src/core/errors';
import {
  fromRows,
  identity,
  matrix,
  maxAbs,
  maxAbsDiff,
  multiply,
  scale,
  sub,
  toRows,
  transpose,
  type Matrix,
} from '../../../src/core/linalg/matrix';
import {
  defaultRankTol,
  inverse,
  penroseResiduals,
  pinv,
  pinvFullColRank,
  pinvFullRowRank,
  pinvOfSvd,
  rank,
  rankOfSingularValues,
  solveMinNorm,
} from '../../../src/core/linalg/pinv';
import { svd } from '../../../src/core/linalg/svd';
import { EPS, SEED, anyMatrix, knownRank, norm2, vector } from './arbitraries';

const THESIS_A = fromRows([
  [1, 4, 3],
  [-1, 1, 2],
  [-2, -2, 0],
]);
const THESIS_APLUS = scale(
  fromRows([
    [3, -43, -54],
    [27, -2, -24],
    [24, 41, 30],
  ]),
  1 / 231,
);

describe('the thesis worked example (eqs. 2.50–2.60)', () => {
  it('pinv(A) = (1/231)·[[3, −43, −54], [27, −2, −24], [24, 41, 30]] to 1e-12, rank 2', () => {
    const X = pinv(THESIS_A);
    for (let i = 0; i < 9; i++) expect(Math.abs(X.data[i] - THESIS_APLUS.data[i])).toBeLessThanOrEqual(1e-12);
    expect(rank(THESIS_A)).toBe(2);
  });

  it('the thesis value satisfies the four Penrose conditions exactly up to rounding', () => {
    const r = penroseResiduals(THESIS_A, THESIS_APLUS);
    expect(Math.max(r.axa, r.xax, r.axSymmetric, r.xaSymmetric)).toBeLessThanOrEqual(1e-14);
  });
});

describe('pinv on known matrices', () => {
  it('zero matrices of every shape give the zero pseudoinverse of the transposed shape', () => {
    for (const [m, n] of [[1, 1], [3, 3], [2, 5], [5, 2], [0, 3], [3, 0]]) {
      const X = pinv(matrix(m, n));
      expect([X.rows, X.cols]).toEqual([n, m]);
      expect(Array.from(X.data)).toEqual(new Array(m * n).fill(0));
      expect(rank(matrix(m, n))).toBe(0);
    }
  });

  it('rank one: A⁺ = Aᵀ/‖A‖_F²', () => {
    const A = fromRows([
      [1, 2],
      [2, 4],
    ]);
    expect(maxAbsDiff(pinv(A), scale(A, 1 / 25))).toBeLessThanOrEqual(1e-16);
    const col = fromRows([[1], [2], [2]]);
    expect(maxAbsDiff(pinv(col), fromRows([[1 / 9, 2 / 9, 2 / 9]]))).toBeLessThanOrEqual(1e-16);
    expect(maxAbsDiff(pinv(fromRows([[-4]])), fromRows([[-0.25]]))).toBe(0);
  });

  it('an invertible matrix: pinv = inverse', () => {
    const A = fromRows([
      [4, 7],
      [2, 6],
    ]);
    const expected = fromRows([
      [0.6, -0.7],
      [-0.2, 0.4],
    ]);
    expect(maxAbsDiff(pinv(A), expected)).toBeLessThanOrEqual(1e-15);
    expect(maxAbsDiff(inverse(A), expected)).toBeLessThanOrEqual(1e-15);
  });

  it('the rank tolerance: default max(m, n)·ε·σ₁, or as given', () => {
    const A = fromRows([
      [1, 0],
      [0, 1e-8],
    ]);
    expect(defaultRankTol(2, 2, 1)).toBe(2 * EPS);
    expect(rank(A)).toBe(2);
    expect(rank(A, 1e-6)).toBe(1);
    expect(toRows(pinv(A))).toEqual([
      [1, 0],
      [0, 1e8],
    ]);
    expect(toRows(pinv(A, 1e-6))).toEqual([
      [1, 0],
      [0, 0],
    ]);
    // 1e-17 is below 2·ε·σ₁ = 4.4e-16: numerically zero.
    expect(rank(fromRows([[1, 0], [0, 1e-17]]))).toBe(1);
  });

  it('a subnormal singular value gives Infinity where 1/σ overflows, and no NaN', () => {
    expect(toRows(pinv(fromRows([[0], [5e-324]])))).toEqual([[0, Infinity]]);
    expect(toRows(pinv(fromRows([[-5e-324]])))).toEqual([[-Infinity]]);
  });

  it('validation errors name the field and value', () => {
    expect(() => pinv(THESIS_A, -1)).toThrow(new FfdError('tol', -1, 'must be a finite non-negative number'));
    expect(() => rank(THESIS_A, NaN)).toThrow('tol must be a finite non-negative number (got NaN)');
    expect(() => pinv(matrix(2, 2, [1, Infinity, 0, 1]))).toThrow('A[0][1] must be a finite number (got Infinity)');
  });
});

describe('penroseResiduals', () => {
  it('reports each residual of a wrong candidate', () => {
    // A = [2], X = [1]: AXA = 4 (residual 2), XAX = 2 (residual 1), 1×1 products are symmetric.
    expect(penroseResiduals(fromRows([[2]]), fromRows([[1]]))).toEqual({ axa: 2, xax: 1, axSymmetric: 0, xaSymmetric: 0 });
    // A = [[1, 1], [0, 0]], X = I: AX = A is not symmetric (residual 1), XA = A neither.
    const A = fromRows([
      [1, 1],
      [0, 0],
    ]);
    expect(penroseResiduals(A, identity(2))).toEqual({ axa: 0, xax: 1, axSymmetric: 1, xaSymmetric: 1 });
  });

  it('throws naming the shape X must have', () => {
    expect(() => penroseResiduals(matrix(2, 3), matrix(2, 3))).toThrow(
      'X must be 3×2 (the shape of A⁺ for the 2×3 matrix A) (got "2×3")',
    );
  });
});

/** Penrose residual bounds scaled by σ₁ and κ = σ₁/σ_r (backward-stable SVD). */
function expectPenrose(A: Matrix, X: Matrix, slack = 1): void {
  const { S } = svd(A);
  const r = rank(A);
  const m = Math.max(A.rows, A.cols);
  const res = penroseResiduals(A, X);
  if (r === 0) {
    expect(maxAbs(X)).toBe(0);
    return;
  }
  const kappa = S[0] / S[r - 1];
  const c = slack * 50 * m * EPS * kappa;
  expect(res.axa).toBeLessThanOrEqual(c * S[0]);
  expect(res.xax).toBeLessThanOrEqual(c / S[r - 1]);
  expect(res.axSymmetric).toBeLessThanOrEqual(c);
  expect(res.xaSymmetric).toBeLessThanOrEqual(c);
}

describe('Penrose conditions (fixed seed)', () => {
  test.prop([knownRank(7)], { seed: SEED, numRuns: 400 })(
    'pinv of products of random m×r and r×n factors, every shape and rank, satisfies all four',
    ({ A, r }) => {
      expect(rank(A)).toBe(r);
      const X = pinv(A);
      expect([X.rows, X.cols]).toEqual([A.cols, A.rows]);
      expectPenrose(A, X);
      if (r > 0) {
        // Absolute check for these well-conditioned cases (κ ≤ 225): relative residuals below 1e-11.
        const res = penroseResiduals(A, X);
        expect(res.axa / maxAbs(A)).toBeLessThanOrEqual(1e-11);
        expect(res.xax / maxAbs(X)).toBeLessThanOrEqual(1e-11);
        expect(Math.max(res.axSymmetric, res.xaSymmetric)).toBeLessThanOrEqual(1e-11);
      }
    },
  );

  test.prop([anyMatrix(8)], { seed: SEED, numRuns: 300 })('pinv of any matrix satisfies all four', (A) => {
    expectPenrose(A, pinv(A));
  });

  test.prop([knownRank(6)], { seed: SEED, numRuns: 200 })("pinv(Aᵀ) = pinv(A)ᵀ and pinv(pinv(A)) = A", ({ A, r }) => {
    const X = pinv(A);
    const s = maxAbs(X) + Number.MIN_VALUE;
    expect(maxAbsDiff(pinv(transpose(A)), transpose(X)) / s).toBeLessThanOrEqual(1e-11);
    if (r > 0) expect(maxAbsDiff(pinv(X), A) / maxAbs(A)).toBeLessThanOrEqual(1e-10);
  });
});

describe('pinv and rank from one SVD', () => {
  test.prop([anyMatrix(8), fc.constantFrom(undefined, 1e-6, 0.5)], { seed: SEED, numRuns: 200 })(
    'pinvOfSvd(svd(A)) and rankOfSingularValues are bit for bit pinv(A) and rank(A)',
    (A, given) => {
      const dec = svd(A);
      const tol = given ?? defaultRankTol(A.rows, A.cols, dec.S.length > 0 ? dec.S[0] : 0);
      expect(Array.from(pinvOfSvd(dec, A.rows, A.cols, tol).data)).toEqual(Array.from(pinv(A, given).data));
      expect(rankOfSingularValues(dec.S, tol)).toBe(rank(A, given));
    },
  );
});

describe('full-rank formulas (eqs. 2.43, 2.44)', () => {
  test.prop([knownRank(6)], { seed: SEED, numRuns: 300 })(
    'equal pinv on full-rank matrices and throw with the rank otherwise',
    ({ A, r }) => {
      const X = pinv(A);
      const s = maxAbs(X) + Number.MIN_VALUE;
      if (r === A.rows) {
        const Y = pinvFullRowRank(A);
        expect(maxAbsDiff(Y, X) / s).toBeLessThanOrEqual(1e-9);
        expect(maxAbsDiff(multiply(A, Y), identity(A.rows))).toBeLessThanOrEqual(1e-9);
      } else {
        expect(() => pinvFullRowRank(A)).toThrow(
          `rank(A) must equal the row count ${A.rows} of the ${A.rows}×${A.cols} matrix A for A⁺ = Aᵀ(AAᵀ)⁻¹ (full row rank) (got ${r})`,
        );
      }
      if (r === A.cols) {
        const Y = pinvFullColRank(A);
        expect(maxAbsDiff(Y, X) / s).toBeLessThanOrEqual(1e-9);
        expect(maxAbsDiff(multiply(Y, A), identity(A.cols))).toBeLessThanOrEqual(1e-9);
      } else {
        expect(() => pinvFullColRank(A)).toThrow(
          `rank(A) must equal the column count ${A.cols} of the ${A.rows}×${A.cols} matrix A for A⁺ = (AᵀA)⁻¹Aᵀ (full column rank) (got ${r})`,
        );
      }
    },
  );

  it('the thesis matrix (rank 2) has neither full row nor full column rank', () => {
    expect(() => pinvFullRowRank(THESIS_A)).toThrow(/\(got 2\)$/);
    expect(() => pinvFullColRank(THESIS_A)).toThrow(/\(got 2\)$/);
  });

  it('a 2×3 matrix of full row rank: A·A⁺ = I₂', () => {
    const A = fromRows([
      [1, 1, 0],
      [0, 1, 1],
    ]);
    const Y = pinvFullRowRank(A);
    // The thesis's C⁺ (eq. 2.59).
    expect(maxAbsDiff(Y, scale(fromRows([[2, -1], [1, 1], [-1, 2]]), 1 / 3))).toBeLessThanOrEqual(1e-15);
  });
});

describe('inverse (Gauss–Jordan, partial pivoting)', () => {
  it('needs pivoting for [[0, 1], [1, 0]] and inverts it', () => {
    expect(toRows(inverse(fromRows([[0, 1], [1, 0]])))).toEqual([
      [0, 1],
      [1, 0],
    ]);
    expect(inverse(matrix(0, 0)).rows).toBe(0);
  });

  test.prop([knownRank(6, 1).filter(({ A, r }) => A.rows === A.cols && r === A.rows)], { seed: SEED, numRuns: 200 })(
    'A·A⁻¹ = A⁻¹·A = I for invertible A',
    ({ A }) => {
      const X = inverse(A);
      expect(maxAbsDiff(multiply(A, X), identity(A.rows))).toBeLessThanOrEqual(1e-10);
      expect(maxAbsDiff(multiply(X, A), identity(A.rows))).toBeLessThanOrEqual(1e-10);
    },
  );

  it('throws on singular and non-square matrices, naming the pivot column', () => {
    expect(() => inverse(THESIS_A)).toThrow(/^A must be non-singular: the largest pivot candidate in column 2 is /);
    expect(() => inverse(matrix(2, 2))).toThrow(
      'A must be non-singular: the largest pivot candidate in column 0 is 0 ≤ 0 = n·ε·max|a_ij| (after equilibration) (got "2×2")',
    );
    expect(() => inverse(fromRows([[1, 2], [2, 4]]))).toThrow(/column 1 is 0 ≤ /);
  });

  it('inverts badly scaled but well-conditioned matrices (equilibration)', () => {
    expect(toRows(inverse(fromRows([[1e-12, 0], [0, 1.7e-42]])))).toEqual([
      [1e12, 0],
      [0, 1 / 1.7e-42],
    ]);
    const A = fromRows([
      [1e-20, 2e-20],
      [3, 4],
    ]);
    const X = inverse(A);
    expect(maxAbsDiff(multiply(A, X), identity(2))).toBeLessThanOrEqual(1e-15);
    expect(X.data[0]).toBeCloseTo(-2e20, -6);
    expect(() => inverse(matrix(2, 3))).toThrow('A must be square to be inverted (got "2×3")');
  });
});

describe('minimum-norm solution x = A⁺b (§2.2.5)', () => {
  it('an under-determined system: x + y = 2 gives x = y = 1', () => {
    const x = solveMinNorm(fromRows([[1, 1]]), [2]);
    expect(x).toBeInstanceOf(Float64Array);
    expect(Array.from(x).map((v) => Math.round(v * 1e12) / 1e12)).toEqual([1, 1]);
  });

  it('several right-hand sides as a matrix', () => {
    const A = fromRows([[1, 1]]);
    const X = solveMinNorm(A, fromRows([[2, -4, 0]]));
    expect([X.rows, X.cols]).toEqual([2, 3]);
    expect(maxAbsDiff(X, fromRows([[1, -2, 0], [1, -2, 0]]))).toBeLessThanOrEqual(1e-15);
  });

  it('validation names b', () => {
    expect(() => solveMinNorm(THESIS_A, [1, 2])).toThrow('b.length must equal the row count 3 of the 3×3 matrix A (got 2)');
    expect(() => solveMinNorm(THESIS_A, matrix(2, 1))).toThrow('b.rows must equal the row count 3 of the 3×3 matrix A (got 2)');
    expect(() => solveMinNorm(THESIS_A, [1, NaN, 0])).toThrow('b[1] must be a finite number (got NaN)');
  });

  test.prop(
    [knownRank(6).chain((c) => fc.record({ c: fc.constant(c), y: vector(c.A.cols), w: vector(c.A.cols) }))],
    { seed: SEED, numRuns: 300 },
  )('consistent systems: A x = b, and ‖x‖ ≤ ‖x + z‖ for every z in the null space', ({ c: { A }, y, w }) => {
    const b = multiply(A, matrix(A.cols, 1, y)).data;
    const x = solveMinNorm(A, b);
    const bScale = maxAbs(A) * Math.max(1, norm2(y));
    const Ax = multiply(A, matrix(A.cols, 1, x)).data;
    for (let i = 0; i < b.length; i++) expect(Math.abs(Ax[i] - b[i])).toBeLessThanOrEqual(1e-11 * bScale);
    // z = (I − A⁺A)w lies in the null space of A.
    const P = sub(identity(A.cols), multiply(pinv(A), A));
    const z = multiply(P, matrix(A.cols, 1, w)).data;
    const Az = multiply(A, matrix(A.cols, 1, z)).data;
    for (let i = 0; i < Az.length; i++) expect(Math.abs(Az[i])).toBeLessThanOrEqual(1e-11 * maxAbs(A) * Math.max(1, norm2(w)));
    const xz = x.map((v, i) => v + z[i]);
    const nx = norm2(x);
    expect(norm2(xz)).toBeGreaterThanOrEqual(nx * (1 - 1e-12));
    // Pythagoras: x lies in the row space, orthogonal to z.
    expect(norm2(xz) ** 2).toBeCloseTo(nx ** 2 + norm2(z) ** 2, 8);
    // Also no smaller than the generating solution y.
    expect(nx).toBeLessThanOrEqual(norm2(y) * (1 + 1e-12) + 1e-12);
  });

  test.prop(
    [knownRank(6).chain((c) => fc.record({ c: fc.constant(c), b: vector(c.A.rows) }))],
    { seed: SEED, numRuns: 300 },
  )('inconsistent systems: x solves the normal equations Aᵀ(Ax − b) = 0', ({ c: { A }, b }) => {
    const x = solveMinNorm(A, b);
    const r = sub(multiply(A, matrix(A.cols, 1, x)), matrix(A.rows, 1, b));
    const g = multiply(transpose(A), r);
    expect(maxAbs(g)).toBeLessThanOrEqual(1e-10 * maxAbs(A) * Math.max(1, norm2(b)));
  });
});
