/**
 * A picture of what the page shows now, for the PNG exports of the editor's panes and the 3D view: each canvas is
 * copied in the task that drew it (a WebGPU canvas is blank once its frame is presented), each SVG overlay becomes a
 * document of its own with the styles the page's stylesheet gives it written onto its elements (an SVG drawn as an
 * image sees no page stylesheet), and the layers are placed where they lie inside a root element.
 */
import { t } from '../i18n';
import { layersToPng, type PngLayer } from './png';

/** The style properties an overlay's look depends on (copied as presentation attributes). */
const SVG_PROPERTIES = [
  'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap', 'stroke-linejoin',
  'opacity', 'display', 'visibility', 'font-family', 'font-size', 'font-weight', 'font-style', 'text-anchor', 'dominant-baseline', 'paint-order',
] as const;

/** A copy of a canvas's pixels as they are now (call it in the task that drew them). Allocates the copy. */
export function copyCanvas(source: HTMLCanvasElement): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = Math.max(1, source.width);
  c.height = Math.max(1, source.height);
  const g = c.getContext('2d');
  if (!g) throw new Error(t('chrome.png.noCopyCanvas'));
  g.drawImage(source, 0, 0);
  return c;
}

/**
 * The SVG element as a standalone document of width × height CSS px: a deep copy whose every element carries its
 * computed style (SVG_PROPERTIES) as attributes, without the page's focus rings and invisible hit areas.
 */
export function svgSnapshot(svg: SVGSVGElement, width: number, height: number): string {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const from = [svg, ...Array.from(svg.querySelectorAll('*'))];
  const to = [copy, ...Array.from(copy.querySelectorAll('*'))];
  from.forEach((el, i) => {
    const cs = getComputedStyle(el);
    const out = to[i];
    for (const p of SVG_PROPERTIES) {
      const v = cs.getPropertyValue(p);
      if (v !== '') out.setAttribute(p, v);
    }
    out.removeAttribute('class');
    out.removeAttribute('tabindex');
  });
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.setAttribute('width', String(width));
  copy.setAttribute('height', String(height));
  if (!copy.hasAttribute('viewBox')) copy.setAttribute('viewBox', `0 0 ${width} ${height}`);
  return new XMLSerializer().serializeToString(copy);
}

/** The first opaque background colour of the element or its ancestors (the page's paper), else white. */
export function paperOf(el: Element): string {
  for (let e: Element | null = el; e; e = e.parentElement) {
    const c = getComputedStyle(e).backgroundColor;
    if (c && c !== 'transparent' && !/rgba\([^)]*,\s*0\)$/.test(c)) return c;
  }
  return '#fff';
}

/** A canvas or an SVG overlay inside a picture's root. */
export type PicturePart = HTMLCanvasElement | SVGSVGElement;

/**
 * The parts as one PNG of the root's CSS size times `scale` on the root's paper, each part placed where it lies in
 * the root. Canvases are copied before anything is awaited: call it in the task that drew them.
 */
export function picturePng(root: Element, parts: readonly PicturePart[], scale: number): Promise<Blob> {
  const r = root.getBoundingClientRect();
  const layers: PngLayer[] = [];
  for (const part of parts) {
    const b = part.getBoundingClientRect();
    if (!(b.width > 0 && b.height > 0)) continue;
    const at = { x: b.left - r.left, y: b.top - r.top, width: b.width, height: b.height };
    layers.push({ content: part instanceof HTMLCanvasElement ? copyCanvas(part) : svgSnapshot(part, b.width, b.height), at });
  }
  return layersToPng(layers, r.width, r.height, scale, paperOf(root));
}
