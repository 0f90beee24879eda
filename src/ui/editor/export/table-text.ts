/**
 * The displacement table as the page shows it (thesis tables 3.1/3.2): the data of a side, and the cell text
 * "dx;dy" (the same rounding as the table exports of src/core/io).
 */
import { formatFixed } from '../../../core';

export interface TableData {
  readonly counts: readonly number[];
  /** Deformed surface points, flat (a * n_v + b) * 2. */
  readonly deformed: ArrayLike<number>;
  /** Surface displacements Σ N ΔP, same layout. */
  readonly displacement: ArrayLike<number>;
}

/** Digits of the table cells (the thesis's tables print 2). */
export const TABLE_DIGITS = 2;

/** "dx;dy" of sample (a, b), trailing zeros dropped as the thesis prints them ("0.15;0.1", "0;0"). */
export function tableCell(t: TableData, a: number, b: number, decimal: '.' | ',' = '.'): string {
  const o = (a * t.counts[1] + b) * 2;
  return `${formatFixed(t.displacement[o], TABLE_DIGITS, true, decimal)};${formatFixed(t.displacement[o + 1], TABLE_DIGITS, true, decimal)}`;
}
