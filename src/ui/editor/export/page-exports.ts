/**
 * The editor's export files, through the same functions as the CLI and named and typed by the core's format table
 * (src/core/io/formats.ts): the displacement table of the side the table shows in any value format (the bytes of
 * `ffd eval --output displacements --format <id>` for the same scene, evaluator and grid), and the figure of the
 * primary pane in any figure format. Files are always f64: a grid the page drew from the GPU (f32, whose values
 * stay on the GPU) is evaluated again on the CPU for the file.
 */
import { figureWords } from '../../../i18n/figure-words';
import {
  DECIMAL_COMMA_FORMATS,
  deformedControlPoints,
  evaluateGrid,
  exportFigure,
  exportFileName,
  exportFormat,
  exportValues,
  surfaceValues,
  type FigureFormat,
  type ValueFormat,
} from '../../../core';
import { hasSurface, type FrameModel } from '../compute/frame-model';
import { CATALOGUES, language, render, t, type MessageKey, type Params } from '../../../i18n';
import { formatName } from './format-names';

export interface ExportFile {
  readonly filename: string;
  readonly text: string;
  readonly mime: string;
  /** What the status line says once it is downloaded. */
  readonly message: string;
}

/** The thesis's name of the displacement matrix (FFD1's "Posuny" export). */
const MATRIX_NAME = 'Posuny';

/**
 * A file name stem from the scene's name: ASCII word characters, dots and dashes, at most 60; letters with
 * diacritics keep their base letter ("Křivka" → "krivka").
 */
export function fileStem(name: string | undefined): string {
  const s = (name ?? 'ffd-lab-scene').normalize('NFKD').replace(/\p{M}+/gu, '').replace(/[^\w.-]+/g, '-').replace(/^-+|-+$/g, '').toLowerCase();
  return s.slice(0, 60) || 'ffd-lab-scene';
}

/** The figure of the primary pane in format `id`; null when it has no surface. */
export function figureFile(id: FigureFormat, model: FrameModel | null, name: string | undefined): ExportFile | null {
  const side = model?.sides[0];
  if (!model || !side || !hasSurface(side) || !side.lattice) return null;
  const l = side.lattice;
  const surface = side.key === 'webgpu' || !side.surface ? evaluateGrid(l, model.counts, { method: 'fast' }) : side.surface;
  const fig = { size: [...l.size], base: l.base, control: deformedControlPoints(l), counts: model.counts, surface, displacements: l.displacements };
  const f = exportFormat(id);
  const text = exportFigure(fig, { ...figureWords(), format: id, title: name ?? 'FFD Lab', terminal: 'pngcairo', output: 'ffd-figure.png' });
  return { filename: exportFileName(`${fileStem(name)}-figure`, id), text, mime: f.mime, message: t('editor.export.figure', { format: formatName(f) }) };
}

/**
 * The displacement table of side `sideIndex` in value format `id`; null when that side has no surface.
 * `decimal`: the separator of the formats that take one (the others always write '.').
 */
export function tableFile(id: ValueFormat, model: FrameModel | null, sideIndex: number, name: string | undefined, decimal: '.' | ','): ExportFile | null {
  const side = model?.sides[sideIndex];
  if (!model || !side?.lattice || !hasSurface(side)) return null;
  const gpu = side.key === 'webgpu';
  // Formats written for people (those that take a decimal comma: text, tables, LaTeX) follow the page's language;
  // the others (CSV, Matlab) are machine formats, in English whatever the page's language.
  const lang = DECIMAL_COMMA_FORMATS.includes(id) ? language() : 'en';
  const inLang = (key: MessageKey, params?: Params) => render(lang, CATALOGUES[lang][key], params);
  const label = gpu ? inLang('editor.export.gpuSide') : lang === 'en' ? side.fileLabel : side.label;
  const f = exportFormat(id);
  const grid = surfaceValues(side.lattice, model.counts, gpu ? 'fast' : side.method);
  const text = exportValues(grid, {
    format: id,
    output: 'displacements',
    decimal: DECIMAL_COMMA_FORMATS.includes(id) ? decimal : '.',
    title: f.options.includes('title') ? inLang('editor.export.tableTitle', { name: name ?? inLang('editor.export.untitled'), side: label, counts: model.counts.join('x') }) : undefined,
    name: f.options.includes('name') ? MATRIX_NAME : undefined,
  });
  return { filename: exportFileName(`${fileStem(name)}-displacements`, id), text, mime: f.mime, message: t('editor.export.table', { format: formatName(f), side: gpu ? t('editor.export.gpuSide') : side.label }) };
}
