/**
 * A pool of worker threads for the CLI's large grids (`ffd eval --threads`, `ffd bench --threads`): each worker
 * runs grid-thread.ts's tasks one at a time in the order it got them; `run` gives a task to the worker with the
 * fewest waiting and resolves with its reply. Workers start once per pool and stop with close().
 *
 * A task's lattice is copied to a worker (structured clone) only when that worker was not sent the same lattice
 * object last: a stream's slabs all carry one lattice, and a large one (up to a million control points, 32 MB) was
 * copied once per slab before. A caller that changes a lattice between tasks calls resend() (runInOrder does, once
 * per stream).
 *
 * The CLI runs its TypeScript through tsx, which a worker thread does not inherit (and registering it in every
 * worker costs seconds). So the worker's code — grid-thread-entry.ts and the core it imports — is bundled once per
 * process with esbuild (the transpiler tsx itself uses) into one script that each worker evaluates.
 */
import { buildSync } from 'esbuild';
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import type { Lattice } from '../core';
import type { GridReply, GridTask, WireTask } from './grid-thread';

let workerCode: string | null = null;

/** The worker's script: grid-thread-entry.ts bundled as CommonJS for Node (built on first use, then kept). */
function workerScript(): string {
  workerCode ??= buildSync({
    entryPoints: [fileURLToPath(new URL('./grid-thread-entry.ts', import.meta.url))],
    bundle: true,
    format: 'cjs',
    platform: 'node',
    target: 'node20',
    write: false,
    logLevel: 'silent',
  }).outputFiles[0].text;
  return workerCode;
}

/** Grids with at least this many samples use worker threads when --threads is not given (smaller ones finish before a worker starts). */
export const AUTO_THREAD_POINTS = 1 << 18;

/** At most this many workers when --threads is not given. */
export const MAX_AUTO_THREADS = 4;

/** The most --threads may ask for. */
export const MAX_THREADS = 64;

/** The number of threads for a grid of `points` samples: `asked` if given, else the cores (up to MAX_AUTO_THREADS) for large grids, else 1. */
export function threadCount(points: number, asked: number | undefined): number {
  if (asked !== undefined) return asked;
  return points >= AUTO_THREAD_POINTS ? Math.max(1, Math.min(MAX_AUTO_THREADS, availableParallelism())) : 1;
}

interface Pending {
  resolve(reply: GridReply): void;
  reject(error: Error): void;
}

export class ThreadPool {
  private readonly workers: Worker[] = [];
  private readonly waiting: number[] = [];
  private readonly pending = new Map<number, Pending>();
  /** The lattice object each worker was sent last (null: none, or forgotten by resend()). */
  private readonly sent: (Lattice | null)[] = [];
  private nextId = 0;
  private copies = 0;

  /**
   * Starts `size` workers. `slabPoints`, the most points one task evaluates, sizes each worker's heap: room for a
   * few slabs' text (at most ~200 bytes a point) above a base of 64 MB, so that V8 collects a worker's garbage
   * early rather than letting every worker's heap grow towards the default limit of gigabytes.
   */
  constructor(
    readonly size: number,
    slabPoints = 1 << 16,
  ) {
    const maxOldGenerationSizeMb = 64 + Math.ceil((4 * 200 * slabPoints) / 2 ** 20);
    for (let i = 0; i < size; i++) {
      const w = new Worker(workerScript(), { eval: true, resourceLimits: { maxOldGenerationSizeMb } });
      w.on('message', (m: { id: number; reply?: GridReply; error?: string }) => {
        const p = this.pending.get(m.id);
        if (!p) return;
        this.pending.delete(m.id);
        this.waiting[i]--;
        if (m.error !== undefined) p.reject(new Error(`worker thread: ${m.error}`));
        else p.resolve(m.reply ?? '');
      });
      w.on('error', (e) => this.failAll(e));
      this.workers.push(w);
      this.waiting.push(0);
      this.sent.push(null);
    }
  }

  /** Resolves once every worker has loaded its code and answered (for timing the start on its own). */
  async ready(): Promise<void> {
    await Promise.all(this.workers.map((_, i) => this.runOn(i, { kind: 'ping' })));
  }

  /** Runs the task on the least busy worker. */
  run(task: GridTask): Promise<GridReply> {
    let best = 0;
    for (let i = 1; i < this.size; i++) if (this.waiting[i] < this.waiting[best]) best = i;
    return this.runOn(best, task);
  }

  /** Lattices copied to workers so far. */
  get latticesSent(): number {
    return this.copies;
  }

  /** Makes the next task of every worker carry its lattice again (after a lattice may have changed). */
  resend(): void {
    this.sent.fill(null);
  }

  private runOn(worker: number, task: GridTask): Promise<GridReply> {
    const id = this.nextId++;
    this.waiting[worker]++;
    let wire: WireTask = task;
    if (task.kind !== 'ping') {
      if (this.sent[worker] === task.lattice) wire = { ...task, lattice: null };
      else {
        this.sent[worker] = task.lattice;
        this.copies++;
      }
    }
    return new Promise<GridReply>((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.workers[worker].postMessage({ id, task: wire });
    });
  }

  /** Stops every worker (tasks still running are dropped). */
  async close(): Promise<void> {
    await Promise.all(this.workers.map((w) => w.terminate()));
  }

  private failAll(e: Error): void {
    for (const p of this.pending.values()) p.reject(e);
    this.pending.clear();
  }
}

/**
 * Runs one task per slab on the pool, at most `window` at a time, and hands the replies to `write` in slab order
 * (so at most `window` slabs' text is held at once, whatever the grid's size).
 */
export async function runInOrder(
  pool: ThreadPool,
  count: number,
  taskOf: (index: number) => GridTask,
  write: (reply: GridReply) => void | Promise<void>,
  window = 2 * pool.size,
): Promise<void> {
  const queue: Promise<GridReply>[] = [];
  pool.resend();
  for (let i = 0; i < count; i++) {
    const reply = pool.run(taskOf(i));
    // Awaited in order below; a later slab's failure must not count as unhandled while an earlier one is awaited.
    reply.catch(() => undefined);
    queue.push(reply);
    if (queue.length >= window) await write(await queue.shift()!);
  }
  while (queue.length) await write(await queue.shift()!);
}
