/**
 * The adjoint product of the sensitivities (docs/mathematics.md#sensitivities): the gradient of an objective I
 * with respect to the control points and weights from its gradient with respect to the embedded points,
 * ∂I/∂P = Sᵀ (∂I/∂X) and ∂I/∂w = (∂X/∂w)ᵀ vec(∂I/∂X), read straight from the CSR arrays (nothing dense is formed).
 */
import { FfdError } from '../errors';
import type { CsrMatrix, Sensitivity } from './sensitivity';

export interface AdjointResult {
  /** ∂I/∂P per control point, N·dim (control point i's gradient at i·dim). */
  readonly dIdP: Float64Array;
  /** ∂I/∂w, one per control point; null when the sensitivity has no ∂X/∂w. */
  readonly dIdW: Float64Array | null;
}

/** out (cols·k) = Aᵀ Y for Y of A.rows·k numbers, row-major (k columns). Writes out, allocates nothing. */
function transposeProduct(A: CsrMatrix, Y: ArrayLike<number>, k: number, out: Float64Array): Float64Array {
  out.fill(0);
  const { rows, rowPtr, colIdx, values } = A;
  for (let r = 0; r < rows; r++)
    for (let e = rowPtr[r]; e < rowPtr[r + 1]; e++) {
      const v = values[e];
      const o = colIdx[e] * k;
      for (let c = 0; c < k; c++) out[o + c] += v * Y[r * k + c];
    }
  return out;
}

/**
 * ∂I/∂P and (when `sensitivity.dXdW` is present) ∂I/∂w from ∂I/∂X given as M·dim numbers, point m's gradient at
 * m·dim. FfdError unless it has exactly M·dim finite numbers. Allocates the result.
 */
export function adjointProduct(sensitivity: Sensitivity, dIdX: ArrayLike<number>): AdjointResult {
  const { dim, dXdP, dXdW } = sensitivity;
  if (dIdX.length !== dXdP.rows * dim)
    throw new FfdError('dIdX', dIdX.length, `must hold ${dim} numbers for each of the ${dXdP.rows} points (${dXdP.rows * dim} numbers)`);
  for (let e = 0; e < dIdX.length; e++)
    if (!Number.isFinite(dIdX[e])) throw new FfdError(`dIdX[${e}]`, dIdX[e], 'must be a finite number');
  const dIdP = transposeProduct(dXdP, dIdX, dim, new Float64Array(dXdP.cols * dim));
  const dIdW = dXdW ? transposeProduct(dXdW, dIdX, 1, new Float64Array(dXdW.cols)) : null;
  return { dIdP, dIdW };
}
