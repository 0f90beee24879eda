/**
 * One entry point per kind of export (formats.ts lists the formats), shared by the CLI and the page so that both
 * write byte-identical files:
 * - `exportValues` / `valueExportLines`: a grid of points (the surface samples or the control points) in any of
 *   the value formats (csv, text, table, latex, latex-tabular, latex-booktabs, pmatrix, bmatrix, matlab);
 * - `exportGridJson`: the dense grid as JSON (`ffd eval --format json`);
 * - `exportFigure`: the lattice figure as gnuplot (self-contained), tikz or svg.
 */
import { FfdError } from '../errors';
import { evaluateGrid, type Method, type RowRange } from '../lattice/evaluate';
import type { EvaluationControl } from '../lattice/grid';
import { gridSlabs } from '../lattice/grid-slabs';
import { deformedControlPoints, type Lattice } from '../lattice/lattice';
import { gridCsvLines } from './export-csv';
import type { FigureData, FigureTextOptions } from './export-figure';
import { exportGnuplot, type GnuplotTerminal } from './export-gnuplot';
import { exportDisplacementTableLatex, exportMatrixLatex, type LatexTableStyle } from './export-latex';
import { matlabLines } from './export-matlab';
import { exportSvgFigure } from './export-svg';
import { gridTableLines, joinLines, textLines, validateDigits, type DecimalSeparator } from './export-text';
import { exportTikz } from './export-tikz';
import { DECIMAL_COMMA_FORMATS, FIGURE_FORMATS, VALUE_FORMATS, type FigureFormat, type ValueFormat } from './formats';


/** A grid of points to export: positions and displacements in the library's grid layout. */
export interface ValueGrid {
  /** `surface` (samples a, b[, c] of a dense grid) or `control` (control points i, j[, k]). */
  readonly what: 'surface' | 'control';
  readonly counts: readonly number[];
  readonly positions: ArrayLike<number>;
  readonly displacements: ArrayLike<number>;
  /**
   * A slab of a streamed export (export-stream.ts): positions and displacements hold only the first-axis samples
   * [start, end), and valueExportLines yields the lines of that part of the whole file. Default: every sample.
   */
  readonly rows?: RowRange;
}

export interface ValueExportOptions {
  readonly format: ValueFormat;
  /** What text/table/latex/matrix/matlab show (csv has both). Default positions. */
  readonly output?: 'positions' | 'displacements';
  /** Decimals; undefined/null: the format's default (csv, text, matlab: full precision; tables 2; matrices 4). */
  readonly digits?: number | null;
  /** Decimal separator for DECIMAL_COMMA_FORMATS. Default '.'. */
  readonly decimal?: DecimalSeparator;
  /** Caption (latex tables) or an extra comment line (matlab). */
  readonly title?: string;
  /** \label key (latex tables). */
  readonly label?: string;
  /** Matrix / variable name (pmatrix, bmatrix, matlab). Default S or dS (surface), P or dP (control). */
  readonly name?: string;
}

/** The value formats written slab by slab (one line per point, or per first-axis row): export-stream.ts. */
export const STREAMED_FORMATS: readonly ValueFormat[] = ['csv', 'text', 'table', 'matlab'];

/** The surface of a lattice sampled on `counts` with `method`, positions and displacements. Allocates. */
export function surfaceValues(lattice: Lattice, counts: readonly number[], method: Method = 'fast'): ValueGrid {
  return {
    what: 'surface',
    counts: Array.from(counts),
    positions: evaluateGrid(lattice, counts, { method, output: 'deformed' }),
    displacements: evaluateGrid(lattice, counts, { method, output: 'displacement' }),
  };
}

/**
 * The surface of a lattice sampled on `counts` in slabs of whole first-axis samples (lattice/grid-slabs.ts): each
 * a ValueGrid with `rows`, whose arrays the next slab overwrites. Allocates two slab buffers.
 */
export function* surfaceSlabs(lattice: Lattice, counts: readonly number[], method: Method = 'fast', slabPoints?: number): Generator<ValueGrid> {
  const displacements = gridSlabs(lattice, counts, { method, output: 'displacement', slabPoints });
  for (const p of gridSlabs(lattice, counts, { method, output: 'deformed', slabPoints })) {
    const d = displacements.next();
    if (d.done) return;
    yield { what: 'surface', counts: Array.from(counts), rows: p.rows, positions: p.values, displacements: d.value.values };
  }
}

/**
 * The lines of the surface's export in a value format, exactly those of exportValues(surfaceValues(…)): the
 * STREAMED_FORMATS are evaluated and written slab by slab in bounded memory (`ffd eval` writes millions of points
 * this way), the others from the whole grid.
 */
export function* surfaceExportLines(
  lattice: Lattice,
  counts: readonly number[],
  options: ValueExportOptions & { readonly method?: Method; readonly slabPoints?: number },
): Generator<string> {
  const method = options.method ?? 'fast';
  if (!STREAMED_FORMATS.includes(options.format)) {
    yield* valueExportLines(surfaceValues(lattice, counts, method), options);
    return;
  }
  for (const slab of surfaceSlabs(lattice, counts, method, options.slabPoints)) yield* valueExportLines(slab, options);
}

/** Reusable buffers of surfaceSlabLines: each at least one slab's numbers (rows · points per row · dim). */
export interface SlabBuffers {
  positions: Float64Array;
  displacements: Float64Array;
}

/** evaluationControl of one lattice for the two outputs a surface's slab needs, made once for all its slabs. */
export interface SurfaceControls {
  readonly deformed: EvaluationControl;
  readonly displacement: EvaluationControl;
}

/**
 * The lines of the first-axis samples [rows.start, rows.end) of surfaceExportLines's output in a streamed format,
 * evaluated on their own: the slabs of a grid, written in order, give exactly surfaceExportLines's lines, so that
 * workers can each evaluate and format a slab (`ffd eval --threads`). Allocates the slab's arrays unless `buffers`,
 * and the lattice's control data unless `controls` (evaluateGrid's `control`).
 */
export function surfaceSlabLines(
  lattice: Lattice,
  counts: readonly number[],
  rows: RowRange,
  options: ValueExportOptions & { readonly method?: Method },
  buffers?: SlabBuffers,
  controls?: SurfaceControls,
): Generator<string> {
  let perRow = lattice.dim;
  for (let a = 1; a < counts.length; a++) perRow *= counts[a];
  const n = (rows.end - rows.start) * perRow;
  const pick = (b: Float64Array | undefined) => (b && b.length >= n ? b.subarray(0, n) : new Float64Array(n));
  const method = options.method ?? 'fast';
  const positions = evaluateGrid(lattice, counts, { method, output: 'deformed', rows, out: pick(buffers?.positions), control: controls?.deformed });
  const displacements = evaluateGrid(lattice, counts, { method, output: 'displacement', rows, out: pick(buffers?.displacements), control: controls?.displacement });
  return valueExportLines({ what: 'surface', counts: Array.from(counts), rows, positions, displacements }, options);
}

/** The control points of a lattice: deformed positions and ΔP. Allocates. */
export function controlValues(lattice: Lattice): ValueGrid {
  return { what: 'control', counts: Array.from(lattice.size), positions: deformedControlPoints(lattice), displacements: Float64Array.from(lattice.displacements) };
}

/** The comment line of a value grid's files: what the points are. */
export function describeGrid(grid: ValueGrid, output: 'positions' | 'displacements'): string {
  const what = grid.what === 'surface' ? `surface points (grid ${grid.counts.join(' x ')})` : `control points (lattice ${grid.counts.join(' x ')})`;
  return `FFD Lab: ${output === 'positions' ? 'deformed positions' : 'displacements'} of the ${what}`;
}

function cellNames(dim: number, output: 'positions' | 'displacements'): string {
  const axes = dim === 2 ? ['x', 'y'] : ['x', 'y', 'z'];
  return axes.map((a) => (output === 'positions' ? a : 'd' + a)).join(';');
}

const TABLE_STYLES: Record<string, LatexTableStyle> = { latex: 'thesis', 'latex-tabular': 'tabular', 'latex-booktabs': 'booktabs' };

/**
 * The lines (no line ends) of a value grid in one of the value formats; long formats (csv, text, table, matlab)
 * are generated one line at a time so that millions of points can be streamed.
 */
export function* valueExportLines(grid: ValueGrid, options: ValueExportOptions): Generator<string> {
  const { format } = options;
  if (!VALUE_FORMATS.includes(format)) throw new FfdError('format', format, `must be one of ${VALUE_FORMATS.join(', ')}`);
  const output = options.output ?? 'positions';
  if (output !== 'positions' && output !== 'displacements') throw new FfdError('output', output, 'must be positions or displacements');
  const decimal = options.decimal ?? '.';
  if (decimal === ',' && !DECIMAL_COMMA_FORMATS.includes(format))
    throw new FfdError('decimal', decimal, `applies to ${DECIMAL_COMMA_FORMATS.join(', ')} only (${format} always uses '.')`);
  const digits = options.digits ?? undefined;
  validateDigits(digits);
  const dim = grid.counts.length;
  const chosen = output === 'positions' ? grid.positions : grid.displacements;
  const indexNames = grid.what === 'surface' ? ['a', 'b', 'c'] : ['i', 'j', 'k'];
  const name = options.name ?? (grid.what === 'surface' ? 'S' : 'P');
  const varName = options.name ?? (output === 'positions' ? name : `d${name}`);
  const split = (s: string) => s.replace(/\n$/, '').split('\n');
  const rows = grid.rows ?? { start: 0, end: grid.counts[0] };
  const whole = rows.start === 0 && rows.end === grid.counts[0];
  if (!whole && !STREAMED_FORMATS.includes(format))
    throw new FfdError('format', format, `is written whole, not in slabs (the streamed formats: ${STREAMED_FORMATS.join(', ')})`);
  switch (format) {
    case 'csv':
      yield* gridCsvLines(grid.positions, grid.displacements, grid.counts, { indexNames, parameters: grid.what === 'surface', digits }, rows);
      return;
    case 'text':
      yield* textLines(chosen, dim, { digits, decimal });
      return;
    case 'table':
      yield* gridTableLines(chosen, grid.counts, dim, { digits: digits ?? 2, decimal }, rows);
      return;
    case 'latex':
    case 'latex-tabular':
    case 'latex-booktabs': {
      const d = digits ?? 2;
      yield* split(
        exportDisplacementTableLatex(chosen, grid.counts, dim, {
          style: TABLE_STYLES[format],
          digits: d,
          decimal,
          indexNames,
          caption: options.title,
          label: options.label,
          comment: `${describeGrid(grid, output)}; cells ${cellNames(dim, output)}, ${d} decimals, exact ties rounded half away from zero`,
        }),
      );
      return;
    }
    case 'pmatrix':
    case 'bmatrix': {
      const d = digits ?? 4;
      yield* split(
        exportMatrixLatex(chosen, dim, {
          env: format,
          digits: d,
          decimal,
          name: varName,
          comment: `${describeGrid(grid, output)}, one point per row, ${d} decimals`,
        }),
      );
      return;
    }
    case 'matlab': {
      const rounding = digits === undefined ? 'full precision' : `${digits} decimals, exact ties rounded half away from zero`;
      const comment = `${describeGrid(grid, output)}, one point per row, ${rounding}${options.title !== undefined ? `\n${options.title}` : ''}`;
      yield* matlabLines(varName, chosen, dim, { digits, comment, part: { first: rows.start === 0, last: rows.end === grid.counts[0] } });
      return;
    }
  }
}

/** `valueExportLines` joined into the file's text (ending in a newline). Allocates. */
export function exportValues(grid: ValueGrid, options: ValueExportOptions): string {
  return joinLines(valueExportLines(grid, options));
}

/** Samples per piece of gridJsonChunks. */
const JSON_CHUNK = 4096;

/** What a grid JSON document holds: the grid's method and which values. */
export interface GridJsonOptions {
  readonly method?: Method;
  readonly output?: 'positions' | 'displacements';
}

/** The JSON document's text before its first value: `{"format":"ffd-lab-grid",…,"values":[`. */
export function gridJsonHead(counts: readonly number[], options: GridJsonOptions = {}): string {
  const head = JSON.stringify({ format: 'ffd-lab-grid', version: 1, method: options.method ?? 'fast', output: options.output ?? 'positions', counts, values: [] });
  return head.slice(0, -2);
}

/** The JSON document's text after its last value. */
export const GRID_JSON_TAIL = ']}\n';

/**
 * The JSON text of one slab's values (dim numbers per sample), in pieces of JSON_CHUNK samples: `[x,y]` joined by
 * commas, with a leading comma unless the slab holds the grid's first sample (`first`). Non-finite numbers are null.
 */
export function* gridJsonSlabPieces(values: ArrayLike<number>, dim: number, first: boolean): Generator<string> {
  const json = (x: number) => (Number.isFinite(x) ? String(x) : 'null');
  const n = values.length / dim;
  for (let start = 0; start < n; start += JSON_CHUNK) {
    let piece = '';
    for (let i = start; i < Math.min(n, start + JSON_CHUNK); i++) {
      piece += first && i === 0 ? '[' : ',[';
      for (let c = 0; c < dim; c++) piece += (c ? ',' : '') + json(values[i * dim + c]);
      piece += ']';
    }
    yield piece;
  }
}

/**
 * The lattice sampled on `counts` as the JSON document of `ffd eval --format json`: {"format": "ffd-lab-grid",
 * "version": 1, method, output, counts, "values": one [x, y(, z)] per sample in the grid's order}, on one line,
 * in pieces of a few thousand samples (JSON.stringify's text), evaluated slab by slab (lattice/grid-slabs.ts), so
 * that any number of samples is streamed in bounded memory. Allocates one slab buffer and the pieces.
 */
export function* gridJsonChunks(
  lattice: Lattice,
  counts: readonly number[],
  options: GridJsonOptions & { slabPoints?: number } = {},
): Generator<string> {
  const method = options.method ?? 'fast';
  const output = options.output ?? 'positions';
  yield gridJsonHead(counts, { method, output });
  for (const slab of gridSlabs(lattice, counts, { method, output: output === 'positions' ? 'deformed' : 'displacement', slabPoints: options.slabPoints }))
    yield* gridJsonSlabPieces(slab.values, lattice.dim, slab.rows.start === 0);
  yield GRID_JSON_TAIL;
}

/** `gridJsonChunks` joined: the whole JSON text. Allocates. */
export function exportGridJson(lattice: Lattice, counts: readonly number[], options: { method?: Method; output?: 'positions' | 'displacements' } = {}): string {
  let text = '';
  for (const piece of gridJsonChunks(lattice, counts, options)) text += piece;
  return text;
}

/** `labels` and `decimal` (FigureTextOptions): the figure's words and the separator of the numbers it prints as text. */
export interface FigureExportOptions extends FigureTextOptions {
  readonly format: FigureFormat;
  readonly title?: string;
  /** gnuplot: the terminal the script sets (default none). */
  readonly terminal?: GnuplotTerminal;
  /** gnuplot: the file the terminal writes (default figure.png / figure.svg). */
  readonly output?: string;
  /** tikz: decimals of the coordinates (default 4). */
  readonly digits?: number;
}

/** The figure in one figure format as one document (gnuplot: self-contained, inline data). Allocates. */
export function exportFigure(fig: FigureData, options: FigureExportOptions): string {
  switch (options.format) {
    case 'gnuplot':
      return exportGnuplot(fig, { inline: true, terminal: options.terminal, output: options.output, title: options.title, labels: options.labels, decimal: options.decimal }).script;
    case 'tikz':
      return exportTikz(fig, { title: options.title, digits: options.digits, decimal: options.decimal });
    case 'svg':
      return exportSvgFigure(fig, { title: options.title, labels: options.labels, decimal: options.decimal });
    default:
      throw new FfdError('format', options.format, `must be one of ${FIGURE_FORMATS.join(', ')}`);
  }
}
