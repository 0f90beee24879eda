/**
 * Presentation mode: large type and thick lines (CSS on the `presentation` class, written from the store), full
 * screen where the browser allows, and the side panels that fold away for it (they open again as they were).
 */
import { t } from '../../i18n';
import type { Store } from '../state/store';

export class Presentation {
  private enteredFullscreen = false;
  private collapsed: HTMLDetailsElement[] = [];

  constructor(
    private readonly store: Store,
    /** The panels that fold away in presentation mode. */
    private readonly foldable: () => readonly HTMLElement[],
    private readonly announce: (text: string) => void,
  ) {
    document.addEventListener('fullscreenchange', () => {
      if (!document.fullscreenElement && this.store.page.presentation && this.enteredFullscreen) void this.set(false);
    });
  }

  toggle(): Promise<void> {
    return this.set(!this.store.page.presentation);
  }

  async set(on: boolean): Promise<void> {
    if (on) {
      this.collapsed = this.foldable().filter((d): d is HTMLDetailsElement => d instanceof HTMLDetailsElement && d.open);
      for (const d of this.collapsed) d.open = false;
    } else {
      for (const d of this.collapsed) d.open = true;
      this.collapsed = [];
    }
    this.store.setPage({ presentation: on });
    const root = document.documentElement;
    if (on && !document.fullscreenElement && root.requestFullscreen) {
      try {
        await root.requestFullscreen();
        this.enteredFullscreen = true;
      } catch {
        this.enteredFullscreen = false;
      }
    } else if (!on && document.fullscreenElement && this.enteredFullscreen) {
      this.enteredFullscreen = false;
      await document.exitFullscreen().catch(() => undefined);
    }
    this.announce(t(on ? 'chrome.presentation.on' : 'chrome.presentation.off'));
  }
}
