/**
 * The PNG export control of the editor and the 3D view: a scale of PNG_SCALES (1×, 2×, 4× the size on screen) and
 * a button that makes the picture and downloads it, and a line beside them saying what it wrote or why it failed.
 */
import { exportFileName } from '../core';
import { t } from '../i18n';
import { errorText, h } from './dom';
import { downloadPng, PNG_SCALES } from './png';

export interface PngExportSource {
  /** The picture at `scale` device pixels per CSS pixel. */
  picture(scale: number): Promise<Blob>;
  /** The file's name without extension. */
  stem(): string;
}

let nextId = 0;

/**
 * The control: `testid` names the button, `${testid}-scale` the scale select; `what` says what is pictured, in the page's
 * language (the subject of "… as a PNG picture": in Czech the nominative, „panely grafu“).
 */
export function pngExportControl(testid: string, what: string, source: PngExportSource): HTMLElement {
  const id = `png-scale-${++nextId}`;
  const scale = h('select', { id });
  scale.dataset.testid = `${testid}-scale`;
  for (const s of PNG_SCALES) scale.append(h('option', { value: String(s) }, t('chrome.png.scaleOption', { scale: s })));
  const b = h('button', { type: 'button', title: t('chrome.png.title', { what }) }, t('chrome.png.export'));
  b.dataset.testid = testid;
  const said = h('p', { class: 'png-export-message', role: 'status' });
  said.dataset.testid = `${testid}-message`;
  b.addEventListener('click', () => {
    const s = Number(scale.value);
    const stem = source.stem();
    source.picture(s).then(
      (png) => {
        downloadPng(stem, png);
        said.textContent = t('chrome.png.wrote', { file: exportFileName(stem, 'png'), what, scale: s });
      },
      (e: unknown) => (said.textContent = t('chrome.png.failed', { error: errorText(e) })),
    );
  });
  return h('div', { class: 'png-export' }, h('div', { class: 'row2' }, h('label', { class: 'field', for: id }, h('span', { class: 'field-label' }, t('chrome.png.scale')), scale), b), said);
}
