/**
 * The code of an `ffd` worker thread (thread-pool.ts bundles this file with what it imports and starts it): each
 * message is { id, task } (grid-thread.ts), where a task's lattice is null when it is the one this worker was sent
 * last (the pool sends a lattice once per worker and stream: thread-pool.ts); the answer is { id, reply } or
 * { id, error }.
 */
import { parentPort } from 'node:worker_threads';
import type { Lattice } from '../core';
import { runGridTask, type WireTask } from './grid-thread';

/** The lattice of the last task that carried one: kept as one object, so that grid-thread.ts's cache holds. */
let lattice: Lattice | null = null;

parentPort?.on('message', ({ id, task }: { id: number; task: WireTask }) => {
  try {
    if (task.kind !== 'ping') {
      lattice = task.lattice ?? lattice;
      if (!lattice) throw new Error('a task without a lattice came first');
      parentPort?.postMessage({ id, reply: runGridTask({ ...task, lattice }) });
    } else parentPort?.postMessage({ id, reply: runGridTask(task) });
  } catch (e) {
    parentPort?.postMessage({ id, error: e instanceof Error ? e.message : String(e) });
  }
});
