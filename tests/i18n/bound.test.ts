/**
 * The displacement bound's texts in both languages (src/i18n/errors.ts, family bound.*): each bound.* pattern
 * matches a text core/check/bound.ts writes, and every reason the core gives for an inapplicable bound, and every
 * source it names, reads in English exactly as the core wrote it and in Czech wholly in Czech.
 */
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { createLattice, displacementBound, type Lattice } from '../../src/core';
import { CATALOGUES, setLanguage, type MessageKey } from '../../src/i18n';
import { boundText, matchRule } from '../../src/i18n/errors';
import { englishIn } from './english-words';
import { literals, ROOT } from './source-scan';

afterEach(() => setLanguage('en'));

/** One lattice per reason the core gives for an inapplicable bound (2D and 3D), and the two the bound applies to. */
function lattices(): Lattice[] {
  const nurbs = createLattice({ dim: 2, size: [4, 4], degree: [3, 3], basis: 'nurbs', knots: 'uniform' });
  nurbs.weights![5] = 2;
  const skew = createLattice({ dim: 2, size: [4, 4], degree: [3, 3], basis: 'bspline', knots: 'uniform' });
  skew.base[2] += 0.1;
  return [
    createLattice({ dim: 3, size: [4, 4, 4], degree: [3, 3, 3], basis: 'bernstein' }),
    nurbs,
    createLattice({ dim: 3, size: [4, 4, 4], degree: [3, 2, 3], basis: 'bspline', knots: 'uniform' }),
    createLattice({ dim: 2, size: [5, 5], degree: [3, 3], basis: 'bspline', knots: 'clamped' }),
    skew,
    createLattice({ dim: 2, size: [5, 5], degree: [3, 3], basis: 'bspline', knots: 'uniform' }),
    createLattice({ dim: 3, size: [5, 5, 5], degree: [3, 3, 3], basis: 'bspline', knots: 'uniform' }),
  ];
}

/** The texts of the reports a page shows: the reason of an inapplicable bound, the source of an applicable one. */
function shownTexts(): string[] {
  return lattices().map((l) => displacementBound(l)).map((r) => (r.applicable ? r.source : r.reason));
}

describe('the displacement bound in both languages (bound.*)', () => {
  it('each bound.* pattern matches a text of core/check/bound.ts (a ${…} reads "1")', () => {
    const keys = (Object.keys(CATALOGUES.en) as MessageKey[]).filter((k) => k.startsWith('bound.'));
    const matched = new Set(literals(join(ROOT, 'src/core/check/bound.ts')).map((l) => matchRule(l.text.replace(/\{\}/g, '1'), 'bound.')?.key));
    expect(keys.length).toBe(9);
    expect(keys.filter((k) => !matched.has(k))).toEqual([]);
  });

  it('every reason and source the core gives has its pattern, one each', () => {
    const texts = shownTexts();
    const keys = texts.map((text) => matchRule(text, 'bound.')?.key);
    expect(keys).toEqual(['bound.reason.bernstein', 'bound.reason.weights', 'bound.reason.degree', 'bound.reason.knots', 'bound.reason.spacing', 'bound.source.lee', 'bound.source.choi']);
  });

  it('reads in English exactly as the core wrote it', () => {
    for (const text of shownTexts()) expect(boundText(text)).toBe(text);
  });

  it('reads wholly in Czech: the knot kind in words, K₃ with the decimal comma', () => {
    setLanguage('cs');
    const cs = shownTexts().map(boundText);
    for (const text of cs) expect(englishIn(text), text).toEqual([]);
    expect(cs[3]).toBe('mez platí pro uniformní B-spline (všechny uzlové intervaly stejné); otevřený uzlový vektor osy u takový není');
    expect(cs[6]).toBe('Choi, Lee, Graphical Models 62 (2000) 411–427, K₃ = 2,479472335');
  });
});
