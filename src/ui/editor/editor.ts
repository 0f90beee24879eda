/**
 * The lattice editor (Compare, Lattice and Direct mode): composes its parts — the frame loop, the grid source, the
 * plot panes, pointer and keyboard input, the panels of the registry, files and exports — and draws one frame per
 * animation frame when the store changed. State flows one way: the store changes, the editor draws.
 */
import type { Lattice } from '../../core';
import type { Announcer } from '../a11y/announcer';
import type { StatusLine } from '../chrome/status-line';
import type { FrameModel } from './compute/frame-model';
import { byId } from '../dom';
import { picturePng } from '../picture';
import { addHandle, nudgeHandles } from './edit/direct-ops';
import { Legend } from './panels/legend';
import type { Panel, PanelContext } from './panels/panel';
import { shownCells } from './panels/table-panel';
import { readPalette, type Palette } from './render/palette';
import { DETECTING, REBUILDING, STARTING, type RenderState } from '../renderer-choice';
import { drawSampleImage, SAMPLE_SIZE } from './render/sample-image';
import { SceneBuilder } from './render/scene-builder';
import type { Preset } from '../state/presets';
import type { Change, Store } from '../state/store';
import type { Mode } from '../state/view';
import type { Backend } from '../backend';
import { EditorExports } from './exports';
import { Files } from './files';
import { FrameLoop, type FrameInfo, type FrameResult } from './frame-loop';
import { GridSource } from './grid-source';
import { EditorInteraction } from './interaction';
import { PaneLayout } from './pane-layout';
import { PANELS, shownIn, type PanelEntry } from './panel-registry';
import { SceneOrigin } from './scene-origin';
import { language, localiseNumberText, point, t, type MessageKey } from '../../i18n';

/** What a screen reader hears when the mode changes. */
const MODE_SAID: Record<Mode, MessageKey> = { compare: 'editor.mode.compare', lattice: 'editor.mode.lattice', direct: 'editor.mode.direct' };

/** How long rendererSettled waits for a renderer still starting (a stuck driver), ms. */
const RENDERER_SETTLE_MS = 20_000;
const RENDERER_POLL_MS = 20;

export interface EditorContext {
  readonly store: Store;
  readonly announcer: Announcer;
  readonly status: StatusLine;
  readonly backend: Backend;
  /** The preset the store's initial scene is (null: another scene). */
  readonly initialPreset: Preset | null;
  /** Shows a 3D lattice (from another FFD tool's file) in the 3D tab. */
  readonly openThreeD: (lattice: Lattice, name: string) => void;
}

export class Editor {
  readonly store: Store;
  readonly loop: FrameLoop;
  readonly grid: GridSource;
  readonly layout: PaneLayout;
  readonly interaction: EditorInteraction;
  readonly files: Files;
  readonly origin: SceneOrigin;
  private readonly panels: { entry: PanelEntry; panel: Panel }[];
  private readonly legend = new Legend(byId('legend'));
  private readonly caption = byId('caption');
  private readonly workspace = byId('workspace');
  private palette: Palette | null = null;
  /** The page state the editor last followed (theme and presentation change colours and the fit). */
  private seen = { theme: '', presentation: false, section: null as string | null };
  /** What the editor last said in the status line about the loaded preset (null: nothing). */
  private originSaid: string | null = null;

  constructor(private readonly ctx: EditorContext) {
    const store = (this.store = ctx.store);
    this.origin = new SceneOrigin(store, ctx.initialPreset);
    this.loop = new FrameLoop(
      (recompute) => this.drawFrame(recompute),
      (info) => this.showFrame(info),
    );
    this.interaction = new EditorInteraction(store, ctx.announcer, {
      flush: () => this.loop.flush(),
      input: (t) => this.loop.input(t),
      directDragChanged: () => this.loop.schedule(),
      // The selection Enter just made reaches the panel with the next frame; draw it now so the fields are enabled
      // before they take focus (a late frame otherwise left the focus on the point).
      openEntry: () => {
        this.loop.flush();
        for (const { panel } of this.panels) panel.focusEntry?.();
      },
    });
    const sample = { texture: { image: drawSampleImage(), width: SAMPLE_SIZE, height: SAMPLE_SIZE }, name: t('editor.picture.builtIn') };
    this.layout = new PaneLayout(byId('plots'), store, this.interaction.pointer, this.loop, new SceneBuilder(sample));
    this.grid = new GridSource(store, {
      evaluator: () => ctx.backend.evaluator,
      takeInput: () => this.loop.takeInput(),
      invalidate: () => this.loop.invalidate(),
      gpuFailed: (error) => {
        ctx.status.say(t('editor.gpu.failedStatus', { error }), 'error');
        ctx.backend.fallBack(t('editor.gpu.failed', { error }));
      },
      workersFailed: (reason) => ctx.status.say(t('editor.grid.workersFailedStatus', { reason }), 'error'),
    });
    this.interaction.attach(this.layout, this.grid);
    const say = (text: string, kind?: 'info' | 'error') => ctx.status.say(text, kind);
    const announce = (text: string) => ctx.announcer.say(text);
    this.files = new Files(store, { say, announce, picture: (p) => this.usePicture(p), threeD: ctx.openThreeD });
    const exports = new EditorExports(store, {
      model: () => this.grid.model,
      gridError: () => this.grid.gridError,
      say,
      picture: (scale) => this.picturePng(scale),
    });
    const deps = {
      store,
      interaction: this.interaction,
      files: this.files,
      exports,
      announce,
      picture: { name: () => this.layout.scenes.picture.name, useSample: () => this.usePicture(sample) },
      directByNumbers: (x: number, y: number, dx: number, dy: number) => this.directByNumbers(x, y, dx, dy),
    };
    this.panels = PANELS.map((entry) => ({ entry, panel: entry.create(deps) }));
    const side = byId('side');
    const below = byId('table-host');
    for (const { entry, panel } of this.panels) (entry.slot === 'side' ? side : below).append(panel.root);
    store.subscribe((c) => this.changed(c));
    this.arrange();
  }

  /** Draws the first frame (the store holds the scene of the link, if any). */
  start(): void {
    this.loop.start();
  }

  /** The backend changed: forget the GPU grid and evaluate again. */
  backendChanged(noGpuReason: string): void {
    this.layout.renderers.noGpuReason(noGpuReason);
    this.grid.reset();
    this.loop.invalidate();
  }

  /** The panels presentation mode folds away. */
  foldable(): HTMLElement[] {
    return this.panels.filter((p) => p.entry.foldInPresentation).map((p) => p.panel.root);
  }

  get model(): FrameModel | null {
    return this.grid.model;
  }

  /** The displacement table's cells as shown, after drawing any waiting change. */
  tableCells(): string[][] {
    this.loop.flush();
    return shownCells(this.store, this.grid.model);
  }

  setMode(m: Mode): void {
    if (this.store.view.mode === m) return;
    this.store.batch(() => {
      this.store.setView((v) => (v.mode = m));
      this.store.select(null);
      this.store.selectHandles([]);
    });
    this.ctx.announcer.say(t(MODE_SAID[m]));
  }

  loadPreset(id: string): void {
    const p = this.origin.load(id);
    if (!p) return;
    this.originSaid = t('editor.origin.loaded', { label: p.label });
    this.ctx.status.say(this.originSaid);
    this.ctx.announcer.say(t('editor.origin.loadedSaid', { label: p.label }));
  }

  /**
   * The thesis's FFD3 input: hold the surface point at world (x, y) (or the held point already there) and move it
   * by (dx, dy) — one undo step. Returns an error text, or null.
   */
  directByNumbers(x: number, y: number, dx: number, dy: number): string | null {
    const st = this.store;
    const positions = this.interaction.handlePositions();
    let k = -1;
    for (let i = 0; 2 * i < positions.length && k < 0; i++) if (Math.hypot(positions[2 * i] - x, positions[2 * i + 1] - y) < 1e-6) k = i;
    st.begin();
    if (k < 0) {
      const hit = this.interaction.pointer.pickParameters(x, y, 1e-9);
      if (!hit) {
        st.cancel();
        return t('editor.direct.notOnSurface', { point: point([localiseNumberText(String(x), language()), localiseNumberText(String(y), language())]) });
      }
      k = addHandle(st, hit.u, hit.v);
    }
    st.selectHandles([k]);
    nudgeHandles(st, [k], dx, dy);
    st.commit();
    this.ctx.announcer.say(this.interaction.describeHandle(k));
    this.interaction.focusHandle(k);
    return null;
  }

  /**
   * Resolves after the first frame drawn by the renderer the page settles on (WebGPU once its pipelines are
   * built, else Canvas2D) with everything it asked for (Canvas2D draws a GPU grid from its CPU copy, read back);
   * gives up waiting after 20 s (a stuck driver) and resolves with what draws then.
   */
  async rendererSettled(): Promise<RenderState> {
    const until = performance.now() + RENDERER_SETTLE_MS;
    for (;;) {
      await this.loop.nextFrame();
      const r = this.layout.renderState;
      const starting = r.active === 'canvas2d' && (r.reason === STARTING || r.reason === DETECTING || r.reason === REBUILDING);
      const waiting = starting || this.grid.gpu.copyPending;
      if (!waiting || performance.now() > until) return r;
      await new Promise((res) => setTimeout(res, RENDERER_POLL_MS));
    }
  }

  /** A pane's canvas pixels as drawn now: draws a frame and copies the canvas in the same task. */
  canvasPixels(pane: 'left' | 'right'): { width: number; height: number; data: Uint8ClampedArray } {
    this.loop.drawNow();
    const px = this.layout.pixels(pane);
    if (!px) throw new Error(`there is no ${pane} pane in ${this.store.view.mode} mode`);
    return px;
  }

  /** "Fig. 3.4 … (edited)." replaces "Loaded Fig. 3.4 …" (and back after Undo) while the status line says it. */
  private sayOrigin(): void {
    const label = this.origin.label();
    if (label === null || this.originSaid === null || this.ctx.status.said !== this.originSaid) return;
    this.originSaid = this.origin.state?.edited ? `${label}.` : t('editor.origin.loaded', { label });
    this.ctx.status.say(this.originSaid);
  }

  /** The plot panes (canvas and overlays) as drawn now, as one PNG at `scale`: draws a frame and copies it at once. */
  picturePng(scale: number): Promise<Blob> {
    this.loop.drawNow();
    return picturePng(byId('plots'), this.layout.panes().flatMap((p) => [p.canvas, p.lines, p.svg]), scale);
  }

  private usePicture(p: SceneBuilder['picture']): void {
    this.layout.scenes.picture = p;
    this.store.setView((v) => (v.layers.picture = true));
  }

  private changed(c: ReadonlySet<Change>): void {
    if (c.has('structure') || c.has('values')) this.grid.valuesChanged();
    // An edit shows the lattice as it is: the morph ends at the deformed surface (drags and keys act on t = 1).
    if ((c.has('structure') || c.has('values')) && this.store.morph !== 1) this.store.setMorph(1);
    if (this.origin.changed(c)) this.sayOrigin();
    if (c.has('view')) this.arrange();
    const restyled = c.has('page') && this.pageChanged();
    if (restyled || c.has('structure') || c.has('values') || c.has('view')) this.loop.invalidate();
    else this.loop.schedule();
  }

  /**
   * Theme and presentation change the colours and the fit; a section shown hides the workspace (and the editor
   * fits again when it comes back). Returns whether the editor must draw anew.
   */
  private pageChanged(): boolean {
    const p = this.store.page;
    const s = this.seen;
    if (p.theme === s.theme && p.presentation === s.presentation && p.section === s.section) return false;
    if (p.section !== s.section) {
      this.workspace.hidden = p.section !== null;
      this.ctx.status.sectionShown(p.section !== null);
    }
    this.seen = { theme: p.theme, presentation: p.presentation, section: p.section };
    this.palette = null;
    this.layout.refit();
    return true;
  }

  /** The panes and the panels of the mode. */
  private arrange(): void {
    this.layout.layout();
    const mode = this.store.view.mode;
    for (const { entry, panel } of this.panels) if (entry.modes) panel.root.hidden = !shownIn(entry, mode);
  }

  private drawFrame(recompute: boolean): FrameResult {
    if (recompute && this.grid.recompute()) this.layout.refit();
    const computeEnd = performance.now();
    const st = this.store;
    const positions = this.interaction.updatePositions();
    this.palette ??= readPalette();
    const render = this.layout.draw({ model: this.grid.model, gridError: this.grid.gridError, palette: this.palette, positions, gpu: this.gpuEvaluator(), morph: st.morph });
    this.ctx.status.setRenderer(render);
    st.setPage({ renderer: render.active });
    const model = this.grid.model;
    const ctx: PanelContext = { store: st, frame: model, gridError: this.grid.gridError, directDrag: this.interaction.directDrag, handlePositions: positions };
    const mode = st.view.mode;
    for (const { entry, panel } of this.panels) if (shownIn(entry, mode)) panel.update(ctx);
    const v = st.view;
    this.legend.update(v.mode === 'compare', (model?.sides ?? []).map((s) => s.label), v.layers.ghost, this.layout.scenes.heatLegend(model, v), v.layers.picture);
    const caption = this.origin.caption(model, this.grid.density());
    if (this.caption.textContent !== caption) {
      this.caption.textContent = caption;
      this.caption.title = caption;
    }
    return { computeEnd, inputStamp: this.grid.inputStamp() };
  }

  private showFrame(info: FrameInfo): void {
    this.ctx.status.setFrame(info.totalMs, info.computeMs, info.drawMs, this.grid.model?.counts ?? null, this.grid.whereText());
  }

  private gpuEvaluator() {
    const e = this.ctx.backend.evaluator;
    return e?.backend === 'webgpu' ? e.gpu : null;
  }
}
