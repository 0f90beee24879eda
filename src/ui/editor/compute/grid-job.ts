/**
 * What a grid worker does (grid-worker.ts runs it, grid-workers.ts sends the messages): evaluates its range of
 * whole first-axis samples with the core's f64 `evaluateGrid` (docs/architecture.md#evaluating-a-grid-in-slabs),
 * so that the ranges of `splitRows` together hold bit for bit the numbers of one evaluation of the whole grid.
 * One worker of each grid assembles it: it evaluates its range straight into the whole grid and copies the other
 * workers' rows into place as they arrive, so that the main thread gets one finished grid, transferred, and
 * copies nothing.
 *
 * A worker keeps a few arrays for its next jobs instead of allocating each grid anew (in Chromium a fresh 16 MB
 * array costs tens of milliseconds, frame-buffers.ts): the rows other workers sent it, once copied into place, and
 * the whole grids the main thread gives back once it no longer reads them (RecycleGrid). Every number of a grid or
 * of a range is written by its job, so what a kept array held before does not matter.
 */
import { evaluateGrid, type Lattice, type Method, type OutputKind, type RowRange } from '../../../core';

export interface GridJob {
  readonly kind: 'evaluate';
  /** The grid's id (every range of one grid has the same). */
  readonly id: number;
  readonly lattice: Lattice;
  readonly counts: readonly number[];
  readonly method: Method;
  readonly output: OutputKind;
  readonly rows: RowRange;
  /**
   * How many ranges the grid is split into, when this worker assembles it (it then waits for the other ranges'
   * rows, PlaceRows); 0: the worker sends its rows back.
   */
  readonly assemble: number;
  /**
   * The whole grid's buffer when the page may share memory (crossOriginIsolated): the job writes its rows there,
   * at their place in the grid, and sends no numbers back (`assemble` is then 0).
   */
  readonly shared: SharedArrayBuffer | null;
}

/** Another worker's rows of a grid this worker assembles. */
export interface PlaceRows {
  readonly kind: 'place';
  readonly id: number;
  readonly rows: RowRange;
  readonly values: Float64Array;
}

/** A grid this worker's pool gave the page, given back when the page no longer reads it: its array is kept for a next job. */
export interface RecycleGrid {
  readonly kind: 'recycle';
  readonly values: Float64Array;
}

export type GridMessage = GridJob | PlaceRows | RecycleGrid;

/** Arrays a worker keeps for its next jobs (the newest kept; at most a whole grid and a range at a time in practice). */
export const KEPT_ARRAYS = 2;

export interface GridJobReply {
  readonly id: number;
  /** The rows the values hold; null: the values are the whole grid, assembled. */
  readonly rows: RowRange | null;
  /** The rows (the grid's layout, from their first row) or the whole grid; null when written to the shared buffer or on an error. */
  readonly values: Float64Array | null;
  /** Why the evaluation failed (the error's message), else null. */
  readonly error: string | null;
}

/** Numbers per first-axis sample of a grid: dim · the counts of the other axes. */
export function rowLength(dim: number, counts: readonly number[]): number {
  let n = dim;
  for (let a = 1; a < counts.length; a++) n *= counts[a];
  return n;
}

interface Assembly {
  readonly grid: Float64Array;
  readonly perRow: number;
  /** Ranges still to arrive. */
  waiting: number;
}

/** One worker's state: the grids it assembles. */
export class GridJobRunner {
  private readonly assembling = new Map<number, Assembly>();
  /** Arrays for the next jobs, oldest first (at most KEPT_ARRAYS). */
  private readonly kept: Float64Array[] = [];

  /** Handles one message; returns the replies to send (none while a grid it assembles waits for rows). Never throws. */
  handle(m: GridMessage): GridJobReply[] {
    if (m.kind === 'recycle') {
      this.keep(m.values);
      return [];
    }
    try {
      return m.kind === 'evaluate' ? this.evaluate(m) : this.place(m);
    } catch (e) {
      this.assembling.delete(m.id);
      return [{ id: m.id, rows: m.rows, values: null, error: e instanceof Error ? e.message : String(e) }];
    }
  }

  /** How many arrays are kept for the next jobs. */
  get keptArrays(): number {
    return this.kept.length;
  }

  private keep(values: Float64Array): void {
    this.kept.push(values);
    if (this.kept.length > KEPT_ARRAYS) this.kept.shift();
  }

  /** A kept array of exactly `length` numbers (the newest such), or a new one. Its contents are stale. */
  private take(length: number): Float64Array {
    for (let i = this.kept.length - 1; i >= 0; i--) if (this.kept[i].length === length) return this.kept.splice(i, 1)[0];
    return new Float64Array(length);
  }

  private evaluate(job: GridJob): GridJobReply[] {
    const { id, lattice, counts, rows } = job;
    const perRow = rowLength(lattice.dim, counts);
    const options = { method: job.method, output: job.output, rows };
    if (job.shared) {
      const out = new Float64Array(job.shared, rows.start * perRow * Float64Array.BYTES_PER_ELEMENT, (rows.end - rows.start) * perRow);
      evaluateGrid(lattice, counts, { ...options, out });
      return [{ id, rows, values: null, error: null }];
    }
    if (job.assemble === 0) {
      const out = this.take((rows.end - rows.start) * perRow);
      evaluateGrid(lattice, counts, { ...options, out });
      return [{ id, rows, values: out, error: null }];
    }
    const grid = this.take(counts[0] * perRow);
    evaluateGrid(lattice, counts, { ...options, out: grid.subarray(rows.start * perRow, rows.end * perRow) });
    if (job.assemble === 1) return [{ id, rows: null, values: grid, error: null }];
    this.assembling.set(id, { grid, perRow, waiting: job.assemble - 1 });
    return [];
  }

  private place(m: PlaceRows): GridJobReply[] {
    const a = this.assembling.get(m.id);
    if (!a) throw new Error(`rows ${m.rows.start}–${m.rows.end} of grid ${m.id} arrived, but this worker assembles no such grid`);
    a.grid.set(m.values, m.rows.start * a.perRow);
    this.keep(m.values);
    if (--a.waiting > 0) return [];
    this.assembling.delete(m.id);
    return [{ id: m.id, rows: null, values: a.grid, error: null }];
  }
}
