/**
 * The WebGPU evaluator: dense grids (positions, displacements, undeformed positions), Jacobian determinants and
 * point mapping of 2D and 3D lattices, with the shape of the CPU evaluators (`evaluateGrid(lattice, counts,
 * { output })` → Float32Array) plus methods that leave the result in a GPUBuffer for the renderer.
 *
 * It composes the parts: resources.ts (pipelines and buffers of one device generation), grid-pass.ts and
 * map-pass.ts (what each pass uploads and binds), pass-sequence.ts (the chunked dispatches they share) and
 * timing.ts. A frame only writes buffers and encodes dispatches. Calls are serialised (they share the buffers).
 * After a device loss, a call that failed is retried once on the rebuilt device; when the device helper gives up,
 * calls throw GpuUnavailableError.
 */
import type { Lattice, OutputKind } from '../core';
import { acquireGpu, GpuUnavailableError, type AcquireOptions, type AdapterSummary, type GpuDevice } from './device';
import { checkGrid, planGrid, type BufferOptions, type GridBuffer, type GridOptions, type GridPass } from './grid-pass';
import { checkMap, mapAndRead, submitMap, type MapBuffer, type MapResult32 } from './map-pass';
import { encodePasses, readMapped, submitScoped } from './pass-sequence';
import { Resources } from './resources';
import { timeSequence, type GpuTiming } from './timing';
import { checkWorkgroups, DEFAULT_WORKGROUPS, type WorkgroupSizes } from './workgroups';

export interface GpuEvaluatorOptions {
  workgroups?: Partial<WorkgroupSizes>;
  /**
   * Largest storage binding one dispatch writes, in bytes; default the device's maxStorageBufferBindingSize.
   * Smaller values force the chunked path (tests do this).
   */
  maxBindingBytes?: number;
}

function delay(ms: number): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

/** Creates the GPU evaluator, or throws GpuUnavailableError with the reason. */
export async function createGpuEvaluator(options: AcquireOptions & GpuEvaluatorOptions = {}): Promise<GpuEvaluator> {
  const got = await acquireGpu(options);
  if (!got.ok) throw new GpuUnavailableError(got.reason);
  return new GpuEvaluator(got.gpu, { ...options, ownsDevice: true });
}

/** Dense grids, Jacobians and point mapping on one WebGPU device (see the file's header). */
export class GpuEvaluator {
  readonly backend = 'webgpu' as const;
  readonly workgroups: Readonly<WorkgroupSizes>;
  private res: Resources | null = null;
  private tail: Promise<unknown> = Promise.resolve();
  private readonly maxBindingBytes: number | undefined;
  private readonly ownsDevice: boolean;

  /**
   * An evaluator on a device from acquireGpu. Several evaluators may share one device; destroy() then leaves it
   * alone unless `ownsDevice` (createGpuEvaluator passes true).
   */
  constructor(
    readonly gpu: GpuDevice,
    options: GpuEvaluatorOptions & { ownsDevice?: boolean } = {},
  ) {
    this.ownsDevice = options.ownsDevice ?? false;
    this.workgroups = { ...DEFAULT_WORKGROUPS, ...options.workgroups };
    this.maxBindingBytes = options.maxBindingBytes;
    checkWorkgroups(this.workgroups, gpu.adapter.limits);
  }

  get adapter(): AdapterSummary {
    return this.gpu.adapter;
  }
  /** Device generation of the buffers handed out by the *ToBuffer methods. */
  get generation(): number {
    return this.gpu.generation;
  }
  /** False once the device helper gave up (or was destroyed): calls then throw GpuUnavailableError. */
  get usable(): boolean {
    return this.gpu.state === 'ready' || this.gpu.state === 'rebuilding';
  }

  /**
   * Compiles the three WGSL modules now (throws GpuShaderError on a problem) and, with 'pipelines', builds the
   * three pipelines too; otherwise each is made on first use.
   */
  warmUp(what: 'modules' | 'pipelines' = 'pipelines'): Promise<void> {
    return this.run(async (r) => {
      const kinds = ['grid', 'jacobian', 'map'] as const;
      if (what === 'modules') await Promise.all(kinds.map((k) => r.module(k)));
      else await Promise.all(kinds.map((k) => r.pipeline(k)));
    });
  }

  /** Positions (or displacements, undeformed positions) on the grid, read back: counts-product · dim floats. */
  async evaluateGrid(lattice: Lattice, counts: readonly number[], options: GridOptions = {}): Promise<Float32Array> {
    checkGrid(lattice, counts, options.output);
    return this.run((r) => this.gridAndRead(r, lattice, counts, 'grid', options.output ?? 'deformed'));
  }

  /** Jacobian determinants on the grid (see shaders/ffd_jacobian.wgsl), read back: one float per point. */
  async jacobianGrid(lattice: Lattice, counts: readonly number[]): Promise<Float32Array> {
    checkGrid(lattice, counts, 'deformed');
    return this.run((r) => this.gridAndRead(r, lattice, counts, 'jacobian', 'deformed'));
  }

  /** Evaluates the grid into the evaluator's output buffer (or the named slot) and returns it without reading it back. */
  gridToBuffer(lattice: Lattice, counts: readonly number[], options: BufferOptions = {}): Promise<GridBuffer> {
    return this.toBuffer(lattice, counts, 'grid', options.output ?? 'deformed', options.slot);
  }

  /**
   * Reads a result of gridToBuffer / jacobianToBuffer back (one copy into the read-back buffer, one mapAsync).
   * Allocates the result. Throws RangeError for a buffer of another device generation (it died with its device).
   */
  readBuffer(grid: GridBuffer): Promise<Float32Array> {
    return this.run(async (r) => {
      if (grid.generation !== r.generation)
        throw new RangeError(`grid buffer is of device generation ${grid.generation}; the device is at generation ${r.generation} (a lost device's buffers are gone)`);
      const rb = r.readback.ensure(grid.byteLength);
      await submitScoped(r.device, 'ffd grid buffer readback', (enc) => enc.copyBufferToBuffer(grid.buffer, 0, rb, 0, grid.byteLength));
      return new Float32Array(await readMapped(rb, grid.byteLength));
    });
  }

  /** Jacobian determinants into the evaluator's Jacobian buffer (for the fold heat map), not read back. */
  jacobianToBuffer(lattice: Lattice, counts: readonly number[]): Promise<GridBuffer> {
    return this.toBuffer(lattice, counts, 'jacobian', 'deformed');
  }

  /**
   * Maps undeformed world points (flat, dim per point; rounded to f32) through the lattice. Points outside the
   * frame (beyond MAP_INSIDE_TOLERANCE_F32) are returned unchanged with inside = 0.
   */
  async mapPoints(lattice: Lattice, points: ArrayLike<number>): Promise<MapResult32> {
    checkMap(lattice, points);
    if (points.length === 0) return { points: new Float32Array(0), inside: new Uint8Array(0) };
    return this.run((r) => mapAndRead(r, lattice, points));
  }

  /**
   * mapPoints into the evaluator's buffers, not read back (for warping a mesh in the renderer): `points` holds the
   * mapped points (dim floats each), `inside` one u32 flag per point. Both are written again by the next mapping.
   */
  async mapPointsToBuffer(lattice: Lattice, points: ArrayLike<number>): Promise<MapBuffer> {
    checkMap(lattice, points);
    if (points.length === 0) throw new RangeError('points must hold at least one point');
    return this.run(async (r) => {
      const m = await submitMap(r, lattice, points, false);
      return {
        buffer: r.mapOut.buffer,
        inside: r.mapInside.buffer,
        byteLength: m * lattice.dim * 4,
        points: m,
        floatsPerPoint: lattice.dim,
        generation: r.generation,
      };
    });
  }

  /**
   * Times `repeats` evaluations of one pass inside one compute pass: GPU timestamps when the device has
   * `timestamp-query`, else the CPU-side time to onSubmittedWorkDone. Uploads once, warms up once.
   */
  async timeGrid(
    lattice: Lattice,
    counts: readonly number[],
    options: { pass?: GridPass; output?: OutputKind; repeats?: number } = {},
  ): Promise<GpuTiming> {
    const repeats = Math.max(1, Math.floor(options.repeats ?? 10));
    checkGrid(lattice, counts, options.output);
    return this.run(async (r) => {
      const grid = await planGrid(r, lattice, counts, options.pass ?? 'grid', options.output ?? 'deformed', r.scratchOut);
      return timeSequence(r.device, grid.seq, repeats, r.timestamps());
    });
  }

  /** Releases the buffers (and destroys the device when this evaluator owns it). */
  destroy(): void {
    if (this.res && this.gpu.state === 'ready') this.res.destroy();
    this.res = null;
    if (this.ownsDevice) this.gpu.destroy();
  }

  /** Serialises calls; retries once after a device loss that the helper recovered from. */
  private run<T>(op: (r: Resources) => Promise<T>): Promise<T> {
    const task = this.tail.then(async () => {
      for (let attempt = 0; ; attempt++) {
        const r = await this.resources();
        try {
          return await op(r);
        } catch (e) {
          // Size errors (RangeError) are the caller's; anything else may come from a lost device.
          if (e instanceof RangeError || !(await this.lostDuring(r))) throw e;
          await this.gpu.whenSettled();
          if (this.gpu.state !== 'ready') throw new GpuUnavailableError(this.gpu.failure ?? this.gpu.state);
          if (attempt >= 1) throw e;
        }
      }
    });
    this.tail = task.catch(() => undefined);
    return task;
  }

  private async resources(): Promise<Resources> {
    await this.gpu.whenSettled();
    if (this.gpu.state !== 'ready') throw new GpuUnavailableError(this.gpu.failure ?? this.gpu.state);
    if (!this.res || this.res.generation !== this.gpu.generation) {
      // The old generation's objects died with their device.
      this.res = new Resources(this.gpu, this.workgroups, this.maxBindingBytes);
    }
    return this.res;
  }

  private async lostDuring(r: Resources): Promise<boolean> {
    if (r.generation !== this.gpu.generation || this.gpu.state !== 'ready') return true;
    // A failed mapAsync may be reported before device.lost resolves.
    return Promise.race([r.device.lost.then(() => true), delay(200).then(() => false)]);
  }

  /** One grid pass into the read-back scratch buffer, read back. Allocates the result. */
  private async gridAndRead(r: Resources, lattice: Lattice, counts: readonly number[], pass: GridPass, output: OutputKind): Promise<Float32Array> {
    const grid = await planGrid(r, lattice, counts, pass, output, r.scratchOut);
    const rb = r.readback.ensure(grid.bytes);
    await submitScoped(r.device, `ffd ${pass} readback`, (enc) => {
      encodePasses(enc, grid.seq, 1);
      enc.copyBufferToBuffer(grid.out, 0, rb, 0, grid.bytes);
    });
    return new Float32Array(await readMapped(rb, grid.bytes));
  }

  private async toBuffer(lattice: Lattice, counts: readonly number[], pass: GridPass, output: OutputKind, slot?: string): Promise<GridBuffer> {
    checkGrid(lattice, counts, output);
    return this.run(async (r) => {
      const target = slot !== undefined ? r.slot(slot) : pass === 'grid' ? r.gridOut : r.jacobianOut;
      const grid = await planGrid(r, lattice, counts, pass, output, target);
      await submitScoped(r.device, `ffd ${pass} to buffer`, (enc) => encodePasses(enc, grid.seq, 1));
      const points = counts.reduce((a, b) => a * b, 1);
      const floatsPerPoint = pass === 'grid' ? lattice.dim : 1;
      return { buffer: grid.out, byteLength: grid.bytes, points, floatsPerPoint, counts: [...counts], generation: r.generation };
    });
  }
}
