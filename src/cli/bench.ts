/**
 * `ffd bench`: the thesis's timing comparison (tables 3.3–3.5) with a real timer. Times the per-point `deboor`
 * reference, the per-point-basis `pointwise` evaluator, Bernstein tables (Bézier lattices only) and the separable
 * `fast` evaluator (f64 and f32 output) in one run: warm-up, then the median of several runs. The slow methods
 * run on a smaller grid (printed) so the benchmark stays short; throughput (points/s) makes them comparable.
 * `--manip`: the direct-manipulation solve per option variant instead (bench-manip.ts).
 */
import { loadavg } from 'node:os';
import {
  benchmarkLattice,
  DEBOOR_GRID_CAP,
  isBezierLattice,
  MAX_BENCH_GRID_COUNT,
  MAX_BENCH_POINTS,
  parseDecimalInteger,
  THESIS_TIMING,
  thesisTimingComparison,
  timeEvaluation,
  type Method,
  type Timing,
} from '../core';
import { language, localiseNumberText, t } from '../i18n';
import { CliError, flag, intFlag, sizeList, type FlagSpec, type ParsedArgs } from './args';
import { formatCsvBench, runCsvBench } from './bench-csv';
import { fitDegreeRows, formatDegreeBench, runDegreeBench } from './bench-degrees';
import { formatMapBench, runMapBench } from './bench-map';
import { MANIP_SCALING_BATCH, runManipBenchmark, runManipScaling } from './bench-manip';
import { formatThreadBench, runThreadBench } from './bench-threads';
import { MAX_THREADS } from './thread-pool';

export const BENCH_FLAGS: Record<string, FlagSpec> = {
  lattice: { value: true },
  degree: { value: true },
  grid: { value: true },
  runs: { value: true },
  json: { value: false },
  thesis: { value: false },
  csv: { value: false },
  degrees: { value: false },
  map: { value: false },
  manip: { value: false },
  threads: { value: true },
};

export interface BenchRow {
  method: string;
  grid: number[];
  points: number;
  runs: number;
  medianMs: number;
  minMs: number;
  maxMs: number;
  mptsPerS: number;
  /** Throughput relative to deboor. */
  vsDeboor: number;
}

function row(t: Timing): Omit<BenchRow, 'vsDeboor'> {
  return {
    method: t.f32 ? `${t.method} (f32 out)` : t.method,
    grid: t.counts,
    points: t.points,
    runs: t.times.length,
    medianMs: t.medianMs,
    minMs: t.minMs,
    maxMs: t.maxMs,
    mptsPerS: t.mptsPerS,
  };
}

export function runBenchmark(size: number[], gridPerAxis: number[], runs: number, degree?: number | number[]): BenchRow[] {
  const lattice = benchmarkLattice(size, degree);
  const dim = lattice.dim;
  const full = gridPerAxis.length === 1 ? new Array<number>(dim).fill(gridPerAxis[0]) : gridPerAxis;
  const cap = (n: number) => full.map((g) => Math.min(g, n));
  const plan: [Method, number[], boolean][] = [
    ['deboor', cap(DEBOOR_GRID_CAP[dim]), false],
    ['pointwise', cap(dim === 2 ? 1024 : 96), false],
  ];
  if (isBezierLattice(lattice)) plan.push(['bernstein', cap(dim === 2 ? 1024 : 96), false]);
  plan.push(['fast', full, false], ['fast', full, true]);
  const rows = plan.map(([m, c, f32]) => row(timeEvaluation(lattice, m, c, runs, () => performance.now(), { f32 })));
  const ref = rows[0].mptsPerS;
  return rows.map((r) => ({ ...r, vsDeboor: r.mptsPerS / ref }));
}

/** `--thesis`: tables 3.3–3.5 re-run on the thesis's lattice, the 2017 numbers beside ours. */
function runThesisBench(args: ParsedArgs): void {
  for (const f of ['lattice', 'grid', 'degree'])
    if (flag(args, f) !== undefined) throw new CliError(t('cli.bench.notWithThesis', { flag: `--${f}` }));
  const runs = intFlag(args, 'runs', 15, 1, 1000);
  const table = thesisTimingComparison(() => performance.now(), runs);
  if (args.flags.has('json')) {
    process.stdout.write(JSON.stringify({ thesis: THESIS_TIMING, runs, rows: table }, null, 2) + '\n');
    return;
  }
  const lines = [
    t('cli.bench.thesisTitle', { runs }),
    t('cli.bench.thesisHeader'),
  ];
  THESIS_TIMING.forEach((t, i) => {
    const [d, b, p, f] = table[i];
    lines.push(
      `${String(t.density).padStart(7)} ${String(t.points).padStart(7)} | ${t.deboorMs.toFixed(2).padStart(19)} ${t.bernsteinMs.toFixed(2).padStart(10)} ${(t.deboorMs / t.bernsteinMs).toFixed(1).padStart(6)} | ` +
        `${d.medianMs.toFixed(4).padStart(19)} ${b.medianMs.toFixed(4).padStart(10)} ${p.medianMs.toFixed(4).padStart(10)} ${f.medianMs.toFixed(4).padStart(8)} ${(d.medianMs / b.medianMs).toFixed(1).padStart(6)}`,
    );
  });
  lines.push(t('cli.bench.thesisNote'));
  process.stdout.write(lines.join('\n') + '\n');
}

/** `--csv`: the CSV writer against a plain loop (bench-csv.ts), on a 2D grid (default 1024²). */
function runCsvBenchCommand(args: ParsedArgs): void {
  for (const f of ['lattice', 'degree', 'thesis'])
    if (args.flags.has(f)) throw new CliError(t('cli.bench.notWithCsv', { flag: `--${f}` }));
  const grid = sizeList(flag(args, 'grid') ?? '1024', 'grid', 1, 1);
  if (grid[0] < 2 || grid[0] > MAX_BENCH_GRID_COUNT) throw new CliError(t('cli.bench.csvGrid', { max: MAX_BENCH_GRID_COUNT, value: String(grid[0]) }));
  const bench = runCsvBench(grid[0], intFlag(args, 'runs', 5, 1, 1000));
  process.stdout.write(args.flags.has('json') ? JSON.stringify(bench, null, 2) + '\n' : formatCsvBench(bench));
}

/** `--manip`: median time per direct-manipulation solve, per option variant and drag. */
function runManipBench(args: ParsedArgs): void {
  for (const f of ['grid', 'degree', 'thesis'])
    if (args.flags.has(f)) throw new CliError(t('cli.bench.notWithManip', { flag: `--${f}` }));
  const size = sizeList(flag(args, 'lattice') ?? '16x16', 'lattice', 2, 3);
  if (size.some((n) => n < 4)) throw new CliError(t('cli.bench.manipLattice', { value: size.join('x') }));
  const runs = intFlag(args, 'runs', 15, 1, 1000);
  const rows = runManipBenchmark(size, runs);
  const scaling = runManipScaling(runs);
  const load = loadavg().map((x) => x.toFixed(2)).join(' ');
  if (args.flags.has('json')) {
    process.stdout.write(JSON.stringify({ lattice: size, load, rows, scaling }, null, 2) + '\n');
    return;
  }
  const lines = [
    t('cli.bench.manipTitle', { size: size.join('×'), runs, node: process.version, load: localiseNumberText(load, language()) }),
    t('cli.bench.manipHeader'),
  ];
  for (const r of rows)
    lines.push(
      [
        r.variant.padEnd(19),
        r.drag.padEnd(24),
        r.medianMs.toFixed(2).padStart(11),
        `(${r.minMs.toFixed(2)}–${r.maxMs.toFixed(2)})`.padEnd(22).padStart(24),
        (r.fraction === null ? '—' : r.fraction.toFixed(4)).padStart(8),
        (r.certifications === null ? '—' : String(r.certifications)).padStart(13),
      ].join(' '),
    );
  const { sizes, medianMs, ratio } = scaling;
  const widths = [24, 22, 20, 24];
  lines.push('', t('cli.bench.manipScalingTitle', { rounds: runs, batch: MANIP_SCALING_BATCH }), t('cli.bench.manipScalingHeader'));
  sizes.forEach((n, s) => lines.push(`${n}×${n}`.padEnd(9) + medianMs[s].map((ms, w) => ms.toFixed(4).padStart(widths[w])).join('')));
  const label = t('cli.bench.manipScalingRatio', { large: `${sizes[sizes.length - 1]}×${sizes[sizes.length - 1]}`, small: `${sizes[0]}×${sizes[0]}` });
  lines.push(label.padEnd(9) + ratio.map((x, w) => `${x.toFixed(2)}×`.padStart(widths[w])).join(''));
  process.stdout.write(lines.join('\n') + '\n');
}

/** `--threads N`: one thread against N workers (bench-threads.ts). */
async function runThreadBenchCommand(args: ParsedArgs): Promise<void> {
  for (const f of ['lattice', 'degree', 'grid', 'thesis', 'csv', 'map', 'degrees', 'manip'])
    if (args.flags.has(f)) throw new CliError(t('cli.bench.notWithThreads', { flag: `--${f}` }));
  const threads = intFlag(args, 'threads', 2, 2, MAX_THREADS);
  const bench = await runThreadBench(threads, intFlag(args, 'runs', 7, 1, 1000));
  process.stdout.write(args.flags.has('json') ? JSON.stringify(bench, null, 2) + '\n' : formatThreadBench(bench));
}

/** Runs `ffd bench`; a promise when it runs on worker threads (--threads). */
export function runBench(args: ParsedArgs): void | Promise<void> {
  if (args.flags.has('threads')) return runThreadBenchCommand(args);
  if (args.flags.has('manip')) return runManipBench(args);
  if (args.flags.has('thesis')) return runThesisBench(args);
  if (args.flags.has('csv')) return runCsvBenchCommand(args);
  if (args.flags.has('map')) {
    for (const f of ['lattice', 'degree', 'grid', 'thesis'])
      if (args.flags.has(f)) throw new CliError(t('cli.bench.notWithMap', { flag: `--${f}` }));
    const runs = intFlag(args, 'runs', 7, 1, 1000);
    const rows = runMapBench(1_000_000, runs);
    process.stdout.write(args.flags.has('json') ? JSON.stringify({ runs, rows }, null, 2) + '\n' : formatMapBench(rows, runs));
    return;
  }
  if (args.flags.has('degrees')) {
    for (const f of ['lattice', 'degree', 'grid', 'thesis'])
      if (args.flags.has(f)) throw new CliError(t('cli.bench.notWithDegrees', { flag: `--${f}` }));
    const runs = intFlag(args, 'runs', 15, 1, 1000);
    const bench = runDegreeBench(runs);
    const { rows, stores } = bench;
    process.stdout.write(
      args.flags.has('json') ? JSON.stringify({ runs, rows, fits: [fitDegreeRows(rows, 2), fitDegreeRows(rows, 3)], stores }, null, 2) + '\n' : formatDegreeBench(bench, runs),
    );
    return;
  }
  const size = sizeList(flag(args, 'lattice') ?? '25x25', 'lattice', 2, 3);
  const grid = sizeList(flag(args, 'grid') ?? (size.length === 2 ? '2048' : '256'), 'grid', 1, 3);
  if (grid.length !== 1 && grid.length !== size.length)
    throw new CliError(t('cli.bench.gridCounts', { dim: size.length, value: String(grid.length) }));
  if (grid.some((g) => g < 2 || g > MAX_BENCH_GRID_COUNT)) throw new CliError(t('cli.bench.gridRange', { max: MAX_BENCH_GRID_COUNT, value: grid.join('x') }));
  const total = (grid.length === 1 ? grid[0] ** size.length : grid.reduce((a, b) => a * b, 1));
  if (total > MAX_BENCH_POINTS) throw new CliError(t('cli.bench.tooMany', { total, max: MAX_BENCH_POINTS }));
  const runs = intFlag(args, 'runs', 7, 1, 1000);
  const degreeText = flag(args, 'degree');
  const degree = degreeText === undefined ? undefined : degreeText.split(',').map(parseDecimalInteger);
  if (degree && degree.some((d) => !Number.isInteger(d))) throw new CliError(t('cli.bench.degree', { value: degreeText! }));
  const rows = runBenchmark(size, grid, runs, degree && degree.length === 1 ? degree[0] : degree);
  if (args.flags.has('json')) {
    process.stdout.write(JSON.stringify({ lattice: size, rows }, null, 2) + '\n');
    return;
  }
  const fast = rows.find((r) => r.method === 'fast')!;
  const lines = [
    t('cli.bench.title', { size: size.join('×'), runs, node: process.version }),
    t('cli.bench.header'),
  ];
  for (const r of rows) {
    lines.push(
      [
        r.method.padEnd(19),
        r.grid.join('×').padEnd(13),
        r.medianMs.toFixed(2).padStart(10),
        `(${r.minMs.toFixed(2)}–${r.maxMs.toFixed(2)})`.padEnd(20).padStart(22),
        r.mptsPerS.toFixed(2).padStart(9),
        r.vsDeboor.toFixed(1).padStart(10),
        (fast.mptsPerS / r.mptsPerS).toFixed(1).padStart(8),
      ].join(' '),
    );
  }
  process.stdout.write(lines.join('\n') + '\n');
}
