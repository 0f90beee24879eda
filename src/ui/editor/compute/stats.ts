/** Pointwise comparison of two evaluated grids (Compare mode): |A − B| per point and its max, mean and RMS. */
import { language, localiseNumberText } from '../../../i18n';

export interface DifferenceStats {
  /** Euclidean distance per grid point, flat (a * n_v + b). */
  readonly values: Float64Array;
  readonly max: number;
  readonly mean: number;
  readonly rms: number;
  /** Index of the largest difference. */
  readonly maxAt: number;
}

/** Compares two flat 2D point grids of the same length. Allocates `values`. */
export function differenceStats(a: ArrayLike<number>, b: ArrayLike<number>): DifferenceStats {
  const n = Math.min(a.length, b.length) >> 1;
  const values = new Float64Array(n);
  let max = 0;
  let maxAt = 0;
  let sum = 0;
  let sum2 = 0;
  for (let i = 0; i < n; i++) {
    const d = Math.hypot(a[2 * i] - b[2 * i], a[2 * i + 1] - b[2 * i + 1]);
    values[i] = d;
    sum += d;
    sum2 += d * d;
    if (d > max) {
      max = d;
      maxAt = i;
    }
  }
  return { values, max, mean: n ? sum / n : 0, rms: n ? Math.sqrt(sum2 / n) : 0, maxAt };
}

/** |v| per point of a flat 2D vector grid. Writes out (allocates when omitted). */
export function magnitudes(v: ArrayLike<number>, out = new Float64Array(v.length >> 1)): Float64Array {
  for (let i = 0; i < out.length; i++) out[i] = Math.hypot(v[2 * i], v[2 * i + 1]);
  return out;
}

/** Short scientific text for tiny numbers (1.1e-16), fixed for ordinary ones (0.0123). */
export function formatSmall(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  // In the page's language: "1,1e-16" and "0,0123" in Czech.
  return localiseNumberText(a < 1e-3 || a >= 1e4 ? x.toExponential(1) : x.toPrecision(3), language());
}
