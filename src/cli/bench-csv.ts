/**
 * `ffd bench --csv`: how fast `ffd eval --format csv` writes, against a plain loop in the same run. Three ways
 * write the same bytes of a 2D surface's CSV to /dev/null with fs.writeSync in 1 MiB pieces:
 * - `plain loop`: the whole grid evaluated, then one template string per point, every number by String() (the
 *   shortest round-trip text the CSV writes) — what a script would write by hand;
 * - `ffd eval`: the CLI's own path (surfaceExportLines: slabs of the grid evaluated and written in bounded memory);
 * - `prebuilt bytes`: the finished text written again — the floor of the writing itself.
 * Each: a warm-up, then the median of `runs`; the ratios are of medians in this run. The byte counts are checked
 * equal before anything is timed.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { benchmarkLattice, evaluateGrid, median, sampleAt, surfaceExportLines, type Lattice } from '../core';
import { language, localiseNumberText, t } from '../i18n';
import { LineWriter } from './output';

const PIECE = 1 << 20;

export interface CsvBenchRow {
  way: 'plain loop' | 'ffd eval' | 'prebuilt bytes';
  medianMs: number;
  minMs: number;
  maxMs: number;
  /** Megabytes (10⁶ bytes) of CSV per second. */
  mbPerS: number;
  /** Speed relative to the plain loop (> 1: faster). */
  vsPlain: number;
}

export interface CsvBench {
  grid: number[];
  bytes: number;
  runs: number;
  rows: CsvBenchRow[];
}

/** The plain loop: evaluate everything, format each line by hand, write in pieces. Returns the bytes written. */
function plainLoop(lattice: Lattice, n: number, fd: number): number {
  const counts = [n, n];
  const p = evaluateGrid(lattice, counts, { output: 'deformed' });
  const d = evaluateGrid(lattice, counts, { output: 'displacement' });
  let piece = 'a,b,u,v,x,y,dx,dy\n';
  let bytes = 0;
  for (let a = 0, i = 0; a < n; a++) {
    const u = sampleAt(a, n);
    for (let b = 0; b < n; b++, i += 2) {
      piece += `${a},${b},${u},${sampleAt(b, n)},${p[i]},${p[i + 1]},${d[i]},${d[i + 1]}\n`;
      if (piece.length >= PIECE) {
        bytes += writeSync(fd, piece);
        piece = '';
      }
    }
  }
  return bytes + writeSync(fd, piece);
}

/** The CLI's writer, as `ffd eval --format csv` runs it, into fd. */
function cliWriter(lattice: Lattice, n: number, fd: number): number {
  let bytes = 0;
  const w = new LineWriter((chunk) => {
    bytes += writeSync(fd, chunk);
  });
  for (const line of surfaceExportLines(lattice, [n, n], { format: 'csv' })) w.line(line);
  w.flush();
  return bytes;
}

function prebuilt(text: string, fd: number): number {
  let bytes = 0;
  for (let at = 0; at < text.length; at += PIECE) bytes += writeSync(fd, text.slice(at, at + PIECE));
  return bytes;
}

export function runCsvBench(n: number, runs: number, now: () => number = () => performance.now()): CsvBench {
  const lattice = benchmarkLattice([25, 25]);
  const fd = openSync('/dev/null', 'w');
  try {
    let text = '';
    for (const line of surfaceExportLines(lattice, [n, n], { format: 'csv' })) text += line + '\n';
    const ways: [CsvBenchRow['way'], () => number][] = [
      ['plain loop', () => plainLoop(lattice, n, fd)],
      ['ffd eval', () => cliWriter(lattice, n, fd)],
      ['prebuilt bytes', () => prebuilt(text, fd)],
    ];
    const bytes = Buffer.byteLength(text);
    for (const [way, f] of ways) {
      const written = f();
      if (written !== bytes) throw new Error(`csv bench: ${way} wrote ${written} bytes, not the CLI's ${bytes}`);
    }
    const times = ways.map(() => [] as number[]);
    // Rounds interleave the ways, so that a change in the machine's load hits all of them alike.
    for (let r = 0; r < runs; r++)
      ways.forEach(([, f], k) => {
        const t0 = now();
        f();
        times[k].push(now() - t0);
      });
    const medians = times.map(median);
    const rows = ways.map(([way], k) => ({
      way,
      medianMs: medians[k],
      minMs: Math.min(...times[k]),
      maxMs: Math.max(...times[k]),
      mbPerS: bytes / 1e6 / (medians[k] / 1000),
      vsPlain: medians[0] / medians[k],
    }));
    return { grid: [n, n], bytes, runs, rows };
  } finally {
    closeSync(fd);
  }
}

export function formatCsvBench(b: CsvBench): string {
  const lines = [
    t('cli.bench.csvTitle', { grid: b.grid.join('×'), mb: localiseNumberText((b.bytes / 1e6).toFixed(1), language()), runs: b.runs, node: process.version }),
    t('cli.bench.csvHeader'),
  ];
  for (const r of b.rows)
    lines.push(
      [r.way.padEnd(16), r.medianMs.toFixed(0).padStart(10), `(${r.minMs.toFixed(0)}–${r.maxMs.toFixed(0)})`.padStart(16), r.mbPerS.toFixed(0).padStart(10), r.vsPlain.toFixed(2).padStart(12)].join(' '),
    );
  return lines.join('\n') + '\n';
}
