/**
 * The figure exports' words and decimal separator in the language in effect (docs/architecture.md#languages): the
 * FigureTextOptions the page and the CLI pass to exportFigure, exportGnuplot and exportBundle. The English words are
 * the core's own (FIGURE_LABELS), so an English export is the library's output unchanged.
 */
import type { FigureTextOptions } from '../core/io/export-figure';
import { language, t } from './index';
import { formatNumber } from './number';

/** The language's decimal separator: ',' where it writes 0,5. */
export function decimalSeparator(): '.' | ',' {
  return formatNumber(0.5, language()).charAt(1) === ',' ? ',' : '.';
}

export function figureWords(): FigureTextOptions {
  return {
    labels: {
      undeformed: t('figure.undeformed'),
      surface: t('figure.surface'),
      control: t('figure.control'),
      points: t('figure.points'),
      moves: t('figure.moves'),
      pointAt: t('figure.pointAt'),
    },
    decimal: decimalSeparator(),
  };
}
