/**
 * Where the editor's frame model comes from: the f64 CPU evaluators on the main thread (compute/frame-model.ts; its
 * dense grids into reused arrays, compute/frame-buffers.ts), or — for the dense grids of Lattice and Direct mode —
 * the GPU grid on WebGPU (compute/gpu-grid.ts) or, on the CPU, for the evaluators slower than `fast`, the page's
 * grid workers (compute/grid-workers.ts: f64, the main thread's numbers bit for bit). Both dense
 * paths keep GpuGrid's bookkeeping: one evaluation in flight, the newest state winning when it ends and the last
 * grid of the same counts shown meanwhile. Where no worker can run, the CPU's dense grids stay on the main thread
 * and the status line says why.
 */
import { cloneLattice, isBezierLattice, type Lattice } from '../../core';
import type { AutoEvaluator } from '../../gpu';
import { CATALOGUES, num, render, t } from '../../i18n';
import { FrameBuffers } from './compute/frame-buffers';
import { computeFrame, ghostMethod, METHOD_LABEL, viewCounts, type FrameModel, type GridOverride } from './compute/frame-model';
import { GpuGrid, type GridEvaluator } from './compute/gpu-grid';
import { gridWorkerCount, GridWorkers, startGridWorkers, WORKER_MIN_POINTS, workersFor, workersPay } from './compute/grid-workers';
import { errorText } from '../dom';
import type { Store } from '../state/store';
import { COMPARE_DENSITY_MAX } from '../state/view';
import { GPU_MIN_POINTS } from '../backend';

/** Where a frame's primary grid is evaluated. */
type GridPath = 'main' | 'gpu' | 'workers';

export interface GridSourceHost {
  /** The evaluator of the backend now (null: CPU only). */
  evaluator(): AutoEvaluator | null;
  /** The input event a new GPU request answers (taken from the frame loop), or null. */
  takeInput(): number | null;
  /** A GPU grid arrived or failed: recompute and draw. */
  invalidate(): void;
  /** The GPU evaluation failed (the error's text): fall back to the CPU for good. */
  gpuFailed(error: string): void;
  /** The grid workers failed (the reason): dense CPU grids are evaluated on the main thread from now on. */
  workersFailed(reason: string): void;
}

export class GridSource {
  /** The last computed frame (null before the first one or when the grid is refused). */
  model: FrameModel | null = null;
  /** Why no grid was computed (e.g. the density is too high), else null. */
  gridError: string | null = null;
  /** The GPU grid; a CPU copy it reads back later draws the frame again (a failed read ends the GPU path). */
  readonly gpu = new GpuGrid((e) => (e === null ? this.host.invalidate() : this.host.gpuFailed(errorText(e))));
  /** The CPU's dense grids, evaluated in the grid workers with the GPU grid's bookkeeping. */
  readonly workerGrid = new GpuGrid();
  private pool: GridWorkers | null = null;
  /** Workers in the pool (kept after it stopped, for the grid it evaluated last). */
  private workerCount = gridWorkerCount(globalThis.navigator?.hardwareConcurrency);
  /** Why the CPU's dense grids are evaluated on the main thread (no worker can run, or they failed), else null. */
  private noWorkers: string | null = null;
  private structureId = 0;
  private valuesVersion = 0;
  private lastLattice: Lattice | null = null;
  /** The main thread's dense grids are evaluated into these (frame-buffers.ts). */
  private readonly buffers = new FrameBuffers();

  constructor(
    private readonly store: Store,
    private readonly host: GridSourceHost,
  ) {}

  /** The displacements or weights changed (a new GPU grid is needed). */
  valuesChanged(): void {
    this.valuesVersion++;
  }

  /** The view's density as evaluated (Compare mode stops at the thesis's 10). */
  density(): number {
    const v = this.store.view;
    return v.mode === 'compare' ? Math.min(v.density, COMPARE_DENSITY_MAX) : v.density;
  }

  /** Where this frame's primary grid is evaluated (starts the workers on the first dense CPU grid). */
  private path(counts: readonly number[]): GridPath {
    const v = this.store.view;
    if (v.mode === 'compare') return 'main';
    const points = counts[0] * counts[1];
    if (this.host.evaluator()?.backend === 'webgpu') return points > GPU_MIN_POINTS ? 'gpu' : 'main';
    // The fast evaluator costs less than a frame on the main thread (workersFor); a method the lattice does not admit
    // stays there too, and its side says why.
    if (points <= WORKER_MIN_POINTS || !workersFor(v.method) || (v.method === 'bernstein' && !isBezierLattice(this.store.lattice))) return 'main';
    return this.workers() ? 'workers' : 'main';
  }

  /** The pool, started on first use; null where no worker can run (noWorkers says why). */
  private workers(): GridWorkers | null {
    if (this.pool || this.noWorkers !== null) return this.pool;
    if (!workersPay(globalThis.navigator?.hardwareConcurrency)) {
      this.noWorkers = t('editor.grid.fewCores');
      return null;
    }
    const started = startGridWorkers(this.workerCount);
    if (typeof started === 'string') this.noWorkers = started;
    else this.pool = started;
    return this.pool;
  }

  /** Computes the frame model of the store now. Returns whether the lattice is a new structure (refit the view). */
  recompute(): boolean {
    const st = this.store;
    const l = st.lattice;
    const newStructure = l !== this.lastLattice;
    if (newStructure) {
      this.lastLattice = l;
      this.structureId++;
    }
    let counts: number[];
    try {
      counts = viewCounts(l, this.density());
      this.gridError = null;
    } catch (e) {
      this.gridError = errorText(e);
      this.model = null;
      return newStructure;
    }
    const wantFolds = st.view.mode === 'direct' || st.view.layers.heat === 'jacobian';
    let override: GridOverride | null = null;
    const path = this.path(counts);
    if (path !== 'main') {
      const method = st.view.method;
      const grid = path === 'gpu' ? this.gpu : this.workerGrid;
      // The workers' grid is the method's (the GPU has one evaluator); its undeformed grid is ghostMethod's.
      const [key, ghostKey] =
        path === 'gpu'
          ? [`${this.structureId}|${this.valuesVersion}|${counts.join('x')}`, `${this.structureId}|${counts.join('x')}`]
          : [`${this.structureId}|${this.valuesVersion}|${counts.join('x')}|${method}`, `${this.structureId}|${counts.join('x')}|${ghostMethod(method)}`];
      const r = grid.result;
      if (!r || r.key !== key) {
        if (path === 'gpu') this.request(key, ghostKey, counts);
        else this.requestWorkers(key, ghostKey, counts);
      }
      // Until the new grid arrives, the last one of the same counts is shown (at most one frame behind).
      // (The workers' side: the result's arrays, read through its getters, under the workers' names.)
      if (r && r.countsKey === counts.join('x'))
        override = path === 'gpu' ? r : { surface: r.surface, ghost: r.ghost, displacement: r.displacement, resident: null, evalMs: r.evalMs, ...this.workerSide() };
      else {
        this.gridError = path === 'gpu' ? t('editor.grid.pendingGpu') : t('editor.grid.pendingWorkers', { count: this.workerCount });
        this.model = null;
        return newStructure;
      }
    }
    if (path !== 'main') this.buffers.clear();
    this.model = computeFrame(st, counts, wantFolds, override, path === 'main' ? this.buffers : null);
    return newStructure;
  }

  /**
   * The input event the frame now drawn answers: the GPU grid's own when it is shown for the first time, else the
   * waiting input (unless a GPU grid that will answer it is still in flight).
   */
  inputStamp(): number | null {
    const key = this.model?.sides[0]?.key;
    const gr = key === 'webgpu' ? this.gpu.result : key === 'workers' ? this.workerGrid.result : null;
    if (gr && !gr.drawn) {
      gr.drawn = true;
      return gr.stamp;
    }
    return this.gpu.inFlight || this.workerGrid.inFlight ? null : this.host.takeInput();
  }

  /** Where the grid now shown was evaluated, in the status line's words. */
  whereText(): string {
    const m = this.model;
    const side = m?.sides[0];
    // A grid on the GPU is drawn from its buffer (no read-back); the CPU fallback's numbers made the round trip.
    if (side?.resident) return t('editor.frame.onGpuBuffer', { ms: num(side.evalMs, 1) });
    if (side?.key === 'webgpu') return t('editor.frame.onGpu', { ms: num(side.evalMs, 1) });
    if (side?.key === 'workers') return t('editor.grid.inWorkers', { count: this.workerCount, ms: num(side.evalMs, 1) });
    if (m && this.noWorkers !== null && this.store.view.mode !== 'compare' && workersFor(this.store.view.method) && m.counts[0] * m.counts[1] > WORKER_MIN_POINTS)
      return t('editor.grid.mainThread', { reason: this.noWorkers });
    return t('editor.frame.onCpu');
  }

  /** The backend changed: forget the GPU grid. */
  reset(): void {
    this.gpu.reset();
  }

  /** Starts a GPU evaluation of the current lattice unless one is running (the newest state wins when it ends). */
  private request(key: string, ghostKey: string, counts: number[]): void {
    const ev = this.host.evaluator();
    if (!ev || this.gpu.inFlight) return;
    const stamp = this.host.takeInput();
    this.gpu
      .request(ev, cloneLattice(this.store.lattice), key, ghostKey, counts, stamp)
      .catch((e: unknown) => this.host.gpuFailed(errorText(e)))
      .finally(() => this.host.invalidate());
  }

  /** The same in the grid workers, with the view's method (a failure moves dense grids to the main thread for good). */
  private requestWorkers(key: string, ghostKey: string, counts: number[]): void {
    const pool = this.pool;
    if (!pool || this.workerGrid.inFlight) return;
    const method = this.store.view.method;
    const ev: GridEvaluator = {
      backend: 'cpu',
      evaluateGrid: (lattice, c, { output }) => pool.evaluate(lattice, c, output === 'undeformed' ? ghostMethod(method) : method, output),
      recycle: (grid) => {
        if (grid instanceof Float64Array) pool.recycle(grid);
      },
    };
    const stamp = this.host.takeInput();
    this.workerGrid
      .request(ev, cloneLattice(this.store.lattice), key, ghostKey, counts, stamp)
      .catch((e: unknown) => {
        pool.terminate();
        this.pool = null;
        this.noWorkers = t('editor.grid.workersFailed', { error: errorText(e) });
        this.workerGrid.reset();
        this.host.workersFailed(this.noWorkers);
      })
      .finally(() => this.host.invalidate());
  }

  /** The names of the workers' side: the method's, with the workers that evaluated it. */
  private workerSide(): Pick<GridOverride, 'sideKey' | 'label' | 'fileLabel' | 'detail'> {
    const name = METHOD_LABEL[this.store.view.method];
    const count = this.workerCount;
    const en = CATALOGUES.en;
    return {
      sideKey: 'workers',
      label: t('editor.grid.workersLabel', { method: t(name), count }),
      fileLabel: render('en', en['editor.grid.workersLabel'], { method: render('en', en[name]), count }),
      detail: t('editor.grid.workersDetail', { count }),
    };
  }
}
