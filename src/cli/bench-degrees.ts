/**
 * `ffd bench --degrees`: the `fast` evaluator at every degree 1–5 in one run, 2D (25×25 lattice, 1024² grid) and 3D
 * (12×12×12, 128³), rounds interleaved so that a change of the machine's load hits every degree alike; the median
 * per degree, points per second, and two ratios to cubic: points/s, and points/s per inner tap (the q + 1
 * multiply-adds of the innermost sum per output point and coordinate, eval-fast.ts; the outer axes' collapse is
 * shared by a whole row). Cubic is the reference: the common lattice, and the one the evaluator was first tuned
 * for. Per dimension, a least-squares line through the medians of degrees 2–5 against the taps,
 * time ≈ F + T·(degree + 1), splits the time into what every point costs whatever its degree (F: its stores and the loop) and
 * what a tap costs (T). Degree 1 is left out of the fit: it sums by forward differences, with no basis value per
 * tap (eval-fast-kernels.ts). Per tap, a degree d on the line runs at (F + 4T)(d + 1) / (4(F + (d + 1)T)) of cubic:
 * it reaches 0.9 only while F is small next to T (degree 1: F ≤ T/2), which the fit shows. A store loop, timed in
 * the same rounds, writes as many numbers into the same array with nothing to compute (`storeLoop`): what storing
 * the points costs on its own.
 */
import { benchmarkLattice, evaluateGrid, median } from '../core';
import { t } from '../i18n';

export interface DegreeBenchRow {
  dim: 2 | 3;
  degree: number;
  grid: number[];
  medianMs: number;
  mptsPerS: number;
  /** Points/s relative to cubic. */
  vsCubic: number;
  /** Points/s × (degree + 1) relative to cubic's × 4. */
  perTapVsCubic: number;
}

export const BENCH_DEGREES = [1, 2, 3, 4, 5] as const;

/** The degrees whose medians the line is fitted to: those whose innermost sum takes a basis value per tap. */
export const FIT_DEGREES: readonly number[] = [2, 3, 4, 5];

/** time ≈ fixedMs + perTapMs · (degree + 1), least squares over one dimension's rows of FIT_DEGREES. */
export interface DegreeFit {
  dim: 2 | 3;
  fixedMs: number;
  perTapMs: number;
}

export function fitDegreeRows(rows: readonly DegreeBenchRow[], dim: 2 | 3): DegreeFit {
  const pts = rows.filter((r) => r.dim === dim && FIT_DEGREES.includes(r.degree)).map((r) => [r.degree + 1, r.medianMs]);
  const n = pts.length;
  const mx = pts.reduce((s, [x]) => s + x, 0) / n;
  const my = pts.reduce((s, [, y]) => s + y, 0) / n;
  const sxy = pts.reduce((s, [x, y]) => s + (x - mx) * (y - my), 0);
  const sxx = pts.reduce((s, [x]) => s + (x - mx) ** 2, 0);
  const perTapMs = sxy / sxx;
  return { dim, fixedMs: my - perTapMs * mx, perTapMs };
}

/** Per dimension, the median of the store loop: `points` points of `dim` numbers into the same array. */
export interface StoreLoopRow {
  dim: 2 | 3;
  medianMs: number;
}

export interface DegreeBench {
  rows: DegreeBenchRow[];
  stores: StoreLoopRow[];
}

/**
 * Writes `points` points of `dim` numbers into out, in grid order: the stores of an evaluation with nothing to
 * compute. One loop per dimension, one index o, two points per pass, as the kernels have; a pass writes x = o ·
 * `scale` and `scale` in turn (so that nothing can be folded away). An odd last point is left alone: the
 * benchmark's grids are even.
 */
export function storeLoop(out: Float64Array, points: number, dim: 2 | 3, scale: number): void {
  const end = (points - (points % 2)) * dim;
  if (dim === 2)
    for (let o = 0; o < end; o += 4) {
      const x = o * scale;
      out[o] = x;
      out[o + 1] = scale;
      out[o + 2] = x;
      out[o + 3] = scale;
    }
  else
    for (let o = 0; o < end; o += 6) {
      const x = o * scale;
      out[o] = x;
      out[o + 1] = scale;
      out[o + 2] = x;
      out[o + 3] = scale;
      out[o + 4] = x;
      out[o + 5] = scale;
    }
}

export function runDegreeBench(runs: number, now: () => number = () => performance.now()): DegreeBench {
  const rows: DegreeBenchRow[] = [];
  const stores: StoreLoopRow[] = [];
  for (const dim of [2, 3] as const) {
    const grid = new Array<number>(dim).fill(dim === 2 ? 1024 : 128);
    const lattices = BENCH_DEGREES.map((d) => benchmarkLattice(new Array<number>(dim).fill(dim === 2 ? 25 : 12), d));
    const points = grid.reduce((a, b) => a * b, 1);
    const out = new Float64Array(points * dim);
    for (const l of lattices) evaluateGrid(l, grid, { out });
    storeLoop(out, points, dim, 1e-6);
    const times = lattices.map(() => [] as number[]);
    const storeTimes: number[] = [];
    for (let r = 0; r < runs; r++) {
      lattices.forEach((l, k) => {
        const t0 = now();
        evaluateGrid(l, grid, { out });
        times[k].push(now() - t0);
      });
      const t0 = now();
      storeLoop(out, points, dim, 1e-6 + r * 1e-12);
      storeTimes.push(now() - t0);
    }
    stores.push({ dim, medianMs: median(storeTimes) });
    const medians = times.map(median);
    const cubic = medians[BENCH_DEGREES.indexOf(3)];
    BENCH_DEGREES.forEach((degree, k) => {
      const vsCubic = cubic / medians[k];
      rows.push({ dim, degree, grid, medianMs: medians[k], mptsPerS: points / medians[k] / 1000, vsCubic, perTapVsCubic: (vsCubic * (degree + 1)) / 4 });
    });
  }
  return { rows, stores };
}

export function formatDegreeBench({ rows, stores }: DegreeBench, runs: number): string {
  const lines = [
    t('cli.bench.degreesTitle', { runs, node: process.version }),
    t('cli.bench.degreesHeader'),
  ];
  for (const r of rows)
    lines.push(
      [`${r.dim}D`.padEnd(4), String(r.degree).padStart(6), r.grid.join('×').padEnd(12).padStart(14), r.medianMs.toFixed(2).padStart(10), r.mptsPerS.toFixed(1).padStart(10), r.vsCubic.toFixed(2).padStart(9), r.perTapVsCubic.toFixed(2).padStart(17)].join(' '),
    );
  for (const dim of [2, 3] as const) {
    const f = fitDegreeRows(rows, dim);
    lines.push(t('cli.bench.degreesFit', { dim, fixed: f.fixedMs.toFixed(2), tap: f.perTapMs.toFixed(2), ratio: (f.fixedMs / f.perTapMs).toFixed(1) }));
    const store = stores.find((x) => x.dim === dim);
    const at = (degree: number) => rows.find((r) => r.dim === dim && r.degree === degree)!.medianMs;
    if (store)
      lines.push(
        t('cli.bench.degreesStores', {
          dim,
          ms: store.medianMs.toFixed(2),
          degree1: (at(1) / store.medianMs).toFixed(2),
          // Degree 1 at 0.9 of cubic per tap takes cubic's time × 2 / (4 × 0.9).
          needed: ((at(3) * 2) / (4 * 0.9) / store.medianMs).toFixed(2),
        }),
      );
  }
  return lines.join('\n') + '\n';
}
