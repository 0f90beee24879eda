/**
 * The benchmark (thesis tables 3.3–3.5 carried to millions of points): per grid size, the CPU `deboor` reference
 * (on a smaller grid, scaled by its throughput), the CPU separable `fast` evaluator (f32 output, like the GPU),
 * the GPU kernel time (timestamp queries, else onSubmittedWorkDone) and the GPU end to end (upload, dispatch,
 * readback). Every figure is the median of several runs; ratios are against CPU `fast` measured in the same run.
 * DOM-free: the page and the headless runner both call runBenchmark.
 */
import { benchmarkLattice, DEBOOR_GRID_CAP, evaluateGrid, median, type Method } from '../core';
import type { AutoEvaluator } from '../gpu';

/** 'smoke': tiny grids for the end-to-end tests; 'quick': up to 256² and 32³; 'full': up to 4096² and 256³. */
export type BenchMode = 'smoke' | 'quick' | 'full';

export interface BenchCase {
  readonly label: string;
  readonly lattice: { size: number[]; degree: number };
  readonly grid: number[];
}

export interface BenchRow {
  readonly case: string;
  readonly grid: readonly number[];
  readonly points: number;
  readonly method: 'CPU deboor' | 'CPU fast' | 'GPU kernel' | 'GPU end-to-end';
  /** The grid actually run (deboor runs a smaller one and is scaled to `grid` by its throughput). */
  readonly ranGrid: readonly number[];
  readonly runs: number;
  /** Median ms for the full grid (deboor: measured ms × points / ran points). */
  readonly ms: number | null;
  readonly pointsPerSecond: number | null;
  /** CPU fast ms / this row's ms: how many times faster than CPU fast. */
  readonly vsFast: number | null;
  readonly note: string;
}

/** Grid sizes per mode: the 4096² (2D) and 256³ (3D) at the top of 'full'. */
export function benchCases(mode: BenchMode): BenchCase[] {
  const two = mode === 'full' ? [256, 1024, 4096] : mode === 'quick' ? [64, 256] : [32];
  const three = mode === 'full' ? [64, 128, 256] : mode === 'quick' ? [16, 32] : [8];
  return [
    ...two.map((n) => ({ label: '2D cubic, 16×16 lattice', lattice: { size: [16, 16], degree: 3 }, grid: [n, n] })),
    ...three.map((n) => ({ label: '3D cubic, 8×8×8 lattice', lattice: { size: [8, 8, 8], degree: 3 }, grid: [n, n, n] })),
  ];
}

/** On a software adapter, GPU rows above this many points are skipped unless asked for (they take minutes). */
export const SOFTWARE_GPU_MAX_POINTS = 1 << 18;
/** deboor runs on at most this many points per axis (2D / 3D), then is scaled by throughput. */

/**
 * Browsers coarsen performance.now() (Chromium: 0.1 ms without cross-origin isolation), so a sample repeats fn
 * until it lasts at least this long and reports the mean per call.
 */
const MIN_SAMPLE_MS = 25;

/**
 * One warm-up, then `runs` samples (fewer once budgetMs is spent, at least one); each sample is the mean ms per
 * call over enough calls to last MIN_SAMPLE_MS.
 */
async function timeRuns(fn: () => unknown, runs: number, budgetMs: number): Promise<number[]> {
  let t0 = performance.now();
  await fn();
  const once = performance.now() - t0;
  const reps = Math.min(1000, Math.max(1, Math.ceil(MIN_SAMPLE_MS / Math.max(once, 0.01))));
  const times: number[] = [];
  const start = performance.now();
  while (times.length < runs) {
    t0 = performance.now();
    for (let k = 0; k < reps; k++) await fn();
    times.push((performance.now() - t0) / reps);
    if (performance.now() - start > budgetMs) break;
  }
  return times;
}

export interface BenchOptions {
  mode: BenchMode;
  evaluator: AutoEvaluator;
  /** Runs per figure (median); default 5. */
  runs?: number;
  /** Run GPU rows above SOFTWARE_GPU_MAX_POINTS on a software adapter too. */
  gpuAll?: boolean;
  /** Called after every row (the page fills its table as it goes). */
  onRow?: (row: BenchRow) => void;
  /** Lets the page breathe between rows. */
  yieldToUi?: () => Promise<void>;
}

/** Runs every case of the mode. Allocates the output arrays once per case. */
export async function runBenchmark(opts: BenchOptions): Promise<BenchRow[]> {
  const runs = opts.runs ?? (opts.mode === 'smoke' ? 2 : 5);
  const rows: BenchRow[] = [];
  const push = (r: BenchRow) => {
    rows.push(r);
    opts.onRow?.(r);
  };
  const gpu = opts.evaluator.gpu;
  for (const c of benchCases(opts.mode)) {
    const lattice = benchmarkLattice(c.lattice.size, c.lattice.degree);
    const dim = lattice.dim;
    const points = c.grid.reduce((a, b) => a * b, 1);
    const base = { case: c.label, grid: c.grid, points };

    const cap = DEBOOR_GRID_CAP[dim];
    const small = c.grid.map((n) => Math.min(n, cap));
    const smallPoints = small.reduce((a, b) => a * b, 1);
    const cpu = (method: Method, grid: number[]) => {
      const out = new Float32Array(grid.reduce((a, b) => a * b, 1) * dim);
      return () => evaluateGrid(lattice, grid, { method, out });
    };
    const deboorTimes = await timeRuns(cpu('deboor', small), runs, 4000);
    const deboorMs = median(deboorTimes);
    const deboorScaled = (deboorMs * points) / smallPoints;
    const fastTimes = await timeRuns(cpu('fast', c.grid), runs, 6000);
    const fastMs = median(fastTimes);
    const ratio = (ms: number | null) => (ms && ms > 0 ? fastMs / ms : null);
    push({
      ...base,
      method: 'CPU deboor',
      ranGrid: small,
      runs: deboorTimes.length,
      ms: deboorScaled,
      pointsPerSecond: (smallPoints / deboorMs) * 1e3,
      vsFast: ratio(deboorScaled),
      note: smallPoints < points ? `measured on ${small.join('×')}, scaled by throughput` : '',
    });
    push({
      ...base,
      method: 'CPU fast',
      ranGrid: c.grid,
      runs: fastTimes.length,
      ms: fastMs,
      pointsPerSecond: (points / fastMs) * 1e3,
      vsFast: 1,
      note: 'separable f64, f32 output',
    });
    await opts.yieldToUi?.();

    const skip = (note: string) => {
      for (const method of ['GPU kernel', 'GPU end-to-end'] as const)
        push({ ...base, method, ranGrid: c.grid, runs: 0, ms: null, pointsPerSecond: null, vsFast: null, note });
    };
    if (!gpu) {
      skip(`no WebGPU: ${opts.evaluator.reason ?? 'unavailable'}`);
      continue;
    }
    if (gpu.adapter.software && points > SOFTWARE_GPU_MAX_POINTS && !opts.gpuAll) {
      skip(`skipped on a software adapter (over ${SOFTWARE_GPU_MAX_POINTS.toLocaleString('en')} points; add ?gpu=all)`);
      continue;
    }
    const kernel: number[] = [];
    let source = '';
    const repeats = gpu.adapter.software ? 2 : 20;
    const gpuRuns = gpu.adapter.software ? Math.min(runs, 3) : runs;
    for (let r = 0; r < gpuRuns; r++) {
      const t = await gpu.timeGrid(lattice, c.grid, { repeats });
      kernel.push(t.kernelMs);
      source = t.source;
    }
    const kernelMs = median(kernel);
    push({
      ...base,
      method: 'GPU kernel',
      ranGrid: c.grid,
      runs: kernel.length,
      ms: kernelMs,
      pointsPerSecond: (points / kernelMs) * 1e3,
      vsFast: ratio(kernelMs),
      note: `${source}, ${repeats} dispatches per timing`,
    });
    const e2e = await timeRuns(() => gpu.evaluateGrid(lattice, c.grid), gpuRuns, 8000);
    const e2eMs = median(e2e);
    push({
      ...base,
      method: 'GPU end-to-end',
      ranGrid: c.grid,
      runs: e2e.length,
      ms: e2eMs,
      pointsPerSecond: (points / e2eMs) * 1e3,
      vsFast: ratio(e2eMs),
      note: 'upload + dispatch + readback to a Float32Array',
    });
    await opts.yieldToUi?.();
  }
  return rows;
}

/** Milliseconds: 3 decimals below 10 ms, 1 above. */
export function formatMs(ms: number | null): string {
  return ms === null ? '—' : ms < 10 ? ms.toFixed(3) : ms.toFixed(1);
}

/** Million points per second, 3 significant digits. */
export function formatMpts(pointsPerSecond: number | null): string {
  return pointsPerSecond === null ? '—' : formatSignificant(pointsPerSecond / 1e6);
}

/** A ratio, 3 significant digits (0.00123, 1.00, 123). */
export function formatRatio(r: number | null): string {
  return r === null ? '—' : formatSignificant(r);
}

function formatSignificant(x: number): string {
  return x >= 100 ? x.toFixed(0) : x.toPrecision(3);
}

/** A plain-text table of the rows (for the terminal and the page's copy button). */
export function formatRows(rows: readonly BenchRow[]): string {
  const head = ['case', 'grid', 'points', 'method', 'median ms', 'Mpts/s', '× CPU fast', 'runs', 'note'];
  const body = rows.map((r) => [
    r.case,
    r.grid.join('×'),
    r.points.toLocaleString('en'),
    r.method,
    formatMs(r.ms),
    formatMpts(r.pointsPerSecond),
    formatRatio(r.vsFast),
    String(r.runs),
    r.note,
  ]);
  const widths = head.map((h, i) => Math.max(h.length, ...body.map((b) => b[i].length)));
  const line = (cells: string[]) => cells.map((c, i) => c.padEnd(widths[i])).join('  ').trimEnd();
  return [line(head), line(widths.map((w) => '-'.repeat(w))), ...body.map(line)].join('\n');
}
