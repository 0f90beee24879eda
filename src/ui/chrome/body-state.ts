/**
 * Writes the store's page and view state onto <body> (and <html>) for CSS and for tests to read: data-theme,
 * data-mode, data-view, data-backend, data-renderer, data-controls, data-ready, data-embed and the `presentation` class.
 * Nothing in the page reads these back; state flows store → DOM only.
 */
import type { Store } from '../state/store';

export function mirrorBodyState(store: Store, body: HTMLElement = document.body): () => void {
  const write = (): void => {
    const p = store.page;
    const d = body.dataset;
    const set = (key: string, value: string): void => {
      if (d[key] !== value) d[key] = value;
    };
    set('theme', p.theme);
    set('mode', store.view.mode);
    set('view', p.section ?? 'editor');
    set('backend', p.backend);
    set('renderer', p.renderer);
    set('controls', p.controls ? 'open' : 'closed');
    if (p.ready) set('ready', 'true');
    set('embed', String(p.embed));
    body.classList.toggle('presentation', p.presentation);
    body.ownerDocument.documentElement.classList.toggle('presentation', p.presentation);
  };
  write();
  return store.subscribe((c) => {
    if (c.has('page') || c.has('view')) write();
  });
}
