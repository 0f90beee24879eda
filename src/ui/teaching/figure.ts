/**
 * The page side of a theory figure: an SVG element that shows a Sketch (sketch.ts: what the panel drew, as data),
 * draggable points on top (pointer and keyboard), the highlight of a formula's symbol, and the export buttons.
 * The SVG fills its column (viewBox); its text size follows the size it is shown at (text in figure units, with a
 * legibility floor on small screens and larger in presentation mode), and the figure redraws when that changes.
 */
import { exportFileName, exportFormat, type ExportFormatId } from '../../core';
import { point, t } from '../../i18n';
import { errorMessage } from '../../i18n/errors';
import { download } from '../dom';
import { downloadPng, PNG_SCALES, svgToPng } from '../png';
import { fmt } from './math';
import { sketchSvg, Sketch, FONT_PER_WIDTH, type Attrs, type SketchNode, type SketchOptions } from './sketch';

const SVG = 'http://www.w3.org/2000/svg';

/** Creates an SVG element with attributes. */
function svgEl<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Attrs = {}, parent?: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.appendChild(e);
  return e;
}

/** Creates an HTML element with attributes and text. */
export function htmlEl<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, text?: string, parent?: Element): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  parent?.appendChild(e);
  return e;
}

export interface Handle {
  /** Current world position. */
  get(): [number, number];
  /** Called with the proposed world position (the panel may constrain it). */
  set(x: number, y: number): void;
  label: string;
  /** Horizontal only (knots on an axis). */
  axis?: 'x';
  cls?: string;
}

export interface FigureOptions extends SketchOptions {
  /** Keyboard nudge in world units (shift: ×10). */
  step?: number;
  onChange?: () => void;
  /** Presentation mode (larger text), read on every draw. */
  presentation?: () => boolean;
}

/** Radius of a handle in the viewBox (CSS may restyle it). */
const HANDLE_R = 7;
/**
 * Rendered text size bounds in CSS px (legible on a phone, not shouting on a wide screen), normal and in
 * presentation mode, and the text's growth in presentation mode.
 */
const TEXT_PX = { min: 12.5, max: 19 };
const TEXT_PX_PRESENTING = { min: 16, max: 36 };
const PRESENTATION_TEXT = 1.4;
/** Below this shown width (CSS px) a figure is made taller, at least NARROW_ASPECT of its width high (a phone). */
const NARROW_PX = 520;
const NARROW_ASPECT = 0.8;
/** Computed style properties the SVG export writes inline. */
const EXPORTED_STYLE = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'opacity', 'font-size', 'font-family', 'font-weight'];

/** Renders a sketch node (and its tspans) as an SVG element. */
function nodeElement(n: SketchNode): SVGElement {
  const e = svgEl(n.tag, n.attrs);
  if (n.runs) for (const r of n.runs) svgEl('tspan', { ...(r.dx ? { dx: r.dx.toFixed(2) } : {}), ...(r.dy ? { dy: r.dy.toFixed(2) } : {}), 'font-size': r.size.toFixed(2) }, e).textContent = r.text;
  else if (n.text !== undefined) e.textContent = n.text;
  return e;
}

/** An SVG figure: the sketch's nodes in a content group, persistent handles on top. */
export class Figure {
  readonly svg: SVGSVGElement;
  readonly sketch: Sketch;
  private readonly content: SVGGElement;
  private readonly handleLayer: SVGGElement;
  private readonly handles: { h: Handle; node: SVGCircleElement }[] = [];
  private paint: ((s: Sketch) => unknown) | null = null;
  private shownWidth = 0;
  private hot: string | null = null;

  constructor(parent: HTMLElement, private readonly opts: FigureOptions) {
    this.sketch = new Sketch(opts);
    this.svg = svgEl('svg', { role: 'group', 'aria-label': opts.label, class: 'tp-figure' });
    parent.appendChild(this.svg);
    this.content = svgEl('g', {}, this.svg);
    this.handleLayer = svgEl('g', {}, this.svg);
    this.shownWidth = parent.getBoundingClientRect().width;
    this.setHeight(this.heightFor(this.shownWidth || this.opts.width));
    new ResizeObserver(() => this.resized()).observe(this.svg);
  }

  /** Text size in figure units for the width the figure is shown at. */
  private fontSize(): number {
    const present = this.opts.presentation?.() ?? false;
    const base = this.opts.width * FONT_PER_WIDTH * (present ? PRESENTATION_TEXT : 1);
    const scale = this.shownWidth / this.opts.width;
    const px = present ? TEXT_PX_PRESENTING : TEXT_PX;
    return scale > 0 ? Math.min(Math.max(base, px.min / scale), px.max / scale) : base;
  }

  /** The figure's height for the width it is shown at. */
  private heightFor(shown: number): number {
    return shown < NARROW_PX ? Math.max(this.opts.height, Math.round(this.opts.width * NARROW_ASPECT)) : this.opts.height;
  }

  private setHeight(height: number): void {
    this.sketch.height = height;
    this.svg.setAttribute('viewBox', `0 0 ${this.opts.width} ${height}`);
    this.svg.style.setProperty('--aspect', String(this.opts.width / height));
  }

  private resized(): void {
    const w = this.svg.getBoundingClientRect().width;
    if (!(w > 0)) return;
    this.shownWidth = w;
    this.svg.style.setProperty('--px', (this.opts.width / w).toFixed(4));
    const height = this.heightFor(w);
    const taller = height !== this.sketch.height;
    if (taller) this.setHeight(height);
    if (this.paint && (taller || Math.abs(this.fontSize() - this.sketch.fontSize) > 0.05)) this.draw(this.paint);
  }

  /** Redraws: clears the sketch, lets `paint` draw on it, shows the result and moves the handles. Returns paint's result. */
  draw<T>(paint: (s: Sketch) => T): T {
    this.paint = paint;
    this.sketch.clear();
    this.sketch.fontSize = this.fontSize();
    const result = paint(this.sketch);
    for (const { h } of this.handles) {
      const [x, y] = h.get();
      this.sketch.keepClear(x, y, HANDLE_R + 2);
    }
    this.sketch.finish();
    this.content.replaceChildren(...this.sketch.nodes.map(nodeElement));
    this.place();
    this.highlight(this.hot);
    return result;
  }

  /** Redraws with the last paint (after a change the figure's own state does not see, e.g. presentation mode). */
  refresh(): void {
    if (this.paint) this.draw(this.paint);
  }

  /** Highlights the marks of a formula symbol (data-sym), dimming the rest; null: none. */
  highlight(sym: string | null): void {
    this.hot = sym;
    this.svg.classList.toggle('tp-linking', sym !== null);
    for (const e of Array.from(this.content.children)) {
      const syms = (e.getAttribute('data-sym') ?? '').split(' ');
      e.classList.toggle('tp-hot', sym !== null && syms.includes(sym));
    }
  }

  /** Adds a draggable, focusable point. */
  addHandle(h: Handle): SVGCircleElement {
    const node = svgEl('circle', { r: HANDLE_R, class: 'tp-handle ' + (h.cls ?? ''), tabindex: 0, role: 'button', 'aria-roledescription': t('theory.figure.handleRole') }, this.handleLayer);
    const [x0, x1] = this.sketch.world;
    const step = this.opts.step ?? (x1 - x0) / 100;
    node.addEventListener('pointerdown', (e) => {
      node.setPointerCapture(e.pointerId);
      node.focus();
      e.preventDefault();
    });
    node.addEventListener('pointermove', (e) => {
      if (!node.hasPointerCapture(e.pointerId)) return;
      const m = this.svg.getScreenCTM();
      if (!m) return;
      const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
      const [x, y] = this.sketch.toWorld(p.x, p.y);
      h.set(x, h.axis === 'x' ? h.get()[1] : y);
      this.opts.onChange?.();
    });
    node.addEventListener('pointerup', (e) => node.releasePointerCapture(e.pointerId));
    node.addEventListener('keydown', (e) => {
      const s = e.shiftKey ? step * 10 : step;
      const [x, y] = h.get();
      let nx = x, ny = y;
      if (e.key === 'ArrowLeft') nx -= s;
      else if (e.key === 'ArrowRight') nx += s;
      else if (e.key === 'ArrowUp' && h.axis !== 'x') ny += s;
      else if (e.key === 'ArrowDown' && h.axis !== 'x') ny -= s;
      else return;
      e.preventDefault();
      h.set(nx, ny);
      this.opts.onChange?.();
    });
    this.handles.push({ h, node });
    this.place();
    return node;
  }

  /** Removes all handles. */
  clearHandles(): void {
    this.handleLayer.replaceChildren();
    this.handles.length = 0;
  }

  /** Moves the handles to their current positions and refreshes their labels. */
  place(): void {
    for (const { h, node } of this.handles) {
      const [x, y] = h.get();
      node.setAttribute('cx', this.sketch.X(x).toFixed(2));
      node.setAttribute('cy', this.sketch.Y(y).toFixed(2));
      node.setAttribute('aria-label', t('theory.figure.handle', { label: h.label, at: point(h.axis === 'x' ? [fmt(x)] : [fmt(x), fmt(y)]) }));
    }
  }

  /**
   * The figure as a standalone SVG document, with the computed styles (theme, presentation) written inline; at the
   * viewBox's size, or drawn at `width` × `height` when given.
   */
  toSvg(width?: number, height?: number): string {
    const handles: SketchNode[] = this.handles.map(({ node }) => ({ tag: 'circle', attrs: { cx: node.getAttribute('cx') ?? 0, cy: node.getAttribute('cy') ?? 0, r: HANDLE_R } }));
    const live = [...this.content.children, ...this.handles.map((x) => x.node)];
    const style = (i: number): { style: string; r?: string } => {
      const e = live[i];
      const cs = getComputedStyle(e);
      const r = e instanceof SVGCircleElement ? cs.getPropertyValue('r').replace('px', '') || undefined : undefined;
      return { style: EXPORTED_STYLE.map((p) => `${p}:${cs.getPropertyValue(p)}`).join(';'), r };
    };
    return sketchSvg(this.sketch, handles, style, this.paper(), width && height ? { width, height } : undefined);
  }

  /** The figure's drawing as a PNG of its size on screen (inside the border) times `scale`, on the figure's paper. */
  toPng(scale: number): Promise<Blob> {
    // The drawing's box on screen: the figure's size less its border (the viewBox fills the content box).
    const r = this.svg.getBoundingClientRect(), cs = getComputedStyle(this.svg);
    const w = r.width - parseFloat(cs.borderLeftWidth) - parseFloat(cs.borderRightWidth);
    const h = r.height - parseFloat(cs.borderTopWidth) - parseFloat(cs.borderBottomWidth);
    return svgToPng(this.toSvg(Math.round(w * scale), Math.round(h * scale)), w, h, scale, this.paper());
  }

  private paper(): string {
    return getComputedStyle(this.svg).backgroundColor || '#fff';
  }

  /** The figure as a TikZ picture in world coordinates. */
  toTikz(): string {
    return this.sketch.toTikz();
  }
}

/** Downloads text as a file of an export format (the core's format table gives its extension and MIME type). */
export function downloadAs(stem: string, format: ExportFormatId, text: string): void {
  download(exportFileName(stem, format), text, exportFormat(format).mime);
}

/** A row of export buttons for a figure: SVG, TikZ and PNG at each scale (PNG failures are said beside them). */
export function exportButtons(parent: HTMLElement, name: string, fig: () => Figure): HTMLElement {
  const bar = htmlEl('div', { class: 'tp-exports', role: 'group', 'aria-label': t('theory.figure.exports', { name }) }, undefined, parent);
  const svgB = htmlEl('button', { type: 'button' }, t('theory.figure.export', { format: exportFormat('svg').label }), bar);
  svgB.addEventListener('click', () => downloadAs(name, 'svg', fig().toSvg()));
  const tB = htmlEl('button', { type: 'button' }, t('theory.figure.export', { format: exportFormat('tikz').label }), bar);
  tB.addEventListener('click', () => downloadAs(name, 'tikz', fig().toTikz()));
  const problem = htmlEl('span', { class: 'tp-error', role: 'status' }, '');
  for (const scale of PNG_SCALES) {
    const b = htmlEl('button', { type: 'button', 'data-action': `png-${scale}`, title: t('theory.figure.pngTitle', { format: exportFormat('png').label, scale }) }, t('theory.figure.png', { format: exportFormat('png').label, scale }), bar);
    b.addEventListener('click', () => {
      problem.textContent = '';
      fig().toPng(scale).then((png) => downloadPng(name, png), (e: unknown) => { problem.textContent = t('theory.figure.pngFailed', { format: exportFormat('png').label, reason: errorMessage(e) }); });
    });
  }
  bar.appendChild(problem);
  return bar;
}
