/**
 * The words index.html writes itself (the skip link, the landmarks' names, "Starting FFD Lab…", the embedded page's
 * link, the drop overlay), put in the page's language as it starts. index.html keeps them in English: what shows
 * before the script runs (docs/architecture.md#languages).
 */
import { t, type MessageKey } from '../../i18n';

/** Each element (by selector) and its text or its aria-label. */
const TEXTS: readonly (readonly [selector: string, key: MessageKey])[] = [
  ['.skip-link', 'chrome.page.skip'],
  ['#status', 'chrome.page.starting'],
  ['.drop-overlay', 'chrome.page.drop'],
];
const LABELS: readonly (readonly [selector: string, key: MessageKey])[] = [
  ['.stage', 'chrome.page.stage'],
  ['#side', 'chrome.page.side'],
  ['#section-host', 'chrome.page.section'],
  ['.embed-nav', 'chrome.page.embedNav'],
];

export function localisePageText(doc: Document = document): void {
  for (const [selector, key] of TEXTS) {
    const el = doc.querySelector(selector);
    if (el) el.textContent = t(key);
  }
  for (const [selector, key] of LABELS) doc.querySelector(selector)?.setAttribute('aria-label', t(key));
  // The link's words, before its arrow (an aria-hidden span).
  const open = doc.getElementById('embed-open')?.firstChild;
  if (open?.nodeType === Node.TEXT_NODE) open.textContent = `${t('chrome.page.openInLab')} `;
}
