/**
 * The work one `ffd` worker thread does (thread-pool.ts starts it through grid-thread-entry.mjs): evaluate a
 * range of first-axis samples of a grid and either format its lines in a streamed export format, write its JSON
 * pieces, or store its values in a shared buffer. The slabs of a grid, taken in order, give exactly the bytes and
 * numbers of one evaluation on the main thread (docs/architecture.md#evaluating-a-grid-in-slabs).
 */
import {
  evaluateGrid,
  evaluationControl,
  gridJsonSlabPieces,
  surfaceSlabLines,
  type GridJsonOptions,
  type Lattice,
  type Method,
  type OutputKind,
  type RowRange,
  type EvaluationControl,
  type SlabBuffers,
  type ValueExportOptions,
} from '../core';

export type GridTask =
  /** The lines of a streamed value format (csv, text, table, matlab) for `rows`, each ended by a newline. */
  | { readonly kind: 'lines'; readonly lattice: Lattice; readonly counts: number[]; readonly rows: RowRange; readonly options: ValueExportOptions & { readonly method?: Method } }
  /** The JSON text of `rows`' values (gridJsonSlabPieces). */
  | { readonly kind: 'json'; readonly lattice: Lattice; readonly counts: number[]; readonly rows: RowRange; readonly options: GridJsonOptions }
  /** evaluateGrid of `rows` into `shared` (f64), from the range's first number on (the grid's layout). */
  | { readonly kind: 'grid'; readonly lattice: Lattice; readonly counts: number[]; readonly rows: RowRange; readonly method: Method; readonly output: OutputKind; readonly shared: SharedArrayBuffer }
  /** Nothing: answers once the worker has loaded (ThreadPool.ready). */
  | { readonly kind: 'ping' };

/** A task as posted to a worker: its lattice null where the worker already holds it (thread-pool.ts). */
export type WireTask = GridTask extends infer T ? (T extends { readonly lattice: Lattice } ? Omit<T, 'lattice'> & { readonly lattice: Lattice | null } : T) : never;

/** The reply: the text of a 'lines' or 'json' task; '' for a 'grid' task (its numbers are in the shared buffer). */
export type GridReply = string;

/** One worker's reusable slab buffers (the slabs of one grid all have the same size but the last). */
const buffers: SlabBuffers = { positions: new Float64Array(0), displacements: new Float64Array(0) };

function ensureBuffers(n: number): SlabBuffers {
  if (buffers.positions.length < n) {
    buffers.positions = new Float64Array(n);
    buffers.displacements = new Float64Array(n);
  }
  return buffers;
}

/**
 * The control data (evaluationControl) of a task's lattice for one output. A worker passes one that keeps it for
 * the lattice it holds (grid-thread-entry.ts), so that a stream's slabs share one pass over the control points.
 */
export type ControlOf = (output: OutputKind) => EvaluationControl;

/** Numbers per first-axis sample of the grid: the product of the other counts, times dim. */
function perRow(lattice: Lattice, counts: readonly number[]): number {
  let n = lattice.dim;
  for (let a = 1; a < counts.length; a++) n *= counts[a];
  return n;
}

/**
 * Does one task (on a worker thread, or on the main thread in tests) and returns its reply. `controlOf` gives the
 * lattice's control data; by default it is made for this task alone.
 */
export function runGridTask(task: GridTask, controlOf?: ControlOf): GridReply {
  if (task.kind === 'ping') return '';
  const { lattice, counts, rows } = task;
  const control: ControlOf = controlOf ?? ((output) => evaluationControl(lattice, output));
  const n = (rows.end - rows.start) * perRow(lattice, counts);
  switch (task.kind) {
    case 'lines': {
      let text = '';
      const controls = { deformed: control('deformed'), displacement: control('displacement') };
      for (const line of surfaceSlabLines(lattice, counts, rows, task.options, ensureBuffers(n), controls)) text += line + '\n';
      return text;
    }
    case 'json': {
      const output = task.options.output === 'displacements' ? 'displacement' : 'deformed';
      const out = ensureBuffers(n).positions.subarray(0, n);
      const values = evaluateGrid(lattice, counts, { method: task.options.method, output, rows, out, control: control(output) });
      let text = '';
      for (const piece of gridJsonSlabPieces(values, lattice.dim, rows.start === 0)) text += piece;
      return text;
    }
    case 'grid': {
      const out = new Float64Array(task.shared, rows.start * perRow(lattice, counts) * 8, n);
      evaluateGrid(lattice, counts, { method: task.method, output: task.output, rows, out, control: control(task.output) });
      return '';
    }
  }
}
