/**
 * Plain-text exports (thesis §3.2, UnitFileProc): one point per line with tab-separated coordinates, and the
 * thesis's displacement table (tables 3.1/3.2) with "dx;dy" cells.
 *
 * Numbers: `digits` undefined/null prints the shortest text that reads back as the same double; a number of
 * digits rounds with `roundHalfAway` (exact ties the same way for every evaluator, docs/formats.md#rounding-half-away-from-zero).
 * The `…Lines` generators yield one line at a time (no newline) so that a caller can stream millions of points;
 * the `export…` functions join them into one string ending in a newline.
 */
import { FfdError } from '../errors';
import { validateRows, type RowRange } from '../lattice/evaluate';
import { formatExact, formatFixed } from './number-format';

export type DecimalSeparator = '.' | ',';

export interface NumberOptions {
  /** Decimals to round to (0..17), or undefined/null for full precision (shortest round-trip). */
  readonly digits?: number | null;
  /** Decimal separator; the thesis prints ','. Default '.'. */
  readonly decimal?: DecimalSeparator;
  /** Drop trailing zeros and a bare separator ("0.10" → "0.1", "0.00" → "0"). Default false. */
  readonly trim?: boolean;
}

/** Throws FfdError unless digits is undefined, null or an integer from 0 to 17. */
export function validateDigits(digits: number | null | undefined, field = 'digits'): void {
  if (digits === undefined || digits === null) return;
  if (!Number.isInteger(digits) || digits < 0 || digits > 17) throw new FfdError(field, digits, 'must be an integer from 0 to 17');
}

/** Throws FfdError unless decimal is '.', ',' or undefined. */
export function validateDecimal(decimal: string | undefined, field = 'decimal'): void {
  if (decimal !== undefined && decimal !== '.' && decimal !== ',') throw new FfdError(field, decimal, `must be '.' or ','`);
}

/** One number as text with the given options (see the module comment). Throws FfdError on a non-finite x. */
export function formatNumber(x: number, options: NumberOptions = {}): string {
  if (!Number.isFinite(x)) throw new FfdError('value', x, 'must be a finite number');
  const decimal = options.decimal ?? '.';
  if (options.digits === undefined || options.digits === null) {
    const s = formatExact(x);
    return decimal === ',' ? s.replace('.', ',') : s;
  }
  return formatFixed(x, options.digits, options.trim ?? false, decimal);
}

function checkValues(values: ArrayLike<number>, count: number, dim: number, what: string): void {
  if (dim !== 2 && dim !== 3 && dim !== 1) throw new FfdError('dim', dim, 'must be 1, 2 or 3');
  if (values.length !== count * dim) throw new FfdError(what, values.length, `must have ${count} × ${dim} = ${count * dim} numbers`);
}

/** Checks counts (integers ≥ 1, one per axis of a 2D/3D grid) and returns their product. */
export function countsTotal(counts: readonly number[], field = 'counts'): number {
  if (counts.length !== 2 && counts.length !== 3) throw new FfdError(field, Array.from(counts), 'must have 2 or 3 entries');
  let total = 1;
  counts.forEach((n, a) => {
    if (!Number.isInteger(n) || n < 1) throw new FfdError(`${field}[${a}]`, n, 'must be an integer of at least 1');
    total *= n;
  });
  return total;
}

/** Thesis text export: one point per line, its dim coordinates separated by a tab. */
export function* textLines(values: ArrayLike<number>, dim: number, options: NumberOptions = {}): Generator<string> {
  validateDigits(options.digits);
  validateDecimal(options.decimal);
  const n = Math.floor(values.length / dim);
  checkValues(values, n, dim, 'values');
  for (let i = 0; i < n; i++) {
    let line = formatNumber(values[i * dim], options);
    for (let c = 1; c < dim; c++) line += '\t' + formatNumber(values[i * dim + c], options);
    yield line;
  }
}

/** `textLines` joined: the thesis's plain-text file. Allocates the string. */
export function exportText(values: ArrayLike<number>, dim: number, options: NumberOptions = {}): string {
  return joinLines(textLines(values, dim, options));
}

/**
 * The thesis's table (3.1/3.2) as plain text: one line per first-axis sample, cells "dx;dy" (3D "dx;dy;dz")
 * separated by a tab; 3D: one block of counts[1] lines per first-axis sample, blocks separated by a blank line.
 * Defaults: 2 decimals, trailing zeros dropped, '.'. With `rows`, `values` holds those first-axis samples only
 * (a slab of a streamed export) and the lines are theirs.
 */
export function* gridTableLines(
  values: ArrayLike<number>,
  counts: readonly number[],
  dim: number,
  options: NumberOptions = {},
  rows: RowRange = { start: 0, end: counts[0] },
): Generator<string> {
  const opts: NumberOptions = { digits: options.digits === undefined ? 2 : options.digits, decimal: options.decimal, trim: options.trim ?? true };
  validateDigits(opts.digits);
  validateDecimal(opts.decimal);
  countsTotal(counts);
  if (rows.start !== 0 || rows.end !== counts[0]) validateRows(rows, counts);
  checkValues(values, (rows.end - rows.start) * (counts.length === 3 ? counts[1] * counts[2] : counts[1]), dim, 'values');
  const cell = (i: number) => {
    let s = formatNumber(values[i * dim], opts);
    for (let c = 1; c < dim; c++) s += ';' + formatNumber(values[i * dim + c], opts);
    return s;
  };
  const rowLength = counts[counts.length - 1];
  const rowsPerBlock = counts.length === 3 ? counts[1] : 1;
  let i = 0;
  for (let a = rows.start; a < rows.end; a++) {
    if (counts.length === 3 && a > 0) yield '';
    for (let r = 0; r < rowsPerBlock; r++) {
      const cells: string[] = [];
      for (let b = 0; b < rowLength; b++, i++) cells.push(cell(i));
      yield cells.join('\t');
    }
  }
}

/** `gridTableLines` joined. Allocates the string. */
export function exportGridTable(values: ArrayLike<number>, counts: readonly number[], dim: number, options: NumberOptions = {}): string {
  return joinLines(gridTableLines(values, counts, dim, options));
}

/** Joins lines with '\n' and ends with a newline (an empty list gives ""). */
export function joinLines(lines: Iterable<string>): string {
  const parts = Array.from(lines);
  return parts.length === 0 ? '' : parts.join('\n') + '\n';
}

/** One-line text for a comment: line breaks and other control characters become spaces. */
export function singleLine(text: string): string {
  // eslint-disable-next-line no-control-regex
  return text.replace(/[\u0000-\u001f\u007f\u2028\u2029]+/g, ' ').trim();
}
