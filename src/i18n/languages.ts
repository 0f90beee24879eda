/**
 * The languages FFD Lab speaks, and how one is picked from what the user's browser or shell asks for
 * (docs/architecture.md#languages). Adding a language is adding its catalogue (messages/<id>/) and its entry here.
 */
export const LANGUAGES = ['en', 'cs'] as const;
export type Language = (typeof LANGUAGES)[number];

/** Each language's name in itself (what the language switch shows: a Czech reader looks for "Čeština"). */
export const LANGUAGE_NAMES: Record<Language, string> = { en: 'English', cs: 'Čeština' };

export const DEFAULT_LANGUAGE: Language = 'en';

export function isLanguage(x: unknown): x is Language {
  return typeof x === 'string' && (LANGUAGES as readonly string[]).includes(x);
}

/**
 * The language of a BCP 47 tag ("cs-CZ", "en-US") or a POSIX locale ("cs_CZ.UTF-8", "C"), or null when FFD Lab does
 * not speak it.
 */
export function languageOfTag(tag: string): Language | null {
  const primary = tag.trim().toLowerCase().split(/[-_.@]/)[0];
  return isLanguage(primary) ? primary : null;
}

/** The first language FFD Lab speaks among the user's preferences, in their order (the browser's list, LANG…). */
export function pickLanguage(preferences: readonly (string | undefined | null)[]): Language {
  for (const p of preferences) {
    if (!p) continue;
    const lang = languageOfTag(p);
    if (lang) return lang;
  }
  return DEFAULT_LANGUAGE;
}
