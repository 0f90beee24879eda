/**
 * `ffd eval` on a large grid in a streamed format (csv, text, table, matlab, json): written slab by slab with
 * stdout's backpressure (a slow pipe makes the evaluation wait rather than the text pile up in memory), on the main
 * thread or on worker threads. On workers, the grid's slabs (whole first-axis samples, lattice/grid-slabs.ts) are
 * evaluated and formatted by a pool (thread-pool.ts) and written in order, so the output is byte for byte that of
 * one thread, in memory bounded by a few slabs per worker.
 */
import {
  GRID_JSON_TAIL,
  gridJsonChunks,
  gridJsonHead,
  slabRanges,
  surfaceExportLines,
  type GridJsonOptions,
  type Lattice,
  type Method,
  type ValueExportOptions,
} from '../core';
import type { LineWriter } from './output';
import { runInOrder, ThreadPool } from './thread-pool';

/** What to write: the lines of a streamed value format, or the JSON document. */
export type StreamedOutput =
  | { readonly kind: 'lines'; readonly options: ValueExportOptions & { readonly method?: Method } }
  | { readonly kind: 'json'; readonly options: GridJsonOptions };

export interface StreamOptions {
  /** Worker threads; 1 (default): the main thread. */
  readonly threads?: number;
  /** Resolves when the sink can take more (stdoutDrained); awaited after every slab or few thousand lines. */
  readonly drained?: () => Promise<void>;
  /** Points per slab (default: STREAM_SLAB_POINTS on the main thread, THREAD_SLAB_POINTS on workers). */
  readonly slabPoints?: number;
  /** A running pool to use (left running); otherwise one of `threads` workers is started and closed. */
  readonly pool?: ThreadPool;
}

/**
 * Points per slab on worker threads (unless StreamOptions.slabPoints): a quarter of STREAM_SLAB_POINTS, so that the
 * text of the slabs in flight (two per worker, ~2 MB of CSV each) and the workers' heaps stay small.
 */
export const THREAD_SLAB_POINTS = 1 << 14;

/** Lines written between two waits for the sink on the main thread (a JSON piece, a few thousand samples, waits alone). */
const LINES_PER_WAIT = 4096;

/** Evaluates and writes the grid into `w` (not flushed), on the main thread or on worker threads. */
export async function writeGridStreamed(lattice: Lattice, counts: number[], output: StreamedOutput, w: LineWriter, options: StreamOptions = {}): Promise<void> {
  const drained = options.drained ?? (() => Promise.resolve());
  const threads = options.pool?.size ?? options.threads ?? 1;
  if (threads <= 1) {
    if (output.kind === 'json')
      for (const piece of gridJsonChunks(lattice, counts, { ...output.options, slabPoints: options.slabPoints })) {
        w.text(piece);
        await drained();
      }
    else {
      let n = 0;
      for (const line of surfaceExportLines(lattice, counts, { ...output.options, slabPoints: options.slabPoints })) {
        w.line(line);
        if (++n % LINES_PER_WAIT === 0) await drained();
      }
    }
    return;
  }
  const slabPoints = options.slabPoints ?? THREAD_SLAB_POINTS;
  const slabs = slabRanges(counts, slabPoints);
  const perSample = counts.slice(1).reduce((a, b) => a * b, 1);
  const pool = options.pool ?? new ThreadPool(Math.min(threads, slabs.length), Math.max(slabPoints, perSample));
  const write = async (text: string) => {
    w.text(text);
    await drained();
  };
  try {
    if (output.kind === 'json') {
      w.text(gridJsonHead(counts, output.options));
      await runInOrder(pool, slabs.length, (i) => ({ kind: 'json', lattice, counts, rows: slabs[i], options: output.options }), write);
      w.text(GRID_JSON_TAIL);
    } else await runInOrder(pool, slabs.length, (i) => ({ kind: 'lines', lattice, counts, rows: slabs[i], options: output.options }), write);
  } finally {
    if (!options.pool) await pool.close();
  }
}
