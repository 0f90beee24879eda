/**
 * The page: wires the store to the plot panes (canvas + SVG overlay), the panels, pointer and keyboard input, the
 * URL state, files and exports, and draws one frame per animation frame when something changed.
 */
import { cloneLattice, controlMultiIndex, FfdError, deformedControlPoints, parseScene, sceneToObject, serializeScene, type Lattice } from '../core';
import { Announcer } from './a11y/announcer';
import { adapterLabel, type AutoEvaluator } from '../gpu';
import { computeFrame, viewCounts, type FrameModel, type GridOverride } from './compute/frame-model';
import { GpuGrid } from './compute/gpu-grid';
import { byId, download, errorText, h } from './dom';
import { controlPosition } from './edit/control-ops';
import { addHandle, handlePosition, nudgeHandles, type DirectDrag } from './edit/direct-ops';
import { figureFile, fileStem, tableFile, type ExportFile, type FigureKind, type TableKind } from './export/page-exports';
import type { InteractionHost } from './interaction/host';
import { KeyboardInput } from './interaction/keyboard';
import { PointerInput } from './interaction/pointer';
import { controlPointLabel, surfaceHandleLabel } from './overlay/labels';
import { ComparePanel } from './panels/compare-panel';
import { DirectPanel } from './panels/direct-panel';
import { FilePanel } from './panels/file-panel';
import { LatticePanel } from './panels/lattice-panel';
import { LayersPanel } from './panels/layers-panel';
import { Legend } from './panels/legend';
import type { Panel, PanelContext } from './panels/panel';
import { PointPanel } from './panels/point-panel';
import { StatusLine, type BackendState } from './panels/status-line';
import { TablePanel } from './panels/table-panel';
import { Toolbar } from './panels/toolbar';
import { readPalette, type Palette } from './render/palette';
import { DETECTING, REBUILDING, RendererChoice, STARTING, type RenderState } from './render/renderer-choice';
import { SceneBuilder } from './render/scene-builder';
import { drawSampleImage, SAMPLE_SIZE } from './render/sample-image';
import { DEFAULT_PRESET_ID, PRESETS, presetById, type Preset } from './state/presets';
import type { Change } from './state/store';
import { Store } from './state/store';
import { decodeState, encodeState } from './state/url';
import { COMPARE_DENSITY_MAX, type Mode } from './state/view';
import { Pane } from './view/pane';
import { SectionSwitcher } from './section-host';
import type { Section } from './sections/section';
import { boundsOf, padBox, unionBox, type Box, type Margins } from './view/viewport';

/**
 * Lattice and Direct mode grids with more samples than this are evaluated on the GPU when WebGPU is the backend
 * (smaller ones, Compare mode, the table and the exports stay on the f64 CPU path, which is faster there).
 */
export const GPU_MIN_POINTS = 129 * 129;

const URL_DEBOUNCE_MS = 250;
const THEME_KEY = 'ffd-lab-theme';

export interface FrameInfo {
  readonly frame: number;
  readonly totalMs: number;
  readonly computeMs: number;
  readonly drawMs: number;
  /** Input event → end of the frame that shows it, ms (null when the frame had no new input). */
  readonly latencyMs: number | null;
}

export class App implements InteractionHost {
  readonly store: Store;
  readonly announcer: Announcer;
  private readonly plots: HTMLElement;
  private readonly left: Pane;
  private right: Pane | null = null;
  private readonly pointer: PointerInput;
  private readonly keyboard: KeyboardInput;
  private readonly status: StatusLine;
  private readonly legend: Legend;
  private readonly caption: HTMLElement;
  private readonly toolbar: Toolbar;
  private readonly panels: { compare: ComparePanel; lattice: LatticePanel; direct: DirectPanel; point: PointPanel; layers: LayersPanel; file: FilePanel };
  private readonly table: TablePanel;
  private readonly fileInput: HTMLInputElement;
  private readonly imageInput: HTMLInputElement;
  private model: FrameModel | null = null;
  private gridError: string | null = null;
  private dirty = true;
  private scheduled = 0;
  private structureId = 0;
  private lastLattice: Lattice | null = null;
  private fitBox: Box | null = null;
  private palette: Palette;
  private readonly scenes: SceneBuilder;
  private directDrag: DirectDrag | null = null;
  private positions = new Float64Array(0);
  private pendingInput: number | null = null;
  private frameCount = 0;
  private frameWaiters: ((f: FrameInfo) => void)[] = [];
  private lastFrame: FrameInfo | null = null;
  private readonly latencies: number[] = [];
  private urlTimer = 0;
  private urlWrite: Promise<void> = Promise.resolve();
  /** The thesis preset the scene is, unchanged since it was loaded (null once edited, or for any other scene). */
  private preset: Preset | null = null;
  private loadingPreset = false;
  private fitted = false;
  private started = false;
  private evaluator: AutoEvaluator | null = null;
  private valuesVersion = 0;
  private readonly gpu = new GpuGrid();
  readonly sections: SectionSwitcher;
  /** Which renderer draws the panes (WebGPU when the device allows, else Canvas2D). */
  readonly renderers = new RendererChoice(() => {
    this.schedule();
  });
  renderState: RenderState = { active: 'canvas2d', reason: DETECTING };
  backendState: BackendState = { active: 'cpu', reason: 'detecting WebGPU…', adapter: null, detail: 'everything on the CPU (f64)' };

  constructor() {
    const start = presetById(DEFAULT_PRESET_ID)!.build();
    this.store = new Store(start.lattice, start.name, start.view);
    this.preset = presetById(DEFAULT_PRESET_ID)!;
    this.announcer = new Announcer(byId('announcer'));
    this.palette = readPalette();
    const sample = drawSampleImage();
    this.scenes = new SceneBuilder({ texture: { image: sample, width: SAMPLE_SIZE, height: SAMPLE_SIZE }, name: 'built-in picture' });
    this.plots = byId('plots');
    this.caption = byId('caption');
    this.status = new StatusLine(byId('status'));
    this.legend = new Legend(byId('legend'));
    this.pointer = new PointerInput(this);
    this.left = this.makePane('left', true);
    this.plots.append(this.left.root);

    this.fileInput = h('input', { type: 'file', accept: '.json,application/json', hidden: true });
    this.fileInput.dataset.testid = 'scene-file';
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) void this.openFile(f);
      this.fileInput.value = '';
    });
    this.imageInput = h('input', { type: 'file', accept: 'image/*', hidden: true });
    this.imageInput.dataset.testid = 'image-file';
    this.imageInput.addEventListener('change', () => {
      const f = this.imageInput.files?.[0];
      if (f) void this.openImage(f);
      this.imageInput.value = '';
    });
    document.body.append(this.fileInput, this.imageInput);

    this.sections = new SectionSwitcher(byId('section-host'), {
      editorLattice: () => this.store.lattice,
      announce: (t) => this.announcer.say(t),
      evaluator: () => this.evaluator,
      stateChanged: () => this.queueUrl(),
      viewChanged: (id) => {
        document.querySelector<HTMLElement>('main.workspace')!.hidden = id !== null;
        this.toolbar.sectionShown = id !== null;
        this.toolbar.update(this.panelContext());
        document.body.dataset.view = id ?? 'editor';
        this.status.sectionShown(id !== null);
        if (id === null) {
          this.fitBox = null;
          this.dirty = true;
        }
        this.schedule();
      },
    });
    this.toolbar = new Toolbar(this.store, {
      setMode: (m) => {
        this.sections.show(null);
        this.setMode(m);
      },
      preset: (id) => this.loadPreset(id),
      toggleTheme: () => {
        const next = document.body.dataset.theme === 'dark' ? 'light' : 'dark';
        this.setTheme(next);
        this.announcer.say(`${next} theme`);
      },
      togglePresentation: () => void this.setPresentation(!document.body.classList.contains('presentation')),
      share: () => void this.share(),
    });
    byId('toolbar').append(this.toolbar.root);
    const point = new PointPanel(
      this.store,
      (k) => this.announcer.say(this.describeControl(k)),
      () => this.refocusSelection(),
    );
    // The selection Enter just made reaches the panel with the next frame; draw it now so the fields are enabled
    // before they take focus (a late frame otherwise left the focus on the point).
    this.keyboard = new KeyboardInput(this, this.pointer, () => {
      this.flush();
      point.focusEntry();
    });
    this.panels = {
      compare: new ComparePanel(this.store),
      lattice: new LatticePanel(this.store),
      direct: new DirectPanel(
        this.store,
        () => this.store.setView((v) => (v.layers.heat = 'jacobian')),
        (x, y, dx, dy) => this.directByNumbers(x, y, dx, dy),
      ),
      point,
      layers: new LayersPanel(
        this.store,
        () => `picture: ${this.scenes.picture.name}`,
        () => this.imageInput.click(),
        () => {
          this.scenes.picture = { texture: { image: sample, width: SAMPLE_SIZE, height: SAMPLE_SIZE }, name: 'built-in picture' };
          this.store.setView((v) => (v.layers.picture = true));
        },
      ),
      file: new FilePanel(this.store, {
        save: () => this.saveScene(),
        open: () => this.fileInput.click(),
        exportLatex: () => this.exportTable('latex'),
        exportCsv: () => this.exportTable('csv'),
        more: () => [
          ['Table → Matlab', () => this.exportTable('matlab')],
          ['Figure → Gnuplot', () => this.exportFigure('gnuplot')],
          ['Figure → TikZ', () => this.exportFigure('tikz')],
          ['Figure → SVG', () => this.exportFigure('svg')],
        ],
      }),
    };
    this.table = new TablePanel(this.store);
    const side = byId('side');
    side.append(this.panels.compare.root, this.panels.lattice.root, this.panels.direct.root, this.panels.point.root, this.panels.layers.root, this.panels.file.root);
    byId('table-host').append(this.table.root);

    this.wireOverlayKeys(this.left);
    this.installDrop();
    this.initTheme();
    document.addEventListener('fullscreenchange', () => {
      if (!document.fullscreenElement && document.body.classList.contains('presentation') && this.enteredFullscreen) void this.setPresentation(false);
    });
    window.matchMedia?.('(prefers-color-scheme: dark)').addEventListener?.('change', () => this.themeChanged());
    this.store.subscribe((c) => this.changed(c));
    window.addEventListener('hashchange', () => void this.loadFromUrl(false));
    this.layout();
  }

  private enteredFullscreen = false;

  /** Reads the URL state (if any), then draws the first frame. Resolves once it is on screen. */
  async start(): Promise<void> {
    await this.loadFromUrl(true);
    this.dirty = true;
    this.started = true;
    this.drawNow();
  }

  /** Adopts the evaluator of src/gpu (WebGPU or its CPU fallback) and shows the backend in the status line. */
  useEvaluator(e: AutoEvaluator): void {
    this.evaluator = e;
    const points = GPU_MIN_POINTS.toLocaleString('en');
    this.backendState =
      e.backend === 'webgpu' && e.adapter
        ? {
            active: 'webgpu',
            reason: null,
            adapter: `${adapterLabel(e.adapter)}${e.adapter.software ? ', software adapter' : ''}`,
            detail: `Lattice/Direct grids above ${points} points evaluated on the GPU (f32); Compare, smaller grids, tables and exports on the CPU (f64)`,
          }
        : { active: 'cpu', reason: e.reason ?? 'WebGPU not available', adapter: null, detail: 'every grid evaluated on the CPU (f64)' };
    this.status.setBackend(this.backendState);
    document.body.dataset.backend = this.backendState.active;
    this.renderers.noGpuReason(e.backend === 'webgpu' ? 'the GPU device is not usable' : `no WebGPU: ${this.backendState.reason}`);
    this.gpu.reset();
    this.dirty = true;
    this.schedule();
  }

  /**
   * Automation: as if the driver lost the GPU device (see GpuDevice.simulateLoss); resolves once the page has
   * recovered (a rebuilt device) or fallen back (after repeated losses).
   */
  async loseGpu(): Promise<void> {
    const g = this.evaluator?.gpu;
    if (!g) throw new Error(`there is no GPU device to lose (backend ${this.backendState.active})`);
    g.gpu.simulateLoss();
    await g.gpu.whenSettled();
    await this.rendererSettled();
  }

  /** Falls back to the CPU for good, saying why. */
  useCpu(reason: string): void {
    this.evaluator = null;
    this.backendState = { active: 'cpu', reason, adapter: this.backendState.adapter, detail: 'every grid evaluated on the CPU (f64)' };
    this.status.setBackend(this.backendState);
    document.body.dataset.backend = 'cpu';
    this.renderers.noGpuReason(`no WebGPU: ${reason}`);
    this.dirty = true;
    this.schedule();
  }

  /** Whether this frame's primary grid goes to the GPU. */
  private gpuPath(counts: readonly number[]): boolean {
    return this.evaluator?.backend === 'webgpu' && this.store.view.mode !== 'compare' && counts[0] * counts[1] > GPU_MIN_POINTS;
  }

  /** Starts a GPU evaluation of the current lattice unless one is running (the newest state wins when it ends). */
  private requestGpu(key: string, counts: number[]): void {
    const ev = this.evaluator;
    if (!ev || this.gpu.inFlight) return;
    const stamp = this.pendingInput;
    this.pendingInput = null;
    this.gpu
      .request(ev, cloneLattice(this.store.lattice), key, `${this.structureId}|${counts.join('x')}`, counts, stamp)
      .catch((e: unknown) => {
        this.status.say(`GPU evaluation failed (${errorText(e)}); drawing on the CPU.`, 'error');
        this.useCpu(`GPU evaluation failed: ${errorText(e)}`);
      })
      .finally(() => {
        this.dirty = true;
        this.schedule();
      });
  }

  /** Adds a section (theory panels, 3D mode) with its toolbar tab. Call before start(). */
  registerSection(section: Section): void {
    this.toolbar.tablist.append(this.sections.register(section));
  }

  // ---- InteractionHost -------------------------------------------------------------------------------------

  panes(): readonly Pane[] {
    return this.right ? [this.left, this.right] : [this.left];
  }
  radius(): number {
    return document.body.classList.contains('presentation') ? 9 : 6;
  }
  hitRadius(): number {
    return Math.max(12, this.radius() + 8);
  }
  handlePositions(): Float64Array {
    return this.positions;
  }
  pickSurface(): { lattice: Lattice; surface: ArrayLike<number>; counts: number[] } | null {
    const side = this.model?.sides[0];
    if (!side?.surface || !side.lattice || !this.model) return null;
    return { lattice: side.lattice, surface: side.surface, counts: this.model.counts };
  }
  input(timeStamp: number): void {
    if (this.pendingInput === null) this.pendingInput = timeStamp;
  }
  setDirectDrag(drag: DirectDrag | null): void {
    this.directDrag = drag;
    this.schedule();
  }
  focusControl(k: number): void {
    this.left.overlay.handles[k]?.focus({ preventScroll: true });
  }
  focusPlot(): void {
    this.left.svg.focus({ preventScroll: true });
  }
  focusHandle(k: number): void {
    this.flush(); // a handle just added exists once its frame is drawn
    this.left.overlay.surfaceHandleElements[k]?.focus({ preventScroll: true });
  }
  describeControl(k: number): string {
    const l = this.store.lattice;
    const [i, j] = controlMultiIndex(l, k);
    const [x, y] = controlPosition(l, k);
    return controlPointLabel(i, j, x, y);
  }
  describeHandle(k: number): string {
    const hd = this.store.view.direct.handles[k];
    if (!hd) return 'no surface point';
    const p = handlePosition(this.store.lattice, hd);
    return surfaceHandleLabel(k + 1, hd.u, hd.v, p[0], p[1], hd.pinned);
  }

  // ---- automation ------------------------------------------------------------------------------------------

  get frameModel(): FrameModel | null {
    return this.model;
  }
  get frames(): number {
    return this.frameCount;
  }
  get lastFrameInfo(): FrameInfo | null {
    return this.lastFrame;
  }
  latencySamples(): number[] {
    return [...this.latencies];
  }
  clearLatency(): void {
    this.latencies.length = 0;
  }
  /**
   * Draws now when a change is waiting for its frame, so that reads of the model, the table and the panels see
   * every change made so far (a grid evaluated on the GPU still arrives with a later frame: await nextFrame).
   */
  flush(): void {
    if (!this.started || (!this.dirty && !this.scheduled)) return;
    if (this.scheduled) cancelAnimationFrame(this.scheduled);
    this.scheduled = 0;
    this.drawNow();
  }
  nextFrame(): Promise<FrameInfo> {
    return new Promise((resolve) => {
      this.frameWaiters.push(resolve);
      this.schedule();
    });
  }
  /**
   * Resolves after the first frame drawn by the renderer the page settles on (WebGPU once its pipelines are
   * built, else Canvas2D); gives up waiting after 20 s (a stuck driver) and resolves with what draws then.
   */
  async rendererSettled(): Promise<RenderState> {
    const until = performance.now() + 20_000;
    for (;;) {
      await this.nextFrame();
      const r = this.renderState;
      const waiting = r.active === 'canvas2d' && (r.reason === STARTING || r.reason === DETECTING || r.reason === REBUILDING);
      if (!waiting || performance.now() > until) return r;
      await new Promise((res) => setTimeout(res, 20));
    }
  }

  /**
   * The pixels of a pane's canvas as drawn now (device pixels, RGBA, row-major): draws a frame and copies the
   * canvas in the same task, which is when a WebGPU canvas can still be read.
   */
  canvasPixels(pane: 'left' | 'right'): { width: number; height: number; data: Uint8ClampedArray } {
    const p = pane === 'left' ? this.left : this.right;
    if (!p) throw new Error(`there is no ${pane} pane in ${this.store.view.mode} mode`);
    this.drawNow();
    const c = document.createElement('canvas');
    c.width = p.canvas.width;
    c.height = p.canvas.height;
    const g = c.getContext('2d', { willReadFrequently: true })!;
    g.drawImage(p.canvas, 0, 0);
    return { width: c.width, height: c.height, data: g.getImageData(0, 0, c.width, c.height).data };
  }

  /** Resolves when the URL holds the current state. */
  async urlSettled(): Promise<void> {
    window.clearTimeout(this.urlTimer);
    this.urlWrite = this.writeUrl();
    await this.urlWrite;
  }
  tableText(): string[][] {
    const rows: string[][] = [];
    const t = document.querySelector('[data-testid="displacement-table"] tbody');
    if (!t) return rows;
    for (const tr of t.querySelectorAll('tr')) rows.push([...tr.querySelectorAll('td')].map((td) => td.textContent ?? ''));
    return rows;
  }
  /** Replaces the scene from scene JSON (throws FfdError on a bad one, keeping the current scene). */
  setSceneText(text: string): void {
    const scene = parseScene(text);
    if (scene.lattice.dim !== 2)
      throw new FfdError('scene.dim', scene.lattice.dim, 'must be 2 for the page (it draws the plane); 3D scenes work with the ffd command');
    this.store.batch(() => {
      this.store.replaceLattice(scene.lattice, scene.name ?? null);
      this.store.setHandles([]);
    });
  }

  // ---- changes and frames ----------------------------------------------------------------------------------

  private changed(c: ReadonlySet<Change>): void {
    if (c.has('structure') || c.has('values') || c.has('view')) this.dirty = true;
    if (c.has('structure') || c.has('values')) {
      this.valuesVersion++;
      if (!this.loadingPreset) this.preset = null;
    }
    if (c.has('structure') || c.has('values') || c.has('view') || c.has('history')) this.queueUrl();
    if (c.has('view')) this.layout();
    this.schedule();
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = requestAnimationFrame(() => {
      this.scheduled = 0;
      this.drawNow();
    });
  }

  /** Puts one or two panes on the page for the mode. */
  private layout(): void {
    const compare = this.store.view.mode === 'compare';
    if (compare && !this.right) {
      this.right = this.makePane('right', false);
      this.plots.append(this.right.root);
    } else if (!compare && this.right) {
      this.right.destroy();
      this.right = null;
    }
    this.plots.classList.toggle('two', compare);
    document.body.dataset.mode = this.store.view.mode;
    const p = this.panels;
    if (!p) return;
    p.compare.root.hidden = !compare;
    p.lattice.root.hidden = this.store.view.mode !== 'lattice';
    p.direct.root.hidden = this.store.view.mode !== 'direct';
  }

  private makePane(id: 'left' | 'right', primary: boolean): Pane {
    const pane = new Pane(id, primary, () => {
      // Resizing a canvas clears it: draw again now (ResizeObserver runs before paint), not on the next frame.
      this.fitBox = null;
      if (this.started) this.drawNow();
      else this.schedule();
    });
    this.pointer.attach(pane);
    return pane;
  }

  private wireOverlayKeys(pane: Pane): void {
    pane.svg.addEventListener('focusin', (e) => {
      const t = e.target as Element;
      if (t.matches('[data-testid="control-point"]')) {
        const k = this.left.overlay.handles.indexOf(t as SVGCircleElement);
        if (k >= 0 && this.store.view.mode !== 'direct') this.store.select(k);
      } else if (t.matches('[data-testid="surface-handle"]')) {
        const k = Number((t as SVGElement).dataset.index);
        if (!this.store.selectedHandles.includes(k) && !this.pointer.dragging) this.store.selectHandles([k]);
      }
    });
    pane.svg.addEventListener('keydown', (e) => {
      const t = e.target as Element;
      if (t.matches('[data-testid="control-point"]')) {
        const k = this.left.overlay.handles.indexOf(t as SVGCircleElement);
        if (k >= 0) this.keyboard.controlKey(k, e);
      } else if (t.matches('[data-testid="surface-handle"]')) this.keyboard.handleKey(Number((t as SVGElement).dataset.index), e);
    });
  }

  private refocusSelection(): void {
    if (this.store.view.mode === 'direct') {
      const k = this.store.selectedHandles[0];
      if (k !== undefined) this.focusHandle(k);
    } else if (this.store.selected !== null) this.focusControl(this.store.selected);
  }

  private density(): number {
    const v = this.store.view;
    return v.mode === 'compare' ? Math.min(v.density, COMPARE_DENSITY_MAX) : v.density;
  }

  private recompute(): void {
    const st = this.store;
    const l = st.lattice;
    if (l !== this.lastLattice) {
      this.lastLattice = l;
      this.structureId++;
      this.fitBox = null;
    }
    let counts: number[];
    try {
      counts = viewCounts(l, this.density());
      this.gridError = null;
    } catch (e) {
      this.gridError = errorText(e);
      this.model = null;
      return;
    }
    const wantFolds = st.view.mode === 'direct' || st.view.layers.heat === 'jacobian';
    let override: GridOverride | null = null;
    if (this.gpuPath(counts)) {
      const key = `${this.structureId}|${this.valuesVersion}|${counts.join('x')}`;
      const r = this.gpu.result;
      if (!r || r.key !== key) this.requestGpu(key, counts);
      // Until the new grid arrives, the last one of the same counts is shown (at most one frame behind).
      if (r && r.countsKey === counts.join('x')) override = r;
      else {
        this.gridError = 'evaluating on the GPU…';
        this.model = null;
        return;
      }
    }
    this.model = computeFrame(st, counts, wantFolds, override);
  }

  private margins(): Margins {
    const k = document.body.classList.contains('presentation') ? 1.5 : 1;
    return { left: 46 * k, right: 14 * k, top: 26 * k, bottom: 34 * k };
  }

  /** The world box every pane fits: the undeformed lattice with room to drag, grown to all drawn content. */
  private contentBox(control: Float64Array): Box {
    const l = this.store.lattice;
    const sets: ArrayLike<number>[] = [l.base, control, this.positions];
    for (const s of this.model?.sides ?? []) if (s.surface) sets.push(s.surface);
    return unionBox(padBox(boundsOf([l.base]), 0.1), padBox(boundsOf(sets), 0.03));
  }

  private drawNow(): void {
    const t0 = performance.now();
    const st = this.store;
    if (this.dirty) {
      this.dirty = false;
      this.recompute();
    }
    const t1 = performance.now();
    const l = st.lattice;
    const control = deformedControlPoints(l);
    const handles = st.view.direct.handles;
    if (this.positions.length !== handles.length * 2) this.positions = new Float64Array(handles.length * 2);
    handles.forEach((hd, k) => {
      const p = handlePosition(l, hd);
      this.positions[2 * k] = p[0];
      this.positions[2 * k + 1] = p[1];
    });

    const margins = this.margins();
    const panes = this.panes();
    for (const p of panes) p.measure();
    const gpuEval = this.evaluator?.backend === 'webgpu' ? this.evaluator.gpu : null;
    this.renderers.ensure(panes, gpuEval);
    this.renderState = this.renderers.state(panes);
    this.status.setRenderer(this.renderState);
    document.body.dataset.renderer = this.renderState.active;
    if (!this.fitBox || (!st.inGesture && !this.pointer.dragging)) this.fitBox = this.contentBox(control);
    const model = this.model;
    const v = st.view;
    const sides = model?.sides ?? [];
    // During a gesture the mapping stays fixed, even if the pane's size changes: the point under the pointer
    // must stay under the pointer.
    const frozen = (st.inGesture || this.pointer.dragging) && this.fitted;
    this.fitted = true;
    panes.forEach((pane, idx) => {
      if (frozen && pane.viewport.scale > 0 && pane.fittedOnce) {
        pane.viewport.width = pane.width;
        pane.viewport.height = pane.height;
      } else pane.viewport.fit(this.fitBox!, pane.width, pane.height, margins);
      pane.fittedOnce = true;
      const side = sides[idx] ?? null;
      pane.setMessage(side?.error ?? (idx === 0 ? this.gridError : null));
      pane.title.textContent = side ? (v.mode === 'compare' ? `${side.label}${side.error ? '' : ` · ${side.evalMs.toFixed(2)} ms`}` : `${side.label} evaluator`) : '';
      pane.title.title = side?.detail ?? '';
      pane.renderer.draw(this.scenes.paneScene(pane.viewport, idx, model, v, this.palette));
      pane.overlay.update({
        viewport: pane.viewport,
        margins,
        size: l.size,
        base: l.base,
        control,
        weights: l.weights,
        selected: st.selected,
        hover: st.hover,
        arrows: v.layers.arrows,
        editable: v.mode !== 'direct',
        labels: !this.pointer.dragging,
        // Surface points are Direct mode's: elsewhere they are neither drawn nor focusable (their keys would move
        // the lattice by the pseudoinverse, which the mouse cannot do there either).
        handles: v.mode === 'direct' ? handles.map((hd, k) => ({ x: this.positions[2 * k], y: this.positions[2 * k + 1], u: hd.u, v: hd.v, pinned: hd.pinned })) : [],
        selectedHandles: st.selectedHandles,
        hoverHandle: st.hoverHandle,
        radius: this.radius(),
      });
    });

    const ctx: PanelContext = { store: st, frame: model, gridError: this.gridError, directDrag: this.directDrag, handlePositions: this.positions };
    this.toolbar.update(ctx);
    for (const p of Object.values(this.panels) as Panel[]) if (!p.root.hidden) p.update(ctx);
    this.table.update(ctx);
    this.legend.update(v.mode === 'compare', sides.map((s) => s.label), v.layers.ghost, this.scenes.heatLegend(model, v), v.layers.picture);
    const caption = this.captionText(model);
    if (this.caption.textContent !== caption) {
      this.caption.textContent = caption;
      this.caption.title = caption;
    }

    const t2 = performance.now();
    let latency: number | null = null;
    const gr = this.gpu.result;
    if (this.model && this.model.sides[0]?.key === 'webgpu' && gr && !gr.drawn) {
      gr.drawn = true;
      latency = gr.stamp !== null ? t2 - gr.stamp : null;
    } else if (!this.gpu.inFlight) {
      latency = this.pendingInput !== null ? t2 - this.pendingInput : null;
      this.pendingInput = null;
    }
    if (latency !== null) {
      this.latencies.push(latency);
      if (this.latencies.length > 2000) this.latencies.shift();
    }
    this.frameCount++;
    const gpuGrid = model?.sides[0]?.key === 'webgpu';
    this.status.setFrame(t2 - t0, t1 - t0, t2 - t1, model?.counts ?? null, gpuGrid ? `on the GPU (f32, ${model!.sides[0].evalMs.toFixed(1)} ms round trip)` : 'on the CPU (f64)');
    const info: FrameInfo = { frame: this.frameCount, totalMs: t2 - t0, computeMs: t1 - t0, drawMs: t2 - t1, latencyMs: latency };
    this.lastFrame = info;
    document.body.dataset.frame = String(this.frameCount);
    const waiters = this.frameWaiters;
    this.frameWaiters = [];
    for (const w of waiters) w(info);
  }

  private captionText(model: FrameModel | null): string {
    const l = this.store.lattice;
    const what = `${l.size.join('×')} ${l.basis === 'bernstein' ? 'Bernstein (Bézier)' : l.basis === 'nurbs' ? 'NURBS' : 'B-spline'} lattice, degree ${l.degree.join(',')}, ${l.knotKind === 'explicit' ? 'custom' : l.knotKind} knots, ${l.placement} placement`;
    const grid = model ? `Density ${this.density()} gives ${model.counts.join('×')} surface points; ` : '';
    const name = this.preset ? `${this.preset.caption} ` : this.store.name ? `Edited from “${this.store.name}”. ` : '';
    return `${name}${grid}${what}.`;
  }

  /**
   * The thesis's FFD3 input: hold the surface point at world (x, y) (or the held point already there) and move it
   * by (dx, dy) — one undo step. Returns an error text, or null.
   */
  directByNumbers(x: number, y: number, dx: number, dy: number): string | null {
    const st = this.store;
    const near = Array.from({ length: this.positions.length / 2 }, (_, k) => k).find(
      (k) => Math.hypot(this.positions[2 * k] - x, this.positions[2 * k + 1] - y) < 1e-6,
    );
    let k = near ?? -1;
    st.begin();
    if (k < 0) {
      const hit = this.pointer.pickParameters(x, y, 1e-9);
      if (!hit) {
        st.cancel();
        return `point (${x}, ${y}) is not on the deformed surface (no parameters (u, v) map to it)`;
      }
      k = addHandle(st, hit.u, hit.v);
    }
    st.selectHandles([k]);
    nudgeHandles(st, [k], dx, dy);
    st.commit();
    this.announcer.say(this.describeHandle(k));
    this.focusHandle(k);
    return null;
  }

  // ---- modes, presets, theme, presentation -----------------------------------------------------------------

  setMode(m: Mode): void {
    if (this.store.view.mode === m) return;
    this.store.batch(() => {
      this.store.setView((v) => (v.mode = m));
      this.store.select(null);
      this.store.selectHandles([]);
    });
    this.announcer.say(`${m} mode`);
  }

  loadPreset(id: string): void {
    const p = presetById(id);
    if (!p) return;
    const { lattice, name, view } = p.build();
    this.loadingPreset = true;
    try {
      this.store.batch(() => {
        this.store.replaceLattice(lattice, name);
        const keep = this.store.view;
        view.layers.picture = keep.layers.picture;
        view.decimal = keep.decimal;
        this.store.replaceView(view);
        this.store.select(null);
      });
    } finally {
      this.loadingPreset = false;
    }
    this.preset = p;
    this.status.say(`Loaded ${p.label}.`);
    this.announcer.say(`loaded ${p.label}`);
  }

  private initTheme(): void {
    let saved: string | null = null;
    try {
      saved = localStorage.getItem(THEME_KEY);
    } catch {
      saved = null;
    }
    const dark = saved ? saved === 'dark' : window.matchMedia?.('(prefers-color-scheme: dark)').matches === true;
    document.body.dataset.theme = dark ? 'dark' : 'light';
    this.palette = readPalette();
  }

  setTheme(theme: 'light' | 'dark'): void {
    document.body.dataset.theme = theme;
    try {
      localStorage.setItem(THEME_KEY, theme);
    } catch {
      /* private mode: the theme lasts for this visit */
    }
    this.themeChanged();
  }

  private themeChanged(): void {
    this.palette = readPalette();
    this.store.notify('view');
  }

  private collapsed: HTMLDetailsElement[] = [];

  async setPresentation(on: boolean): Promise<void> {
    document.body.classList.toggle('presentation', on);
    document.documentElement.classList.toggle('presentation', on);
    // The plot gets the room: the table, layers and files fold away (and come back as they were).
    if (on) {
      this.collapsed = [this.table.root, this.panels.layers.root, this.panels.file.root].filter(
        (d): d is HTMLDetailsElement => d instanceof HTMLDetailsElement && d.open,
      );
      for (const d of this.collapsed) d.open = false;
    } else {
      for (const d of this.collapsed) d.open = true;
      this.collapsed = [];
    }
    if (on && !document.fullscreenElement && document.documentElement.requestFullscreen) {
      try {
        await document.documentElement.requestFullscreen();
        this.enteredFullscreen = true;
      } catch {
        this.enteredFullscreen = false;
      }
    } else if (!on && document.fullscreenElement && this.enteredFullscreen) {
      this.enteredFullscreen = false;
      await document.exitFullscreen().catch(() => undefined);
    }
    this.palette = readPalette();
    this.fitBox = null;
    this.store.notify('view');
    this.announcer.say(on ? 'presentation mode' : 'presentation mode off');
  }

  // ---- URL, files, exports ---------------------------------------------------------------------------------

  private queueUrl(): void {
    if (this.store.inGesture) return;
    window.clearTimeout(this.urlTimer);
    this.urlTimer = window.setTimeout(() => {
      this.urlWrite = this.writeUrl();
    }, URL_DEBOUNCE_MS);
  }

  private async writeUrl(): Promise<void> {
    const st = this.store;
    let frag = await encodeState(st.lattice, st.name, st.view);
    const view = this.sections.current;
    if (view !== null) {
      const extra = new URLSearchParams({ view });
      const state = this.sections.state(view);
      if (state !== null) extra.set('t', state);
      frag += `&${extra.toString()}`;
    }
    if (location.hash.slice(1) !== frag) {
      this.ownHash = '#' + frag;
      history.replaceState(history.state, '', '#' + frag);
    }
  }

  private ownHash = '';

  private async loadFromUrl(initial: boolean): Promise<void> {
    if (!initial && location.hash === this.ownHash) return;
    const params = new URLSearchParams(location.hash.replace(/^#/, ''));
    const view = params.get('view');
    if (view !== null && !this.sections.ids.includes(view))
      this.status.say(`The link asks for the view "${view}", which this page does not have; showing the editor.`, 'error');
    this.sections.show(view, params.get('t'));
    try {
      const s = await decodeState(location.hash);
      if (!s) return;
      // Opening on a link is not an undo step; following a changed link (hashchange) is one.
      if (initial) this.store.load(s.lattice, s.name, s.view);
      else
        this.store.batch(() => {
          this.store.replaceLattice(s.lattice, s.name ?? null);
          this.store.replaceView(s.view);
        });
      this.preset = presetFor(s.name, s.lattice);
    } catch (e) {
      const msg = `The link's scene could not be read (${errorText(e)}); showing ${initial ? 'the default scene' : 'the current scene'} instead.`;
      this.status.say(msg, 'error');
      this.announcer.say(msg);
    }
  }

  private async share(): Promise<void> {
    await this.urlSettled();
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      this.status.say('Link copied: it reproduces this exact scene.');
    } catch {
      this.status.say(`Link (copy it from the address bar): ${url.length > 80 ? url.slice(0, 77) + '…' : url}`);
    }
  }

  private saveScene(): void {
    const st = this.store;
    const text = serializeScene(st.lattice, st.name);
    download(`${fileStem(st.name)}.json`, text, 'application/json');
    this.status.say('Scene saved as JSON (the scene format of the ffd command).');
  }

  /** Opens a scene file; a bad file is refused with the field it fails on, and the current scene stays. */
  async openFile(file: File): Promise<void> {
    const msg = this.panels.file.message;
    try {
      if (file.size > 64 * 1024 * 1024) throw new Error(`${file.name} is ${file.size} bytes; scene files are at most 64 MiB`);
      const text = await file.text();
      this.setSceneText(text);
      msg.hidden = true;
      this.status.say(`Opened ${file.name}.`);
      this.announcer.say(`opened ${file.name}`);
    } catch (e) {
      const text = `${file.name} was not opened: ${errorText(e)}. The current scene is kept.`;
      msg.textContent = text;
      msg.hidden = false;
      this.status.say(text, 'error');
    }
  }

  async openImage(file: File): Promise<void> {
    try {
      const bmp = await createImageBitmap(file);
      this.scenes.picture = { texture: { image: bmp, width: bmp.width, height: bmp.height }, name: `${file.name} (${bmp.width}×${bmp.height}, stretched onto the lattice frame)` };
      this.store.setView((v) => (v.layers.picture = true));
      this.status.say(`Picture: ${file.name}. It stays on this computer.`);
    } catch (e) {
      const text = `${file.name} is not an image this browser can read (${errorText(e)}).`;
      this.panels.file.message.textContent = text;
      this.panels.file.message.hidden = false;
      this.status.say(text, 'error');
    }
  }

  private installDrop(): void {
    const body = document.body;
    let depth = 0;
    body.addEventListener('dragenter', (e) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      depth++;
      body.classList.add('dropping');
    });
    body.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) body.classList.remove('dropping');
    });
    body.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
    });
    body.addEventListener('drop', (e) => {
      depth = 0;
      body.classList.remove('dropping');
      const f = e.dataTransfer?.files?.[0];
      if (!f) return;
      e.preventDefault();
      if (f.type.startsWith('image/')) void this.openImage(f);
      else void this.openFile(f);
    });
  }

  private panelContext(): PanelContext {
    return { store: this.store, frame: this.model, gridError: this.gridError, directDrag: this.directDrag, handlePositions: this.positions };
  }

  private exportFigure(kind: FigureKind): void {
    this.deliver(() => figureFile(kind, this.model, this.store.name), this.gridError, kind);
  }

  private exportTable(kind: TableKind): void {
    const ctx: PanelContext = { store: this.store, frame: this.model, gridError: this.gridError, directDrag: null, handlePositions: this.positions };
    const v = this.store.view;
    this.deliver(() => tableFile(kind, this.model, this.table.data(ctx), v.mode === 'compare' && v.compare.table === 'right' ? 1 : 0, this.store.name, v.decimal), this.gridError, kind);
  }

  /** Downloads an export, or says why there is none. */
  private deliver(make: () => ExportFile | null, why: string | null, kind: string): void {
    try {
      const f = make();
      if (!f) {
        this.status.say(`Nothing to export: ${why ?? 'no surface'}.`, 'error');
        return;
      }
      download(f.filename, f.text, f.mime);
      this.status.say(f.message);
    } catch (e) {
      this.status.say(`The ${kind} export failed: ${errorText(e)}`, 'error');
    }
  }

  /** The scene object (scene format) of the current lattice. */
  sceneObject(): Record<string, unknown> {
    return sceneToObject(this.store.lattice, this.store.name);
  }
}

/** The preset this scene is, unchanged (null for any other scene). */
function presetFor(name: string | undefined, lattice: Lattice): Preset | null {
  const p = PRESETS.find((x) => x.label === name);
  if (!p) return null;
  const built = p.build();
  return JSON.stringify(sceneToObject(built.lattice, built.name)) === JSON.stringify(sceneToObject(lattice, name)) ? p : null;
}
