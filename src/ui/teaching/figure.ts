/**
 * The page side of a theory figure: an SVG element that shows a Sketch (sketch.ts: what the panel drew, as data)
 * and draggable points on top (pointer and keyboard), and the export buttons.
 */
import { exportFileName, exportFormat, type ExportFormatId } from '../../core';
import { fmt } from './math';
import { sketchSvg, Sketch, type Attrs, type SketchNode, type SketchOptions } from './sketch';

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
}

/** Radius of a handle in the viewBox (CSS may restyle it). */
const HANDLE_R = 7;
/** Computed style properties the SVG export writes inline. */
const EXPORTED_STYLE = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'opacity', 'font-size', 'font-family', 'font-weight'];

/** An SVG figure: the sketch's nodes in a content group, persistent handles on top. */
export class Figure {
  readonly svg: SVGSVGElement;
  readonly sketch: Sketch;
  private readonly content: SVGGElement;
  private readonly handleLayer: SVGGElement;
  private readonly handles: { h: Handle; node: SVGCircleElement }[] = [];

  constructor(parent: HTMLElement, private readonly opts: FigureOptions) {
    this.sketch = new Sketch(opts);
    this.svg = svgEl('svg', { viewBox: `0 0 ${opts.width} ${opts.height}`, role: 'group', 'aria-label': opts.label, class: 'tp-figure' });
    this.svg.style.width = `${opts.width}px`;
    parent.appendChild(this.svg);
    this.content = svgEl('g', {}, this.svg);
    this.handleLayer = svgEl('g', {}, this.svg);
  }

  /** Redraws: clears the sketch, lets `paint` draw on it, shows the result and moves the handles. Returns paint's result. */
  draw<T>(paint: (s: Sketch) => T): T {
    this.sketch.clear();
    const result = paint(this.sketch);
    this.content.replaceChildren(
      ...this.sketch.nodes.map((n) => {
        const e = svgEl(n.tag, n.attrs);
        if (n.text !== undefined) e.textContent = n.text;
        return e;
      }),
    );
    this.place();
    return result;
  }

  /** Adds a draggable, focusable point. */
  addHandle(h: Handle): SVGCircleElement {
    const node = svgEl('circle', { r: HANDLE_R, class: 'tp-handle ' + (h.cls ?? ''), tabindex: 0, role: 'button', 'aria-roledescription': 'draggable point' }, this.handleLayer);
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
      node.setAttribute('aria-label', `${h.label} at (${fmt(x)}, ${h.axis === 'x' ? '' : fmt(y)}); arrow keys move it`.replace(', )', ')'));
    }
  }

  /** The figure as a standalone SVG document, with the computed styles (theme, presentation) written inline. */
  toSvg(): string {
    const handles: SketchNode[] = this.handles.map(({ node }) => ({ tag: 'circle', attrs: { cx: node.getAttribute('cx') ?? 0, cy: node.getAttribute('cy') ?? 0, r: HANDLE_R } }));
    const live = [...this.content.children, ...this.handles.map((x) => x.node)];
    const style = (i: number): { style: string; r?: string } => {
      const e = live[i];
      const cs = getComputedStyle(e);
      const r = e instanceof SVGCircleElement ? cs.getPropertyValue('r').replace('px', '') || undefined : undefined;
      return { style: EXPORTED_STYLE.map((p) => `${p}:${cs.getPropertyValue(p)}`).join(';'), r };
    };
    return sketchSvg(this.sketch, handles, style, getComputedStyle(this.svg).backgroundColor || '#fff');
  }

  /** The figure as a TikZ picture in world coordinates. */
  toTikz(): string {
    return this.sketch.toTikz();
  }
}

/** Starts a file download of text. */
function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Downloads text as a file of an export format (the core's format table gives its extension and MIME type). */
export function downloadAs(stem: string, format: ExportFormatId, text: string): void {
  download(exportFileName(stem, format), text, exportFormat(format).mime);
}

/** A row of export buttons for a figure: SVG and TikZ. */
export function exportButtons(parent: HTMLElement, name: string, fig: () => Figure): HTMLElement {
  const bar = htmlEl('div', { class: 'tp-exports' }, undefined, parent);
  const svgB = htmlEl('button', { type: 'button' }, `Export ${exportFormat('svg').label}`, bar);
  svgB.addEventListener('click', () => downloadAs(name, 'svg', fig().toSvg()));
  const tB = htmlEl('button', { type: 'button' }, `Export ${exportFormat('tikz').label}`, bar);
  tB.addEventListener('click', () => downloadAs(name, 'tikz', fig().toTikz()));
  return bar;
}
