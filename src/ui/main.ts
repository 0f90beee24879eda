/**
 * FFD Lab page entry: builds the page (app.ts) with its sections, starts it, and publishes `window.ffdLab`
 * (automation.ts), the automation surface tests and curious lecturers use from the console.
 */
import './style.css';
import './chrome/embed.css';
import { t } from '../i18n';
import { App } from './app';
import { errorText } from './dom';
import { installLanguage } from './chrome/language';
import { localisePageText } from './chrome/page-text';
import { automation } from './automation';
import { fontsLoaded } from './fonts';
import { registerServiceWorker } from './offline';
import type { Section } from './sections/section';
import { theorySection } from './sections/theory';
import { threeDSection } from './sections/three-d';

/** The sections beside the editor (sections/section.ts), in tab order after the editor's three modes. */
const SECTIONS: readonly Section[] = [threeDSection, theorySection];

let app: App | null = null;

async function start(): Promise<void> {
  try {
    installLanguage();
    localisePageText();
    await fontsLoaded();
    app = new App();
    for (const s of SECTIONS) app.registerSection(s);
    await app.start();
  } catch (e) {
    const status = document.getElementById('status');
    if (status) {
      status.textContent = t('chrome.startFailed', { error: errorText(e) });
      status.classList.add('error');
    }
    throw e;
  }
}

window.ffdLab = automation(() => app, start());
registerServiceWorker();
