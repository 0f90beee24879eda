/**
 * The module Web Worker of the page's grid pool (grid-workers.ts): runs each message it gets (grid-job.ts) and
 * sends the replies back, their buffers transferred, not copied.
 */
import { GridJobRunner, type GridMessage } from './grid-job';

const runner = new GridJobRunner();

self.onmessage = (e: MessageEvent<GridMessage>) => {
  for (const reply of runner.handle(e.data)) self.postMessage(reply, { transfer: reply.values ? [reply.values.buffer] : [] });
};
