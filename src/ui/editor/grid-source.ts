/**
 * Where the editor's frame model comes from: the f64 CPU evaluators (compute/frame-model.ts), or — for the dense
 * grids of Lattice and Direct mode on WebGPU — the GPU grid (compute/gpu-grid.ts), one evaluation in flight, the
 * newest state winning when it ends and the last grid of the same counts shown meanwhile.
 */
import { cloneLattice, type Lattice } from '../../core';
import type { AutoEvaluator } from '../../gpu';
import { computeFrame, viewCounts, type FrameModel, type GridOverride } from './compute/frame-model';
import { GpuGrid } from './compute/gpu-grid';
import { errorText } from '../dom';
import type { Store } from '../state/store';
import { COMPARE_DENSITY_MAX } from '../state/view';
import { GPU_MIN_POINTS } from '../backend';

export interface GridSourceHost {
  /** The evaluator of the backend now (null: CPU only). */
  evaluator(): AutoEvaluator | null;
  /** The input event a new GPU request answers (taken from the frame loop), or null. */
  takeInput(): number | null;
  /** A GPU grid arrived or failed: recompute and draw. */
  invalidate(): void;
  /** The GPU evaluation failed (the error's text): fall back to the CPU for good. */
  gpuFailed(error: string): void;
}

export class GridSource {
  /** The last computed frame (null before the first one or when the grid is refused). */
  model: FrameModel | null = null;
  /** Why no grid was computed (e.g. the density is too high), else null. */
  gridError: string | null = null;
  /** The GPU grid; a CPU copy it reads back later draws the frame again (a failed read ends the GPU path). */
  readonly gpu = new GpuGrid((e) => (e === null ? this.host.invalidate() : this.host.gpuFailed(errorText(e))));
  private structureId = 0;
  private valuesVersion = 0;
  private lastLattice: Lattice | null = null;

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

  /** Whether this frame's primary grid goes to the GPU. */
  private gpuPath(counts: readonly number[]): boolean {
    return this.host.evaluator()?.backend === 'webgpu' && this.store.view.mode !== 'compare' && counts[0] * counts[1] > GPU_MIN_POINTS;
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
    if (this.gpuPath(counts)) {
      const key = `${this.structureId}|${this.valuesVersion}|${counts.join('x')}`;
      const r = this.gpu.result;
      if (!r || r.key !== key) this.request(key, counts);
      // Until the new grid arrives, the last one of the same counts is shown (at most one frame behind).
      if (r && r.countsKey === counts.join('x')) override = r;
      else {
        this.gridError = 'evaluating on the GPU…';
        this.model = null;
        return newStructure;
      }
    }
    this.model = computeFrame(st, counts, wantFolds, override);
    return newStructure;
  }

  /**
   * The input event the frame now drawn answers: the GPU grid's own when it is shown for the first time, else the
   * waiting input (unless a GPU grid that will answer it is still in flight).
   */
  inputStamp(): number | null {
    const gr = this.gpu.result;
    if (this.model?.sides[0]?.key === 'webgpu' && gr && !gr.drawn) {
      gr.drawn = true;
      return gr.stamp;
    }
    return this.gpu.inFlight ? null : this.host.takeInput();
  }

  /** The backend changed: forget the GPU grid. */
  reset(): void {
    this.gpu.reset();
  }

  /** Starts a GPU evaluation of the current lattice unless one is running (the newest state wins when it ends). */
  private request(key: string, counts: number[]): void {
    const ev = this.host.evaluator();
    if (!ev || this.gpu.inFlight) return;
    const stamp = this.host.takeInput();
    this.gpu
      .request(ev, cloneLattice(this.store.lattice), key, `${this.structureId}|${counts.join('x')}`, counts, stamp)
      .catch((e: unknown) => this.host.gpuFailed(errorText(e)))
      .finally(() => this.host.invalidate());
  }
}
