/**
 * The light/dark theme: the user's choice (remembered in localStorage), else the system's preference. The store
 * holds it (page.theme); body-state.ts writes it to <body data-theme> for CSS.
 */
import type { Store } from '../state/store';
import type { Theme } from '../state/page';

const THEME_KEY = 'ffd-lab-theme';

function saved(): Theme | null {
  try {
    const t = localStorage.getItem(THEME_KEY);
    return t === 'dark' || t === 'light' ? t : null;
  } catch {
    return null;
  }
}

function systemDark(): MediaQueryList | null {
  return window.matchMedia?.('(prefers-color-scheme: dark)') ?? null;
}

/** Puts the initial theme in the store and follows the system's preference while the user has chosen none. */
export function installTheme(store: Store): void {
  const media = systemDark();
  store.setPage({ theme: saved() ?? (media?.matches ? 'dark' : 'light') });
  media?.addEventListener?.('change', () => {
    if (saved() === null) store.setPage({ theme: media.matches ? 'dark' : 'light' });
  });
}

/** Sets the theme and remembers the choice. */
export function setTheme(store: Store, theme: Theme): void {
  try {
    localStorage.setItem(THEME_KEY, theme);
  } catch {
    /* private mode: the theme lasts for this visit */
  }
  store.setPage({ theme });
}
