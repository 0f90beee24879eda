/**
 * The dense grid of Lattice/Direct mode evaluated by src/gpu (WebGPU, f32): one evaluation in flight at a time
 * (the newest lattice wins when it ends), the undeformed grid cached per lattice structure and grid size, the
 * displacement as deformed − undeformed. The result stands in for the CPU grid of the frame model (GridOverride).
 */
import type { Lattice } from '../../../core';
import type { AutoEvaluator } from '../../../gpu';
import type { GridOverride } from './frame-model';
import { t } from '../../../i18n';

export interface GpuGridResult extends GridOverride {
  /** structure | values | counts of the lattice it shows. */
  readonly key: string;
  readonly countsKey: string;
  /** Time stamp of the input event it answers (for the latency), or null. */
  readonly stamp: number | null;
  /** Whether a frame has shown it. */
  drawn: boolean;
}

/** What the grid source needs of the evaluator: src/gpu's (f32), or the page's grid workers (f64, grid-workers.ts). */
export interface GridEvaluator {
  readonly backend: AutoEvaluator['backend'];
  evaluateGrid(lattice: Lattice, counts: readonly number[], options: { output: 'deformed' | 'undeformed' }): Promise<Float32Array | Float64Array>;
}

export class GpuGrid {
  inFlight = false;
  result: GpuGridResult | null = null;
  private ghost: { key: string; ghost: Float32Array | Float64Array } | null = null;
  /** Counts reset() calls: a request begun before the latest reset keeps neither its result nor the inFlight flag. */
  private generation = 0;

  /** Forgets the result and the cached undeformed grid; an evaluation still running is dropped when it ends. */
  reset(): void {
    this.generation++;
    this.inFlight = false;
    this.result = null;
    this.ghost = null;
  }

  /**
   * Evaluates `lattice` (a copy the caller no longer changes) on `counts` samples; `ghostKey` names its structure
   * and size. Resolves once `result` holds it (or once it ended, dropped, after a reset); rejects with the
   * evaluator's error. Call only when not inFlight.
   */
  async request(ev: GridEvaluator, lattice: Lattice, key: string, ghostKey: string, counts: number[], stamp: number | null): Promise<void> {
    const generation = this.generation;
    this.inFlight = true;
    try {
      const t0 = performance.now();
      const cached = this.ghost?.key === ghostKey ? this.ghost.ghost : null;
      const [surface, ghost] = await Promise.all([
        ev.evaluateGrid(lattice, counts, { output: 'deformed' }),
        cached ?? ev.evaluateGrid(lattice, counts, { output: 'undeformed' }),
      ]);
      if (generation !== this.generation) return;
      this.ghost = { key: ghostKey, ghost };
      const displacement = surface instanceof Float64Array ? new Float64Array(surface.length) : new Float32Array(surface.length);
      for (let i = 0; i < surface.length; i++) displacement[i] = surface[i] - ghost[i];
      const label = ev.backend === 'webgpu' ? 'WebGPU (f32)' : t('editor.gpu.cpuFallback');
      this.result = { key, countsKey: counts.join('x'), surface, ghost, displacement, evalMs: performance.now() - t0, label, detail: t('editor.gpu.detail'), stamp, drawn: false };
    } finally {
      if (generation === this.generation) this.inFlight = false;
    }
  }
}
