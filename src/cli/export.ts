/**
 * Exports on the command line (thesis §3.2, UnitFileProc); the text comes from the library
 * (src/core/io/export-values.ts), the same functions the page calls, so both write the same bytes:
 * - `ffd eval --format …`: the surface in a value format, or the figure (gnuplot, tikz, svg);
 *   `--format gnuplot --out DIR` writes DIR/figure.gp + DIR/figure.dat instead of the self-contained script;
 * - `ffd export control --format …`: the control points in a value format;
 * - `ffd export all --out DIR`: every file at once.
 */
import {
  assertBezierLattice,
  assertExportFits,
  bundleWorkEstimate,
  controlValues,
  DECIMAL_COMMA_FORMATS,
  exportBundle,
  exportFigure,
  exportFileName,
  exportGnuplot,
  figureFromLattice,
  formatIds,
  METHODS,
  valueExportLines,
  VALUE_FORMATS,
  type FigureFormat,
  type GnuplotTerminal,
  type Lattice,
  type Method,
  type ValueExportOptions,
  type ValueFormat,
  type ValueGrid,
} from '../core';
import { t } from '../i18n';
import { choice, CliError, flag, intFlag, type FlagSpec, type ParsedArgs } from './args';
import { writeOutputFiles } from './files';
import { decimalSeparator, figureWords } from '../i18n/figure-words';
import { runLatticeExport } from './lattice-files';
import { stdoutWriter, type LineWriter } from './output';

const TERMINALS = ['png', 'svg', 'wxt'] as const;
const TERMINAL_NAMES: Record<(typeof TERMINALS)[number], GnuplotTerminal> = { png: 'pngcairo', svg: 'svg', wxt: 'wxt' };
const OUTPUTS = ['positions', 'displacements'] as const;
/** The formats each format flag applies to, from the format table. */
const TABLES = formatIds(['values'], 'label');
const NAMED = formatIds(['values'], 'name');
const TITLED = formatIds(['values'], 'title');
const TERMINAL = formatIds(['figure'], 'terminal');
const FIGURE_DIGITS = formatIds(['figure'], 'digits');

/** Flags of the export formats, shared by `ffd eval` and `ffd export`. */
export const EXPORT_FORMAT_FLAGS: Record<string, FlagSpec> = {
  title: { value: true },
  label: { value: true },
  name: { value: true },
  terminal: { value: true },
  out: { value: true },
  force: { value: false },
};

export const EXPORT_FLAGS: Record<string, FlagSpec> = {
  density: { value: true },
  grid: { value: true },
  method: { value: true },
  format: { value: true },
  output: { value: true },
  digits: { value: true },
  decimal: { value: true },
  deformed: { value: false },
  into: { value: true },
  ...EXPORT_FORMAT_FLAGS,
};

/** Throws unless every flag in `names` is absent: "--x applies to … only". */
function rejectFlags(args: ParsedArgs, names: readonly string[], appliesTo: string): void {
  for (const n of names) if (flag(args, n) !== undefined) throw new CliError(t('cli.export.appliesTo', { flag: `--${n}`, to: appliesTo }));
}

/**
 * The separator of `--decimal point|comma`; without the flag, the language's (a decimal comma in Czech) for the
 * formats that take one, '.' for the others.
 */
function decimalFlag(args: ParsedArgs, format: string, commaFormats: readonly string[]): '.' | ',' {
  const fallback = commaFormats.includes(format) && decimalSeparator() === ',' ? 'comma' : 'point';
  const decimal = choice(args, 'decimal', ['point', 'comma'] as const, fallback);
  if (decimal === 'comma' && !commaFormats.includes(format))
    throw new CliError(t('cli.export.decimalFor', { formats: commaFormats.join(', '), format }));
  return decimal === 'comma' ? ',' : '.';
}

function terminalFlag(args: ParsedArgs): GnuplotTerminal | undefined {
  return flag(args, 'terminal') === undefined ? undefined : TERMINAL_NAMES[choice(args, 'terminal', TERMINALS, 'png')];
}

/** The value-format flags of `ffd eval` / `ffd export control`, checked against the format. */
export function valueOptions(args: ParsedArgs, format: ValueFormat): ValueExportOptions {
  rejectFlags(args, ['terminal', 'out', 'force'], `--format ${TERMINAL.join('|')}`);
  if (!TABLES.includes(format)) rejectFlags(args, ['label'], `--format ${TABLES.join('|')}`);
  if (!NAMED.includes(format)) rejectFlags(args, ['name'], `--format ${NAMED.join('|')}`);
  if (!TITLED.includes(format)) rejectFlags(args, ['title'], t('cli.export.andFigures', { formats: `--format ${TITLED.join('|')}` }));
  const digits = intFlag(args, 'digits', -1, 0, 17);
  return {
    format,
    output: choice(args, 'output', OUTPUTS, 'positions'),
    digits: digits >= 0 ? digits : undefined,
    decimal: decimalFlag(args, format, DECIMAL_COMMA_FORMATS),
    title: flag(args, 'title'),
    label: flag(args, 'label'),
    name: flag(args, 'name'),
  };
}

/** Streams a value grid in a value format to the writer. */
export function writeValues(w: LineWriter, grid: ValueGrid, options: ValueExportOptions): void {
  for (const line of valueExportLines(grid, options)) w.line(line);
}

/** The figure formats of `ffd eval`: one document on stdout, or `--out DIR` (gnuplot: script + data files). */
export function runFigure(lattice: Lattice, counts: readonly number[], method: Method, format: FigureFormat, args: ParsedArgs): void {
  rejectFlags(args, ['output', 'decimal', 'label', 'name'], `--format ${VALUE_FORMATS.join('|')}`);
  if (!TERMINAL.includes(format)) rejectFlags(args, ['terminal', 'out', 'force'], `--format ${TERMINAL.join('|')}`);
  if (!FIGURE_DIGITS.includes(format)) rejectFlags(args, ['digits'], t('cli.export.andValues', { formats: `--format ${FIGURE_DIGITS.join('|')}` }));
  if (format !== 'gnuplot' && lattice.dim !== 2)
    throw new CliError(t('cli.export.figure2d', { format }));
  const fig = figureFromLattice(lattice, counts, method);
  const title = flag(args, 'title');
  const terminal = terminalFlag(args);
  const out = flag(args, 'out');
  if (out === undefined && args.flags.has('force')) throw new CliError(t('cli.forceWithOut'));
  const w = stdoutWriter();
  if (out !== undefined) {
    const dataFile = exportFileName('figure', 'gnuplot-data');
    const g = exportGnuplot(fig, { ...figureWords(), inline: false, terminal, title, dataFile });
    const files = [{ name: exportFileName('figure', 'gnuplot'), content: g.script }, { name: dataFile, content: g.data ?? '' }];
    for (const p of writeOutputFiles(out, files, args.flags.has('force'))) w.line(p);
  } else {
    const digits = intFlag(args, 'digits', -1, 0, 17);
    w.line(exportFigure(fig, { ...figureWords(), format, title, terminal, digits: digits >= 0 ? digits : undefined }).replace(/\n$/, ''));
  }
  w.flush();
}

const EXPORT_WHAT = ['control', 'all', 'lattice'] as const;

/**
 * `ffd export control --format …`, `ffd export all --out DIR` and `ffd export lattice --format ID`; `countsOf` reads
 * --density/--grid, `name` is the scene's name.
 */
export function runExport(lattice: Lattice, args: ParsedArgs, countsOf: (lattice: Lattice, args: ParsedArgs) => number[], name?: string): void {
  const what = args.positional[0];
  if (what === undefined) throw new CliError(t('cli.export.needsWhat'));
  if (!(EXPORT_WHAT as readonly string[]).includes(what)) throw new CliError(t('cli.export.badWhat', { what }));
  if (args.positional.length > 1) throw new CliError(t('cli.main.unexpected', { argument: args.positional[1], command: `export ${what}` }));
  if (what === 'lattice') {
    rejectFlags(args, ['density', 'grid', 'method', 'output', 'digits', 'decimal', 'title', 'label', 'terminal'], t('cli.export.notLattice'));
    runLatticeExport(lattice, args, name);
    return;
  }
  rejectFlags(args, ['deformed', 'into'], '"ffd export lattice"');
  const w = stdoutWriter();
  if (what === 'control') {
    rejectFlags(args, ['density', 'grid', 'method'], t('cli.export.evalAndAll'));
    const format = choice(args, 'format', VALUE_FORMATS, 'csv');
    writeValues(w, controlValues(lattice), valueOptions(args, format));
  } else {
    rejectFlags(args, ['format', 'output', 'name'], t('cli.export.evalAndControl'));
    const dir = flag(args, 'out');
    if (dir === undefined) throw new CliError(t('cli.export.allNeedsOut'));
    const method = choice(args, 'method', METHODS, 'fast');
    if (method === 'bernstein') assertBezierLattice(lattice);
    const digits = intFlag(args, 'digits', -1, 0, 17);
    const counts = countsOf(lattice, args);
    assertExportFits(counts, bundleWorkEstimate(lattice.dim, counts), '"ffd export all"');
    const files = exportBundle(lattice, counts, {
      method,
      digits: digits >= 0 ? digits : undefined,
      decimal: decimalFlag(args, 'latex', TABLES),
      title: flag(args, 'title'),
      label: flag(args, 'label'),
      terminal: terminalFlag(args),
      figure: figureWords(),
    });
    for (const p of writeOutputFiles(dir, files, args.flags.has('force'))) w.line(p);
  }
  w.flush();
}
