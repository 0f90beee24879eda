/**
 * Offline use: registers the service worker the build writes at the site's root (sw.js, build/offline.ts), which
 * precaches every file of the site, so that once opened the page starts and works with the network gone. Only in
 * the built site: the dev server has no sw.js, and the single file (`npm run build:single`, mode "single") needs
 * none. Browsers without service workers (an insecure http:// address) simply stay online-only.
 */
import { t } from '../i18n';
import { errorText } from './dom';

export function registerServiceWorker(): void {
  if (!import.meta.env.PROD || import.meta.env.MODE === 'single' || !('serviceWorker' in navigator)) return;
  const register = (): void => {
    // Relative to the page, so the worker's scope is the site's folder under any base path.
    navigator.serviceWorker.register('./sw.js').catch((e: unknown) => {
      console.warn(t('chrome.offline.unregistered', { error: errorText(e) }));
    });
  };
  // After the page's own loading, so that precaching never competes with the first frame.
  if (document.readyState === 'complete') register();
  else window.addEventListener('load', register, { once: true });
}
