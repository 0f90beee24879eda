/**
 * Knot values as the knot fields show and read them: short and exact. A knot whose shortest round-trip decimal
 * (formatExact) is short prints as that ("0.25", "3"); another that is a fraction with a small denominator prints
 * as one ("-2/3"); any other in the shortest decimal. The fields read both forms. Pure, so the round trip is tested
 * without a page.
 */
import { FfdError, formatExact } from '../../core';

/** The largest denominator a knot is printed with (uniform knots of a 64-point axis have at most 64 + 5). */
const MAX_DENOMINATOR = 128;

/** Decimals up to this many characters ("-0.125") print as decimals even when a fraction is exact too. */
const SHORT_DECIMAL = 6;

/**
 * formatExact(x) when that is at most 6 characters ("0.25", "-3"); else "a/b" when x is exactly the double nearest
 * a/b for some b ≤ 128 ("-2/3"); else formatExact(x) ("3.141592653589793").
 */
export function formatKnot(x: number): string {
  const decimal = formatExact(x);
  if (decimal.length <= SHORT_DECIMAL || !Number.isFinite(x)) return decimal;
  for (let b = 2; b <= MAX_DENOMINATOR; b++) {
    const a = Math.round(x * b);
    if (a / b === x) return `${a}/${b}`;
  }
  return decimal;
}

const FRACTION = /^([+-]?\d+)\/(\d+)$/;

/** One knot as typed: a decimal ("0.25", "2e-3") or a fraction of whole numbers ("-2/3"). Throws FfdError. */
export function readKnot(field: string, text: string): number {
  const t = text.replace(/\u2212/g, '-');
  const f = FRACTION.exec(t);
  const x = f ? Number(f[1]) / Number(f[2]) : t.includes('/') ? NaN : Number(t);
  if (!Number.isFinite(x)) throw new FfdError(field, text, 'must be a finite number or a fraction such as -2/3');
  return Object.is(x, -0) ? 0 : x;
}
