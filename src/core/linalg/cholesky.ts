/**
 * Cholesky factorisation W = L·Lᵀ of a symmetric positive definite matrix (Golub & Van Loan, Matrix Computations,
 * §4.2) and the two triangular solves with L. The weighted minimum-norm solve of direct manipulation
 * (docs/mathematics.md#smooth-direct-manipulation) maps x = L⁻ᵀz so that ‖x‖_W = ‖z‖₂.
 *
 * Envelope (profile) form, George & Liu §4: row i of L is zero left of the first non-zero column f_i of W's row i,
 * so the loops start there. Banded matrices such as the lattice energies then cost Σ (i − f_i)² instead of n³/3;
 * dense ones cost the same as the textbook algorithm. Storage stays dense row-major.
 */
import { FfdError } from '../errors';
import { EPS } from './svd';
import { matrix, shapeOf, type Matrix } from './matrix';

export interface Cholesky {
  /** Lower-triangular L (dense n×n, row-major). */
  L: Matrix;
  /** f_i: the first column of row i that may be non-zero (L and W alike). */
  first: Int32Array;
}

/**
 * L with W = L·Lᵀ (only W's lower triangle is read). Throws an FfdError naming the column when a pivot is
 * ≤ n·ε·max|w_ii|: W is then not (numerically) positive definite. Allocates L.
 */
export function cholesky(w: Matrix, field = 'W'): Cholesky {
  if (w.rows !== w.cols) throw new FfdError(field, shapeOf(w), 'must be square for a Cholesky factorisation');
  const n = w.rows;
  const l = matrix(n, n);
  const a = w.data, d = l.data;
  const first = new Int32Array(n);
  let big = 0;
  for (let i = 0; i < n; i++) {
    big = Math.max(big, Math.abs(a[i * n + i]));
    let f = 0;
    while (f < i && a[i * n + f] === 0) f++;
    first[i] = f;
  }
  const tiny = n * EPS * big;
  for (let i = 0; i < n; i++) {
    const fi = first[i];
    for (let j = fi; j < i; j++) {
      let t = a[i * n + j];
      for (let k = Math.max(fi, first[j]); k < j; k++) t -= d[i * n + k] * d[j * n + k];
      d[i * n + j] = t / d[j * n + j];
    }
    let s = a[i * n + i];
    for (let k = fi; k < i; k++) s -= d[i * n + k] * d[i * n + k];
    if (!(s > tiny))
      throw new FfdError(field, shapeOf(w), `must be positive definite: the pivot of column ${i} is ${s} ≤ ${tiny} = n·ε·max|w_ii|`);
    d[i * n + i] = Math.sqrt(s);
  }
  return { L: l, first };
}

/** Solves L·x = b in place (b of length n). Allocates nothing. */
export function forwardSubstitute({ L, first }: Cholesky, b: Float64Array): Float64Array {
  const n = L.rows, d = L.data;
  for (let i = 0; i < n; i++) {
    let s = b[i];
    for (let k = first[i]; k < i; k++) s -= d[i * n + k] * b[k];
    b[i] = s / d[i * n + i];
  }
  return b;
}

/** Solves Lᵀ·x = b in place (b of length n). Allocates nothing. */
export function backSubstituteTransposed({ L, first }: Cholesky, b: Float64Array): Float64Array {
  const n = L.rows, d = L.data;
  for (let i = n - 1; i >= 0; i--) {
    const x = b[i] / d[i * n + i];
    b[i] = x;
    for (let k = first[i]; k < i; k++) b[k] -= d[i * n + k] * x;
  }
  return b;
}
