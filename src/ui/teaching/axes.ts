/** Numbered axes of the theory figures (pure): where the ticks go and how they read. */
import { fmtText } from './math';

/** One axis of a figure: its title, and explicit ticks with their text where the default numbers do not fit. */
export interface AxisSpec {
  readonly title?: string;
  readonly ticks?: readonly number[];
  readonly format?: (v: number) => string;
}

/** Round ticks (1, 2 or 5 × 10^k apart) covering [lo, hi], at most `maxCount` + 1 of them. */
export function niceTicks(lo: number, hi: number, maxCount: number): number[] {
  if (!(hi > lo) || !(maxCount >= 1)) return [lo];
  const raw = (hi - lo) / maxCount;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((f) => f * mag).find((s) => s >= raw * (1 - 1e-9)) ?? 10 * mag;
  const out: number[] = [];
  for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k++) out.push(+(k * step).toPrecision(12));
  return out;
}

/**
 * The text of each tick: the spec's format, or the number with as many decimals as the tick spacing needs, in the
 * language's notation.
 */
export function tickTexts(ticks: readonly number[], spec: AxisSpec): string[] {
  if (spec.format) return ticks.map(spec.format);
  const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : 1;
  let decimals = 0;
  while (decimals < 6 && Math.abs(step * 10 ** decimals - Math.round(step * 10 ** decimals)) > 1e-6) decimals++;
  return ticks.map((v) => fmtText(v, decimals));
}

/** The ticks of an axis over [lo, hi]: the spec's own inside the range, or round ones. */
export function axisTicks(spec: AxisSpec, lo: number, hi: number, maxCount: number): number[] {
  const eps = (hi - lo) * 1e-9;
  return (spec.ticks ?? niceTicks(lo, hi, maxCount)).filter((v) => v >= lo - eps && v <= hi + eps);
}
