/** `ffd eval`: a dense grid of surface points (thesis FFD1/FFD2 output) in any export format (see export.ts). */
import {
  assertBezierLattice,
  assertExportFits,
  exportFormat,
  exportVtkSurface,
  exportWorkEstimate,
  formatIds,
  gridCounts,
  gridJsonChunks,
  MAX_DENSITY,
  MAX_GRID_COUNT,
  METHODS,
  STREAMED_FORMATS,
  surfaceExportLines,
  type FigureFormat,
  type GridExportFormat,
  type Lattice,
  type ValueFormat,
} from '../core';
import { t } from '../i18n';
import { choice, CliError, flag, intFlag, sizeList, type FlagSpec, type ParsedArgs } from './args';
import { writeGridStreamed, type StreamedOutput } from './eval-stream';
import { EXPORT_FORMAT_FLAGS, runFigure, valueOptions } from './export';
import { stdoutDrained, stdoutWriter } from './output';
import { AUTO_THREAD_POINTS, MAX_THREADS, threadCount } from './thread-pool';

export const EVAL_FLAGS: Record<string, FlagSpec> = {
  density: { value: true },
  grid: { value: true },
  output: { value: true },
  format: { value: true },
  method: { value: true },
  digits: { value: true },
  decimal: { value: true },
  threads: { value: true },
  ...EXPORT_FORMAT_FLAGS,
};

/** What `ffd eval --format` writes: the value formats, the grids written whole (JSON, VTK) and the figure formats, in table order. */
export type EvalFormat = Exclude<GridExportFormat, 'gnuplot-data'>;
export const EVAL_FORMATS = formatIds(['values', 'grid', 'figure']) as EvalFormat[];
const OUTPUTS = ['positions', 'displacements'] as const;

export function gridFromArgs(lattice: Lattice, args: ParsedArgs): number[] {
  const gridText = flag(args, 'grid');
  if (gridText !== undefined) {
    if (flag(args, 'density') !== undefined) throw new CliError(t('cli.eval.densityOrGrid'));
    const g = sizeList(gridText, 'grid', 1, 3);
    if (g.length !== 1 && g.length !== lattice.dim)
      throw new CliError(t('cli.eval.gridCounts', { dim: lattice.dim, value: gridText }));
    const counts = g.length === 1 ? new Array<number>(lattice.dim).fill(g[0]) : g;
    counts.forEach((c) => {
      if (c < 1 || c > MAX_GRID_COUNT) throw new CliError(t('cli.eval.gridRange', { max: MAX_GRID_COUNT, value: String(c) }));
    });
    return counts;
  }
  return gridCounts(lattice, intFlag(args, 'density', 2, 1, MAX_DENSITY));
}

/**
 * Writes the grid in `--format` to stdout. The streamed formats of a large grid (or of any grid with --threads)
 * are written with stdout's backpressure, on worker threads when there are several (eval-stream.ts): then the
 * returned promise ends the writing.
 */
export function runEval(lattice: Lattice, args: ParsedArgs): void | Promise<void> {
  const method = choice(args, 'method', METHODS, 'fast');
  const format = choice(args, 'format', EVAL_FORMATS, 'csv');
  const asked = flag(args, 'threads') === undefined ? undefined : intFlag(args, 'threads', 1, 1, MAX_THREADS);
  if (method === 'bernstein') assertBezierLattice(lattice);
  const counts = gridFromArgs(lattice, args);
  assertExportFits(counts, exportWorkEstimate(lattice.dim, counts, [format]), `--format ${format}`);
  const points = counts.reduce((a, b) => a * b, 1);
  const streamed = format === 'json' || STREAMED_FORMATS.includes(format as ValueFormat);
  if (asked !== undefined && !streamed) throw new CliError(t('cli.eval.threadsFormat', { format, formats: [...STREAMED_FORMATS, 'json'].join(', ') }));
  const kind = exportFormat(format).kind;
  if (kind === 'figure') return runFigure(lattice, counts, method, format as FigureFormat, args);
  const w = stdoutWriter();
  // JSON's formatting is cheap beside its writing: on workers it measured no faster (README), so it takes them only when asked.
  const threads = format === 'json' && asked === undefined ? 1 : threadCount(points, asked);
  const stream = (output: StreamedOutput) => writeGridStreamed(lattice, counts, output, w, { threads, drained: stdoutDrained }).then(() => w.flush());
  const large = streamed && (asked !== undefined || points >= AUTO_THREAD_POINTS);
  if (kind === 'grid') {
    if (flag(args, 'decimal') === 'comma') throw new CliError(t('cli.eval.gridDecimal', { format }));
    for (const name of ['title', 'label', 'name', 'terminal', 'out', 'force', 'digits', ...(format === 'json' ? [] : ['output'])])
      if (flag(args, name) !== undefined) throw new CliError(t('cli.eval.notFor', { flag: `--${name}`, format }));
    if (format === 'vts' || format === 'vtk') w.text(exportVtkSurface(lattice, counts, format, method));
    else {
      const options = { method, output: choice(args, 'output', OUTPUTS, 'positions') };
      if (large) return stream({ kind: 'json', options });
      for (const piece of gridJsonChunks(lattice, counts, options)) w.text(piece);
    }
  } else {
    const options = { ...valueOptions(args, format as ValueFormat), method };
    if (large) return stream({ kind: 'lines', options });
    for (const line of surfaceExportLines(lattice, counts, options)) w.line(line);
  }
  w.flush();
}
