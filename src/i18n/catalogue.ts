/**
 * The shape of a message catalogue and the one function that turns a message into text
 * (docs/architecture.md#languages).
 *
 * A message is a string with named placeholders, `{name}`, or — where it counts something — one string per plural
 * category of the language (Intl.PluralRules: English one/other, Czech one/few/many/other), chosen by the `count`
 * parameter. Numbers given as parameters print in the language's notation (number.ts: "0,25" in Czech).
 */
import type { Language } from './languages';
import { formatNumber } from './number';

export type PluralMessage = { readonly one: string; readonly few?: string; readonly many?: string; readonly other: string };
export type Message = string | PluralMessage;
export type Catalogue = Readonly<Record<string, Message>>;
export type Params = Readonly<Record<string, string | number>>;

const PLACEHOLDER = /\{([A-Za-z][A-Za-z0-9]*)\}/g;
const pluralRules = new Map<Language, Intl.PluralRules>();

function pluralCategory(lang: Language, count: number): string {
  let rules = pluralRules.get(lang);
  if (!rules) pluralRules.set(lang, (rules = new Intl.PluralRules(lang)));
  return rules.select(count);
}

/** The message's text for the language: the plural form for `count`, every `{name}` replaced by its parameter. */
export function render(lang: Language, message: Message, params: Params = {}): string {
  let text: string;
  if (typeof message === 'string') text = message;
  else {
    const count = params.count;
    const category = typeof count === 'number' ? pluralCategory(lang, count) : 'other';
    text = (message as Record<string, string | undefined>)[category] ?? message.other;
  }
  return text.replace(PLACEHOLDER, (whole, name: string) => {
    const v = params[name];
    if (v === undefined) return whole;
    return typeof v === 'number' ? formatNumber(v, lang) : v;
  });
}

/** The placeholder names a message uses (every plural form together), sorted: catalogues must agree on them. */
export function placeholders(message: Message): string[] {
  const forms = typeof message === 'string' ? [message] : Object.values(message).filter((f): f is string => typeof f === 'string');
  const names = new Set<string>();
  for (const f of forms) for (const m of f.matchAll(PLACEHOLDER)) names.add(m[1]);
  return [...names].sort();
}
