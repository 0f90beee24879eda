/**
 * Cholesky factorisation W = L·Lᵀ of a symmetric positive definite matrix (Golub & Van Loan, Matrix Computations,
 * §4.2) and the two triangular solves with L. The weighted minimum-norm solve of direct manipulation
 * (docs/mathematics.md#smooth-direct-manipulation) maps x = L⁻ᵀz so that ‖x‖_W = ‖z‖₂.
 */
import { FfdError } from '../errors';
import { EPS } from './svd';
import { matrix, shapeOf, type Matrix } from './matrix';

/**
 * The lower-triangular L with W = L·Lᵀ (only W's lower triangle is read). Throws an FfdError naming the column
 * when a pivot is ≤ n·ε·max|w_ii|: W is then not (numerically) positive definite. Allocates L.
 */
export function cholesky(w: Matrix, field = 'W'): Matrix {
  if (w.rows !== w.cols) throw new FfdError(field, shapeOf(w), 'must be square for a Cholesky factorisation');
  const n = w.rows;
  const l = matrix(n, n);
  const a = w.data, d = l.data;
  let big = 0;
  for (let i = 0; i < n; i++) big = Math.max(big, Math.abs(a[i * n + i]));
  const tiny = n * EPS * big;
  for (let j = 0; j < n; j++) {
    let s = a[j * n + j];
    for (let k = 0; k < j; k++) s -= d[j * n + k] * d[j * n + k];
    if (!(s > tiny))
      throw new FfdError(field, shapeOf(w), `must be positive definite: the pivot of column ${j} is ${s} ≤ ${tiny} = n·ε·max|w_ii|`);
    const ljj = Math.sqrt(s);
    d[j * n + j] = ljj;
    for (let i = j + 1; i < n; i++) {
      let t = a[i * n + j];
      for (let k = 0; k < j; k++) t -= d[i * n + k] * d[j * n + k];
      d[i * n + j] = t / ljj;
    }
  }
  return l;
}

/** Solves L·x = b in place (b of length n, L lower triangular n×n). Allocates nothing. */
export function forwardSubstitute(l: Matrix, b: Float64Array): Float64Array {
  const n = l.rows, d = l.data;
  for (let i = 0; i < n; i++) {
    let s = b[i];
    for (let k = 0; k < i; k++) s -= d[i * n + k] * b[k];
    b[i] = s / d[i * n + i];
  }
  return b;
}

/** Solves Lᵀ·x = b in place (b of length n, L lower triangular n×n). Allocates nothing. */
export function backSubstituteTransposed(l: Matrix, b: Float64Array): Float64Array {
  const n = l.rows, d = l.data;
  for (let i = n - 1; i >= 0; i--) {
    let s = b[i];
    for (let k = i + 1; k < n; k++) s -= d[k * n + i] * b[k];
    b[i] = s / d[i * n + i];
  }
  return b;
}
