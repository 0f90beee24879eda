/**
 * Moore–Penrose pseudoinverse (thesis §2.2.4) and the minimum-norm least-squares solution x = A⁺b (§2.2.5).
 * A⁺ is the unique X with AXA = A, XAX = X, (AX)ᵀ = AX, (XA)ᵀ = XA (Penrose 1955).
 */
import { FfdError } from '../errors';
import { assertFinite, assertMatrix, matrix, maxAbs, multiply, shapeOf, sub, transpose, type Matrix } from './matrix';
import { EPS, svd, type Svd } from './svd';

/** Default rank tolerance max(m, n)·ε·σ₁ (as NumPy `pinv`/`matrix_rank` and MATLAB `rank`); 0 for the zero matrix. */
export function defaultRankTol(rows: number, cols: number, sigma1: number): number {
  return Math.max(rows, cols) * EPS * sigma1;
}

function checkTol(tol: number | undefined): void {
  if (tol !== undefined && (typeof tol !== 'number' || !Number.isFinite(tol) || tol < 0))
    throw new FfdError('tol', tol, 'must be a finite non-negative number');
}

/** The number of singular values (descending) above tol. Allocates nothing. */
export function rankOfSingularValues(S: Float64Array, tol: number): number {
  let r = 0;
  while (r < S.length && S[r] > tol) r++;
  return r;
}

/**
 * A⁺ = V·diag(1/σ_i)·Uᵀ over the σ_i > tol (SVD). `tol` defaults to max(m, n)·ε·σ₁. The zero matrix gives the
 * zero n×m matrix. Entries are ±Infinity (never NaN) where 1/σ overflows, i.e. for σ below ~5.6e-309 above `tol`.
 * Allocates the n×m result and the SVD.
 */
export function pinv(a: Matrix, tol?: number): Matrix {
  checkTol(tol);
  const dec = svd(a);
  return pinvOfSvd(dec, a.rows, a.cols, tol ?? defaultRankTol(a.rows, a.cols, dec.S.length > 0 ? dec.S[0] : 0));
}

/**
 * `pinv` from the SVD of an m×n matrix already at hand (`svd(A)`), with the rank tolerance given: for callers
 * that also need the rank or the singular values, so the matrix is decomposed once. Allocates the n×m result.
 */
export function pinvOfSvd({ U, S, V }: Svd, m: number, n: number, tol: number): Matrix {
  const k = S.length;
  const r = rankOfSingularValues(S, tol);
  const x = matrix(n, m);
  const xd = x.data;
  for (let l = 0; l < r; l++) {
    const sl = S[l];
    const inv = 1 / sl;
    const finite = Number.isFinite(inv);
    for (let i = 0; i < n; i++) {
      const vil = V.data[i * k + l];
      if (vil === 0) continue;
      // With 1/σ overflowing (σ subnormal), divide last so that 0/σ stays 0 rather than 0·∞ = NaN.
      if (finite) for (let j = 0, f = vil * inv; j < m; j++) xd[i * m + j] += f * U.data[j * k + l];
      else for (let j = 0; j < m; j++) xd[i * m + j] += (vil * U.data[j * k + l]) / sl;
    }
  }
  return x;
}

/** Numerical rank: the number of singular values > tol, default max(m, n)·ε·σ₁. Allocates the SVD. */
export function rank(a: Matrix, tol?: number): number {
  checkTol(tol);
  const { S } = svd(a);
  return rankOfSingularValues(S, tol ?? defaultRankTol(a.rows, a.cols, S.length > 0 ? S[0] : 0));
}

/**
 * A⁺ = Aᵀ(AAᵀ)⁻¹ for A of full row rank m (thesis eq. 2.43; then AA⁺ = I_m). Throws an `FfdError` naming the rank
 * otherwise. Forms AAᵀ, so it squares the condition number; `pinv` is the accurate route. Allocates.
 */
export function pinvFullRowRank(a: Matrix): Matrix {
  const r = rank(a);
  if (r !== a.rows)
    throw new FfdError('rank(A)', r, `must equal the row count ${a.rows} of the ${shapeOf(a)} matrix A for A⁺ = Aᵀ(AAᵀ)⁻¹ (full row rank)`);
  const at = transpose(a);
  return multiply(at, inverse(multiply(a, at)));
}

/**
 * A⁺ = (AᵀA)⁻¹Aᵀ for A of full column rank n (thesis eq. 2.44; then A⁺A = I_n). Throws an `FfdError` naming the
 * rank otherwise. Squares the condition number, like `pinvFullRowRank`. Allocates.
 */
export function pinvFullColRank(a: Matrix): Matrix {
  const r = rank(a);
  if (r !== a.cols)
    throw new FfdError('rank(A)', r, `must equal the column count ${a.cols} of the ${shapeOf(a)} matrix A for A⁺ = (AᵀA)⁻¹Aᵀ (full column rank)`);
  const at = transpose(a);
  return multiply(inverse(multiply(at, a)), at);
}

/**
 * A⁻¹ by Gauss–Jordan elimination with partial pivoting on [A | I], after exact power-of-two row and column
 * equilibration A_s = R·A·C (cf. LAPACK dgeequ), so A⁻¹ = C·A_s⁻¹·R and badly scaled but well-conditioned matrices
 * such as diag(1, 1e-40) invert. Throws an `FfdError` when A is not square or a pivot of A_s is ≤ n·ε·max|A_s|
 * (numerically singular; exactly 0 for a zero row or column). The 0×0 inverse is 0×0. Allocates the result and an
 * n×n work copy.
 */
export function inverse(a: Matrix): Matrix {
  assertMatrix(a, 'A');
  if (a.rows !== a.cols) throw new FfdError('A', shapeOf(a), 'must be square to be inverted');
  assertFinite(a, 'A');
  const n = a.rows;
  const w = a.data.slice();
  const rs = new Float64Array(n);
  const cs = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let mx = 0;
    for (let j = 0; j < n; j++) mx = Math.max(mx, Math.abs(w[i * n + j]));
    rs[i] = pow2Inverse(mx);
    for (let j = 0; j < n; j++) w[i * n + j] *= rs[i];
  }
  for (let j = 0; j < n; j++) {
    let mx = 0;
    for (let i = 0; i < n; i++) mx = Math.max(mx, Math.abs(w[i * n + j]));
    cs[j] = pow2Inverse(mx);
    for (let i = 0; i < n; i++) w[i * n + j] *= cs[j];
  }

  const x = matrix(n, n);
  const xd = x.data;
  for (let i = 0; i < n; i++) xd[i * n + i] = 1;
  let big = 0;
  for (let i = 0; i < w.length; i++) big = Math.max(big, Math.abs(w[i]));
  const tiny = n * EPS * big;
  for (let k = 0; k < n; k++) {
    let p = k;
    let best = Math.abs(w[k * n + k]);
    for (let i = k + 1; i < n; i++) {
      const v = Math.abs(w[i * n + k]);
      if (v > best) {
        best = v;
        p = i;
      }
    }
    if (best <= tiny)
      throw new FfdError(
        'A',
        shapeOf(a),
        `must be non-singular: the largest pivot candidate in column ${k} is ${best} ≤ ${tiny} = n·ε·max|a_ij| (after equilibration)`,
      );
    if (p !== k) {
      swapRows(w, n, p, k);
      swapRows(xd, n, p, k);
    }
    const inv = 1 / w[k * n + k];
    for (let j = 0; j < n; j++) {
      w[k * n + j] *= inv;
      xd[k * n + j] *= inv;
    }
    w[k * n + k] = 1;
    for (let i = 0; i < n; i++) {
      if (i === k) continue;
      const f = w[i * n + k];
      if (f === 0) continue;
      for (let j = 0; j < n; j++) {
        w[i * n + j] -= f * w[k * n + j];
        xd[i * n + j] -= f * xd[k * n + j];
      }
      w[i * n + k] = 0;
    }
  }
  // A_s⁻¹ = C⁻¹A⁻¹R⁻¹, so A⁻¹ = C·A_s⁻¹·R.
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) xd[i * n + j] *= cs[i] * rs[j];
  return x;
}

/** 2^−⌊log₂ x⌋ (so that x·it ∈ [1, 2)), exponent clamped to ±1000 to stay finite; 1 for x = 0. */
function pow2Inverse(x: number): number {
  if (x === 0) return 1;
  return 2 ** -Math.max(-1000, Math.min(1000, Math.floor(Math.log2(x))));
}

function swapRows(d: Float64Array, n: number, r1: number, r2: number): void {
  for (let j = 0; j < n; j++) {
    const t = d[r1 * n + j];
    d[r1 * n + j] = d[r2 * n + j];
    d[r2 * n + j] = t;
  }
}

/**
 * Minimum-norm least-squares solution x = A⁺b (thesis §2.2.5): among the minimisers of ‖Ax − b‖ the one of least
 * ‖x‖; for a consistent system Ax = b exactly. `b` is a vector of length m (returns a Float64Array of length n) or
 * an m×p matrix of p right-hand sides (returns n×p). Allocates.
 */
export function solveMinNorm(a: Matrix, b: ArrayLike<number>, tol?: number): Float64Array;
export function solveMinNorm(a: Matrix, b: Matrix, tol?: number): Matrix;
export function solveMinNorm(a: Matrix, b: Matrix | ArrayLike<number>, tol?: number): Matrix | Float64Array {
  assertMatrix(a, 'A');
  let bm: Matrix;
  const isMatrix = typeof (b as Matrix).rows === 'number' && (b as Matrix).data instanceof Float64Array;
  if (isMatrix) {
    bm = b as Matrix;
    assertMatrix(bm, 'b');
    if (bm.rows !== a.rows) throw new FfdError('b.rows', bm.rows, `must equal the row count ${a.rows} of the ${shapeOf(a)} matrix A`);
    assertFinite(bm, 'b');
  } else {
    const v = b as ArrayLike<number>;
    if (v.length !== a.rows) throw new FfdError('b.length', v.length, `must equal the row count ${a.rows} of the ${shapeOf(a)} matrix A`);
    for (let i = 0; i < v.length; i++)
      if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) throw new FfdError(`b[${i}]`, v[i], 'must be a finite number');
    bm = matrix(v.length, 1, Float64Array.from(v));
  }
  const x = multiply(pinv(a, tol), bm);
  return isMatrix ? x : x.data;
}

/** Max-abs residuals of the four Penrose conditions for a candidate X of A⁺. */
export interface PenroseResiduals {
  /** max |AXA − A| */
  axa: number;
  /** max |XAX − X| */
  xax: number;
  /** max |(AX)ᵀ − AX| */
  axSymmetric: number;
  /** max |(XA)ᵀ − XA| */
  xaSymmetric: number;
}

/** The four Penrose residuals of X against A (X must be n×m for A m×n). Allocates the products. */
export function penroseResiduals(a: Matrix, x: Matrix): PenroseResiduals {
  assertMatrix(a, 'A');
  assertMatrix(x, 'X');
  if (x.rows !== a.cols || x.cols !== a.rows)
    throw new FfdError('X', shapeOf(x), `must be ${a.cols}×${a.rows} (the shape of A⁺ for the ${shapeOf(a)} matrix A)`);
  const ax = multiply(a, x);
  const xa = multiply(x, a);
  return {
    axa: maxAbs(sub(multiply(ax, a), a)),
    xax: maxAbs(sub(multiply(xa, x), x)),
    axSymmetric: asymmetry(ax),
    xaSymmetric: asymmetry(xa),
  };
}

/** max |M − Mᵀ| for square M. Does not allocate. */
function asymmetry(m: Matrix): number {
  const n = m.rows;
  let r = 0;
  for (let i = 0; i < n; i++)
    for (let j = i + 1; j < n; j++) r = Math.max(r, Math.abs(m.data[i * n + j] - m.data[j * n + i]));
  return r;
}
