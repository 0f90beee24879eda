/**
 * FFD Lab's languages (docs/architecture.md#languages): the language in effect, and `t`, which gives a message of
 * its catalogue. The page sets the language once before it builds (ui/chrome/language.ts), the CLI from `--lang`,
 * LC_ALL, LC_MESSAGES or LANG (cli/lang.ts); nothing in src/core depends on it.
 */
import { render, type Message, type Params } from './catalogue';
import { DEFAULT_LANGUAGE, type Language } from './languages';
import { cs } from './messages/cs';
import { en, type MessageKey } from './messages/en';
import { decimalListSeparator, formatIndex, formatNumber, formatPoint } from './number';

export { LANGUAGES, LANGUAGE_NAMES, DEFAULT_LANGUAGE, isLanguage, languageOfTag, pickLanguage, type Language } from './languages';
export { decimalListSeparator, formatIndex, formatNumber, formatPoint, localiseNumberText, THIN_SPACE } from './number';
export { placeholders, render, type Catalogue, type Message, type Params, type PluralMessage } from './catalogue';
export type { MessageKey } from './messages/en';

/** Every language's catalogue; English is the reference every other one has the keys of. */
export const CATALOGUES: Record<Language, Readonly<Record<MessageKey, Message>>> = { en, cs };

let current: Language = DEFAULT_LANGUAGE;

/** Sets the language every later `t` speaks. */
export function setLanguage(lang: Language): void {
  current = lang;
}

/** The language in effect. */
export function language(): Language {
  return current;
}

/** The message `key` in the language in effect, its placeholders filled from `params`. */
export function t(key: MessageKey, params?: Params): string {
  return render(current, CATALOGUES[current][key], params);
}

/** A number in the language in effect's notation (decimal comma in Czech). */
export function num(x: number, digits?: number): string {
  return formatNumber(x, current, digits);
}

/** A point (already printed coordinates) in the language in effect's notation: "(x, y)" or "[x; y]". */
export function point(coords: readonly string[]): string {
  return formatPoint(coords, current);
}

/** A control point's multi-index in the language in effect's notation, without its brackets: "1,1" or "1; 1". */
export function indexText(index: readonly number[]): string {
  return formatIndex(index, current);
}

/** The separator of a list of numbers with decimals in the language in effect: ", " or "; ". */
export function listSeparator(): string {
  return decimalListSeparator(current);
}
