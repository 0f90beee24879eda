/**
 * The phrases the core builds in English words, read wholly in Czech (src/i18n/errors.ts, phrase.* and the value
 * words): the scene limits' owner, a control point's description in a symmetry error, SU2 contexts, the `ffd
 * inverse` report's claims, conflict reasons and locks; lists of decimals separated by "; " and control-point indices
 * "[1; 1]" in Czech. English stays as the core writes it.
 */
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { applyDirectManipulation, createLattice, directManipulationSolver, EDITOR_SCENE_LIMITS, FfdError, PAGE_3D_SCENE_LIMITS, parseScene, readSu2 } from '../../src/core';
import { CATALOGUES, localiseNumberText, setLanguage, type MessageKey } from '../../src/i18n';
import { errorMessage, matchRule, phraseText } from '../../src/i18n/errors';
import { ffd } from '../util/ffd';
import { englishIn } from './english-words';
import { literals, ROOT, sourceFiles } from './source-scan';

afterEach(() => setLanguage('en'));

function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error('expected an error');
}

/** The error's message in English and in Czech. */
function messages(f: () => unknown): { en: string; cs: string } {
  const e = thrown(f);
  expect(e).toBeInstanceOf(FfdError);
  const en = errorMessage(e);
  setLanguage('cs');
  const cs = errorMessage(e);
  setLanguage('en');
  expect(en).toBe((e as Error).message);
  return { en, cs };
}

describe("the core's phrases in Czech", () => {
  it('each phrase.* pattern matches a text of src/core (a ${…} reads "1")', () => {
    const keys = (Object.keys(CATALOGUES.en) as MessageKey[]).filter((k) => k.startsWith('phrase.'));
    const matched = new Set<string>();
    for (const f of sourceFiles(join(ROOT, 'src/core')))
      for (const l of literals(f)) {
        const m = matchRule(l.text.replace(/\{\}/g, '1'), 'phrase.');
        if (m) matched.add(m.key);
      }
    expect(keys.filter((k) => !matched.has(k))).toEqual([]);
  });

  it("the scene limits' owner: the page's 2D editor and 3D section", () => {
    const editor = messages(() => parseScene('{"format":"ffd-lab-scene","version":1,"dim":2,"size":[100,4]}', EDITOR_SCENE_LIMITS));
    expect(editor.en).toBe("scene.size[0] must be at most 64 for the page's 2D editor (got 100)");
    expect(editor.cs).toBe('scene.size[0] musí být nejvýše 64 pro 2D editor stránky (zadáno 100)');
    const three = messages(() => parseScene('{"format":"ffd-lab-scene","version":1,"dim":2,"size":[4,4]}', PAGE_3D_SCENE_LIMITS));
    expect(three.en).toBe("scene.dim must be 3 for the page's 3D section (got 2)");
    expect(three.cs).toBe('scene.dim musí být 3 pro kartu 3D stránky (zadáno 2)');
    for (const m of [editor, three]) expect(englishIn(m.cs.replace(/^scene\.\w+(\[\d\])? /, ''))).toEqual([]);
  });

  it("a symmetry error's control point: its index and position in the thesis's notation", () => {
    const l = createLattice({ dim: 2, size: [4, 4] });
    const m = messages(() => applyDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.1, 0] }], { symmetry: { axis: 'x', at: 0.3 } }));
    expect(m.en).toMatch(/^symmetry needs a lattice symmetric about the plane: control point \[0,0\] at \(0, 0\) has no mirror image/);
    expect(m.cs).toMatch(/^symmetry potřebuje mřížku souměrnou podle roviny: řídicí bod \[0; 0\] v bodě \[0; 0\] nemá mezi řídicími body zrcadlový obraz/);
    // The value is the mirror as the caller gave it (its data), the rest reads in Czech.
    expect(englishIn(m.cs.replace(/\(zadáno .*\)$/, ''))).toEqual([]);
  });

  it('an SU2 file: which corner of which box', () => {
    const text = 'NDIME= 3\nFFD_NBOX= 1\nFFD_NLEVEL= 1\nFFD_TAG= BOX\nFFD_LEVEL= 0\nFFD_DEGREE_I= 1\nFFD_DEGREE_J= 1\nFFD_DEGREE_K= 1\nFFD_BLENDING= BEZIER\nFFD_PARENTS= 0\nFFD_CHILDREN= 0\nFFD_CORNER_POINTS= 8\n0 0 0\n';
    const m = messages(() => readSu2(text, 'box.su2'));
    expect(m.en).toMatch(/corner 2 of 8 of box "BOX" \(x y z\)/);
    expect(m.cs).toMatch(/roh 2 z 8, box „BOX“ \(x y z\)/);
    // The value is what the file gave (its data, "end of file"), the rest reads in Czech.
    expect(englishIn(m.cs.replace(/^box\.su2 line \d+/, '').replace(/\(zadáno .*\)$/, ''))).toEqual([]);
  });

  it('a list of decimals is separated by "; " in Czech, a list of whole numbers keeps ", "', () => {
    expect(localiseNumberText('lengths (1.00, 2.00)', 'cs')).toBe('lengths (1,00; 2,00)');
    expect(localiseNumberText('(0.5, 2)', 'cs')).toBe('(0,5; 2)');
    expect(localiseNumberText('one of 1, 2, 4, 8', 'cs')).toBe('one of 1, 2, 4, 8');
    expect(localiseNumberText('(1.00, 2.00)', 'en')).toBe('(1.00, 2.00)');
  });

  it("the core's claims and conflict reasons: in English as written, in Czech wholly Czech", () => {
    const l = createLattice({ dim: 2, size: [4, 4] });
    const r = applyDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.3, 0.2] }, { at: [0.5, 0.5], by: [0.1, 0.2] }], { noFold: true });
    const texts = [r.fold!.claim, ...r.conflicts.map((c) => c.reason)];
    expect(texts.length).toBe(2);
    for (const text of texts) expect(phraseText(text)).toBe(text);
    setLanguage('cs');
    for (const text of texts) {
      expect(phraseText(text)).not.toBe(text);
      expect(englishIn(phraseText(text)), phraseText(text)).toEqual([]);
    }
    expect(phraseText(r.conflicts[0].reason)).toBe('tentýž bod (0,5; 0,5) má být posunut o různá posunutí; řešení nejmenších čtverců jej posune o jejich průměr');
  });

  it("a drag's certificate that examined only the moved cells: in Czech wholly Czech, the inner claim too", () => {
    const l = createLattice({ dim: 2, size: [16, 16], knots: 'uniform' });
    const solver = directManipulationSolver(l, { noFold: true });
    solver.solve([{ at: [0.5, 0.5], by: [0.3, 0.1] }]);
    const claim = solver.solve([{ at: [0.5, 0.5], by: [2.2, 0.4] }]).fold!.certified!.claim;
    expect(claim).toMatch(/^det J > 0 on the whole closed domain: .* \(the \d+ cells whose control points move examined; the others are the start's, certified\)$/);
    setLanguage('cs');
    const cs = phraseText(claim);
    expect(cs).toMatch(/^det J > 0 na celé uzavřené oblasti: .* \(prozkoumáno \d+ buněk, jejichž řídicí body se hýbou; ostatní jsou jako ve výchozím stavu, certifikované\)$/);
    expect(englishIn(cs), cs).toEqual([]);
  });

  it('ffd inverse --lang cs: locks, conflicts, claims and indices read in Czech; English unchanged', () => {
    const args = ['inverse', '--at', '0.5,0.5', '--by', '3,3', '--no-fold', '--lock', '1,1=x', '--lock', '2,2=y', '--limit', '0.1'];
    const en = ffd(args);
    expect(en.err).toContain('  locks: [1,1] along x; [2,2] along y\n');
    expect(en.err).toContain('(axis u)');
    const cs = ffd(['--lang', 'cs', ...args]);
    expect(cs.err).toContain('  zámky os: [1; 1] podél os x; [2; 2] podél os y\n');
    expect(cs.err).toMatch(/u řídicího bodu \[1; 1\]/);
    expect(cs.err).toMatch(/PŘEKROČEN u \d+ řídicích bodů: \[0; 0\] 0,\d+; \[0; 1\]/);
    expect(englishIn(cs.err.replace(/no-fold:/g, ''))).toEqual([]);
  });

  it('ffd inverse --lang cs: linearly dependent constraints', () => {
    const args = ['inverse', '--size', '7x7', '--basis', 'bspline', '--placement', 'greville', '--at', '0.35,0.5', '--by', '0.4,0.3', '--at', '0.6,0.5', '--by', '0,0', '--lock', 'x'];
    expect(ffd(args).err).toContain('these constraints are linearly dependent (rank 2 of 4 rows)');
    const cs = ffd(['--lang', 'cs', ...args]).err;
    expect(cs).toContain('zámky os: každý řídicí bod se posouvá jen podél os x');
    expect(cs).toContain('tyto podmínky jsou lineárně závislé (hodnost 2 z 4 řádků) a jejich cíle si odporují');
    expect(englishIn(cs)).toEqual([]);
  });

  it("ffd --lang cs: a bad number's reason and a no-fold claim that quotes the bound's reason and source", () => {
    const bad = ffd(['--lang', 'cs', 'eval', '--move', '1,1=,1']).err;
    expect(bad).toBe('ffd: --move: hodnota musí být 2 čísla oddělená čárkou (zadáno ",1"): "" musí být číslo (zadán prázdný text)\n');
    expect(ffd(['eval', '--move', '1,1=,1']).err).toContain('"" must be a number (got an empty text)');
    const args = ['inverse', '--size', '7x7', '--basis', 'bspline', '--knots', 'uniform', '--at', '0.5,0.5', '--by', '0.01,0', '--no-fold'];
    expect(ffd(args).err).toContain('spacing: uniform cubic B-spline lattice (2D): |ΔP|∞ ≤ 0.48 spacing is sufficient for a one-to-one map (Lee, Wolberg, Chwa, Shin, IEEE TVCG 2 (1996); thesis Theorem 17)');
    const cs = ffd(['--lang', 'cs', ...args]).err;
    expect(cs).toContain('kroku mřížky: mřížka uniformních kubických B-spline (2D): k prosté deformaci stačí |ΔP|∞ ≤ 0,48 kroku mřížky (Lee, Wolberg, Chwa, Shin, IEEE TVCG 2 (1996); věta 17 v práci)');
    expect(englishIn(cs.replace(/no-fold:/g, ''))).toEqual([]);
  });
});
