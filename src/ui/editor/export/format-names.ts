/**
 * The names the page shows for the core's export formats, in the page's language. The core's format table
 * (src/core/io/formats.ts) keeps its English labels: the CLI lists them and they name the formats in the files; names
 * that are words rather than format names are translated here (the lattice file formats' names:
 * src/i18n/lattice-file-names.ts).
 */
import type { ExportFormat, ValueFormat } from '../../../core';
import { t, type MessageKey } from '../../../i18n';

/** The message of an export format whose label is a word ("Text", "Table"); null for names (CSV, LaTeX, TikZ …). */
function formatNameKey(id: ExportFormat['id']): MessageKey | null {
  if (id === 'text') return 'editor.format.text';
  if (id === 'table') return 'editor.format.table';
  return null;
}

/** The table formats with a button of their own in the Files panel (the thesis's FFD1 offers these two). */
export type QuickTableFormat = Extract<ValueFormat, 'latex' | 'csv'>;

/** What the quick table buttons' titles say (the core's descriptions, in the page's language). */
const QUICK_DESCRIPTION: Record<QuickTableFormat, MessageKey> = { latex: 'editor.format.latex.description', csv: 'editor.format.csv.description' };

/** An export format's name as the page shows it. */
export function formatName(f: ExportFormat): string {
  const key = formatNameKey(f.id);
  return key ? t(key) : f.label;
}

/** A quick table format's one-line description (its button's title). */
export function quickDescription(id: QuickTableFormat): string {
  return t(QUICK_DESCRIPTION[id]);
}
