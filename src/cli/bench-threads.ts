/**
 * `ffd bench --threads N`: one thread against N worker threads (thread-pool.ts) in the same run, interleaved
 * round by round, medians and their ratio:
 * - `grid 2D` / `grid 3D`: evaluateGrid of the whole grid, on the main thread into one reused buffer, against N
 *   workers each evaluating its splitRows range into one SharedArrayBuffer;
 * - `csv 2D`: what `ffd eval --format csv` writes (surfaceExportLines on the main thread, writeGridThreaded on N
 *   workers), into a sink that counts the characters.
 * The results are checked equal (the grids number for number, the CSV text's length and its hash) before timing. The
 * pool is started once, outside the timed rounds; its start-up time is reported on its own.
 */
import { loadavg } from 'node:os';
import { benchmarkLattice, evaluateGrid, median, splitRows, surfaceExportLines, type Lattice } from '../core';
import { language, localiseNumberText, t } from '../i18n';
import { writeGridStreamed } from './eval-stream';
import { LineWriter } from './output';
import { ThreadPool } from './thread-pool';

export interface ThreadBenchRow {
  task: 'grid 2D' | 'grid 3D' | 'csv 2D';
  grid: number[];
  oneMs: number;
  threadedMs: number;
  /** oneMs / threadedMs: > 1 when the workers are faster. */
  speedUp: number;
}

export interface ThreadBench {
  threads: number;
  runs: number;
  startMs: number;
  load: string;
  rows: ThreadBenchRow[];
}

/** Counts the characters given to it; or keeps them too, for the check before timing. */
class Sink {
  length = 0;
  private parts: string[] | null;
  constructor(keep: boolean) {
    this.parts = keep ? [] : null;
  }
  add(chunk: string): void {
    this.length += chunk.length;
    this.parts?.push(chunk);
  }
  text(): string {
    return (this.parts ?? []).join('');
  }
}

function gridCase(pool: ThreadPool, lattice: Lattice, counts: number[]) {
  const total = counts.reduce((a, b) => a * b, 1) * lattice.dim;
  const own = new Float64Array(total);
  const shared = new SharedArrayBuffer(total * 8);
  const ranges = splitRows(counts[0], pool.size);
  const one = async () => void evaluateGrid(lattice, counts, { out: own });
  const threaded = async () => void (await Promise.all(ranges.map((rows) => pool.run({ kind: 'grid', lattice, counts, rows, method: 'fast', output: 'deformed', shared }))));
  return {
    one,
    threaded,
    same: async () => {
      await one();
      await threaded();
      const s = new Float64Array(shared);
      for (let i = 0; i < total; i++) if (!Object.is(s[i], own[i])) return false;
      return true;
    },
  };
}

function csvCase(pool: ThreadPool, lattice: Lattice, counts: number[]) {
  const one = async (keep: boolean) => {
    const sink = new Sink(keep);
    const w = new LineWriter((c) => sink.add(c));
    for (const line of surfaceExportLines(lattice, counts, { format: 'csv' })) w.line(line);
    w.flush();
    return sink;
  };
  const threaded = async (keep: boolean) => {
    const sink = new Sink(keep);
    const w = new LineWriter((c) => sink.add(c));
    await writeGridStreamed(lattice, counts, { kind: 'lines', options: { format: 'csv' } }, w, { pool });
    w.flush();
    return sink;
  };
  return {
    one: async () => void (await one(false)),
    threaded: async () => void (await threaded(false)),
    same: async () => (await one(true)).text() === (await threaded(true)).text(),
  };
}

/** Runs the three cases with `threads` workers, `runs` interleaved rounds each after a warm-up. */
export async function runThreadBench(threads: number, runs: number): Promise<ThreadBench> {
  const t0 = performance.now();
  const pool = new ThreadPool(threads);
  await pool.ready();
  const startMs = performance.now() - t0;
  try {
    const l2 = benchmarkLattice([25, 25]);
    const l3 = benchmarkLattice([12, 12, 12]);
    const cases = [
      { task: 'grid 2D' as const, grid: [2048, 2048], c: gridCase(pool, l2, [2048, 2048]) },
      { task: 'grid 3D' as const, grid: [128, 128, 128], c: gridCase(pool, l3, [128, 128, 128]) },
      { task: 'csv 2D' as const, grid: [1024, 1024], c: csvCase(pool, l2, [1024, 1024]) },
    ];
    const rows: ThreadBenchRow[] = [];
    for (const { task, grid, c } of cases) {
      if (!(await c.same())) throw new Error(`${task}: the threaded result differs from one thread's`);
      const one: number[] = [];
      const many: number[] = [];
      for (let r = 0; r < runs; r++) {
        let s = performance.now();
        await c.one();
        one.push(performance.now() - s);
        s = performance.now();
        await c.threaded();
        many.push(performance.now() - s);
      }
      const oneMs = median(one);
      const threadedMs = median(many);
      rows.push({ task, grid, oneMs, threadedMs, speedUp: oneMs / threadedMs });
    }
    return { threads, runs, startMs, load: loadavg().map((x) => x.toFixed(2)).join(' '), rows };
  } finally {
    await pool.close();
  }
}

export function formatThreadBench(b: ThreadBench): string {
  const lines = [
    t('cli.bench.threadsTitle', { threads: b.threads, runs: b.runs, node: process.version, load: localiseNumberText(b.load, language()), start: b.startMs.toFixed(0) }),
    t('cli.bench.threadsHeader'),
  ];
  const n = (x: number, digits: number, width: number) => localiseNumberText(x.toFixed(digits), language()).padStart(width);
  for (const r of b.rows) lines.push([r.task.padEnd(9), r.grid.join('×').padEnd(13), n(r.oneMs, 1, 12), n(r.threadedMs, 1, 12), n(r.speedUp, 2, 10)].join(' '));
  return lines.join('\n') + '\n';
}
