/**
 * The page's language (docs/architecture.md#languages): a link's `lang=` first (a shared link opens in the sender's
 * language), then the user's choice (remembered in localStorage), then the browser's (navigator.languages). It is
 * set once, before the page builds; <html lang> follows it. Switching writes the current state into the URL with the
 * new `lang=` and reopens the page there, so the scene, its view and the section shown are kept.
 */
import { isLanguage, pickLanguage, setLanguage, type Language } from '../../i18n';

/** The fragment parameter that carries the language: `lang=cs`. */
export const LANG_PARAM = 'lang';
const LANG_KEY = 'ffd-lab-lang';

function saved(): Language | null {
  try {
    const l = localStorage.getItem(LANG_KEY);
    return isLanguage(l) ? l : null;
  } catch {
    return null;
  }
}

/** The language a fragment asks for (`lang=cs`), or null when it names none FFD Lab speaks. */
export function languageInHash(hash: string): Language | null {
  const l = new URLSearchParams(hash.replace(/^#/, '')).get(LANG_PARAM);
  return isLanguage(l) ? l : null;
}

/** The page's language: the link's, else the remembered choice, else the browser's first one FFD Lab speaks. */
export function initialLanguage(hash: string, remembered: Language | null, browser: readonly string[]): Language {
  return languageInHash(hash) ?? remembered ?? pickLanguage(browser);
}

/** Sets the page's language before anything is built, and <html lang>. */
export function installLanguage(): Language {
  const lang = initialLanguage(location.hash, saved(), navigator.languages ?? [navigator.language]);
  setLanguage(lang);
  document.documentElement.lang = lang;
  return lang;
}

/** Remembers the choice and reopens the page at `href` (the current state) with the fragment's `lang=` set to it. */
export function reopenIn(lang: Language, href: string): void {
  try {
    localStorage.setItem(LANG_KEY, lang);
  } catch {
    /* private mode: the link's lang= still carries the choice */
  }
  const url = new URL(href);
  const params = new URLSearchParams(url.hash.replace(/^#/, ''));
  params.set(LANG_PARAM, lang);
  url.hash = params.toString();
  history.replaceState(history.state, '', url.href);
  location.reload();
}
