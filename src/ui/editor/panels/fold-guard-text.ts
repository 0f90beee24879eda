/**
 * The Direct guard's verdict in words (2D panel and the 3D tab): which test proved the drag fold-free and how much
 * of it was applied (core/manip/no-fold.ts; docs/mathematics.md#fold-free-direct-manipulation).
 */
import type { NoFoldReport } from '../../../core';
import { num, t } from '../../../i18n';

/** The test that proved the applied step, in a few words. */
function testName(f: NoFoldReport): string {
  if (f.test === 'certified-det-j') return t('editor.guard.certified');
  return /1\/K₃/.test(f.claim) ? t('editor.guard.boundChoi') : t('editor.guard.boundLee');
}

/** The percentage of the drag applied, as the panel prints it: "62 %" (never 100 % for a step that stopped). */
export function dragPercent(fraction: number): string {
  const p = Math.floor(fraction * 1000) / 10;
  return `${num(p, Number.isInteger(p) ? 0 : 1)} %`;
}

/**
 * One line: "the whole drag: certified fold-free (Bernstein det J)", "stopped at 62 % of the drag: certified
 * fold-free (Bernstein det J); beyond it the surface folds", or why the guard held the lattice still.
 */
export function foldGuardText(f: NoFoldReport): string {
  if (f.status === 'full') return t('editor.guard.whole', { test: testName(f) });
  if (f.status === 'start-not-proven')
    return t(f.stop?.verdict === 'undecided' ? 'editor.guard.heldUndecided' : 'editor.guard.heldFolded');
  const beyond = f.undecided ? t('editor.guard.beyondUndecided') : t('editor.guard.beyondFolds');
  return t('editor.guard.stopped', { percent: dragPercent(f.fraction), test: testName(f), beyond });
}
