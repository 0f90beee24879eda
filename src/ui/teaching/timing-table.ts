/**
 * The timing panel's table — tables 3.3–3.5 of the thesis beside this browser's runs — and its CSV and LaTeX
 * exports, written by the core's CSV and LaTeX writers. Pure (no DOM).
 */
import { escapeLatex, exportCsv, formatSignificant, latexTabularLines, median } from '../../core';
import { t, type MessageKey } from '../../i18n';
import { local } from './math';

/** Median, min and max of the runs of one cell, in ms. */
export interface TimingSpread {
  median: number;
  min: number;
  max: number;
}

export interface TimingRow {
  density: number;
  points: number;
  thesisDeboorMs: number | null;
  thesisBernsteinMs: number | null;
  /** method → median ms, min, max (null until measured). */
  ours: Record<string, TimingSpread | null>;
}

/** The methods' names as the page and the LaTeX table show them (the CSV keeps the method ids). */
const METHOD_NAME: Record<string, MessageKey> = { deboor: 'theory.timing.method.deboor', bernstein: 'theory.timing.method.bernstein', fast: 'theory.timing.method.fast', gpu: 'theory.timing.method.gpu' };

/** A method's name in the language in effect (an unknown id as it is). */
export function methodName(method: string): string {
  const key = METHOD_NAME[method];
  return key ? t(key) : method;
}

/** Milliseconds as the page's table and the LaTeX export print them: 3 significant digits (one format for every cell). */
export function msText(x: number): string {
  return formatSignificant(x, 3);
}

/** Median, min and max of a list of times (at least one). */
export function timingSpread(xs: readonly number[]): TimingSpread {
  return { median: median(xs), min: Math.min(...xs), max: Math.max(...xs) };
}

/** The timing table as CSV (one row per density / grid, median and spread per method; 6 significant digits). */
export function timingCsv(rows: readonly TimingRow[], methods: readonly string[]): string {
  const head = ['density', 'points', 'thesis_deboor_ms', 'thesis_bernstein_ms', ...methods.flatMap((m) => [`${m}_median_ms`, `${m}_min_ms`, `${m}_max_ms`])];
  const cell = (x: number | null | undefined): number | string => (x === null || x === undefined ? '' : +x.toPrecision(6));
  return exportCsv(
    head,
    rows.map((r) => [r.density, r.points, cell(r.thesisDeboorMs), cell(r.thesisBernsteinMs), ...methods.flatMap((m) => [cell(r.ours[m]?.median), cell(r.ours[m]?.min), cell(r.ours[m]?.max)])]),
  );
}

/**
 * The timing table as a LaTeX booktabs tabular (medians in ms, 3 significant digits; thesis columns beside ours), its
 * headings and decimal separator in the language in effect.
 */
export function timingLatex(rows: readonly TimingRow[], methods: readonly string[]): string {
  const cell = (x: number | null | undefined): string => (x === null || x === undefined ? '--' : local(msText(x)));
  const lines = latexTabularLines({
    columns: `rr${'r'.repeat(2 + methods.length)}`,
    rules: 'booktabs',
    header: ['H', t('theory.timing.points'), t('theory.timing.thesisDeboor'), t('theory.timing.thesisBernstein'), ...methods.map((m) => escapeLatex(methodName(m)))],
    rows: rows.map((r) => [String(r.density), String(r.points), cell(r.thesisDeboorMs), cell(r.thesisBernsteinMs), ...methods.map((m) => cell(r.ours[m]?.median))]),
  });
  return lines.join('\n') + '\n';
}
