/**
 * The lattice figure as a plain TikZ picture for lecture notes (needs `\usepackage{tikz}`, Debian
 * texlive-pictures): the undeformed lattice, the surface grid, the control polygon, dashed control displacements
 * and the control points, in the page's colours, equal axis scale, tick labels along the bottom and left.
 * Coordinates are the model's own (rounded to `digits`), scaled by the picture's x/y unit so the figure fits
 * `width` × `height` centimetres. 2D figures only. The picture writes no words but the caller's title; `decimal`
 * (FigureTextOptions) is the separator of the tick labels ("0,5" in a Czech text), the coordinates keep '.'.
 */
import { FfdError } from '../errors';
import { FIGURE_COLOURS, figureBounds, figureText, gridLines, movedControlPoints, niceTicks, validateFigure, type FigureData, type FigureTextOptions } from './export-figure';
import { formatFixed } from './number-format';
import { escapeLatex } from './export-latex';
import { joinLines, validateDigits } from './export-text';

export interface TikzOptions {
  /** Largest width and height of the data box in cm. Default 8 × 8. */
  readonly width?: number;
  readonly height?: number;
  /** Decimals of the coordinates. Default 4. */
  readonly digits?: number;
  /** Title above the figure (escaped). */
  readonly title?: string;
  /** Tick labels. Default true. */
  readonly axes?: boolean;
  /** The tick labels' decimal separator (FigureTextOptions). Default '.'. */
  readonly decimal?: FigureTextOptions['decimal'];
}

/** TeX dimensions must stay below 16384 pt (about 575 cm); keep every coordinate well inside. */
const MAX_CM = 500;

/** The TikZ picture of the figure. Throws FfdError for a 3D figure or coordinates TeX cannot scale. Allocates. */
export function exportTikz(fig: FigureData, options: TikzOptions = {}): string {
  validateFigure(fig, 2);
  const width = options.width ?? 8;
  const height = options.height ?? 8;
  for (const [name, v] of [['width', width], ['height', height]] as const)
    if (!(Number.isFinite(v) && v >= 1 && v <= 100)) throw new FfdError(name, v, 'must be from 1 to 100 (cm)');
  const digits = options.digits ?? 4;
  validateDigits(digits);
  const { decimal } = figureText({ decimal: options.decimal });
  const box = figureBounds(fig);
  const w = box.max[0] - box.min[0];
  const h = box.max[1] - box.min[1];
  const unit = Number(Math.min(width / w, height / h).toPrecision(4));
  let far = 0;
  for (let c = 0; c < 2; c++) far = Math.max(far, Math.abs(box.min[c]), Math.abs(box.max[c]));
  if (far * unit > MAX_CM)
    throw new FfdError('figure', `coordinates up to ${far}`, `must be within ${MAX_CM} cm of the origin at scale ${unit} cm per unit (move the frame nearer the origin)`);

  const n = (x: number) => formatFixed(x, digits, true);
  const pt = (p: ArrayLike<number>, i: number) => `(${n(p[i * 2])},${n(p[i * 2 + 1])})`;
  const out: string[] = [
    `% FFD Lab figure: control lattice ${fig.size.join(' x ')}, surface grid ${fig.counts.join(' x ')}. Needs \\usepackage{tikz}.`,
    `\\begin{tikzpicture}[x=${unit}cm, y=${unit}cm]`,
    ...Object.entries(FIGURE_COLOURS).map(([name, hex]) => `\\definecolor{ffd${name}}{HTML}{${hex.slice(1).toUpperCase()}}`),
  ];
  const grid = (style: string, p: ArrayLike<number>, counts: readonly number[]) => {
    for (const line of gridLines(counts)) out.push(`\\draw[${style}] ${line.map((i) => pt(p, i)).join(' -- ')};`);
  };
  grid('ffdreference, line width=0.4pt', fig.base, fig.size);
  grid('ffdsurface, line width=0.5pt', fig.surface, fig.counts);
  grid('ffdcontrol, line width=0.6pt', fig.control, fig.size);
  for (const i of movedControlPoints(fig)) out.push(`\\draw[ffdcontrol, dashed, line width=0.4pt] ${pt(fig.base, i)} -- ${pt(fig.control, i)};`);
  const count = fig.control.length / 2;
  const dots: string[] = [];
  for (let i = 0; i < count; i++) dots.push(`${pt(fig.control, i)} circle[radius=1.6pt]`);
  out.push(`\\filldraw[fill=white, draw=ffdcontrol, line width=0.6pt] ${dots.join(' ')};`);
  if (options.axes ?? true) {
    const label = (x: number) => formatFixed(x, 6, true, decimal).replace(/^-/, '$-$');
    for (const x of niceTicks(box.min[0], box.max[0]))
      out.push(`\\node[below, yshift=-4pt, text=ffdmuted, font=\\footnotesize] at (${n(x)},${n(box.min[1])}) {${label(x)}};`);
    for (const y of niceTicks(box.min[1], box.max[1]))
      out.push(`\\node[left, xshift=-4pt, text=ffdmuted, font=\\footnotesize] at (${n(box.min[0])},${n(y)}) {${label(y)}};`);
  }
  if (options.title !== undefined)
    out.push(`\\node[above, yshift=6pt] at (${n((box.min[0] + box.max[0]) / 2)},${n(box.max[1])}) {${escapeLatex(options.title)}};`);
  out.push('\\end{tikzpicture}');
  return joinLines(out);
}
