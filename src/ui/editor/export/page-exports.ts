/**
 * The page's export files: the displacement table (LaTeX, CSV, Matlab) and the figure (Gnuplot, TikZ, SVG) of the
 * primary pane, through the same functions as the CLI. Tables are always f64: a grid the page drew from the GPU
 * (f32) or as deformed − undeformed is evaluated again on the CPU for the file.
 */
import { deformedControlPoints, evaluateGrid } from '../../../core';
import type { FrameModel } from '../compute/frame-model';
import { csvTable, gnuplotFigure, latexTable, matlabTable, svgFigure, tikzFigure, type TableData } from './table-text';

export type FigureKind = 'gnuplot' | 'tikz' | 'svg';
export type TableKind = 'latex' | 'csv' | 'matlab';

export interface ExportFile {
  readonly filename: string;
  readonly text: string;
  readonly mime: string;
  /** What the status line says once it is downloaded. */
  readonly message: string;
}

/**
 * A file name stem from the scene's name: ASCII word characters, dots and dashes, at most 60; letters with
 * diacritics keep their base letter ("Křivka" → "krivka").
 */
export function fileStem(name: string | undefined): string {
  const s = (name ?? 'ffd-lab-scene').normalize('NFKD').replace(/\p{M}+/gu, '').replace(/[^\w.-]+/g, '-').replace(/^-+|-+$/g, '').toLowerCase();
  return s.slice(0, 60) || 'ffd-lab-scene';
}

/** The figure of the primary pane; null when it has no surface. */
export function figureFile(kind: FigureKind, model: FrameModel | null, name: string | undefined): ExportFile | null {
  const side = model?.sides[0];
  if (!model || !side?.surface || !side.lattice) return null;
  const l = side.lattice;
  const fig = { size: [...l.size], base: l.base, control: deformedControlPoints(l), counts: model.counts, surface: side.surface, displacements: l.displacements };
  const title = name ?? 'FFD Lab';
  const stem = `${fileStem(name)}-figure`;
  const message = `Figure exported (${kind}).`;
  if (kind === 'gnuplot') return { filename: `${stem}.gp`, text: gnuplotFigure(fig, title), mime: 'text/plain', message };
  if (kind === 'tikz') return { filename: `${stem}.tex`, text: tikzFigure(fig, title), mime: 'application/x-tex', message };
  return { filename: `${stem}.svg`, text: svgFigure(fig, title), mime: 'image/svg+xml', message };
}

/**
 * The displacement table of side `sideIndex` as shown (`shown`: the table panel's data); null when there is none.
 * `decimal`: the decimal separator of LaTeX cells.
 */
export function tableFile(
  kind: TableKind,
  model: FrameModel | null,
  shown: (TableData & { label: string }) | null,
  sideIndex: number,
  name: string | undefined,
  decimal: Parameters<typeof latexTable>[1],
): ExportFile | null {
  const side = model?.sides[sideIndex];
  if (!shown || !side?.lattice || !model) return null;
  const method = side.key === 'webgpu' ? 'fast' : side.method;
  const counts = model.counts;
  const d = {
    label: side.key === 'webgpu' ? 'separable, CPU f64' : shown.label,
    counts,
    deformed: side.key === 'webgpu' ? evaluateGrid(side.lattice, counts, { method }) : shown.deformed,
    displacement: evaluateGrid(side.lattice, counts, { method, output: 'displacement' }),
  };
  const stem = `${fileStem(name)}-displacements`;
  const message = `Displacement table exported as ${kind === 'latex' ? 'LaTeX' : kind === 'csv' ? 'CSV' : 'Matlab'} (${d.label}).`;
  if (kind === 'latex') {
    const caption = `${name ?? 'FFD Lab scene'} — ${d.label}, ${d.counts.join('x')} surface points`;
    return { filename: `${stem}.tex`, text: latexTable(d, decimal, caption), mime: 'application/x-tex', message };
  }
  if (kind === 'csv') return { filename: `${stem}.csv`, text: csvTable(d), mime: 'text/csv', message };
  return { filename: `${stem}.m`, text: matlabTable(d), mime: 'text/plain', message };
}
