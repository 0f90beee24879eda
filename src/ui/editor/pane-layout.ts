/**
 * The editor's plot panes: one (Lattice, Direct) or two (Compare) Panes in #plots, which renderer draws them, the
 * world box they all fit (the undeformed lattice with room to drag, grown to all drawn content; kept fixed during a
 * gesture so the point under the pointer stays under it), and drawing a frame into each pane and its overlay.
 */
import { deformedControlPoints } from '../../core';
import type { GpuEvaluator } from '../../gpu';
import type { FrameModel } from './compute/frame-model';
import { Morph } from './compute/morph';
import type { PointerInput } from './input/pointer';
import type { Palette } from './render/palette';
import { Canvas2DRenderer } from './render/canvas2d';
import type { Renderer } from './render/pane-scene';
import { DETECTING, RendererChoice, type RenderState } from '../renderer-choice';
import { WebGpu2DRenderer } from './render/webgpu2d';
import { SceneBuilder } from './render/scene-builder';
import type { Store } from '../state/store';
import { pointLabelsShown } from '../state/view';
import { Pane } from './view/pane';
import { boundsOf, padBox, unionBox, type Box, type Margins } from './view/viewport';
import { num, t } from '../../i18n';

/** Drawn radius of a control point, CSS px (presentation mode: larger). */
const POINT_RADIUS = { normal: 6, presentation: 9 } as const;
/**
 * The size of the text inside a figure (tick labels, point labels), CSS px: a fraction of the pane's shorter side,
 * within bounds, so that it scales with the figure — larger in presentation mode (≥ 20 px on a 1920×1080 screen).
 */
const FIGURE_TEXT = { normal: { fraction: 0.026, min: 11, max: 18 }, presentation: { fraction: 0.03, min: 18, max: 32 } } as const;
/** Plot margins around the fitted box, in units of the figure's text size (room for the tick labels). */
const MARGINS_EM: Margins = { left: 3.8, right: 1.2, top: 2.2, bottom: 2.8 };

/** The figure text size of a pane of width × height CSS px. */
export function figureTextPx(width: number, height: number, presentation: boolean): number {
  const text = presentation ? FIGURE_TEXT.presentation : FIGURE_TEXT.normal;
  return Math.round(Math.min(text.max, Math.max(text.min, text.fraction * Math.min(width, height))));
}
/** Room around the undeformed lattice (fraction of its size) and around the drawn content. */
const LATTICE_PAD = 0.1;
const CONTENT_PAD = 0.03;

export interface PaneFrameLoop {
  readonly isStarted: boolean;
  drawNow(): void;
  schedule(): void;
}

/** Everything a frame draws into the panes. */
export interface PaneFrame {
  readonly model: FrameModel | null;
  readonly gridError: string | null;
  readonly palette: Palette;
  /** World positions of Direct mode's surface handles, 2 per handle. */
  readonly positions: Float64Array;
  readonly gpu: GpuEvaluator | null;
  /** The morph's t (1: the deformed surface; Direct mode draws t = 1). */
  readonly morph: number;
}

export class PaneLayout {
  readonly left: Pane;
  private right: Pane | null = null;
  private fitBox: Box | null = null;
  private fitted = false;
  /** Which renderer draws the panes (WebGPU when the device allows, else Canvas2D). */
  readonly renderers: RendererChoice<Renderer, Pane>;
  renderState: RenderState = { active: 'canvas2d', reason: DETECTING };
  private readonly morph = new Morph();
  /** The frame model as last drawn (the morph applied). */
  shown: FrameModel | null = null;

  constructor(
    private readonly plots: HTMLElement,
    private readonly store: Store,
    private readonly pointer: PointerInput,
    private readonly loop: PaneFrameLoop,
    /** What each pane draws (heat textures, the warped picture). */
    readonly scenes: SceneBuilder,
  ) {
    this.renderers = new RendererChoice<Renderer, Pane>(
      { canvas2d: (c) => new Canvas2DRenderer(c), webgpu: (gpu, c) => WebGpu2DRenderer.create(gpu, c) },
      () => loop.schedule(),
    );
    this.left = this.makePane('left', true);
    plots.append(this.left.root);
  }

  panes(): readonly Pane[] {
    return this.right ? [this.left, this.right] : [this.left];
  }

  /** Fits the panes to the content again on the next frame (a new lattice, a resize, presentation mode). */
  refit(): void {
    this.fitBox = null;
  }

  radius(): number {
    return this.store.page.presentation ? POINT_RADIUS.presentation : POINT_RADIUS.normal;
  }

  /** Puts one or two panes on the page for the mode. */
  layout(): void {
    const compare = this.store.view.mode === 'compare';
    if (compare && !this.right) {
      this.right = this.makePane('right', false);
      this.plots.append(this.right.root);
    } else if (!compare && this.right) {
      this.right.destroy();
      this.right = null;
    }
    this.plots.classList.toggle('two', compare);
  }

  /** Draws the frame into every pane (canvas and overlay); returns the renderer state it drew with. */
  draw(f: PaneFrame): RenderState {
    const st = this.store;
    const l = st.lattice;
    const v = st.view;
    const control = deformedControlPoints(l);
    const at = v.mode === 'direct' ? 1 : f.morph;
    const shownControl = at === 1 ? control : this.morph.controlPoints(l.base, l.displacements, at);
    const model = (this.shown = this.morph.frame(f.model, at));
    const panes = this.panes();
    for (const p of panes) p.measure();
    // One text size for every pane of the frame (the smallest pane's), so that both sides of Compare read alike.
    const textPx = Math.min(...panes.map((p) => figureTextPx(p.width, p.height, st.page.presentation)));
    const margins: Margins = { left: MARGINS_EM.left * textPx, right: MARGINS_EM.right * textPx, top: MARGINS_EM.top * textPx, bottom: MARGINS_EM.bottom * textPx };
    this.renderers.ensure(panes, f.gpu);
    this.renderState = this.renderers.state(panes);
    const dragging = st.inGesture || this.pointer.dragging;
    // The fit is the deformed content's (t = 1), so the view stands still while the morph plays.
    if (!this.fitBox || !dragging) this.fitBox = this.contentBox(control, f.model, f.positions);
    const sides = model?.sides ?? [];
    // During a gesture the mapping stays fixed, even if the pane's size changes: the point under the pointer
    // must stay under the pointer.
    const frozen = dragging && this.fitted;
    this.fitted = true;
    const handles = v.direct.handles;
    panes.forEach((pane, idx) => {
      if (frozen && pane.viewport.scale > 0 && pane.fittedOnce) {
        pane.viewport.width = pane.width;
        pane.viewport.height = pane.height;
      } else pane.viewport.fit(this.fitBox!, pane.width, pane.height, margins);
      pane.fittedOnce = true;
      const side = sides[idx] ?? null;
      pane.setMessage(side?.error ?? (idx === 0 ? f.gridError : null));
      pane.title.textContent = side ? (v.mode === 'compare' ? `${side.label}${side.error ? '' : ` · ${t('editor.ms', { ms: num(side.evalMs, 2) })}`}` : t('editor.pane.evaluator', { side: side.label })) : '';
      pane.title.title = side?.detail ?? '';
      pane.renderer.draw(this.scenes.paneScene(pane.viewport, idx, model, v, f.palette, pane.renderer.kind));
      pane.overlay.update({
        viewport: pane.viewport,
        margins,
        size: l.size,
        base: l.base,
        control: shownControl,
        weights: l.weights,
        selected: st.selected,
        hover: st.hover,
        arrows: v.layers.arrows,
        editable: v.mode !== 'direct',
        labels: !this.pointer.dragging,
        // Surface points are Direct mode's: elsewhere they are neither drawn nor focusable (their keys would move
        // the lattice by the pseudoinverse, which the mouse cannot do there either).
        handles: v.mode === 'direct' ? handles.map((hd, i) => ({ x: f.positions[2 * i], y: f.positions[2 * i + 1], u: hd.u, v: hd.v, pinned: hd.pinned })) : [],
        selectedHandles: st.selectedHandles,
        hoverHandle: st.hoverHandle,
        radius: this.radius(),
        textPx,
        pointLabels: pointLabelsShown(v),
      });
    });
    return this.renderState;
  }

  /** The pixels of a pane's canvas as drawn now (device pixels, RGBA, row-major), or null without that pane. */
  pixels(pane: 'left' | 'right'): { width: number; height: number; data: Uint8ClampedArray } | null {
    const p = pane === 'left' ? this.left : this.right;
    if (!p) return null;
    const c = document.createElement('canvas');
    c.width = p.canvas.width;
    c.height = p.canvas.height;
    const g = c.getContext('2d', { willReadFrequently: true })!;
    g.drawImage(p.canvas, 0, 0);
    return { width: c.width, height: c.height, data: g.getImageData(0, 0, c.width, c.height).data };
  }

  private contentBox(control: Float64Array, model: FrameModel | null, positions: Float64Array): Box {
    const l = this.store.lattice;
    const sets: ArrayLike<number>[] = [l.base, control, positions];
    // A grid on the GPU without its CPU copy adds nothing: a B-spline surface (positive weights) lies in the convex
    // hull of its control points, which are in the box already.
    for (const s of model?.sides ?? []) if (s.surface) sets.push(s.surface);
    return unionBox(padBox(boundsOf([l.base]), LATTICE_PAD), padBox(boundsOf(sets), CONTENT_PAD));
  }

  private makePane(id: 'left' | 'right', primary: boolean): Pane {
    const pane = new Pane(id, primary, () => {
      // Resizing a canvas clears it: draw again now (ResizeObserver runs before paint), not on the next frame.
      this.fitBox = null;
      if (this.loop.isStarted) this.loop.drawNow();
      else this.loop.schedule();
    });
    this.pointer.attach(pane);
    return pane;
  }
}
