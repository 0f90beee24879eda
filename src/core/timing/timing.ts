/**
 * Timing the evaluators (thesis §3.5.2, tables 3.3–3.5), shared by `ffd bench` and the page's timing panel.
 * The clock is passed in (`performance.now` in Node and the browser), so the core stays free of host APIs.
 */
import { FfdError } from '../errors';
import { evaluateGrid, type Method } from '../lattice/evaluate';
import { controlIndex, createLattice, type Lattice } from '../lattice/lattice';
import { gridCounts } from '../lattice/grid';

export type Clock = () => number;

export interface Timing {
  method: Method;
  /** Output written to a Float32Array instead of a Float64Array. */
  f32: boolean;
  counts: number[];
  points: number;
  /** Milliseconds of each timed run, in order. */
  times: number[];
  medianMs: number;
  minMs: number;
  maxMs: number;
  /** Million points per second at the median. */
  mptsPerS: number;
  /** Evaluations timed together per run (the time of a run is divided by it). */
  repeat: number;
}

/** Doublings of `repeat` at most while calibrating a batch to minBatchMs (a clock that stands still stops there). */
const MAX_CALIBRATION_DOUBLINGS = 12;

export function median(xs: readonly number[]): number {
  if (xs.length === 0) throw new FfdError('times', 0, 'must hold at least one measurement');
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * One warm-up evaluation, then `runs` timed evaluations of the grid into one reused buffer. `repeat` evaluations
 * are timed together per run (for grids so small that one evaluation is below the clock's resolution) and the
 * time is divided by it. With `minBatchMs`, `repeat` is first doubled (at most 2¹² times) until two batches in a
 * row each take at least that long on the given clock: a browser page's clock may tick in steps of 0.1 ms (Chromium coarsens
 * performance.now where the page is not cross-origin isolated), and a batch shorter than a few ticks would time 0.
 */
export function timeEvaluation(
  lattice: Lattice,
  method: Method,
  counts: readonly number[],
  runs: number,
  now: Clock,
  options: { f32?: boolean; repeat?: number; minBatchMs?: number } = {},
): Timing {
  if (!Number.isInteger(runs) || runs < 1) throw new FfdError('runs', runs, 'must be an integer of at least 1');
  let repeat = options.repeat ?? 1;
  const points = counts.reduce((a, b) => a * b, 1);
  const out = options.f32 ? new Float32Array(points * lattice.dim) : new Float64Array(points * lattice.dim);
  evaluateGrid(lattice, counts, { method, out });
  const minBatch = options.minBatchMs ?? 0;
  // The shorter of two batches decides, so that one pause of the host (a collection, a compilation) does not end
  // the calibration with batches too short for the clock.
  const batch = (): number => {
    const t0 = now();
    for (let i = 0; i < repeat; i++) evaluateGrid(lattice, counts, { method, out });
    return now() - t0;
  };
  for (let k = 0; minBatch > 0 && k < MAX_CALIBRATION_DOUBLINGS; k++) {
    if (Math.min(batch(), batch()) >= minBatch) break;
    repeat *= 2;
  }
  const times: number[] = [];
  for (let r = 0; r < runs; r++) {
    const t0 = now();
    for (let k = 0; k < repeat; k++) evaluateGrid(lattice, counts, { method, out });
    times.push((now() - t0) / repeat);
  }
  const med = median(times);
  return {
    method,
    f32: !!options.f32,
    counts: [...counts],
    points,
    times,
    medianMs: med,
    minMs: Math.min(...times),
    maxMs: Math.max(...times),
    mptsPerS: med > 0 ? points / med / 1e3 : Infinity,
    repeat,
  };
}

/**
 * The thesis's measurements (table 3.5; Athlon II P360, Delphi 7, GetTickCount): one surface of the 4×4 lattice
 * at densities 1, 2, 4, 8, in milliseconds.
 */
export const THESIS_TIMING: readonly { density: number; points: number; deboorMs: number; bernsteinMs: number }[] = [
  { density: 1, points: 16, deboorMs: 5.64, bernsteinMs: 0.56 },
  { density: 2, points: 49, deboorMs: 14.7, bernsteinMs: 3.54 },
  { density: 4, points: 169, deboorMs: 40.3, bernsteinMs: 11.7 },
  { density: 8, points: 625, deboorMs: 275, bernsteinMs: 54 },
];

/** Samples per axis the per-point `deboor` reference is timed on at most (2D, 3D); benchmarks scale it by throughput. */
export const DEBOOR_GRID_CAP: Readonly<Record<2 | 3, number>> = { 2: 256, 3: 24 };

/** The benchmarks' lattice: every coordinate of ΔP set to 0.3·sin(1.7 i + 0.3), deterministic. Allocates it. */
export function benchmarkLattice(size: readonly number[], degree?: number | readonly number[]): Lattice {
  const lattice = createLattice({ size: Array.from(size), degree: typeof degree === 'number' || degree === undefined ? degree : Array.from(degree) });
  const d = lattice.displacements;
  for (let i = 0; i < d.length; i++) d[i] = 0.3 * Math.sin(1.7 * i + 0.3);
  return lattice;
}

/** The thesis's timing lattice: 4×4 cubic, [1;1] moved by (0.9, 0.6) (table 3.4's transformed lattice). */
export function thesisTimingLattice(): Lattice {
  const lat = createLattice({ size: [4, 4] });
  const o = controlIndex(lat, 1, 1) * 2;
  lat.displacements[o] = 0.9;
  lat.displacements[o + 1] = 0.6;
  return lat;
}

/** Re-runs tables 3.3–3.5: every method at densities 1, 2, 4, 8 on the thesis lattice. */
export function thesisTimingComparison(now: Clock, runs = 15, methods: readonly Method[] = ['deboor', 'bernstein', 'pointwise', 'fast']): Timing[][] {
  const lat = thesisTimingLattice();
  return THESIS_TIMING.map(({ density }) => {
    const counts = gridCounts(lat, density);
    const points = counts[0] * counts[1];
    const repeat = Math.max(1, Math.round(20000 / points));
    return methods.map((m) => timeEvaluation(lat, m, counts, runs, now, { repeat }));
  });
}
