/**
 * The dense grid of Lattice/Direct mode evaluated by src/gpu (WebGPU, f32) and left on the GPU where it was
 * computed: the WebGPU renderer draws it from there, and its CPU copy (deformed and undeformed grid, displacement)
 * is read back only when something asks for it (a LazyCopy) — or together with the evaluation for the first grid
 * of a size and when the previous grid's copy was asked for (a layer that needs the values is on). One evaluation in
 * flight at a time (the newest lattice wins when it ends); the undeformed grid is cached per lattice structure and
 * grid size. Each result owns its buffers: the deformed grid alternates between two slots of the evaluator and the
 * undeformed grid between two more, so the grid on screen is never the one the next evaluation writes. When the
 * evaluator works on the CPU (it fell back), the arrays come at once. The result stands in for the CPU grid of the
 * frame model (GridOverride).
 */
import { FrameBuffers } from './frame-buffers';
import type { Lattice } from '../../../core';
import { GpuUnavailableError, type AutoEvaluator, type GpuEvaluator, type GridBuffer } from '../../../gpu';
import type { GridArrays, GridOverride, ResidentGrid } from './frame-model';
import { LazyCopy } from './lazy-copy';
import { t } from '../../../i18n';

/** What the grid needs of the GPU evaluator. */
export type GridGpu = Pick<GpuEvaluator, 'gridToBuffer' | 'readBuffer' | 'generation'>;

/**
 * What the grid source needs of the evaluator: src/gpu's (f32; its `gpu` keeps the grid on the device), or the
 * page's grid workers (f64, grid-workers.ts; no `gpu`).
 */
export interface GridEvaluator {
  readonly backend: AutoEvaluator['backend'];
  evaluateGrid(lattice: Lattice, counts: readonly number[], options: { output: 'deformed' | 'undeformed' }): Promise<Float32Array | Float64Array>;
  readonly gpu?: GridGpu | null;
  /**
   * Takes back a deformed grid it gave on the CPU that the page no longer reads (the grid workers evaluate into it
   * again; GridWorkers.recycle). Optional.
   */
  recycle?(grid: Float32Array | Float64Array): void;
}

/**
 * CPU grids shown before they are given back to their evaluator: the newest result's and the one before. A grid two
 * results back is in no frame model the page reads (it reads only its newest model, which the result after has
 * replaced: frame-buffers.ts).
 */
export const RECYCLE_AFTER = 2;

/** A grid of the GPU, or of the CPU fallback, with its (lazy) CPU copy. */
export class GpuGridResult implements GridOverride {
  /** Whether a frame has shown it. */
  drawn = false;

  constructor(
    /** structure | values | counts of the lattice it shows. */
    readonly key: string,
    readonly countsKey: string,
    /** Time stamp of the input event it answers (for the latency), or null. */
    readonly stamp: number | null,
    readonly evalMs: number,
    readonly label: string,
    readonly detail: string,
    readonly resident: ResidentGrid | null,
    readonly copy: LazyCopy<GridArrays>,
    /** The evaluator slots of its deformed and undeformed grid (0 or 1). */
    readonly slots: readonly [number, number],
  ) {}

  get surface(): Float32Array | Float64Array | null {
    return this.copy.value?.surface ?? null;
  }
  get ghost(): Float32Array | Float64Array | null {
    return this.copy.value?.ghost ?? null;
  }
  get displacement(): Float32Array | Float64Array | null {
    return this.copy.value?.displacement ?? null;
  }
}

/** The undeformed grid of one lattice structure and grid size: on the GPU (null on the CPU fallback), its values once read. */
interface Ghost {
  readonly key: string;
  readonly buffer: GridBuffer | null;
  readonly slot: number;
  values: Float32Array | Float64Array | null;
}

/** deformed − undeformed, sample by sample, in the surface's precision, into `into` (of its length) or a new array. */
function difference(surface: Float32Array | Float64Array, ghost: Float32Array | Float64Array, into?: Float64Array): Float32Array | Float64Array {
  const d = into ?? (surface instanceof Float64Array ? new Float64Array(surface.length) : new Float32Array(surface.length));
  for (let i = 0; i < surface.length; i++) d[i] = surface[i] - ghost[i];
  return d;
}

export class GpuGrid {
  inFlight = false;
  private current: GpuGridResult | null = null;
  private ghost: Ghost | null = null;
  /** The GPU evaluator of the last request (its generation tells whether the buffers still live). */
  private lastGpu: GridGpu | null = null;
  /** Counts reset() calls: a request begun before the latest reset keeps neither its result nor the inFlight flag. */
  private generation = 0;
  /**
   * The displacements of f64 grids evaluated off the GPU (the page's grid workers): two kept arrays used in turn
   * (frame-buffers.ts), so that a grid's arrival does not cost the main thread a fresh array (45.7 ms for 16 MB in
   * Chromium); the result before keeps its numbers until the next one arrives.
   */
  private readonly kept = new FrameBuffers();
  /** The deformed CPU grids of the last results, oldest first, with their evaluators (given back past RECYCLE_AFTER). */
  private readonly shown: { grid: Float32Array | Float64Array; ev: GridEvaluator }[] = [];

  /**
   * `copied`: a CPU copy read back later arrived (null) or its read failed (the error); the page draws again or
   * falls back. Without it nothing is told (a grid on the CPU has its copy at once).
   */
  constructor(private readonly copied: (error: unknown) => void = () => undefined) {}

  /** The newest grid, or null; a grid whose buffers died with a lost device is forgotten here. */
  get result(): GpuGridResult | null {
    const r = this.current;
    if (r?.resident && r.resident.surface.generation !== this.lastGpu?.generation) {
      this.current = null;
      this.ghost = null;
    }
    return this.current;
  }

  /** Whether the CPU copy of the newest grid is being read. */
  get copyPending(): boolean {
    return this.current?.copy.pending ?? false;
  }

  /** Forgets the result and the cached undeformed grid; an evaluation still running is dropped when it ends. */
  reset(): void {
    this.generation++;
    this.inFlight = false;
    this.current = null;
    this.ghost = null;
    this.shown.length = 0;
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
      const made = { key, countsKey: counts.join('x'), stamp, t0 };
      let next: { result: GpuGridResult; ghost: Ghost } | null = null;
      const gpu = ev.backend === 'webgpu' ? ev.gpu : null;
      if (gpu) {
        try {
          next = await this.onGpu(gpu, lattice, ghostKey, counts, made);
        } catch (e) {
          // The device is gone for good: the evaluator computes on the CPU from now on.
          if (!(e instanceof GpuUnavailableError)) throw e;
        }
      }
      next ??= await this.onCpu(ev, lattice, ghostKey, counts, made);
      if (generation !== this.generation) return;
      this.current = next.result;
      this.ghost = next.ghost;
      if (!next.result.resident && ev.recycle) this.giveBack(ev, next.result.surface);
    } finally {
      if (generation === this.generation) this.inFlight = false;
    }
  }

  private async onGpu(
    gpu: GridGpu,
    lattice: Lattice,
    ghostKey: string,
    counts: number[],
    made: { key: string; countsKey: string; stamp: number | null; t0: number },
  ): Promise<{ result: GpuGridResult; ghost: Ghost }> {
    this.lastGpu = gpu;
    const previous = this.current;
    const cached = this.ghost?.key === ghostKey && this.ghost.buffer?.generation === gpu.generation ? this.ghost : null;
    const slot = previous ? 1 - previous.slots[0] : 0;
    const ghostSlot = cached ? cached.slot : this.ghost ? 1 - this.ghost.slot : 0;
    const [surface, ghostBuffer] = await Promise.all([
      gpu.gridToBuffer(lattice, counts, { output: 'deformed', slot: `surface ${slot}` }),
      cached?.buffer ?? gpu.gridToBuffer(lattice, counts, { output: 'undeformed', slot: `ghost ${ghostSlot}` }),
    ]);
    const evalMs = performance.now() - made.t0;
    const ghost: Ghost = cached ?? { key: ghostKey, buffer: ghostBuffer, slot: ghostSlot, values: null };
    const read = async (): Promise<GridArrays> => {
      const [s, g] = await Promise.all([gpu.readBuffer(surface), ghost.values ?? gpu.readBuffer(ghostBuffer)]);
      ghost.values = g;
      return { surface: s, ghost: g, displacement: difference(s, g) };
    };
    // Read with the grid: the first grid of a size (what reads the grid at once — a pick, the automation — finds
    // its values; the drag that follows reads nothing), and a grid after one whose copy was asked for (a layer
    // needs the values, and will ask again).
    const arrays = !previous || previous.countsKey !== made.countsKey || previous.copy.asked ? await read() : null;
    let result: GpuGridResult | null = null;
    const copy = new LazyCopy(read, (e) => this.settled(result, e), arrays);
    let dead = false;
    const live = (): boolean => {
      if (surface.generation === gpu.generation) return true;
      // Told once: the page computes the frame again, which drops this grid and evaluates anew.
      if (!dead) queueMicrotask(() => this.copied(null));
      dead = true;
      return false;
    };
    const resident: ResidentGrid = { surface, ghost: ghostBuffer, requestCopy: () => copy.request(), live };
    result = new GpuGridResult(made.key, made.countsKey, made.stamp, evalMs, 'WebGPU (f32)', t('editor.gpu.detail'), resident, copy, [slot, ghostSlot]);
    return { result, ghost };
  }

  private async onCpu(
    ev: GridEvaluator,
    lattice: Lattice,
    ghostKey: string,
    counts: number[],
    made: { key: string; countsKey: string; stamp: number | null; t0: number },
  ): Promise<{ result: GpuGridResult; ghost: Ghost }> {
    const cached = this.ghost?.key === ghostKey ? this.ghost.values : null;
    const [surface, g] = await Promise.all([
      ev.evaluateGrid(lattice, counts, { output: 'deformed' }),
      cached ?? ev.evaluateGrid(lattice, counts, { output: 'undeformed' }),
    ]);
    const into = surface instanceof Float64Array ? this.kept.take('displacement', surface.length) : undefined;
    const arrays: GridArrays = { surface, ghost: g, displacement: difference(surface, g, into) };
    const label = ev.backend === 'webgpu' ? 'WebGPU (f32)' : t('editor.gpu.cpuFallback');
    const copy = new LazyCopy(() => Promise.resolve(arrays), () => undefined, arrays);
    const result = new GpuGridResult(made.key, made.countsKey, made.stamp, performance.now() - made.t0, label, t('editor.gpu.detail'), null, copy, [0, 0]);
    return { result, ghost: { key: ghostKey, buffer: null, slot: 0, values: g } };
  }

  /** Notes the new CPU grid `grid` of `ev`; gives the grid RECYCLE_AFTER results back to its evaluator. */
  private giveBack(ev: GridEvaluator, grid: Float32Array | Float64Array | null): void {
    if (!grid) return;
    this.shown.push({ grid, ev });
    if (this.shown.length <= RECYCLE_AFTER) return;
    const old = this.shown.shift()!;
    old.ev.recycle?.(old.grid);
  }

  /**
   * A copy's read ended: draw again. A failed read counts only while its grid is still the one shown and its
   * device lives (the buffers of a lost device are simply gone: live() has the grid evaluated again).
   */
  private settled(result: GpuGridResult | null, error: unknown): void {
    if (error === null) this.copied(null);
    else if (result !== null && result === this.current && result.resident?.live() !== false) this.copied(error);
  }
}
