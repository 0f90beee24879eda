/**
 * The page's pool of grid workers: a dense grid split by `splitRows` into one range of whole first-axis samples
 * per worker, evaluated at the same time in module Web Workers (grid-worker.ts, grid-job.ts) with the core's f64
 * evaluators, and assembled into one grid — bit for bit the numbers of one `evaluateGrid` call on the main thread
 * (docs/architecture.md#evaluating-a-grid-in-slabs). One worker per grid (in turn) assembles it: the others' rows
 * reach it through the main thread as transferred buffers, and the whole grid comes back transferred, so the main
 * thread copies nothing; the grids the page no longer reads come back to the workers for the next ones (recycle).
 * On a crossOriginIsolated page every worker writes its rows straight into one SharedArrayBuffer instead. The grid
 * source (grid-source.ts) sends the CPU path's dense grids of the evaluators slower than `fast` here (workersFor),
 * so that the main thread stays free for input.
 */
import { splitRows, type Lattice, type Method, type OutputKind } from '../../../core';
import { t } from '../../../i18n';
import { errorMessage } from '../../../i18n/errors';
import { rowLength, type GridJobReply, type GridMessage } from './grid-job';

/** The most workers the pool starts (more cores than this gain little on the page's grids). */
export const MAX_GRID_WORKERS = 4;

/**
 * Lattice/Direct grids with more samples than this are evaluated in the workers on the CPU path; smaller ones stay
 * on the main thread. Measured in Chromium on a 2-core machine (4×4 cubic lattice, medians): a round trip costs the
 * main thread about 0.5–2 ms (posting the jobs, taking the grid) and shows the grid a frame later, which the
 * main thread's own evaluation only outweighs from about 256² samples (3.6 ms there; 129²: 0.9 ms, below the
 * round trip's 1.6–2.2 ms; 512²: 19 ms against a longest main-thread task of 10 ms while the workers ran).
 */
export const WORKER_MIN_POINTS = 256 * 256;

/**
 * The fewest logical cores on which the page uses the workers. Measured on a 2-core machine without WebGPU
 * (e2e/latency-bench.mjs, 1024², pointwise, README), with the workers evaluating into the grids given back: two
 * workers freed the main thread (15–16 ms of JS per frame against 153–191) but made the drag slower (260–268 ms
 * pointer-to-frame against 164–211): each worker took 88–246 ms for its half of the grid, as long as the main
 * thread takes for all of it, the workers and the browser's own threads (its drawing) sharing two cores. So on two
 * cores or fewer the main thread evaluates, and the status line says why.
 */
export const MIN_WORKER_CORES = 3;

/**
 * Whether a dense grid of `method` is worth the workers. The `fast` evaluator is not: on the main thread, into
 * arrays it reuses (frame-buffers.ts), it evaluated a 1024² grid in 3.1 ms and the editor's largest, 2049², in 10.5
 * ms in Chromium (4×4 cubic lattice, medians), less than a frame, and less than a worker round trip. The other
 * evaluators took 114–294 ms at 1024² (Bernstein, pointwise, de Boor) and 466–1158 ms at 2049²: those grids go to
 * the workers, so that the main thread stays free for input.
 */
export function workersFor(method: Method): boolean {
  return method !== 'fast';
}

/** Whether the workers pay on a machine with `cores` logical cores (unknown: they are tried). */
export function workersPay(cores: number | undefined): boolean {
  return cores === undefined || cores >= MIN_WORKER_CORES;
}

/** What the pool needs of one worker (a Web Worker; the tests pass fakes). */
export interface JobWorker {
  post(message: GridMessage, transfer: Transferable[]): void;
  terminate(): void;
}

/** Starts a worker that answers each message through `reply`, and calls `failed` with the reason if it cannot run. */
export type JobWorkerFactory = (reply: (r: GridJobReply) => void, failed: (error: string) => void) => JobWorker;

/** The pool's size for a machine with `cores` logical cores: one worker per core, from 1 to MAX_GRID_WORKERS. */
export function gridWorkerCount(cores: number | undefined): number {
  return Math.max(1, Math.min(MAX_GRID_WORKERS, Math.floor(cores ?? 1) || 1));
}

/**
 * Starts a pool of `size` workers, or says why none can run here: the single file (npm run build:single) carries
 * no worker script, and its policy (build/single-file.ts) allows none; a browser without Web Workers; one that
 * refuses to start them.
 */
export function startGridWorkers(size: number): GridWorkers | string {
  if (import.meta.env.MODE === 'single') return t('editor.grid.noWorkersSingle');
  if (typeof Worker === 'undefined') return t('editor.grid.noWorkersBrowser');
  try {
    return new GridWorkers(size, moduleWorker);
  } catch (e) {
    return t('editor.grid.workersRefused', { error: errorMessage(e) });
  }
}

/** A module Web Worker running grid-worker.ts (Vite bundles it as a file of its own). */
function moduleWorker(reply: (r: GridJobReply) => void, failed: (error: string) => void): JobWorker {
  const w = new Worker(new URL('./grid-worker.ts', import.meta.url), { type: 'module' });
  w.onmessage = (e: MessageEvent<GridJobReply>) => reply(e.data);
  w.onerror = (e) => {
    e.preventDefault();
    failed(e instanceof ErrorEvent && e.message ? e.message : t('editor.grid.notLoaded'));
  };
  w.onmessageerror = () => failed(t('editor.grid.unreadable'));
  return { post: (message, transfer) => w.postMessage(message, transfer), terminate: () => w.terminate() };
}

/** A grid being evaluated. */
interface Pending {
  readonly assembler: JobWorker;
  /** The shared buffer the workers write into, or null (the assembler sends the grid). */
  readonly shared: SharedArrayBuffer | null;
  /** Replies still to come (shared buffer only). */
  waiting: number;
  resolve(grid: Float64Array): void;
  reject(e: Error): void;
}

export class GridWorkers {
  /** Why the pool stopped (a worker could not load or run, or an evaluation failed), else null: every evaluation from then on rejects with it. */
  failure: string | null = null;
  readonly size: number;
  private readonly workers: JobWorker[] = [];
  private readonly pending = new Map<number, Pending>();
  private nextId = 1;
  /** The worker that assembles the next grid (each in turn, so that a frame's two grids share the copying). */
  private turn = 0;

  /**
   * Starts `size` workers with `factory` (throws what the browser throws when it refuses one). `share`: the
   * workers write into one SharedArrayBuffer instead of transferring their rows (only a crossOriginIsolated page
   * may).
   */
  constructor(
    size: number,
    factory: JobWorkerFactory,
    private readonly share: boolean = globalThis.crossOriginIsolated === true,
  ) {
    this.size = size;
    try {
      for (let i = 0; i < size; i++) this.workers.push(factory((r) => this.settle(r), (error) => this.fail(error)));
    } catch (e) {
      this.terminate();
      throw e;
    }
  }

  /**
   * The grid of `lattice` on `counts` samples (f64, the layout of evaluateGrid), each worker evaluating its range
   * of rows. Rejects with the reason when a worker or the evaluation failed (the pool then stops).
   */
  evaluate(lattice: Lattice, counts: readonly number[], method: Method, output: OutputKind): Promise<Float64Array> {
    if (this.failure !== null) return Promise.reject(new Error(this.failure));
    const ranges = splitRows(counts[0], this.size);
    const first = this.turn++ % this.size;
    const worker = (i: number) => this.workers[(first + i) % this.size];
    const shared = this.share ? new SharedArrayBuffer(counts[0] * rowLength(lattice.dim, counts) * Float64Array.BYTES_PER_ELEMENT) : null;
    const id = this.nextId++;
    return new Promise<Float64Array>((resolve, reject) => {
      this.pending.set(id, { assembler: worker(0), shared, waiting: ranges.length, resolve, reject });
      ranges.forEach((rows, i) => worker(i).post({ kind: 'evaluate', id, lattice, counts, method, output, rows, assemble: shared || i > 0 ? 0 : ranges.length, shared }, []));
    });
  }

  /**
   * Gives back a grid this pool evaluated that the page no longer reads (transferred: `grid` is then empty here), to
   * the worker that assembles the next grid, which evaluates into it instead of allocating (grid-job.ts). Anything
   * else (a shared grid, a view into a larger buffer, a stopped pool) is left alone.
   */
  recycle(grid: Float64Array): void {
    // (Only a plain ArrayBuffer can be transferred; SharedArrayBuffer is not even defined on most pages.)
    const whole = grid.buffer instanceof ArrayBuffer && grid.byteOffset === 0 && grid.byteLength === grid.buffer.byteLength;
    if (this.failure !== null || !whole || grid.length === 0) return;
    this.workers[this.turn % this.size].post({ kind: 'recycle', values: grid }, [grid.buffer]);
  }

  /** Stops the workers; evaluations still waiting reject. */
  terminate(): void {
    for (const w of this.workers) w.terminate();
    this.workers.length = 0;
    this.fail(this.failure ?? t('editor.grid.stopped'));
  }

  private settle(r: GridJobReply): void {
    const p = this.pending.get(r.id);
    if (!p) return;
    if (r.error !== null) return this.fail(r.error);
    if (p.shared) {
      if (--p.waiting > 0) return;
      this.pending.delete(r.id);
      return p.resolve(new Float64Array(p.shared));
    }
    // Another worker's rows go on to the assembler (transferred); the assembler's reply is the whole grid.
    if (r.rows) p.assembler.post({ kind: 'place', id: r.id, rows: r.rows, values: r.values! }, [r.values!.buffer]);
    else {
      this.pending.delete(r.id);
      p.resolve(r.values!);
    }
  }

  private fail(error: string): void {
    this.failure ??= error;
    const pending = [...this.pending.values()];
    this.pending.clear();
    for (const p of pending) p.reject(new Error(this.failure));
  }
}
