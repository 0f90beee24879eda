/**
 * Pictures for slides: what a figure shows, as a PNG at 1×, 2× or 4× its size on screen. A layer is either an SVG
 * document (a Theory figure, an editor pane's overlay) or a canvas (an editor pane's drawing, the 3D view); layers
 * are drawn in order onto one canvas of the CSS size times the scale.
 *
 * An SVG drawn as an image is a document of its own: it cannot use the page's fonts. So before it is drawn, the
 * page's @font-face rules for the families the SVG names are copied into the SVG's own <style>, each font file
 * fetched from the page's origin and inlined as a data: URL. The PNG then shows the same text on every machine.
 */
import { exportFileName, exportFormat } from '../core';
import { t } from '../i18n';
import { download } from './dom';

/** The scales the page offers (device pixels per CSS pixel of the picture). */
export const PNG_SCALES = [1, 2, 4] as const;

/** A picture's content: SVG document text, or a canvas. */
export type PngContent = string | HTMLCanvasElement;

/** Where a layer lies in the picture, CSS px from its top left. */
export interface PngPlace {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** A layer of a picture: content stretched to the whole picture, or placed in a rectangle of it (a pane of several). */
export type PngLayer = PngContent | { readonly content: PngContent; readonly at: PngPlace };

/** Data URLs of the font files fetched so far (a font file is fetched once per page). */
const fontData = new Map<string, Promise<string>>();

function dataUrl(url: string): Promise<string> {
  let p = fontData.get(url);
  if (!p) {
    p = fetch(url)
      .then((r) => {
        if (!r.ok) throw new Error(`font ${url}: HTTP ${r.status}`);
        return r.blob();
      })
      .then((b) => new Promise<string>((resolve, reject) => {
        const reader = new FileReader();
        reader.onload = () => resolve(String(reader.result));
        reader.onerror = () => reject(reader.error ?? new Error(`font ${url} could not be read`));
        reader.readAsDataURL(b);
      }));
    p.catch(() => fontData.delete(url));
    fontData.set(url, p);
  }
  return p;
}

/** Code point ranges of a unicode-range descriptor ("U+0000-00FF,U+0131,U+02??"); empty: every code point. */
export function unicodeRanges(descriptor: string): [number, number][] {
  const out: [number, number][] = [];
  for (const part of descriptor.split(',')) {
    const m = /^\s*U\+([0-9a-f?]+)(?:-([0-9a-f]+))?\s*$/i.exec(part);
    if (!m) continue;
    const lo = parseInt(m[1].replace(/\?/g, '0'), 16);
    const hi = m[2] ? parseInt(m[2], 16) : parseInt(m[1].replace(/\?/g, 'f'), 16);
    out.push([lo, hi]);
  }
  return out;
}

/** Whether some character of `text` falls in the ranges (no ranges: always). */
export function coversSome(ranges: readonly [number, number][], text: string): boolean {
  if (ranges.length === 0) return true;
  for (const ch of text) {
    const c = ch.codePointAt(0)!;
    if (ranges.some(([lo, hi]) => c >= lo && c <= hi)) return true;
  }
  return false;
}

/** The first url(…) of a src descriptor, resolved against the stylesheet that holds it. */
function fontUrl(src: string, base: string): string | null {
  const m = /url\(\s*(['"]?)([^'")]+)\1\s*\)/.exec(src);
  return m ? new URL(m[2], base).href : null;
}

/** The family names an SVG document uses (font-family properties and attributes). */
export function svgFamilies(svg: string): Set<string> {
  const names = new Set<string>();
  const text = svg.replace(/&quot;|&#34;/g, "'").replace(/&apos;|&#39;/g, "'");
  for (const m of text.matchAll(/font-family\s*(?:=\s*"([^"]*)"|:\s*([^;"]*))/g))
    for (const f of (m[1] ?? m[2]).split(',')) names.add(f.trim().replace(/^['"]|['"]$/g, ''));
  return names;
}

/**
 * The @font-face rules (with data: URLs) of the page's faces that the SVG uses: its families, and only the faces
 * whose unicode-range covers some character of it.
 */
export async function embeddedFontCss(svg: string): Promise<string> {
  const families = svgFamilies(svg);
  const rules: Promise<string>[] = [];
  for (const sheet of Array.from(document.styleSheets)) {
    let list: CSSRuleList;
    try {
      list = sheet.cssRules;
    } catch {
      continue; // a stylesheet of another origin (none on this page) cannot be read
    }
    for (const rule of Array.from(list)) {
      if (!(rule instanceof CSSFontFaceRule)) continue;
      const st = rule.style;
      const family = st.getPropertyValue('font-family').trim().replace(/^['"]|['"]$/g, '');
      if (!families.has(family) || !coversSome(unicodeRanges(st.getPropertyValue('unicode-range')), svg)) continue;
      const url = fontUrl(st.getPropertyValue('src'), sheet.href ?? document.baseURI);
      if (!url) continue;
      const descriptors = ['font-weight', 'font-style', 'unicode-range']
        .map((d) => [d, st.getPropertyValue(d).trim()] as const)
        .filter(([, v]) => v !== '')
        .map(([d, v]) => `${d}:${v};`)
        .join('');
      rules.push(dataUrl(url).then((u) => `@font-face{font-family:"${family}";src:url(${u});${descriptors}}`));
    }
  }
  return (await Promise.all(rules)).join('\n');
}

/** The SVG document with the page's fonts it uses embedded in its own <style> (see the module comment). */
export async function svgWithFonts(svg: string): Promise<string> {
  const css = await embeddedFontCss(svg);
  if (!css) return svg;
  const open = svg.indexOf('<svg');
  const end = open < 0 ? -1 : svg.indexOf('>', open);
  if (end < 0) throw new Error('svgWithFonts: the text has no <svg> element');
  return `${svg.slice(0, end + 1)}\n<style>${css}</style>${svg.slice(end + 1)}`;
}

async function svgImage(svg: string): Promise<HTMLImageElement> {
  const url = URL.createObjectURL(new Blob([await svgWithFonts(svg)], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    return img;
  } finally {
    URL.revokeObjectURL(url);
  }
}

/**
 * The layers drawn in order onto a canvas of round(widthCss · scale) × round(heightCss · scale) pixels (a canvas
 * layer is stretched to it or to its place, an SVG layer drawn at that size), on `background` when given, as a PNG Blob.
 */
export async function layersToPng(layers: readonly PngLayer[], widthCss: number, heightCss: number, scale: number, background?: string): Promise<Blob> {
  if (!(widthCss > 0 && heightCss > 0)) throw new RangeError(t('chrome.png.badSize', { width: widthCss, height: heightCss }));
  if (!(scale > 0 && scale <= 8)) throw new RangeError(t('chrome.png.badScale', { scale }));
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(widthCss * scale);
  canvas.height = Math.round(heightCss * scale);
  const g = canvas.getContext('2d');
  if (!g) throw new Error(t('chrome.png.noCanvas'));
  if (background) {
    g.fillStyle = background;
    g.fillRect(0, 0, canvas.width, canvas.height);
  }
  const whole: PngPlace = { x: 0, y: 0, width: widthCss, height: heightCss };
  const placed = layers.map((l) => (typeof l === 'string' || l instanceof HTMLCanvasElement ? { content: l, at: whole } : l));
  const images = await Promise.all(placed.map((l) => (typeof l.content === 'string' ? svgImage(l.content) : l.content)));
  images.forEach((img, i) => {
    const at = placed[i].at;
    g.drawImage(img, at.x * scale, at.y * scale, at.width * scale, at.height * scale);
  });
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error(t('chrome.png.noPng')))), 'image/png'));
}

/** One SVG document as a PNG of round(widthCss · scale) × round(heightCss · scale) pixels, on `background` when given. */
export function svgToPng(svg: string, widthCss: number, heightCss: number, scale: number, background?: string): Promise<Blob> {
  return layersToPng([svg], widthCss, heightCss, scale, background);
}

/** Offers a PNG as a download named stem.png (the core's format table gives the extension and MIME type). */
export function downloadPng(stem: string, png: Blob): void {
  download(exportFileName(stem, 'png'), png, exportFormat('png').mime);
}
