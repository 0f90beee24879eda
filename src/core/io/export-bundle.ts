/**
 * `ffd export all`: every file of a scene at once, named by the format table (formats.ts): the surface, its
 * displacement tables, the control points and the figure.
 */
import type { Lattice } from '../lattice/lattice';
import type { Method } from '../lattice/evaluate';
import { exportGridCsv } from './export-csv';
import { figureFromLattice, type FigureData, type FigureTextOptions } from './export-figure';
import { exportGnuplot, type GnuplotExport, type GnuplotTerminal } from './export-gnuplot';
import { exportMatlab } from './export-matlab';
import { exportSvgFigure } from './export-svg';
import { exportText, type DecimalSeparator } from './export-text';
import { exportTikz } from './export-tikz';
import { controlValues, describeGrid, exportValues, surfaceValues, type ValueGrid } from './export-values';
import { exportWorkEstimate, type ExportWorkEstimate, type GridExportFormat } from './export-cost';
import { exportFileName, type ValueFormat } from './formats';

export interface BundleOptions {
  readonly method?: Method;
  /** Decimals of the LaTeX tables (default 2) and matrices (default 4); CSV and .m stay full precision. */
  readonly digits?: number | null;
  /** Decimal separator of the LaTeX files. */
  readonly decimal?: DecimalSeparator;
  /** Caption of the tables, title of the figures. */
  readonly title?: string;
  /** \label key of the thesis table (the tabular/booktabs ones get -tabular/-booktabs appended). */
  readonly label?: string;
  /** Terminal of figure.gp. Default pngcairo (writes figure.png). */
  readonly terminal?: GnuplotTerminal;
  /** The words and the decimal separator of the figures (figure.gp, figure.tex, figure.svg); default English, '.'. */
  readonly figure?: FigureTextOptions;
}

/** One file of a bundle. */
export interface BundleFile {
  readonly name: string;
  readonly content: string;
}

interface BundleContext {
  readonly lattice: Lattice;
  readonly surface: ValueGrid;
  readonly control: ValueGrid;
  readonly fig: FigureData;
  readonly gnuplot: GnuplotExport;
  readonly options: BundleOptions;
}

/** The Matlab matrix of a grid's positions or displacements, full precision. */
function matlab(grid: ValueGrid, name: string, output: 'positions' | 'displacements'): string {
  return exportMatlab(name, output === 'positions' ? grid.positions : grid.displacements, grid.counts.length, {
    comment: `${describeGrid(grid, output)}, one point per row, full precision`,
  });
}

/** A displacement table of the surface; the tabular/booktabs labels get their style appended. */
function table(c: BundleContext, format: ValueFormat, suffix: string): string {
  const label = c.options.label === undefined ? undefined : c.options.label + suffix;
  return exportValues(c.surface, { digits: c.options.digits, decimal: c.options.decimal, format, output: 'displacements', title: c.options.title, label });
}

const BUNDLE: readonly { readonly stem: string; readonly format: GridExportFormat; readonly only2d?: true; readonly write: (c: BundleContext) => string }[] = [
  { stem: 'surface', format: 'csv', write: (c) => exportGridCsv(c.surface.positions, c.surface.displacements, c.surface.counts) },
  { stem: 'surface', format: 'text', write: (c) => exportText(c.surface.positions, c.lattice.dim) },
  { stem: 'surface', format: 'matlab', write: (c) => matlab(c.surface, 'S', 'positions') + matlab(c.surface, 'dS', 'displacements') },
  { stem: 'table', format: 'latex', write: (c) => table(c, 'latex', '') },
  { stem: 'table-tabular', format: 'latex-tabular', write: (c) => table(c, 'latex-tabular', '-tabular') },
  { stem: 'table-booktabs', format: 'latex-booktabs', write: (c) => table(c, 'latex-booktabs', '-booktabs') },
  { stem: 'control', format: 'csv', write: (c) => exportValues(c.control, { format: 'csv' }) },
  {
    stem: 'control',
    format: 'matlab',
    write: (c) =>
      exportMatlab('P0', c.lattice.base, c.lattice.dim, { comment: 'FFD Lab: undeformed control points, one point per row, full precision' }) +
      matlab(c.control, 'P', 'positions') +
      matlab(c.control, 'dP', 'displacements'),
  },
  { stem: 'control', format: 'pmatrix', write: (c) => exportValues(c.control, { digits: c.options.digits, decimal: c.options.decimal, format: 'pmatrix' }) },
  { stem: 'figure', format: 'gnuplot', write: (c) => c.gnuplot.script },
  { stem: 'figure', format: 'gnuplot-data', write: (c) => c.gnuplot.data ?? '' },
  { stem: 'figure', format: 'tikz', only2d: true, write: (c) => exportTikz(c.fig, { title: c.options.title, decimal: c.options.figure?.decimal }) },
  { stem: 'figure', format: 'svg', only2d: true, write: (c) => exportSvgFigure(c.fig, { ...c.options.figure, title: c.options.title }) },
];

/** The memory estimate of exportBundle on a grid of `counts` (every file is built whole, all held at once). */
export function bundleWorkEstimate(dim: 2 | 3, counts: readonly number[]): ExportWorkEstimate {
  const formats = BUNDLE.filter((f) => dim === 2 || !f.only2d).map((f) => f.format);
  return exportWorkEstimate(dim, counts, formats, true);
}

/** The names of the files exportBundle writes for a lattice of dimension dim, in order. */
export function bundleFileNames(dim: 2 | 3): string[] {
  return BUNDLE.filter((f) => dim === 2 || !f.only2d).map((f) => exportFileName(f.stem, f.format));
}

/**
 * Every export of a lattice sampled on `counts`: surface.csv, surface.txt, surface.m (S, dS), table.tex,
 * table-tabular.tex, table-booktabs.tex (surface displacements), control.csv, control.m (P0, P, dP), control.tex
 * (pmatrix of P), figure.gp + figure.dat (gnuplot reads figure.dat from its working directory), and for 2D
 * figure.tex (TikZ) and figure.svg. Allocates.
 */
export function exportBundle(lattice: Lattice, counts: readonly number[], options: BundleOptions = {}): BundleFile[] {
  const fig = figureFromLattice(lattice, counts, options.method);
  const dataFile = exportFileName('figure', 'gnuplot-data');
  const c: BundleContext = {
    lattice,
    surface: surfaceValues(lattice, counts, options.method),
    control: controlValues(lattice),
    fig,
    gnuplot: exportGnuplot(fig, { ...options.figure, inline: false, terminal: options.terminal ?? 'pngcairo', title: options.title, dataFile }),
    options,
  };
  return BUNDLE.filter((f) => lattice.dim === 2 || !f.only2d).map((f) => ({ name: exportFileName(f.stem, f.format), content: f.write(c) }));
}
