/**
 * The first-run hint: one line in plain words under the figure the first time the page is opened, until the user
 * dismisses it (remembered in localStorage; for this visit only where storage is refused).
 */
import { t } from '../../i18n';
import { h } from '../dom';

const KEY = 'ffd-lab-hint-dismissed';

function dismissed(): boolean {
  try {
    return localStorage.getItem(KEY) === '1';
  } catch {
    return false;
  }
}

/** The hint element, or null when it was dismissed before. `help` opens the help dialog. */
export function firstRunHint(help: () => void): HTMLElement | null {
  if (dismissed()) return null;
  const more = h('button', { type: 'button', class: 'link-button' }, t('chrome.hint.help'));
  more.addEventListener('click', help);
  const close = h('button', { type: 'button' }, t('chrome.hint.dismiss'));
  close.dataset.testid = 'dismiss-hint';
  const hint = h(
    'p',
    { class: 'first-run', role: 'note' },
    `${t('chrome.hint.text')} `,
    more,
    ' ',
    close,
  );
  hint.dataset.testid = 'first-run-hint';
  close.addEventListener('click', () => {
    try {
      localStorage.setItem(KEY, '1');
    } catch {
      /* private mode: dismissed for this visit */
    }
    hint.remove();
  });
  return hint;
}
