/**
 * What a grid worker does (grid-worker.ts runs it, grid-workers.ts sends the messages): evaluates its range of
 * whole first-axis samples with the core's f64 `evaluateGrid` (docs/architecture.md#evaluating-a-grid-in-slabs),
 * so that the ranges of `splitRows` together hold bit for bit the numbers of one evaluation of the whole grid.
 * One worker of each grid assembles it: it evaluates its range straight into the whole grid and copies the other
 * workers' rows into place as they arrive, so that the main thread gets one finished grid, transferred, and
 * copies nothing.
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

export type GridMessage = GridJob | PlaceRows;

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

  /** Handles one message; returns the replies to send (none while a grid it assembles waits for rows). Never throws. */
  handle(m: GridMessage): GridJobReply[] {
    try {
      return m.kind === 'evaluate' ? this.evaluate(m) : this.place(m);
    } catch (e) {
      this.assembling.delete(m.id);
      return [{ id: m.id, rows: m.rows, values: null, error: e instanceof Error ? e.message : String(e) }];
    }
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
    if (job.assemble === 0) return [{ id, rows, values: evaluateGrid(lattice, counts, options) as Float64Array, error: null }];
    const grid = new Float64Array(counts[0] * perRow);
    evaluateGrid(lattice, counts, { ...options, out: grid.subarray(rows.start * perRow, rows.end * perRow) });
    if (job.assemble === 1) return [{ id, rows: null, values: grid, error: null }];
    this.assembling.set(id, { grid, perRow, waiting: job.assemble - 1 });
    return [];
  }

  private place(m: PlaceRows): GridJobReply[] {
    const a = this.assembling.get(m.id);
    if (!a) throw new Error(`rows ${m.rows.start}–${m.rows.end} of grid ${m.id} arrived, but this worker assembles no such grid`);
    a.grid.set(m.values, m.rows.start * a.perRow);
    if (--a.waiting > 0) return [];
    this.assembling.delete(m.id);
    return [{ id: m.id, rows: null, values: a.grid, error: null }];
  }
}
