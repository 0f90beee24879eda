/**
 * The header: modes (Compare / Lattice / Direct) and sections, thesis presets, undo/redo, theme, presentation,
 * share, help. In presentation mode one row stays: the title, the tabs, Controls (opens the controls column),
 * Help and Present.
 */
import { language, LANGUAGE_NAMES, LANGUAGES, t, type Language } from '../../i18n';
import { h } from '../dom';
import { PRESETS } from '../state/presets';
import { MODES, type Mode } from '../state/view';
import type { Store } from '../state/store';
import { button } from '../forms/form';

export interface ToolbarActions {
  setMode(m: Mode): void;
  preset(id: string): void;
  /** The preset the scene came from and whether it is edited since (null: another scene). */
  presetState(): { preset: { id: string }; edited: boolean } | null;
  toggleTheme(): void;
  togglePresentation(): void;
  share(): void;
  toggleControls(): void;
  help(): void;
  /** Reopens the page in another language, keeping its state. */
  setLanguage(lang: Language): void;
}

const MODE_TEXT: Record<Mode, [string, string]> = {
  compare: ['Compare', 'FFD1: two methods side by side on the 4×4 lattice'],
  lattice: ['Lattice', 'FFD2: any size, degree, knots, weights'],
  direct: ['Direct', 'FFD3: drag the surface, the lattice follows'],
};

export class Toolbar {
  readonly root: HTMLElement;
  private readonly tabs: HTMLButtonElement[];
  private readonly undoBtn: HTMLButtonElement;
  /** A toggle: aria-pressed says whether presentation mode is on. */
  private readonly presentBtn: HTMLButtonElement;
  /** Presentation only: shows or hides the controls column (aria-expanded). */
  private readonly controlsBtn: HTMLButtonElement;
  private readonly redoBtn: HTMLButtonElement;
  private readonly presets: HTMLSelectElement;
  /** The language switch: each language named in itself. */
  private readonly lang: HTMLSelectElement;
  /** The tab list (sections append their tabs after the modes). */
  readonly tablist: HTMLElement;

  constructor(
    private readonly store: Store,
    private readonly actions: ToolbarActions,
  ) {
    this.tabs = MODES.map((m) => {
      const b = h('button', { type: 'button', role: 'tab', title: MODE_TEXT[m][1], 'aria-selected': 'false' });
      b.dataset.testid = `mode-${m}`;
      b.dataset.mode = m;
      b.append(h('span', { class: 'tab-name' }, MODE_TEXT[m][0]), h('span', { class: 'tab-sub' }, ` ${['FFD1', 'FFD2', 'FFD3'][MODES.indexOf(m)]}`));
      b.addEventListener('click', () => actions.setMode(m));
      return b;
    });
    this.presets = h('select', { 'aria-label': 'thesis figures' });
    this.presets.dataset.testid = 'presets';
    this.presets.append(h('option', { value: '' }, 'Thesis figures…'));
    for (const p of PRESETS) this.presets.append(h('option', { value: p.id }, p.label));
    // While the list has the focus it shows the figure just loaded, so the arrow keys step on to the next one
    // (resetting it at once sent every ArrowDown back to the first figure); leaving it shows “Thesis figures…”
    // again, so the same figure can be chosen again to restore it.
    this.presets.addEventListener('change', () => {
      if (this.presets.value) actions.preset(this.presets.value);
    });
    this.presets.addEventListener('blur', () => (this.presets.value = ''));
    this.lang = h('select', { 'aria-label': t('lang.label'), title: t('lang.title') });
    this.lang.dataset.testid = 'lang';
    for (const l of LANGUAGES) this.lang.append(h('option', { value: l, lang: l }, LANGUAGE_NAMES[l]));
    this.lang.value = language();
    this.lang.addEventListener('change', () => actions.setLanguage(this.lang.value as Language));
    this.presentBtn = button('Present', actions.togglePresentation, { testid: 'presentation', title: 'full screen, large type, thick lines, high contrast', class: 'stays' });
    this.controlsBtn = button('Controls', actions.toggleControls, { testid: 'controls', title: 'show or hide the controls beside the figure', class: 'stays presentation-only' });
    this.controlsBtn.setAttribute('aria-controls', 'side');
    this.undoBtn = button('Undo', () => store.undo(), { testid: 'undo', title: 'Undo (Ctrl+Z)' });
    this.redoBtn = button('Redo', () => store.redo(), { testid: 'redo', title: 'Redo (Ctrl+Shift+Z)' });
    this.tablist = h('div', { class: 'tabs', role: 'tablist', 'aria-label': 'mode' }, ...this.tabs);
    // Arrow keys move between the tabs (modes and sections), as in the ARIA tabs pattern.
    this.tablist.addEventListener('keydown', (e) => {
      const d = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
      if (!d) return;
      const all = [...this.tablist.querySelectorAll<HTMLButtonElement>('[role="tab"]')];
      const i = all.indexOf(e.target as HTMLButtonElement);
      if (i < 0) return;
      e.preventDefault();
      const next = all[(i + d + all.length) % all.length];
      next.click();
      next.focus();
    });
    this.root = h(
      'div',
      { class: 'toolbar-inner' },
      h('h1', {}, 'FFD Lab'),
      this.tablist,
      h(
        'div',
        { class: 'tools' },
        this.presets,
        this.undoBtn,
        this.redoBtn,
        this.lang,
        button('Theme', actions.toggleTheme, { testid: 'theme', title: 'light / dark' }),
        button('Copy link', actions.share, { testid: 'share', title: 'copy a link that reproduces this exact page' }),
        this.controlsBtn,
        button('Help', actions.help, { testid: 'help', title: 'keyboard shortcuts and what each mode does (?)', class: 'stays' }),
        this.presentBtn,
      ),
    );
  }

  /** Shows the store's mode, history and page state (a section shown: no mode tab selected, no editor history). */
  update(): void {
    const mode = this.store.view.mode;
    const sectionShown = this.store.page.section !== null;
    for (const t of this.tabs) {
      const on = !sectionShown && t.dataset.mode === mode;
      t.setAttribute('aria-selected', String(on));
      t.tabIndex = on ? 0 : -1;
    }
    this.presentBtn.setAttribute('aria-pressed', String(this.store.page.presentation));
    this.controlsBtn.setAttribute('aria-expanded', String(this.store.page.controls));
    this.undoBtn.disabled = !this.store.canUndo;
    this.redoBtn.disabled = !this.store.canRedo;
    // The figure the scene came from reads "… (edited)" in the list once it is edited (and not after an Undo back).
    const origin = this.actions.presetState();
    PRESETS.forEach((p, i) => {
      const text = `${p.label}${origin?.edited && origin.preset.id === p.id ? ' (edited)' : ''}`;
      const option = this.presets.options[i + 1];
      if (option.text !== text) option.text = text;
    });
    // The presets and the editor's history belong to the editor; a section has its own.
    for (const el of [this.presets, this.undoBtn, this.redoBtn]) el.hidden = sectionShown;
  }
}
