/**
 * The code of an `ffd` worker thread (thread-pool.ts bundles this file with what it imports and starts it): each
 * message is { id, task } (grid-thread.ts); the answer is { id, reply } or { id, error }.
 */
import { parentPort } from 'node:worker_threads';
import { runGridTask, type GridTask } from './grid-thread';

parentPort?.on('message', ({ id, task }: { id: number; task: GridTask }) => {
  try {
    parentPort?.postMessage({ id, reply: runGridTask(task) });
  } catch (e) {
    parentPort?.postMessage({ id, error: e instanceof Error ? e.message : String(e) });
  }
});
