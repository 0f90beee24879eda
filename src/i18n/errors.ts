/**
 * Error messages in the language in effect (docs/architecture.md#languages). The library's errors (FfdError) keep
 * their field, value and rule in English words — the keys scripts match on, the same in every language — and the
 * page and the CLI show them through `errorMessage`, which renders the rule in the language in effect.
 *
 * A rule is translated by matching it against the English catalogue's `rule.*` messages, read as patterns (each
 * `{name}` matches any text; the patterns with the most fixed text are tried first): the first that matches the
 * whole rule gives its words, and the captured values (counts, bounds, names) are put into the same message of the
 * language in effect, numbers in its notation. Two names say
 * more: `{count}` is the number the message's plural form agrees with (a whole number), and `{rule}` is a rule
 * inside the rule (an error that explains another: "…that the pins do not remove ({rule})"), translated in turn.
 * A rule no pattern matches stays in English: the catalogue test lists every rule of src/core and fails on one
 * without a pattern. The same matching words the GPU host's reasons (`gpu.*`) and the displacement bound's reasons
 * and sources (`bound.*`, src/core/check/bound.ts), each family its own set of patterns.
 */
import { formatValue } from '../core/errors';
import { render } from './catalogue';
import { CATALOGUES, language, t, type MessageKey } from './index';
import type { Language } from './languages';
import { decimalListSeparator, formatIndex, localiseNumberText } from './number';

interface Pattern {
  key: MessageKey;
  regex: RegExp;
  names: string[];
  /** The English text's length without its placeholders: patterns with more fixed words are tried first. */
  length: number;
}

/**
 * The translatable texts read as patterns: FfdError rules (`rule.*`), the GPU host's reasons (`gpu.*`), why the
 * displacement bound does (not) apply, with its source (`bound.*`), and the other phrases the core builds in
 * English words (`phrase.*`: certificate claims, conflict reasons, axis locks, a control point's description, a part
 * of a lattice file), which a rule or a report can hold. An error's value stays as given (it is data).
 */
export type PatternFamily = 'rule.' | 'gpu.' | 'bound.' | 'phrase.';
const patterns = new Map<PatternFamily, Pattern[]>();

/**
 * A phrase's placeholder: text whose parentheses pair up (two levels deep), so that "{why} ({source})" splits a
 * reason that holds "(2D)" from a source that holds "(1996)" where they really part.
 */
const BALANCED = '((?:[^()]|\\((?:[^()]|\\([^()]*\\))*\\))+?)';

function escape(text: string): string {
  return text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

/**
 * The English rule messages as whole-text patterns, the most fixed text first (the most specific wins: "must be 2 or
 * 3" before "must be {value}", though the latter's text is longer).
 */
function rulePatterns(family: PatternFamily): Pattern[] {
  const known = patterns.get(family);
  if (known) return known;
  const made = (Object.keys(CATALOGUES.en) as MessageKey[])
    .filter((k) => k.startsWith(family))
    .map((key) => {
      const message = CATALOGUES.en[key];
      const text = typeof message === 'string' ? message : message.other;
      const names: string[] = [];
      const source = text
        .split(/(\{[A-Za-z][A-Za-z0-9]*\})/)
        .map((part) => {
          const m = /^\{([A-Za-z][A-Za-z0-9]*)\}$/.exec(part);
          if (!m) return escape(part);
          names.push(m[1]);
          return family === 'phrase.' ? BALANCED : '([\\s\\S]+?)';
        })
        .join('');
      return { key, regex: new RegExp(`^${source}$`), names, length: text.replace(/\{[A-Za-z][A-Za-z0-9]*\}/g, '').length };
    })
    .sort((a, b) => b.length - a.length);
  patterns.set(family, made);
  return made;
}

/** The key of the family (`rule.*` unless named) whose English pattern matches the text, with the captured values, or null. */
export function matchRule(rule: string, family: PatternFamily = 'rule.'): { key: MessageKey; values: Record<string, string> } | null {
  for (const p of rulePatterns(family)) {
    const m = p.regex.exec(rule);
    if (!m) continue;
    const values: Record<string, string> = {};
    p.names.forEach((n, i) => (values[n] = m[i + 1]));
    return { key: p.key, values };
  }
  return null;
}

/**
 * The words a captured value of a name can be, each an English message equal to the core's word: a knot vector's
 * kind (`{knots}`, the core's KnotKind, as a bound reason names it), who sets a scene's limits (`{owner}`,
 * SceneLimits.owner of src/core/limits.ts).
 */
const VALUE_WORDS: Readonly<Record<string, readonly MessageKey[]>> = {
  knots: ['knotKind.clamped', 'knotKind.uniform', 'knotKind.explicit'],
  owner: ['limitsOwner.editor2d', 'limitsOwner.section3d'],
};

/** The families a captured value may be a text of: the core's phrases and the bound's reasons and sources. */
const INNER: readonly PatternFamily[] = ['phrase.', 'bound.'];

/**
 * A captured value in the language: a rule inside the rule translated in turn, a count as a number, a known word in
 * words, a control point's multi-index and a point's coordinates in the language's notation, a phrase of the core in
 * its words.
 */
function localiseValue(name: string, value: string, lang: Language, family: PatternFamily): string | number {
  const inner = name === 'rule' || name === 'reason' ? [family, ...INNER] : INNER;
  for (const f of inner) if (matchRule(value, f)) return translateRule(value, lang, f);
  if (name === 'rule' || name === 'reason') return value;
  if (name === 'count' && /^\d+$/.test(value)) return Number(value);
  const word = VALUE_WORDS[name]?.find((key) => CATALOGUES.en[key] === value);
  if (word) return render(lang, CATALOGUES[lang][word]);
  if (name === 'index' && /^\d+(,\d+)*$/.test(value)) return formatIndex(value.split(',').map(Number), lang);
  // A point's coordinates inside the message's brackets: separated as a point's are ("[0; 0,5]" in Czech).
  if (name === 'coords' && /^[-\d.e+]+(, [-\d.e+]+)*$/.test(value)) return value.split(', ').map((x) => localiseNumberText(x, lang)).join(decimalListSeparator(lang));
  return localiseNumberText(value, lang);
}

/** The rule in the language: its catalogue message with the captured values, or the rule itself if none matches. */
export function translateRule(rule: string, lang: Language = language(), family: PatternFamily = 'rule.'): string {
  if (lang === 'en') return rule;
  // A phrase of the core that is a rule too (decimalProblem's "must be a number (…)") is more specific than any rule.
  const match = (family === 'rule.' && matchRule(rule, 'phrase.')) || matchRule(rule, family);
  if (!match) return rule;
  const values: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(match.values)) values[k] = localiseValue(k, v, lang, family);
  return render(lang, CATALOGUES[lang][match.key], values);
}

/**
 * Why WebGPU is not used, in the language in effect: src/gpu says it in English words (a reason names the API call that
 * failed), matched against the catalogue's `gpu.*` patterns like a rule; the browser's own message inside stays as is.
 */
export function gpuReasonText(reason: string): string {
  return translateRule(reason, language(), 'gpu.');
}

/**
 * Why the one-to-one displacement bound does not apply, or where it comes from (the report of src/core/check/bound.ts,
 * in English words), in the language in effect: matched against the catalogue's `bound.*` patterns like a rule.
 */
export function boundText(text: string): string {
  return translateRule(text, language(), 'bound.');
}

/**
 * A phrase the core builds in English words (a certificate's claim, a conflict's reason, an axis lock), in
 * the language in effect: matched against the catalogue's `phrase.*` patterns like a rule; unmatched, as it is.
 */
export function phraseText(text: string): string {
  return translateRule(text, language(), 'phrase.');
}


interface RuleError {
  readonly field: string;
  readonly value: unknown;
  readonly rule: string;
}

function isRuleError(e: unknown): e is RuleError {
  return e instanceof Error && typeof (e as Partial<RuleError>).field === 'string' && typeof (e as Partial<RuleError>).rule === 'string' && 'value' in e;
}

/**
 * What went wrong, in the language in effect: an FfdError's field, rule and value (the English message, unchanged, in
 * English), any other error's message.
 */
export function errorMessage(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  if (language() === 'en' || !isRuleError(e)) return e.message;
  return t('error.withValue', { field: e.field, rule: translateRule(e.rule), value: e.value === undefined ? t('error.nothing') : typeof e.value === 'number' ? localiseNumberText(formatValue(e.value), language()) : formatValue(e.value) });
}
