/**
 * CSV (RFC 4180): a header row, ',' between cells, '.' as the decimal separator, numbers in shortest round-trip
 * form (they parse back to the same double), lines ended by '\n' (RFC 4180 says CRLF; every CSV reader accepts
 * LF, and `parseCsv` reads both).
 *
 * Text cells are quoted when they hold ',', '"', CR or LF (quotes doubled). A text cell that starts with = + - @,
 * a tab or CR would be run as a formula by a spreadsheet (OWASP "CSV injection"): it is prefixed with ' and
 * quoted. Numeric cells are numbers, never text, so a negative number stays "-0.5".
 */
import { FfdError } from '../errors';
import { validateRows, type RowRange } from '../lattice/evaluate';
import { sampleAt } from '../lattice/grid';
import { parseDecimal } from './decimal';
import { formatExact } from './number-format';
import { stripBom } from './text-input';
import { countsTotal, formatNumber, joinLines, validateDigits } from './export-text';

export type CsvCell = string | number;

/** One CSV cell: a finite number in shortest round-trip form, or text quoted and neutralised as above. */
export function csvCell(value: CsvCell): string {
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) throw new FfdError('csv cell', value, 'must be a finite number');
    return formatExact(value);
  }
  let s = String(value);
  const formula = /^[=+\-@\t\r]/.test(s);
  if (formula) s = `'${s}`;
  return formula || /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** One CSV record (no line end). */
function csvRow(cells: readonly CsvCell[]): string {
  return cells.map(csvCell).join(',');
}

/** A CSV document: the header row, then the rows. Allocates the string. */
export function exportCsv(header: readonly string[], rows: Iterable<readonly CsvCell[]>): string {
  const lines = [csvRow(header)];
  for (const r of rows) lines.push(csvRow(r));
  return joinLines(lines);
}

/**
 * Parses RFC 4180 CSV into records of text cells: quoted cells may hold ',', '""' and line breaks; records end
 * with CRLF or LF; a final line end is optional; a byte order mark before the text is skipped. Throws FfdError on
 * an unterminated quote or text after a closing quote. Allocates.
 */
export function parseCsv(text: string): string[][] {
  text = stripBom(text);
  const rows: string[][] = [];
  let row: string[] = [];
  let cell = '';
  let inQuotes = false;
  let afterQuote = false;
  let line = 1;
  let quoteLine = 1;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (inQuotes) {
      if (c !== '"') {
        if (c === '\n') line++;
        cell += c;
      } else if (text[i + 1] === '"') {
        cell += '"';
        i++;
      } else {
        inQuotes = false;
        afterQuote = true;
      }
      continue;
    }
    if (c === ',') {
      row.push(cell);
      cell = '';
      afterQuote = false;
    } else if (c === '\n' || c === '\r') {
      if (c === '\r' && text[i + 1] === '\n') i++;
      row.push(cell);
      rows.push(row);
      row = [];
      cell = '';
      afterQuote = false;
      line++;
    } else if (afterQuote) {
      throw new FfdError('csv', `line ${line}`, 'must end a quoted cell at a comma or a line end');
    } else if (c === '"') {
      if (cell !== '') throw new FfdError('csv', `line ${line}`, 'has a quote inside an unquoted cell');
      inQuotes = true;
      quoteLine = line;
    } else {
      cell += c;
    }
  }
  if (inQuotes) throw new FfdError('csv', `line ${quoteLine}`, 'has a quoted cell without its closing quote');
  if (cell !== '' || afterQuote || row.length > 0) {
    row.push(cell);
    rows.push(row);
  }
  return rows;
}

/** Options of the grid CSV. */
export interface GridCsvOptions {
  /** Names of the index columns, one per axis. Default a, b, c (surface samples); i, j, k for control points. */
  readonly indexNames?: readonly string[];
  /** Include the normalised parameters u, v[, w] = a/(n − 1). Default true. */
  readonly parameters?: boolean;
  /** Round positions and displacements to this many decimals; default full precision (exact re-import). */
  readonly digits?: number | null;
}

/** The grid CSV header: index names, then u, v[, w] (if parameters), x, y[, z], dx, dy[, dz]. */
function gridCsvHeader(dim: 2 | 3, options: GridCsvOptions = {}): string[] {
  const idx = options.indexNames ?? ['a', 'b', 'c'];
  if (idx.length < dim) throw new FfdError('indexNames', Array.from(idx), `must have ${dim} names`);
  const axes = dim === 2 ? ['x', 'y'] : ['x', 'y', 'z'];
  return [
    ...idx.slice(0, dim),
    ...(options.parameters ?? true ? ['u', 'v', 'w'].slice(0, dim) : []),
    ...axes,
    ...axes.map((a) => 'd' + a),
  ];
}

/**
 * The grid CSV of `ffd eval` (the surface) or of the control points: the header line, then one record per grid
 * point in the library's order (first axis slowest): indices, parameters, position, displacement.
 * `positions` and `displacements` are counts-product · dim numbers each — or, with `rows`, the points of those
 * first-axis samples only (a slab of a streamed export: the header comes with the slab that starts at 0).
 * The index and parameter cells of the second and third axes are formatted once per call, not once per line.
 */
export function* gridCsvLines(
  positions: ArrayLike<number>,
  displacements: ArrayLike<number>,
  counts: readonly number[],
  options: GridCsvOptions = {},
  rows: RowRange = { start: 0, end: counts[0] },
): Generator<string> {
  const dim = counts.length as 2 | 3;
  countsTotal(counts);
  if (rows.start !== 0 || rows.end !== counts[0]) validateRows(rows, counts);
  const nw = dim === 3 ? counts[2] : 1;
  const total = (rows.end - rows.start) * counts[1] * nw;
  if (positions.length !== total * dim) throw new FfdError('positions', positions.length, `must have ${total * dim} numbers`);
  if (displacements.length !== total * dim)
    throw new FfdError('displacements', displacements.length, `must have ${total * dim} numbers`);
  const withParameters = options.parameters ?? true;
  validateDigits(options.digits);
  if (rows.start === 0) yield csvRow(gridCsvHeader(dim, options));
  const digits = options.digits;
  // Full precision: String(x) is the shortest round-trip text (and prints −0 as "0"); csvCell only to refuse a non-finite number.
  const exact = (x: number) => (Number.isFinite(x) ? String(x) : csvCell(x));
  const value = digits === undefined || digits === null ? exact : (x: number) => formatNumber(x, { digits });
  // Cells of the inner axes: ",b" then (with parameters) the parameter cell, formatted once.
  const inner = (n: number, at: (i: number) => string) => Array.from({ length: n }, (_, i) => at(i));
  const bIndex = inner(counts[1], (b) => `,${b}`);
  const cIndex = inner(nw, (c) => (dim === 3 ? `,${c}` : ''));
  const vCell = inner(counts[1], (b) => (withParameters ? ',' + csvCell(sampleAt(b, counts[1])) : ''));
  const wCell = inner(nw, (c) => (withParameters && dim === 3 ? ',' + csvCell(sampleAt(c, counts[2])) : ''));
  let i = 0;
  for (let a = rows.start; a < rows.end; a++) {
    const aIndex = String(a);
    const uCell = withParameters ? ',' + csvCell(sampleAt(a, counts[0])) : '';
    for (let b = 0; b < counts[1]; b++)
      for (let c = 0; c < nw; c++, i++) {
        let line = aIndex + bIndex[b] + cIndex[c] + uCell + vCell[b] + wCell[c];
        for (let k = 0; k < dim; k++) line += ',' + value(positions[i * dim + k]);
        for (let k = 0; k < dim; k++) line += ',' + value(displacements[i * dim + k]);
        yield line;
      }
  }
}

/** `gridCsvLines` joined. Allocates the string. */
export function exportGridCsv(
  positions: ArrayLike<number>,
  displacements: ArrayLike<number>,
  counts: readonly number[],
  options: GridCsvOptions = {},
): string {
  return joinLines(gridCsvLines(positions, displacements, counts, options));
}

/** A grid CSV read back: counts, positions and displacements exactly as written. */
export interface GridCsv {
  readonly dim: 2 | 3;
  readonly counts: number[];
  readonly positions: Float64Array;
  readonly displacements: Float64Array;
}

/**
 * Reads a grid CSV written by `exportGridCsv` (with or without parameters, any index names) back into the
 * library: the header fixes dim and the columns; the records must list every grid index once, in order.
 * Numbers (decimal notation only) parse to exactly the doubles that were written. Throws FfdError naming the line. Allocates.
 */
export function parseGridCsv(text: string): GridCsv {
  const rows = parseCsv(text).filter((r) => !(r.length === 1 && r[0] === ''));
  if (rows.length === 0) throw new FfdError('csv', 'empty', 'must have a header line');
  const header = rows[0];
  const xAt = header.indexOf('x');
  const dim = header.includes('z') ? 3 : 2;
  const axes = dim === 2 ? ['x', 'y'] : ['x', 'y', 'z'];
  const want = [...axes, ...axes.map((a) => 'd' + a)];
  if (xAt !== dim && xAt !== 2 * dim) throw new FfdError('csv header', header.join(','), `must have ${dim} index columns (and optionally ${dim} parameters) before x`);
  if (header.length !== xAt + 2 * dim || want.some((name, k) => header[xAt + k] !== name))
    throw new FfdError('csv header', header.join(','), `must end with ${want.join(',')}`);
  const records = rows.slice(1);
  const idx = records.map((r, n) => {
    if (r.length !== header.length) throw new FfdError(`csv line ${n + 2}`, r.length, `must have ${header.length} cells`);
    return r.slice(0, dim).map((s) => {
      if (!/^\d+$/.test(s)) throw new FfdError(`csv line ${n + 2}`, s, 'must start with whole-number indices');
      return Number(s);
    });
  });
  const counts = new Array<number>(dim).fill(0);
  for (const ix of idx) for (let a = 0; a < dim; a++) counts[a] = Math.max(counts[a], ix[a] + 1);
  const total = counts.reduce((x, y) => x * y, 1);
  if (records.length !== total) throw new FfdError('csv', records.length, `must have one record per grid point (${counts.join('×')} = ${total})`);
  const positions = new Float64Array(total * dim);
  const displacements = new Float64Array(total * dim);
  records.forEach((r, n) => {
    const ix = idx[n];
    const flat = dim === 2 ? ix[0] * counts[1] + ix[1] : (ix[0] * counts[1] + ix[1]) * counts[2] + ix[2];
    if (flat !== n) throw new FfdError(`csv line ${n + 2}`, ix.join(','), 'must list the grid points in order, first index slowest');
    for (let k = 0; k < 2 * dim; k++) {
      const s = r[xAt + k];
      const v = parseDecimal(s);
      if (!Number.isFinite(v)) throw new FfdError(`csv line ${n + 2}`, s, `must have a finite number in column ${header[xAt + k]}`);
      (k < dim ? positions : displacements)[n * dim + (k % dim)] = v;
    }
  });
  return { dim, counts, positions, displacements };
}
