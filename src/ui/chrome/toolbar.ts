/**
 * The header: modes (Compare / Lattice / Direct) and sections, thesis presets, undo/redo, theme, presentation,
 * share, help. In presentation mode one row stays: the title, the tabs, Controls (opens the controls column),
 * Help and Present.
 */
import { language, LANGUAGE_NAMES, LANGUAGES, t, type Language, type MessageKey } from '../../i18n';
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

/** Each mode's tab name and its title (what it does). */
const MODE_TEXT: Record<Mode, [MessageKey, MessageKey]> = {
  compare: ['chrome.mode.compare', 'chrome.mode.compare.title'],
  lattice: ['chrome.mode.lattice', 'chrome.mode.lattice.title'],
  direct: ['chrome.mode.direct', 'chrome.mode.direct.title'],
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
      const b = h('button', { type: 'button', role: 'tab', title: t(MODE_TEXT[m][1]), 'aria-selected': 'false' });
      b.dataset.testid = `mode-${m}`;
      b.dataset.mode = m;
      b.append(h('span', { class: 'tab-name' }, t(MODE_TEXT[m][0])), h('span', { class: 'tab-sub' }, ` ${['FFD1', 'FFD2', 'FFD3'][MODES.indexOf(m)]}`));
      b.addEventListener('click', () => actions.setMode(m));
      return b;
    });
    this.presets = h('select', { 'aria-label': t('chrome.presets.label') });
    this.presets.dataset.testid = 'presets';
    this.presets.append(h('option', { value: '' }, t('chrome.presets.choose')));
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
    this.presentBtn = button(t('chrome.toolbar.present'), actions.togglePresentation, { testid: 'presentation', title: t('chrome.toolbar.present.title'), class: 'stays' });
    this.controlsBtn = button(t('chrome.toolbar.controls'), actions.toggleControls, { testid: 'controls', title: t('chrome.toolbar.controls.title'), class: 'stays presentation-only' });
    this.controlsBtn.setAttribute('aria-controls', 'side');
    this.undoBtn = button(t('chrome.toolbar.undo'), () => store.undo(), { testid: 'undo', title: t('chrome.toolbar.undo.title') });
    this.redoBtn = button(t('chrome.toolbar.redo'), () => store.redo(), { testid: 'redo', title: t('chrome.toolbar.redo.title') });
    this.tablist = h('div', { class: 'tabs', role: 'tablist', 'aria-label': t('chrome.modes.label') }, ...this.tabs);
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
        button(t('chrome.toolbar.theme'), actions.toggleTheme, { testid: 'theme', title: t('chrome.toolbar.theme.title') }),
        button(t('chrome.toolbar.share'), actions.share, { testid: 'share', title: t('chrome.toolbar.share.title') }),
        this.controlsBtn,
        button(t('chrome.toolbar.help'), actions.help, { testid: 'help', title: t('chrome.toolbar.help.title'), class: 'stays' }),
        this.presentBtn,
      ),
    );
  }

  /** Shows the store's mode, history and page state (a section shown: no mode tab selected, no editor history). */
  update(): void {
    const mode = this.store.view.mode;
    const sectionShown = this.store.page.section !== null;
    for (const tab of this.tabs) {
      const on = !sectionShown && tab.dataset.mode === mode;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
    }
    this.presentBtn.setAttribute('aria-pressed', String(this.store.page.presentation));
    this.controlsBtn.setAttribute('aria-expanded', String(this.store.page.controls));
    this.undoBtn.disabled = !this.store.canUndo;
    this.redoBtn.disabled = !this.store.canRedo;
    // The figure the scene came from reads "… (edited)" in the list once it is edited (and not after an Undo back).
    const origin = this.actions.presetState();
    PRESETS.forEach((p, i) => {
      const text = origin?.edited && origin.preset.id === p.id ? t('chrome.presets.edited', { label: p.label }) : p.label;
      const option = this.presets.options[i + 1];
      if (option.text !== text) option.text = text;
    });
    // The presets and the editor's history belong to the editor; a section has its own.
    for (const el of [this.presets, this.undoBtn, this.redoBtn]) el.hidden = sectionShown;
  }
}
