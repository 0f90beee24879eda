/** Download links to the sample files of public/ (samples.ts), folded, for the Files panel and the 3D section. */
import { h } from './dom';
import type { Sample } from './samples';
import './sample-links.css';

/** A folded list of download links, or null in the single-file page (`npm run build:single`): it ships no public/. */
export function sampleLinks(title: string, samples: readonly Sample[], testid: string): HTMLElement | null {
  if (import.meta.env.MODE === 'single') return null;
  const list = h('ul', { class: 'samples' }, ...samples.map((s) => h('li', {}, h('a', { href: s.file, download: s.file.split('/').pop() }, s.label))));
  const box = h('details', { class: 'samples-box' }, h('summary', {}, title), list);
  box.dataset.testid = testid;
  return box;
}
