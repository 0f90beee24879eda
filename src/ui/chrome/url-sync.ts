/**
 * The page state in the URL fragment (state/url.ts): written debounced after every change (not during a gesture),
 * read when the page opens on a link and when the fragment changes (following a changed link is one undo step),
 * and the link copied by Share. Beside the editor's `s=`, `view=<section>&t=<section state>` say which section
 * is shown, `embed=1` that only the figure is (page.embed), with a link to the same address without it, and
 * `lang=` the page's language (chrome/language.ts).
 */
import type { Lattice } from '../../core';
import { language, t } from '../../i18n';
import { errorText } from '../dom';
import { LANG_PARAM, languageInHash, reopenIn } from './language';
import type { SectionSwitcher } from '../sections/section-host';
import { decodeState, EMBED_PARAM, embedRequested, encodeState, withoutEmbed } from '../state/url';
import type { Store } from '../state/store';

const URL_DEBOUNCE_MS = 250;
/** Longest link the status line shows in full when the clipboard is refused. */
const SHOWN_LINK_CHARS = 80;

export interface UrlSyncHost {
  /** A transient message in the status line. */
  say(text: string, kind?: 'info' | 'error'): void;
  announce(text: string): void;
  /** The scene opened from the link (its name and lattice), to recognise a preset. */
  opened(name: string | undefined, lattice: Lattice): void;
}

export class UrlSync {
  private timer = 0;
  private write: Promise<void> = Promise.resolve();
  /** The fragment this page wrote last (its own hashchange is not a new link). */
  private ownHash = '';

  constructor(
    private readonly store: Store,
    private readonly sections: SectionSwitcher,
    private readonly host: UrlSyncHost,
    /** The embedded page's "Open in FFD Lab" link: kept at this address without `embed=1`. */
    private readonly openLink: HTMLAnchorElement,
  ) {
    window.addEventListener('hashchange', () => void this.load(false));
  }

  /** Writes the state after a pause (nothing during a gesture: its end writes). */
  queue(): void {
    if (this.store.inGesture) return;
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      this.write = this.writeNow();
    }, URL_DEBOUNCE_MS);
  }

  /** Resolves when the URL holds the current state. */
  async settled(): Promise<void> {
    window.clearTimeout(this.timer);
    this.write = this.writeNow();
    await this.write;
  }

  private async writeNow(): Promise<void> {
    const st = this.store;
    let frag = await encodeState(st.lattice, st.name, st.view);
    const view = this.sections.current;
    const extra = new URLSearchParams();
    if (view !== null) {
      extra.set('view', view);
      const state = this.sections.state(view);
      if (state !== null) extra.set('t', state);
    }
    if (st.page.embed) extra.set(EMBED_PARAM, '1');
    extra.set(LANG_PARAM, language());
    if (extra.size > 0) frag += `&${extra.toString()}`;
    if (location.hash.slice(1) !== frag) {
      this.ownHash = '#' + frag;
      history.replaceState(history.state, '', '#' + frag);
    }
    this.openLink.href = withoutEmbed(location.href);
  }

  /** Reads the link: the section it shows and the scene it holds (a bad one is refused, saying why). */
  async load(initial: boolean): Promise<void> {
    if (!initial && location.hash === this.ownHash) return;
    // A followed link in another language reopens the page in it (the page is built in one language).
    const asked = languageInHash(location.hash);
    if (!initial && asked !== null && asked !== language()) return reopenIn(asked, location.href);
    const params = new URLSearchParams(location.hash.replace(/^#/, ''));
    this.store.setPage({ embed: embedRequested(location.hash) });
    this.openLink.href = withoutEmbed(location.href);
    const view = params.get('view');
    if (view !== null && !this.sections.ids.includes(view))
      this.host.say(t('chrome.url.unknownView', { view }), 'error');
    this.sections.show(view, params.get('t'));
    try {
      const s = await decodeState(location.hash);
      if (!s) return;
      // Opening on a link is not an undo step; following a changed link (hashchange) is one.
      if (initial) this.store.load(s.lattice, s.name, s.view);
      else
        this.store.batch(() => {
          this.store.replaceLattice(s.lattice, s.name ?? null);
          this.store.replaceView(s.view);
        });
      this.host.opened(s.name, s.lattice);
    } catch (e) {
      const msg = t(initial ? 'chrome.url.unreadDefault' : 'chrome.url.unreadCurrent', { error: errorText(e) });
      this.host.say(msg, 'error');
      this.host.announce(msg);
    }
  }

  /** Copies the link to the clipboard (or shows it where the clipboard is refused). */
  async share(): Promise<void> {
    await this.settled();
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      this.host.say(t('chrome.url.copied'));
    } catch {
      this.host.say(t('chrome.url.notCopied', { url: url.length > SHOWN_LINK_CHARS ? url.slice(0, SHOWN_LINK_CHARS - 3) + '…' : url }));
    }
  }
}
