/**
 * `ffd bench --degrees`: the `fast` evaluator at every degree 1–5 in one run, 2D (25×25 lattice, 1024² grid) and
 * 3D (12×12×12, 128³), rounds interleaved so that a change of the machine's load hits every degree alike; the
 * median per degree, points per second, and two ratios to cubic: points/s, and points/s per inner tap (the q + 1
 * multiply-adds of the innermost sum per output point and coordinate, eval-fast.ts; the outer axes' collapse is
 * shared by a whole row). Cubic is the reference: the common lattice, and the one the evaluator was first tuned for.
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

export function runDegreeBench(runs: number, now: () => number = () => performance.now()): DegreeBenchRow[] {
  const rows: DegreeBenchRow[] = [];
  for (const dim of [2, 3] as const) {
    const grid = new Array<number>(dim).fill(dim === 2 ? 1024 : 128);
    const lattices = BENCH_DEGREES.map((d) => benchmarkLattice(new Array<number>(dim).fill(dim === 2 ? 25 : 12), d));
    const points = grid.reduce((a, b) => a * b, 1);
    const out = new Float64Array(points * dim);
    for (const l of lattices) evaluateGrid(l, grid, { out });
    const times = lattices.map(() => [] as number[]);
    for (let r = 0; r < runs; r++)
      lattices.forEach((l, k) => {
        const t0 = now();
        evaluateGrid(l, grid, { out });
        times[k].push(now() - t0);
      });
    const medians = times.map(median);
    const cubic = medians[BENCH_DEGREES.indexOf(3)];
    BENCH_DEGREES.forEach((degree, k) => {
      const vsCubic = cubic / medians[k];
      rows.push({ dim, degree, grid, medianMs: medians[k], mptsPerS: points / medians[k] / 1000, vsCubic, perTapVsCubic: (vsCubic * (degree + 1)) / 4 });
    });
  }
  return rows;
}

export function formatDegreeBench(rows: readonly DegreeBenchRow[], runs: number): string {
  const lines = [
    t('cli.bench.degreesTitle', { runs, node: process.version }),
    t('cli.bench.degreesHeader'),
  ];
  for (const r of rows)
    lines.push(
      [`${r.dim}D`.padEnd(4), String(r.degree).padStart(6), r.grid.join('×').padEnd(12).padStart(14), r.medianMs.toFixed(2).padStart(10), r.mptsPerS.toFixed(1).padStart(10), r.vsCubic.toFixed(2).padStart(9), r.perTapVsCubic.toFixed(2).padStart(17)].join(' '),
    );
  return lines.join('\n') + '\n';
}
