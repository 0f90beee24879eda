/**
 * NURBS weights are scale-invariant: Σ N w P / Σ N w does not change when every weight is multiplied by the same
 * s > 0, and neither does the sign of det J. The evaluators and the injectivity tests therefore use the weights
 * times a power of two that brings the largest to [1, 2) — an exact scaling, so ordinary weights give bit for bit
 * the same results, while weights of 1e-300 or 1e308 no longer underflow or overflow (docs/mathematics.md#nurbs-weights).
 */
import { FfdError } from '../errors';
import { MAX_WEIGHT_RATIO } from '../limits';

/** 2^−e with 2^e ≤ max < 2^(e+1) (e clamped to the normal exponents); 1 for 0 or a non-finite max. */
export function inversePowerOfTwo(max: number): number {
  if (!(max > 0 && max < Infinity)) return 1;
  return 2 ** -Math.min(1023, Math.max(-1022, Math.floor(Math.log2(max))));
}

/**
 * inversePowerOfTwo of the largest |value| over values[indices[0..count)] (all values when indices is omitted):
 * exact to multiply by. Allocates nothing.
 */
export function powerOfTwoScale(values: ArrayLike<number>, indices?: ArrayLike<number>, count = indices?.length ?? values.length): number {
  let max = 0;
  for (let i = 0; i < count; i++) {
    const v = Math.abs(values[indices ? indices[i] : i]);
    if (v > max) max = v;
  }
  return inversePowerOfTwo(max);
}

/**
 * Throws unless every weight is finite and > 0 and the largest is at most MAX_WEIGHT_RATIO times the smallest
 * (beyond it the normalised smallest weight leaves the range where Σ N w and W^(dim+1) are computable).
 */
export function validateWeights(weights: ArrayLike<number>, field = 'weights'): void {
  let min = Infinity, max = 0;
  for (let i = 0; i < weights.length; i++) {
    const w = weights[i];
    if (typeof w !== 'number' || !Number.isFinite(w) || w <= 0) throw new FfdError(`${field}[${i}]`, w, 'must be a finite number greater than 0');
    if (w < min) min = w;
    if (w > max) max = w;
  }
  if (max / min > MAX_WEIGHT_RATIO)
    throw new FfdError(field, `largest ${max}, smallest ${min}`, `must have a largest-to-smallest ratio of at most ${MAX_WEIGHT_RATIO} (weights are scale-invariant: only their ratios matter)`);
}
