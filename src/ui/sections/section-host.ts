/**
 * The host of the page's sections (sections/section.ts): the theory panels, the 3D mode — parts beside the lattice
 * editor. One view is shown at a time: the editor (its three modes) or a section; toolbar tabs switch; the URL
 * fragment says which (`view=<id>&t=<section state>`, beside the editor's `s=`).
 */
import { cloneLattice } from '../../core';
import type { AutoEvaluator } from '../../gpu';
import { h } from '../dom';
import type { Store } from '../state/store';
import type { MountedSection, Section, SectionHost } from './section';

export interface SectionContext {
  announce(text: string): void;
  evaluator(): AutoEvaluator | null;
  /** Called when a section changes its URL state or the shown view changes. */
  stateChanged(): void;
}

export class SectionSwitcher {
  /** Toolbar tabs of the sections (appended after the editor's mode tabs). */
  readonly tabs: HTMLButtonElement[] = [];
  private readonly sections: Section[] = [];
  private mounted: { section: Section; handle: MountedSection; root: HTMLElement } | null = null;
  private states = new Map<string, string>();

  constructor(
    /** Where a shown section draws (hidden while the editor is shown). */
    readonly root: HTMLElement,
    /** The page's store: the editor's lattice, and page.section (which view is shown) and page.presentation. */
    private readonly store: Store,
    private readonly ctx: SectionContext,
  ) {}

  /** Adds a section and its tab (call before the page starts). */
  register(section: Section): HTMLButtonElement {
    if (this.sections.some((s) => s.id === section.id)) throw new Error(`section "${section.id}" registered twice`);
    this.sections.push(section);
    const b = h('button', { type: 'button', role: 'tab', 'aria-selected': 'false', tabindex: '-1' }, section.title);
    b.dataset.testid = `tab-${section.id}`;
    b.addEventListener('click', () => this.show(section.id));
    this.tabs.push(b);
    return b;
  }

  get ids(): string[] {
    return this.sections.map((s) => s.id);
  }

  /** The section shown, or null for the editor. */
  get current(): string | null {
    return this.mounted?.section.id ?? null;
  }

  state(id: string): string | null {
    return this.states.get(id) ?? null;
  }

  /** Shows section `id` (null or an unknown id: the editor), with its URL state when given. */
  show(id: string | null, state?: string | null): void {
    const next = id === null ? undefined : this.sections.find((s) => s.id === id);
    if (state !== undefined && next) {
      if (state === null) this.states.delete(next.id);
      else this.states.set(next.id, state);
    }
    if ((this.mounted?.section ?? undefined) === next) return;
    if (this.mounted) {
      this.mounted.handle.unmount();
      this.mounted.root.remove();
      this.mounted = null;
    }
    this.root.hidden = !next;
    for (const b of this.tabs) {
      const on = next !== undefined && b.dataset.testid === `tab-${next.id}`;
      b.setAttribute('aria-selected', String(on));
      b.tabIndex = on ? 0 : -1;
    }
    if (next) {
      const root = h('div', { class: 'section-root', 'data-section': next.id });
      this.root.replaceChildren(root);
      const host: SectionHost = {
        root,
        editorLattice: () => cloneLattice(this.store.lattice),
        readState: () => this.states.get(next.id) ?? null,
        writeState: (s) => {
          this.states.set(next.id, s);
          this.ctx.stateChanged();
        },
        announce: (t) => this.ctx.announce(t),
        evaluator: () => this.ctx.evaluator(),
        presentation: () => this.store.page.presentation,
        onPresentationChange: (fn) => {
          let last = this.store.page.presentation;
          return this.store.subscribe((c) => {
            if (!c.has('page') || this.store.page.presentation === last) return;
            last = this.store.page.presentation;
            fn(last);
          });
        },
      };
      this.mounted = { section: next, handle: next.mount(host), root };
      this.ctx.announce(`${next.title}`);
    }
    this.store.setPage({ section: next?.id ?? null });
    this.ctx.stateChanged();
  }

  /** The shown section's automation surface (window.ffdLab.section()). */
  automation(): Record<string, unknown> {
    const m = this.mounted;
    if (!m) return { id: null };
    return { id: m.section.id, ...(m.handle.automation?.() ?? {}) };
  }
}
