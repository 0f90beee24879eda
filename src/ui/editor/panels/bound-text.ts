/** The one-to-one bound on the control displacements, in words (thesis Theorem 17; Lee et al. 1996; Choi & Lee). */
import { displacementBound, type Lattice } from '../../../core';
import { language, localiseNumberText, t } from '../../../i18n';
import { boundText } from '../../../i18n/errors';
import { coord } from '../../a11y/labels';

/** One sentence from src/core/check's displacementBound: the largest |ΔP|∞ and what the bound says, if it applies. */
export function controlBoundText(l: Lattice): string {
  const r = displacementBound(l);
  const lang = language();
  const max = localiseNumberText(coord(r.maxDisplacement.value), lang);
  if (!r.applicable || r.bound === null) return t('editor.bound.notApplicable', { max, reason: boundText(r.reason) });
  const bound = localiseNumberText(coord(r.bound), lang);
  return r.holds
    ? t('editor.bound.holds', { max, relation: r.inclusive ? '≤' : '<', bound, source: boundText(r.source) })
    : t('editor.bound.exceeded', { max, bound });
}
