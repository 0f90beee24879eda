/**
 * Gnuplot export (thesis §3.2, UnitFileProc): a data file and a script that draws the page's figure.
 *
 * Data: tab-separated columns, '.' decimal, full precision; inside a block one blank line separates the scan
 * lines (each grid line is one scan, so `with lines` draws the grid and does not join the lines), and TWO blank
 * lines separate the blocks (gnuplot's `index`): 0 undeformed lattice, 1 surface, 2 control polygon, 3 control
 * points, 4 control displacements (x y[ z] dx dy[ dz]; only when a control point is displaced).
 *
 * Script: `reset`, equal axis scale (`set size ratio -1`; 3D `set view equal xyz`), `set grid`, the figure's
 * colours. Inline (default) the data sits in the script as datablocks (`$surface << EOD … EOD`), so the script is
 * self-contained; otherwise it reads `dataFile` (relative to gnuplot's working directory). Without `terminal` it
 * sets none, so `gnuplot -e "set terminal pngcairo; set output 'f.png'" figure.gp` works; `pngcairo` and `svg`
 * write `output`, `wxt` opens a window (thesis: `wxt size 600,400 persist`).
 *
 * FigureTextOptions: `labels` are the legend's words (and the data blocks' comments); `decimal: ','` sets gnuplot's
 * `decimalsign`, so the tick labels print "0,5" — the data keep '.', which gnuplot reads.
 */
import { FfdError } from '../errors';
import { formatExact, formatSignificant } from './number-format';
import { controlDisplacement, FIGURE_COLOURS, figureBounds, figureText, gridLines, movedControlPoints, validateFigure, type FigureData, type FigureLabels, type FigureTextOptions } from './export-figure';
import { singleLine } from './export-text';

export type GnuplotTerminal = 'pngcairo' | 'svg' | 'wxt';
const GNUPLOT_TERMINALS: readonly GnuplotTerminal[] = ['pngcairo', 'svg', 'wxt'];

export interface GnuplotOptions extends FigureTextOptions {
  /** Data as datablocks inside the script (default true); false: the script reads `dataFile`. */
  readonly inline?: boolean;
  /** Terminal the script sets; omitted: none (the caller's or gnuplot's default). */
  readonly terminal?: GnuplotTerminal;
  /** File the pngcairo/svg terminal writes. Default figure.png / figure.svg. */
  readonly output?: string;
  /** Data file name the script reads when not inline. Default figure.dat. */
  readonly dataFile?: string;
  /** Figure title (user text; printed literally, no enhanced-text markup). */
  readonly title?: string;
  /** Terminal size in pixels (pngcairo, svg, wxt). Default 800 × 600. */
  readonly width?: number;
  readonly height?: number;
}

export interface GnuplotExport {
  /** The .gp script. */
  readonly script: string;
  /** The data file (only when inline is false). */
  readonly data?: string;
}

/** A gnuplot single-quoted string: quotes doubled, line breaks removed. */
export function gnuplotString(text: string): string {
  return `'${singleLine(String(text)).replace(/'/g, "''")}'`;
}


interface Block {
  readonly name: string;
  readonly title: string;
  readonly lines: string[];
}

function blocks(fig: FigureData, labels: FigureLabels): Block[] {
  const dim = fig.size.length;
  const row = (p: ArrayLike<number>, i: number) => {
    let s = formatExact(p[i * dim]);
    for (let c = 1; c < dim; c++) s += '\t' + formatExact(p[i * dim + c]);
    return s;
  };
  const grid = (p: ArrayLike<number>, counts: readonly number[]) => {
    let lines = gridLines(counts);
    if (lines.length === 0) lines = Array.from({ length: p.length / dim }, (_, i) => [i]);
    const out: string[] = [];
    lines.forEach((line, k) => {
      if (k > 0) out.push('');
      for (const i of line) out.push(row(p, i));
    });
    return out;
  };
  const count = fig.base.length / dim;
  const result: Block[] = [
    { name: 'undeformed', title: labels.undeformed, lines: grid(fig.base, fig.size) },
    { name: 'surface', title: labels.surface, lines: grid(fig.surface, fig.counts) },
    { name: 'control', title: labels.control, lines: grid(fig.control, fig.size) },
    { name: 'points', title: labels.points, lines: Array.from({ length: count }, (_, i) => row(fig.control, i)) },
  ];
  const moved = movedControlPoints(fig);
  if (moved.length > 0)
    result.push({
      name: 'moves',
      title: labels.moves,
      lines: moved.map((i) => {
        let s = row(fig.base, i);
        for (let c = 0; c < dim; c++) s += '\t' + formatExact(controlDisplacement(fig, i, c));
        return s;
      }),
    });
  return result;
}

function blockComment(b: Block, index: number, dim: number): string {
  const cols = dim === 2 ? 'x y' : 'x y z';
  return `# index ${index}: ${singleLine(b.title)} (${b.name === 'moves' ? `${cols} d${cols.split(' ').join(' d')}` : cols})`;
}

/** The data file: the figure's blocks, see the module comment (`options.labels` name them). Allocates the string. */
export function gnuplotData(fig: FigureData, options: FigureTextOptions = {}): string {
  const dim = validateFigure(fig);
  const parts = blocks(fig, figureText(options).labels).map((b, k) => [blockComment(b, k, dim), ...b.lines].join('\n'));
  return parts.join('\n\n\n') + '\n';
}

function round6(x: number): string {
  return formatSignificant(x, 6);
}

/** The script (and, when not inline, the data file) that draws the figure. Allocates the strings. */
export function exportGnuplot(fig: FigureData, options: GnuplotOptions = {}): GnuplotExport {
  const dim = validateFigure(fig);
  const inline = options.inline ?? true;
  const terminal = options.terminal;
  if (terminal !== undefined && !GNUPLOT_TERMINALS.includes(terminal))
    throw new FfdError('terminal', terminal, `must be one of ${GNUPLOT_TERMINALS.join(', ')}`);
  const width = options.width ?? 800;
  const height = options.height ?? 600;
  for (const [name, v] of [['width', width], ['height', height]] as const)
    if (!Number.isInteger(v) || v < 16 || v > 16384) throw new FfdError(name, v, 'must be an integer from 16 to 16384 (pixels)');
  const dataFile = options.dataFile ?? 'figure.dat';
  const { labels, decimal } = figureText(options);
  const bs = blocks(fig, labels);

  const out: string[] = [];
  out.push(`# FFD Lab figure (gnuplot 5): control lattice ${fig.size.join(' x ')}, surface grid ${fig.counts.join(' x ')}`);
  if (options.title !== undefined) out.push(`# ${singleLine(options.title)}`);
  out.push(
    terminal === undefined
      ? `# Sets no terminal: gnuplot -e "set terminal pngcairo; set output 'figure.png'" FILE.gp`
      : `# Run: gnuplot FILE.gp`,
  );
  if (!inline) out.push(`# Reads ${gnuplotString(dataFile)} from the working directory.`);
  out.push('reset');
  if (terminal === 'wxt') out.push(`set terminal wxt size ${width},${height} persist`);
  else if (terminal !== undefined) {
    const file = options.output ?? (terminal === 'svg' ? 'figure.svg' : 'figure.png');
    out.push(
      terminal === 'svg'
        ? `set terminal svg size ${width},${height} background rgb 'white'`
        : `set terminal pngcairo size ${width},${height} background rgb 'white'`,
      `set output ${gnuplotString(file)}`,
    );
  }
  const source = (b: Block, k: number) => (inline ? `$${b.name}` : `${gnuplotString(dataFile)} index ${k}`);
  if (inline)
    for (const [k, b] of bs.entries()) out.push(`$${b.name} << EOD`, blockComment(b, k, dim), ...b.lines, 'EOD');

  const box = figureBounds(fig);
  let extent = 0;
  for (let c = 0; c < dim; c++) extent = Math.max(extent, box.max[c] - box.min[c]);
  const pad = 0.05 * extent;
  const axes = dim === 2 ? ['x', 'y'] : ['x', 'y', 'z'];
  // `noenhanced` on the title alone is not enough: gnuplot 5.4 still runs the enhanced-text parser over it while
  // laying out the plot and warns about an unmatched "}". The terminal option turns it off for the whole plot (the
  // script's own labels use no markup); it follows `set terminal`, which would reset it.
  if (options.title !== undefined) out.push('set termoption noenhanced', `set title ${gnuplotString(options.title)} noenhanced`);
  if (decimal === ',') out.push(`set decimalsign ','`);
  out.push(dim === 2 ? 'set size ratio -1' : 'set view equal xyz', 'set grid', dim === 2 ? 'set key below' : 'set key outside right top');
  if (dim === 3) out.push('set xyplane 0');
  axes.forEach((a, c) => {
    out.push(`set ${a}label '${a}'`, `set ${a}range [${round6(box.min[c] - pad)}:${round6(box.max[c] + pad)}]`);
  });

  const style: Record<string, string> = {
    undeformed: `with lines lc rgb '${FIGURE_COLOURS.reference}' lw 1`,
    surface: `with lines lc rgb '${FIGURE_COLOURS.surface}' lw 1.25`,
    control: `with lines lc rgb '${FIGURE_COLOURS.control}' lw 1.5`,
    moves: `using ${dim === 2 ? '1:2:3:4' : '1:2:3:4:5:6'} with vectors nohead dt 2 lc rgb '${FIGURE_COLOURS.control}'`,
    points: `with points pt 6 ps 1.2 lc rgb '${FIGURE_COLOURS.control}'`,
  };
  // Draw order of the page: reference lattice, surface, control polygon, displacements, points on top.
  const order = ['undeformed', 'surface', 'control', 'moves', 'points'];
  const clauses = order
    .map((name) => bs.findIndex((b) => b.name === name))
    .filter((k) => k >= 0)
    .map((k) => `${source(bs[k], k)} ${style[bs[k].name]} ${bs[k].name === 'moves' ? 'notitle' : `title ${gnuplotString(bs[k].title)}`}`);
  out.push(`${dim === 2 ? 'plot' : 'splot'} ${clauses.join(', \\\n     ')}`);
  if (terminal === 'pngcairo' || terminal === 'svg') out.push('unset output');
  const script = out.join('\n') + '\n';
  return inline ? { script } : { script, data: gnuplotData(fig, options) };
}
