/** The one-to-one bound on the control displacements, in words (thesis Theorem 17; Lee et al. 1996; Choi & Lee). */
import { displacementBound, type Lattice } from '../../../core';
import { CATALOGUES, language, localiseNumberText, t, type MessageKey } from '../../../i18n';
import { coord } from '../../a11y/labels';

/**
 * The core's reasons why the bound does not apply and its sources (src/core/check/bound.ts), as the English catalogue
 * words them; `{name}` stands for a value the core puts in (an axis, a degree, a knot kind).
 */
const REASONS: readonly MessageKey[] = [
  'editor.bound.reason.bernstein',
  'editor.bound.reason.weights',
  'editor.bound.reason.degree',
  'editor.bound.reason.knots',
  'editor.bound.reason.spacing',
  'editor.bound.source.lee',
  'editor.bound.source.choi',
];

/** The knot kinds a reason names, by the words the Lattice panel shows for them. */
const KNOT_KIND: Readonly<Record<string, MessageKey>> = {
  clamped: 'editor.lattice.knots.clamped',
  uniform: 'editor.lattice.knots.uniform',
  explicit: 'editor.lattice.knots.explicit',
};

/** A text of the core's in the page's language: the catalogue message whose English pattern it matches, else itself. */
function coreText(text: string): string {
  if (language() === 'en') return text;
  for (const key of REASONS) {
    const names: string[] = [];
    const source = (CATALOGUES.en[key] as string)
      .split(/(\{[a-z]+\})/)
      .map((part) => {
        const name = /^\{([a-z]+)\}$/.exec(part)?.[1];
        if (!name) return part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
        names.push(name);
        return '(.+?)';
      })
      .join('');
    const m = new RegExp(`^${source}$`).exec(text);
    if (!m) continue;
    const params: Record<string, string> = {};
    names.forEach((n, i) => (params[n] = n === 'kind' && KNOT_KIND[m[i + 1]] ? t(KNOT_KIND[m[i + 1]]) : localiseNumberText(m[i + 1], language())));
    return t(key, params);
  }
  return text;
}

/** One sentence from src/core/check's displacementBound: the largest |ΔP|∞ and what the bound says, if it applies. */
export function controlBoundText(l: Lattice): string {
  const r = displacementBound(l);
  const lang = language();
  const max = localiseNumberText(coord(r.maxDisplacement.value), lang);
  if (!r.applicable || r.bound === null) return t('editor.bound.notApplicable', { max, reason: coreText(r.reason) });
  const bound = localiseNumberText(coord(r.bound), lang);
  return r.holds
    ? t('editor.bound.holds', { max, relation: r.inclusive ? '≤' : '<', bound, source: coreText(r.source) })
    : t('editor.bound.exceeded', { max, bound });
}
