/**
 * The catalogues (src/i18n/messages): every language has every key of the English one with the same placeholders and
 * its own plural forms; every key is used; every rule of an FfdError has a `rule.*` message, so an error reads in
 * the language of the page and the CLI.
 */
import { readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CATALOGUES, LANGUAGES, placeholders, type MessageKey } from '../../src/i18n';
import { matchRule } from '../../src/i18n/errors';
import { ffdErrorRules, literals, ROOT, sourceFiles } from './source-scan';

const EN_KEYS = Object.keys(CATALOGUES.en).sort() as MessageKey[];
const CATALOGUE_DIR = join(ROOT, 'src/i18n/messages');
const BOUND_SOURCE = join(ROOT, 'src/core/check/bound.ts');

describe('message catalogues', () => {
  it('the English catalogue has messages', () => {
    expect(EN_KEYS.length).toBeGreaterThan(0);
  });

  for (const lang of LANGUAGES) {
    it(`${lang} has exactly the keys of the English catalogue`, () => {
      expect(Object.keys(CATALOGUES[lang]).sort()).toEqual(EN_KEYS);
    });

    it(`${lang} uses each message's placeholders, no more and no fewer`, () => {
      const wrong = EN_KEYS.filter((k) => placeholders(CATALOGUES[lang][k]).join() !== placeholders(CATALOGUES.en[k]).join());
      expect(wrong.map((k) => `${k}: ${placeholders(CATALOGUES[lang][k]).join()} ≠ ${placeholders(CATALOGUES.en[k]).join()}`)).toEqual([]);
    });

    it(`${lang}'s plural messages have exactly the language's plural forms and count with {count}`, () => {
      const categories = new Intl.PluralRules(lang).resolvedOptions().pluralCategories.slice().sort();
      const plural = EN_KEYS.filter((k) => typeof CATALOGUES[lang][k] !== 'string');
      for (const k of plural) {
        expect(Object.keys(CATALOGUES[lang][k]).sort(), `${lang} ${k}`).toEqual(categories);
        expect(typeof CATALOGUES.en[k], `${k} is plural in en too`).toBe('object');
      }
      for (const k of EN_KEYS.filter((k) => typeof CATALOGUES.en[k] !== 'string')) {
        expect(typeof CATALOGUES[lang][k], `${lang} ${k} is plural`).toBe('object');
      }
    });

    it(`${lang} has no empty message and no stray white space at either end`, () => {
      for (const k of EN_KEYS) {
        const m = CATALOGUES[lang][k];
        for (const form of typeof m === 'string' ? [m] : Object.values(m)) {
          expect(form.length, `${lang} ${k}`).toBeGreaterThan(0);
          expect(form, `${lang} ${k}`).toBe(form.trim());
        }
      }
    });
  }

  it('every key is used: it appears as a string literal outside the catalogues (rule.* keys: each matches a rule; gpu.* keys: a reason of src/gpu; bound.* keys: a text of core/check/bound.ts; phrase.* keys: a text of src/core)', () => {
    const used = new Set<string>();
    for (const f of sourceFiles(join(ROOT, 'src')).filter((f) => !f.startsWith(CATALOGUE_DIR)))
      for (const l of literals(f)) used.add(l.text);
    const matched = new Set<string>();
    for (const f of sourceFiles(join(ROOT, 'src')))
      for (const r of ffdErrorRules(f)) for (const text of r.texts ?? []) {
        const m = matchRule(text);
        if (m) matched.add(m.key);
      }
    // gpu.* keys are the GPU host's reasons read as patterns: each matches a text written in src/gpu.
    for (const f of sourceFiles(join(ROOT, 'src/gpu')))
      for (const l of literals(f)) {
        const m = matchRule(l.text.replace(/\{\}/g, '1'), 'gpu.');
        if (m) matched.add(m.key);
      }
    // bound.* keys are the displacement bound's reasons and sources read as patterns: each matches a text of its report.
    for (const l of literals(BOUND_SOURCE)) {
      const m = matchRule(l.text.replace(/\{\}/g, '1'), 'bound.');
      if (m) matched.add(m.key);
    }
    // phrase.* keys are the phrases the core builds (claims, reasons, descriptions): each matches a text of src/core.
    for (const f of sourceFiles(join(ROOT, 'src/core')))
      for (const l of literals(f)) {
        const m = matchRule(l.text.replace(/\{\}/g, '1'), 'phrase.');
        if (m) matched.add(m.key);
      }
    const pattern = (k: string) => ['rule.', 'gpu.', 'bound.', 'phrase.'].some((family) => k.startsWith(family));
    const unused = EN_KEYS.filter((k) => (pattern(k) ? !matched.has(k) : !used.has(k)));
    expect(unused).toEqual([]);
  });

  it('every FfdError rule written in src/ has a rule.* message (so it reads in every language)', () => {
    const missing: string[] = [];
    for (const f of sourceFiles(join(ROOT, 'src')))
      for (const r of ffdErrorRules(f)) for (const text of r.texts ?? []) if (!matchRule(text)) missing.push(`${r.file}:${r.line} ${JSON.stringify(text)}`);
    expect(missing).toEqual([]);
  });

  it('the catalogues are the only files that hold messages: one folder per language, the same files as English, each with the keys of its English file', async () => {
    const files = (lang: string) => sourceFiles(join(CATALOGUE_DIR, lang)).map((f) => relative(join(CATALOGUE_DIR, lang), f)).sort();
    const all = sourceFiles(CATALOGUE_DIR).map((f) => relative(CATALOGUE_DIR, f).split(/[\\/]/)[0]);
    expect([...new Set(all)].sort()).toEqual([...LANGUAGES].sort());
    const families = files('en').filter((f) => f !== 'index.ts');
    expect(families.length).toBeGreaterThan(1);
    for (const l of LANGUAGES) {
      expect(files(l), l).toEqual(files('en'));
      expect(readFileSync(join(CATALOGUE_DIR, l, 'index.ts'), 'utf8')).toContain(`export const ${l}`);
      let keys = 0;
      for (const f of families) {
        const en = Object.values(await import(`../../src/i18n/messages/en/${f.replace(/\.ts$/, '')}`))[0] as object;
        const mine = Object.values(await import(`../../src/i18n/messages/${l}/${f.replace(/\.ts$/, '')}`))[0] as object;
        expect(Object.keys(mine).sort(), `${l}/${f}`).toEqual(Object.keys(en).sort());
        keys += Object.keys(mine).length;
      }
      // The family files hold the whole catalogue, each key once.
      expect(keys, l).toBe(EN_KEYS.length);
    }
  });
});
