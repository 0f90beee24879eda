/**
 * Help: a modal dialog (the native <dialog>: focus trapped, Escape closes, focus returns) that lists what each mode
 * does and every keyboard shortcut. The Help button and the `?` key open it (not while typing in a field).
 */
import { t, type MessageKey } from '../../i18n';
import { h } from '../dom';

/** Each mode or section: its name and what it does. */
const MODES: readonly (readonly [MessageKey, MessageKey])[] = [
  ['chrome.help.compare.name', 'chrome.help.compare'],
  ['chrome.help.lattice.name', 'chrome.help.lattice'],
  ['chrome.help.direct.name', 'chrome.help.direct'],
  ['chrome.help.3d.name', 'chrome.help.3d'],
  ['chrome.help.theory.name', 'chrome.help.theory'],
];

/** Each shortcut: the keys and what they do. */
const KEYS: readonly (readonly [MessageKey, MessageKey])[] = [
  ['chrome.help.key.tab', 'chrome.help.key.tab.does'],
  ['chrome.help.key.arrows', 'chrome.help.key.arrows.does'],
  ['chrome.help.key.enter', 'chrome.help.key.enter.does'],
  ['chrome.help.key.delete', 'chrome.help.key.delete.does'],
  ['chrome.help.key.pin', 'chrome.help.key.pin.does'],
  ['chrome.help.key.escape', 'chrome.help.key.escape.does'],
  ['chrome.help.key.undo', 'chrome.help.key.undo.does'],
  ['chrome.help.key.alt', 'chrome.help.key.alt.does'],
  ['chrome.help.key.3dMouse', 'chrome.help.key.3dMouse.does'],
  ['chrome.help.key.3dHome', 'chrome.help.key.3dHome.does'],
  ['chrome.help.key.help', 'chrome.help.key.help.does'],
];

export class Help {
  readonly dialog: HTMLDialogElement;

  constructor() {
    const close = h('button', { type: 'button', class: 'help-close' }, t('chrome.help.close'));
    close.dataset.testid = 'help-close';
    close.addEventListener('click', () => this.dialog.close());
    const title = h('h2', { id: 'help-title' }, t('chrome.help.heading'));
    const modes = h('dl', { class: 'help-modes' });
    for (const [name, text] of MODES) modes.append(h('dt', {}, t(name)), h('dd', {}, t(text)));
    const keys = h('table', { class: 'help-keys' }, h('caption', {}, t('chrome.help.keyboard')), h('tbody', {}, ...KEYS.map(([k, v]) => h('tr', {}, h('th', { scope: 'row' }, h('kbd', {}, t(k))), h('td', {}, t(v))))));
    this.dialog = h(
      'dialog',
      { class: 'help', 'aria-labelledby': 'help-title' },
      h('div', { class: 'help-head' }, title, close),
      h('h3', {}, t('chrome.help.modes')),
      modes,
      keys,
      h('p', { class: 'hint' }, t('chrome.help.hint')),
    );
    this.dialog.dataset.testid = 'help-dialog';
    document.body.append(this.dialog);
    document.addEventListener('keydown', (e) => {
      if (e.key !== '?' || e.ctrlKey || e.metaKey || e.altKey) return;
      const target = e.target as HTMLElement | null;
      if (target && (target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT' || target.isContentEditable)) return;
      e.preventDefault();
      this.open();
    });
  }

  open(): void {
    if (!this.dialog.open) this.dialog.showModal();
  }
}
