/** Small DOM helpers shared by the panels and the overlay. */
import { errorMessage } from '../i18n/errors';

export const SVG_NS = 'http://www.w3.org/2000/svg';

type Attrs = Record<string, string | number | boolean | undefined>;

function applyAttrs(e: Element, attrs: Attrs): void {
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    e.setAttribute(k, v === true ? '' : String(v));
  }
}

/** An HTML element with attributes and children (strings become text nodes). */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  applyAttrs(e, attrs);
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

/** An SVG element with attributes. */
export function s<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Attrs = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  applyAttrs(e, attrs);
  return e;
}

/** The element with this id; throws naming the id when index.html lacks it. */
export function byId<T extends HTMLElement = HTMLElement>(id: string): T {
  const e = document.getElementById(id);
  if (!e) throw new Error(`index.html has no element #${id}`);
  return e as T;
}

/** Sets an attribute only when its value changes (keeps large overlays cheap to update). */
export function setAttr(e: Element, name: string, value: string): void {
  if (e.getAttribute(name) !== value) e.setAttribute(name, value);
}

/** Offers text, bytes or a Blob as a file download (the browser's save dialog or download bar). */
export function download(filename: string, data: string | Uint8Array | Blob, type: string): void {
  const url = URL.createObjectURL(new Blob([data as BlobPart], { type }));
  const a = h('a', { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A labelled <select> with (value, text) options. */
export function select(id: string, options: readonly (readonly [string, string])[], attrs: Attrs = {}): HTMLSelectElement {
  const e = h('select', { id, ...attrs });
  for (const [value, text] of options) e.append(h('option', { value }, text));
  return e;
}

/** Message text of anything thrown, in the page's language (i18n/errors.ts). */
export function errorText(e: unknown): string {
  return errorMessage(e);
}
