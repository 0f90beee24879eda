/**
 * One plot pane: a canvas (the dense surface, drawn by a Renderer) under two SVG layers — the lines (axes,
 * control polygon) and, on top in its own compositing layer, the handles, so that a drag repaints the polygon
 * without repainting thousands of handles — all the pane's CSS size, with a title. Reports size and device-pixel-ratio changes so the page redraws crisp.
 */
import { h, s } from '../../dom';
import { Overlay } from '../overlay/overlay';
import { Canvas2DRenderer } from '../render/canvas2d';
import type { Renderer } from '../render/pane-scene';
import { Viewport } from './viewport';
import { t } from '../../../i18n';

export class Pane {
  readonly root: HTMLDivElement;
  readonly canvas: HTMLCanvasElement;
  /** Top layer: the handles (control points, surface points) — focus targets and pointer input. */
  readonly svg: SVGSVGElement;
  /** Middle layer: axes, control polygon, displacement arrows (redrawn every frame of a drag). */
  readonly lines: SVGSVGElement;
  readonly overlay: Overlay;
  readonly viewport = new Viewport();
  readonly title: HTMLDivElement;
  readonly message: HTMLDivElement;
  renderer: Renderer;
  width = 1;
  height = 1;
  dpr = 1;
  /** Whether the viewport has been fitted at least once (a gesture keeps that mapping). */
  fittedOnce = false;
  /** True once destroy() ran (a renderer built for it afterwards is thrown away). */
  destroyed = false;
  private readonly observer: ResizeObserver;

  constructor(
    readonly id: 'left' | 'right',
    readonly primary: boolean,
    onResize: () => void,
  ) {
    this.canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
    this.canvas.dataset.testid = `canvas-${id}`;
    this.lines = s('svg', { class: 'plot-lines', xmlns: 'http://www.w3.org/2000/svg', 'aria-hidden': 'true' });
    this.svg = s('svg', { class: 'plot-overlay', xmlns: 'http://www.w3.org/2000/svg' });
    this.svg.dataset.testid = `overlay-${id}`;
    if (primary) {
      this.svg.id = 'plot';
      // Focusable by script only (Escape from a point lands here, so the next Tab enters the lattice again).
      this.svg.setAttribute('tabindex', '-1');
    }
    this.svg.setAttribute('role', 'group');
    this.svg.setAttribute('aria-label', t(primary ? 'editor.pane.primary' : 'editor.pane.second'));
    this.title = h('div', { class: 'pane-title' });
    this.message = h('div', { class: 'pane-message', role: 'note', hidden: true });
    this.root = h('div', { class: 'pane', 'data-pane': id }, this.canvas, this.lines, this.svg, this.title, this.message);
    this.overlay = new Overlay(this.lines, this.svg, primary);
    this.renderer = new Canvas2DRenderer(this.canvas);
    this.observer = new ResizeObserver(() => {
      if (this.measure()) onResize();
    });
    this.observer.observe(this.root);
  }

  /** Reads the pane's CSS size and the device pixel ratio; returns whether either changed. */
  measure(): boolean {
    const r = this.root.getBoundingClientRect();
    const w = Math.max(1, Math.floor(r.width));
    const hh = Math.max(1, Math.floor(r.height));
    const dpr = window.devicePixelRatio || 1;
    const changed = w !== this.width || hh !== this.height || dpr !== this.dpr;
    this.width = w;
    this.height = hh;
    this.dpr = dpr;
    if (changed) this.renderer.resize(w, hh, dpr);
    return changed;
  }

  /** Swaps in another renderer (e.g. WebGPU) drawing on `canvas`, which replaces the current canvas. */
  useRenderer(renderer: Renderer, canvas: HTMLCanvasElement): void {
    this.renderer.destroy();
    canvas.className = 'plot-canvas';
    canvas.dataset.testid = `canvas-${this.id}`;
    canvas.setAttribute('aria-hidden', 'true');
    this.canvas.replaceWith(canvas);
    (this as { canvas: HTMLCanvasElement }).canvas = canvas;
    this.renderer = renderer;
    this.renderer.resize(this.width, this.height, this.dpr);
  }

  setMessage(text: string | null): void {
    this.message.hidden = text === null;
    this.message.textContent = text ?? '';
  }

  destroy(): void {
    this.destroyed = true;
    this.observer.disconnect();
    this.renderer.destroy();
    this.root.remove();
  }
}
