/**
 * createEvaluator(): the GPU evaluator when WebGPU works, the CPU one otherwise, behind one interface. The
 * backend is live: after the device helper gives up (repeated device loss), the evaluator switches to the CPU for
 * good and says why. `gpu` gives the renderer the GPU evaluator's buffer-resident methods while it is active.
 */
import { CpuEvaluator } from './cpu-evaluator';
import { adapterLabel, GpuUnavailableError, type AcquireOptions, type AdapterSummary } from './device';
import { createGpuEvaluator, type GpuEvaluator, type GpuEvaluatorOptions } from './gpu-evaluator';
import type { GridOptions } from './grid-pass';
import type { MapResult32 } from './map-pass';
import type { Lattice, Method } from '../core';

export type Backend = 'webgpu' | 'cpu';

/** What both backends do. Results are f32 in the core's layouts. */
export interface FfdEvaluator {
  readonly backend: Backend;
  /** Why the CPU is used; null on WebGPU. */
  readonly reason: string | null;
  /** The adapter on WebGPU; null on the CPU. */
  readonly adapter: AdapterSummary | null;
  evaluateGrid(lattice: Lattice, counts: readonly number[], options?: GridOptions): Promise<Float32Array>;
  jacobianGrid(lattice: Lattice, counts: readonly number[]): Promise<Float32Array>;
  mapPoints(lattice: Lattice, points: ArrayLike<number>): Promise<MapResult32>;
  destroy(): void;
}

export interface CreateEvaluatorOptions extends AcquireOptions, GpuEvaluatorOptions {
  /** 'cpu' skips WebGPU (reason "CPU requested"). Default 'webgpu'. */
  prefer?: Backend;
  /** Core method of the CPU backend; default 'fast'. */
  cpuMethod?: Method;
  /**
   * What to build before resolving: 'modules' (default) compiles the WGSL, so a broken shader falls back to the CPU
   * at once; 'pipelines' also builds the three pipelines (seconds on a software adapter); 'none' builds on first use.
   */
  warmUp?: 'modules' | 'pipelines' | 'none';
}

/** One line for a status bar: "WebGPU (vendor / architecture)" or "CPU (reason)". */
export function describeBackend(e: Pick<FfdEvaluator, 'backend' | 'reason' | 'adapter'>): string {
  if (e.backend === 'webgpu' && e.adapter) return `WebGPU (${adapterLabel(e.adapter)}${e.adapter.software ? ', software adapter' : ''})`;
  return `CPU (${e.reason ?? 'no reason given'})`;
}

/** The switch that createEvaluator() returns: GPU while it works, the CPU after, with the reason. */
export class AutoEvaluator implements FfdEvaluator {
  private gpuEval: GpuEvaluator | null;
  private why: string | null;
  private readonly cpu: CpuEvaluator;
  private readonly listeners = new Set<(e: AutoEvaluator) => void>();

  constructor(gpu: GpuEvaluator | null, reason: string | null, cpuMethod: Method = 'fast') {
    this.gpuEval = gpu;
    this.why = gpu ? null : (reason ?? 'WebGPU not available');
    this.cpu = new CpuEvaluator(this.why ?? 'fallback', cpuMethod);
    gpu?.gpu.onChange((state) => {
      if (state === 'failed') this.fallBack(gpu.gpu.failure ?? 'the GPU device failed');
    });
  }

  get backend(): Backend {
    return this.gpuEval ? 'webgpu' : 'cpu';
  }
  get reason(): string | null {
    return this.why;
  }
  get adapter(): AdapterSummary | null {
    return this.gpuEval ? this.gpuEval.adapter : null;
  }
  /** The GPU evaluator while WebGPU is the backend (for gridToBuffer, timeGrid); null on the CPU. */
  get gpu(): GpuEvaluator | null {
    return this.gpuEval;
  }

  /** Calls fn when the backend changes (WebGPU → CPU); returns the unsubscribe function. */
  onBackendChange(fn: (e: AutoEvaluator) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  evaluateGrid(lattice: Lattice, counts: readonly number[], options: GridOptions = {}): Promise<Float32Array> {
    return this.either(
      (g) => g.evaluateGrid(lattice, counts, options),
      () => this.cpu.evaluateGrid(lattice, counts, options),
    );
  }
  jacobianGrid(lattice: Lattice, counts: readonly number[]): Promise<Float32Array> {
    return this.either(
      (g) => g.jacobianGrid(lattice, counts),
      () => this.cpu.jacobianGrid(lattice, counts),
    );
  }
  mapPoints(lattice: Lattice, points: ArrayLike<number>): Promise<MapResult32> {
    return this.either(
      (g) => g.mapPoints(lattice, points),
      () => this.cpu.mapPoints(lattice, points),
    );
  }

  destroy(): void {
    this.gpuEval?.destroy();
    this.gpuEval = null;
    this.why ??= 'evaluator destroyed';
  }

  private async either<T>(onGpu: (g: GpuEvaluator) => Promise<T>, onCpu: () => Promise<T>): Promise<T> {
    const g = this.gpuEval;
    if (g) {
      try {
        return await onGpu(g);
      } catch (e) {
        if (!(e instanceof GpuUnavailableError)) throw e;
        this.fallBack(e.reason);
      }
    }
    return onCpu();
  }

  private fallBack(reason: string): void {
    if (!this.gpuEval) return;
    this.gpuEval = null;
    this.why = reason;
    for (const fn of this.listeners) fn(this);
  }
}

/**
 * The GPU evaluator when navigator.gpu (or options.gpu) gives an adapter and a device and the shaders compile;
 * otherwise the CPU evaluator with the reason. Never rejects.
 */
export async function createEvaluator(options: CreateEvaluatorOptions = {}): Promise<AutoEvaluator> {
  if (options.prefer === 'cpu') return new AutoEvaluator(null, 'CPU requested', options.cpuMethod);
  let gpu: GpuEvaluator;
  try {
    gpu = await createGpuEvaluator(options);
  } catch (e) {
    const reason = e instanceof GpuUnavailableError ? e.reason : `WebGPU setup failed: ${e instanceof Error ? e.message : String(e)}`;
    return new AutoEvaluator(null, reason, options.cpuMethod);
  }
  const warm = options.warmUp ?? 'modules';
  if (warm !== 'none') {
    try {
      await gpu.warmUp(warm);
    } catch (e) {
      gpu.destroy();
      return new AutoEvaluator(null, `the WebGPU pipelines could not be built: ${e instanceof Error ? e.message : String(e)}`, options.cpuMethod);
    }
  }
  return new AutoEvaluator(gpu, null, options.cpuMethod);
}
