/**
 * The code of an `ffd` worker thread (thread-pool.ts bundles this file with what it imports and starts it): each
 * message is { id, task } (grid-thread.ts), where a task's lattice is null when it is the one this worker was sent
 * last (the pool sends a lattice once per worker and stream: thread-pool.ts); the answer is { id, reply } or
 * { id, error }.
 */
import { parentPort } from 'node:worker_threads';
import { evaluationControl, type EvaluationControl, type Lattice, type OutputKind } from '../core';
import { runGridTask, type ControlOf, type WireTask } from './grid-thread';

/** The lattice of the last task that carried one, and its control data per output (made when first asked for). */
let held: { readonly lattice: Lattice; readonly controlOf: ControlOf } | null = null;

function hold(lattice: Lattice): { readonly lattice: Lattice; readonly controlOf: ControlOf } {
  const controls = new Map<OutputKind, EvaluationControl>();
  const controlOf = (output: OutputKind): EvaluationControl => {
    let control = controls.get(output);
    if (!control) {
      control = evaluationControl(lattice, output);
      controls.set(output, control);
    }
    return control;
  };
  return { lattice, controlOf };
}

parentPort?.on('message', ({ id, task }: { id: number; task: WireTask }) => {
  try {
    if (task.kind === 'ping') {
      parentPort?.postMessage({ id, reply: runGridTask(task) });
      return;
    }
    if (task.lattice) held = hold(task.lattice);
    if (!held) throw new Error('a task without a lattice came first');
    parentPort?.postMessage({ id, reply: runGridTask({ ...task, lattice: held.lattice }, held.controlOf) });
  } catch (e) {
    parentPort?.postMessage({ id, error: e instanceof Error ? e.message : String(e) });
  }
});
