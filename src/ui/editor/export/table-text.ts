/**
 * The page's exports, on top of the core's export functions (src/core/io/export-*.ts): the displacement table
 * (thesis tables 3.1/3.2) as LaTeX in the thesis's form and as the `ffd eval` CSV, the surface displacements as a
 * Matlab matrix, and the figure as a Gnuplot script, TikZ picture or SVG. `tableCell` is the HTML table's cell.
 */
import {
  exportDisplacementTableLatex,
  exportGnuplot,
  exportGridCsv,
  exportMatlab,
  exportSvgFigure,
  exportTikz,
  formatFixed,
  type FigureData,
} from '../../../core';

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

/** The thesis's LaTeX table ("Posuny" button of FFD1): `array` of "dx;dy" cells in `equation*`. */
export function latexTable(t: TableData, decimal: '.' | ',', caption: string): string {
  return exportDisplacementTableLatex(t.displacement, t.counts, 2, {
    decimal,
    caption,
    comment: 'FFD Lab displacement table: row a = u-sample a/(n_u - 1), column b = v-sample b/(n_v - 1); cells dx;dy rounded half away from zero',
  });
}

/** CSV `a,b,u,v,x,y,dx,dy` (the `ffd eval` layout), full precision. */
export function csvTable(t: TableData): string {
  return exportGridCsv(t.deformed, t.displacement, t.counts);
}

/** The surface displacements as the Matlab matrix `Posuny = [dx dy; …]` (one row per sample). */
export function matlabTable(t: TableData): string {
  return exportMatlab('Posuny', t.displacement, 2, { comment: `FFD Lab: surface displacements, ${t.counts.join('x')} samples, row a*${t.counts[1]} + b` });
}

export function gnuplotFigure(fig: FigureData, title: string): string {
  return exportGnuplot(fig, { title, terminal: 'pngcairo', output: 'ffd-figure.png' }).script;
}

export function tikzFigure(fig: FigureData, title: string): string {
  return exportTikz(fig, { title });
}

export function svgFigure(fig: FigureData, title: string): string {
  return exportSvgFigure(fig, { title });
}
