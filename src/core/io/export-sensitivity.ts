/**
 * The sensitivity matrices (lattice/sensitivity.ts, docs/mathematics.md#sensitivities) as files for optimisers,
 * and the adjoint product's gradient as CSV. Numbers in shortest round-trip form (they read back as the same
 * double). The matrix writers are generators of text pieces (a few thousand entries each), so that a caller can
 * stream millions of entries; `exportSensitivity` joins them.
 *
 * - `mtx`: Matrix Market "coordinate real general", 1-based, '%' comment lines naming the lattice and what the rows
 *   and columns are, then "rows cols entries" and one "row col value" line per stored entry.
 * - `csv`: a header line "row,col,value", then one triplet per stored entry, 0-based.
 * - `json`: {"format": "ffd-lab-sensitivity", "version": 1, …} with the CSR arrays rowPtr, colIdx, values (0-based).
 */
import { FfdError } from '../errors';
import type { Lattice } from '../lattice/lattice';
import type { AdjointResult } from '../lattice/adjoint';
import type { CsrMatrix, Sensitivity } from '../lattice/sensitivity';
import { controlMultiIndex } from '../lattice/lattice';
import { exportCsv, type CsvCell } from './export-csv';
import { singleLine } from './export-text';
import { formatExact } from './number-format';

export type SensitivityFormat = 'mtx' | 'csv' | 'json';
export const SENSITIVITY_FORMATS: readonly SensitivityFormat[] = ['mtx', 'csv', 'json'];
/** Which matrix a file holds: ∂X/∂P (M × N) or ∂X/∂w ((M·dim) × N). */
export type SensitivityMatrixId = 'dXdP' | 'dXdw';
export const SENSITIVITY_FORMAT_VERSION = 1;

export interface SensitivityExportOptions {
  readonly format: SensitivityFormat;
  /** Default 'dXdP'; 'dXdw' needs a sensitivity computed with the weights. */
  readonly matrix?: SensitivityMatrixId;
  /** The scene's name, for the header. */
  readonly name?: string;
}

/** Entries per yielded piece. */
const PIECE = 4096;
const AXES = ['x', 'y', 'z'];

/**
 * What the matrix is, what its rows and columns are, as one-line sentences (mtx comments, JSON fields), for
 * indices starting at `base` (1 in Matrix Market, 0 elsewhere).
 */
function describe(lattice: Lattice, sens: Sensitivity, matrix: SensitivityMatrixId, name: string | undefined, base: 0 | 1) {
  const dim = lattice.dim;
  const knots = lattice.basis === 'bernstein' ? '' : `, ${lattice.knotKind} knots`;
  const title = `${matrix === 'dXdP' ? 'dX/dP' : 'dX/dw'}${name ? ` of "${singleLine(name)}"` : ''}`;
  const latticeText = `${dim}D lattice ${lattice.size.join('x')}, ${lattice.basis}, degree ${lattice.degree.join(',')}${knots}`;
  const one = base === 1 ? '1 + ' : '';
  const flat = dim === 2 ? `${one}i*${lattice.size[1]} + j` : `${one}(i*${lattice.size[1]} + j)*${lattice.size[2]} + k`;
  const columns = `column ${flat} is control point (${dim === 2 ? 'i,j' : 'i,j,k'}), indices from 0, first axis slowest`;
  const coords = AXES.slice(0, dim).join(', ');
  const point = base === 1 ? 'the m-th point (m from 1)' : 'point m (m from 0)';
  const rows =
    matrix === 'dXdP'
      ? `row m is ${point} in input order; entry (m, c) = dX_d/dP_d for every coordinate d = ${coords} (the full Jacobian is I_${dim} (x) S with coordinate-major order)`
      : `row ${base === 1 ? `(m-1)*${dim} + d` : `m*${dim} + d`} is coordinate d = ${base}..${dim - 1 + base} (${coords}) of ${point}; entry (row, c) = dX_d/dw_c = R_c (P_c,d - X_d)/w_c`;
  const outside = sens.inside.length - sens.inside.reduce((a, b) => a + b, 0);
  const notes = outside > 0 ? `${outside} of the ${sens.inside.length} points ${outside === 1 ? 'lies outside the frame: its row is zero' : 'lie outside the frame: their rows are zero'}` : '';
  return { title, latticeText, columns, rows, notes };
}

function chosen(sens: Sensitivity, matrix: SensitivityMatrixId): CsrMatrix {
  if (matrix === 'dXdP') return sens.dXdP;
  if (matrix === 'dXdw' && sens.dXdW) return sens.dXdW;
  if (matrix === 'dXdw') throw new FfdError('matrix', matrix, 'needs a sensitivity computed with the weights (a NURBS lattice, weights: true)');
  throw new FfdError('matrix', matrix, 'must be dXdP or dXdw');
}

/** Lines of "row col value" (offset added to the indices) in pieces of PIECE entries, each piece ending in '\n'. */
function* tripletPieces(A: CsrMatrix, base: number, sep: string): Generator<string> {
  const lines: string[] = [];
  for (let r = 0; r < A.rows; r++)
    for (let e = A.rowPtr[r]; e < A.rowPtr[r + 1]; e++) {
      lines.push(`${r + base}${sep}${A.colIdx[e] + base}${sep}${formatExact(A.values[e])}`);
      if (lines.length === PIECE) {
        yield lines.join('\n') + '\n';
        lines.length = 0;
      }
    }
  if (lines.length > 0) yield lines.join('\n') + '\n';
}

/** A JSON array of numbers in pieces of PIECE numbers (no separators around it). */
function* arrayPieces(values: ArrayLike<number>): Generator<string> {
  yield '[';
  for (let at = 0; at < values.length; at += PIECE) {
    const end = Math.min(values.length, at + PIECE);
    const parts: string[] = [];
    for (let e = at; e < end; e++) parts.push(formatExact(values[e]));
    yield (at > 0 ? ',' : '') + parts.join(',');
  }
  yield ']';
}

/**
 * The matrix `options.matrix` of `sens` (computed for `lattice`) in `options.format`, as text pieces whose
 * concatenation is the file. FfdError for an unknown format or a missing ∂X/∂w. Allocates the pieces.
 */
export function* sensitivityPieces(lattice: Lattice, sens: Sensitivity, options: SensitivityExportOptions): Generator<string> {
  const matrix = options.matrix ?? 'dXdP';
  const A = chosen(sens, matrix);
  const { format } = options;
  if (!SENSITIVITY_FORMATS.includes(format)) throw new FfdError('format', format, `must be one of ${SENSITIVITY_FORMATS.join(', ')}`);
  const d = describe(lattice, sens, matrix, options.name, format === 'mtx' ? 1 : 0);
  const nnz = A.rowPtr[A.rows];
  if (format === 'mtx') {
    const comments = [`FFD Lab sensitivity ${d.title}: ${d.latticeText}`, `rows 1..${A.rows}: ${d.rows}`, `columns 1..${A.cols}: ${d.columns}`];
    if (d.notes) comments.push(d.notes);
    yield `%%MatrixMarket matrix coordinate real general\n${comments.map((c) => `% ${ascii(c)}\n`).join('')}${A.rows} ${A.cols} ${nnz}\n`;
    yield* tripletPieces(A, 1, ' ');
  } else if (format === 'csv') {
    yield 'row,col,value\n';
    yield* tripletPieces(A, 0, ',');
  } else {
    const head = {
      format: 'ffd-lab-sensitivity',
      version: SENSITIVITY_FORMAT_VERSION,
      matrix,
      name: options.name ?? '',
      lattice: d.latticeText,
      rowMeaning: d.rows,
      colMeaning: d.columns,
      notes: d.notes,
      storage: 'csr, 0-based: row r holds colIdx[e], values[e] for rowPtr[r] <= e < rowPtr[r + 1]',
      rows: A.rows,
      cols: A.cols,
      nnz,
    };
    yield JSON.stringify(head).slice(0, -1) + ',"rowPtr":';
    yield* arrayPieces(A.rowPtr);
    yield ',"colIdx":';
    yield* arrayPieces(A.colIdx);
    yield ',"values":';
    yield* arrayPieces(A.values);
    yield '}\n';
  }
}

/** Matrix Market comments are read as ASCII: anything else becomes '?'. */
function ascii(text: string): string {
  return text.replace(/[^\x20-\x7e]/g, '?');
}

/**
 * sensitivityPieces joined into one string. Allocates the string; a string holds at most about 2²⁹ characters
 * (about 15 million Matrix Market entries), so stream sensitivityPieces for larger matrices, as `ffd sensitivity` does.
 */
export function exportSensitivity(lattice: Lattice, sens: Sensitivity, options: SensitivityExportOptions): string {
  return Array.from(sensitivityPieces(lattice, sens, options)).join('');
}

/**
 * The adjoint product as CSV: one line per control point "i,j[,k],dI/dx,dI/dy[,dI/dz]" in flat order, with a
 * last column dI/dw when the result has ∂I/∂w. Allocates the string.
 */
export function exportAdjointCsv(lattice: Lattice, result: AdjointResult): string {
  const dim = lattice.dim;
  const { dIdP, dIdW } = result;
  const n = dIdP.length / dim;
  const header = [...['i', 'j', 'k'].slice(0, dim), ...AXES.slice(0, dim).map((a) => `dI/d${a}`), ...(dIdW ? ['dI/dw'] : [])];
  const rows: CsvCell[][] = [];
  for (let c = 0; c < n; c++) {
    const row: CsvCell[] = controlMultiIndex(lattice, c);
    for (let e = 0; e < dim; e++) row.push(dIdP[c * dim + e]);
    if (dIdW) row.push(dIdW[c]);
    rows.push(row);
  }
  return exportCsv(header, rows);
}
