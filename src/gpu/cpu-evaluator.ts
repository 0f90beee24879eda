/**
 * The CPU backend with the GPU evaluator's interface: the core's f64 evaluators, results rounded to f32 like the
 * GPU's. It is what createEvaluator() returns without WebGPU, and what the GPU path falls back to.
 */
import { evaluateGrid, jacobianGrid, mapPoints, validateCounts, type Lattice, type Method } from '../core';
import type { GridOptions } from './grid-pass';
import type { MapResult32 } from './map-pass';

/** The core's f64 evaluators behind the GPU evaluator's interface, f32 results. */
export class CpuEvaluator {
  readonly backend = 'cpu' as const;
  readonly adapter = null;

  /**
   * @param reason why the CPU is used (shown to the user)
   * @param method the core evaluator for dense grids; default 'fast'
   */
  constructor(
    readonly reason: string,
    readonly method: Method = 'fast',
  ) {}

  /** Positions (or displacements, undeformed positions): counts-product · dim floats. Allocates the result. */
  async evaluateGrid(lattice: Lattice, counts: readonly number[], options: GridOptions = {}): Promise<Float32Array> {
    validateCounts(lattice, counts);
    const out = new Float32Array(counts.reduce((a, b) => a * b, 1) * lattice.dim);
    evaluateGrid(lattice, counts, { method: this.method, output: options.output ?? 'deformed', out });
    return out;
  }

  /** det ∂X/∂x per point in the GPU pass's separable order (the core's jacobianGrid): one float per point. Allocates the result. */
  async jacobianGrid(lattice: Lattice, counts: readonly number[]): Promise<Float32Array> {
    validateCounts(lattice, counts);
    const out = new Float32Array(counts.reduce((a, b) => a * b, 1));
    jacobianGrid(lattice, counts, { respectTo: 'world', summation: 'separable', out });
    return out;
  }

  /** The core's mapPoints (inside tolerance 1e-12), rounded to f32. Allocates the result. */
  async mapPoints(lattice: Lattice, points: ArrayLike<number>): Promise<MapResult32> {
    const r = mapPoints(lattice, points);
    return { points: Float32Array.from(r.points), inside: r.inside };
  }

  destroy(): void {}
}
