/**
 * Timing a pass sequence: `repeats` evaluations inside one compute pass, measured by GPU timestamps at the pass's
 * beginning and end when the device has `timestamp-query`, else by the CPU-side time from submit to
 * onSubmittedWorkDone.
 */
import { encodePasses, type PassSequence } from './pass-sequence';

export interface GpuTiming {
  /** Where kernelMs comes from. */
  readonly source: 'timestamp-query' | 'submitted-work-done';
  /** GPU time of one evaluation (all its dispatches), the mean over `repeats` evaluations in one pass. */
  readonly kernelMs: number;
  /** CPU-side submit → onSubmittedWorkDone time per evaluation (the same repeats). */
  readonly submittedMs: number;
  readonly repeats: number;
}

/** The query set of the two timestamps and the buffers they are resolved and read back through. */
export class TimestampQuery {
  readonly set: GPUQuerySet;
  readonly resolve: GPUBuffer;
  readonly read: GPUBuffer;

  /** Needs a device with the 'timestamp-query' feature. */
  constructor(device: GPUDevice) {
    this.set = device.createQuerySet({ label: 'ffd timing query set', type: 'timestamp', count: 2 });
    this.resolve = device.createBuffer({ label: 'ffd timing resolve', size: 256, usage: GPUBufferUsage.QUERY_RESOLVE | GPUBufferUsage.COPY_SRC });
    this.read = device.createBuffer({ label: 'ffd timing readback', size: 256, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  }

  destroy(): void {
    this.set.destroy();
    this.resolve.destroy();
    this.read.destroy();
  }
}

/**
 * Runs the sequence once (warm-up), then `repeats` times in one compute pass, and reports the time per evaluation.
 * `timestamps` null: the CPU-side time only. The sequence's inputs must be uploaded already.
 */
export async function timeSequence(device: GPUDevice, seq: PassSequence, repeats: number, timestamps: TimestampQuery | null): Promise<GpuTiming> {
  const warm = device.createCommandEncoder({ label: 'ffd timing warm-up' });
  encodePasses(warm, seq, 1);
  device.queue.submit([warm.finish({ label: 'ffd timing warm-up commands' })]);
  await device.queue.onSubmittedWorkDone();

  const ts = timestamps;
  const enc = device.createCommandEncoder({ label: 'ffd timing' });
  encodePasses(enc, seq, repeats, ts ? { querySet: ts.set, beginningOfPassWriteIndex: 0, endOfPassWriteIndex: 1 } : undefined);
  if (ts) {
    enc.resolveQuerySet(ts.set, 0, 2, ts.resolve, 0);
    enc.copyBufferToBuffer(ts.resolve, 0, ts.read, 0, 16);
  }
  const t0 = performance.now();
  device.queue.submit([enc.finish({ label: 'ffd timing commands' })]);
  await device.queue.onSubmittedWorkDone();
  const submittedMs = (performance.now() - t0) / repeats;
  if (ts) {
    await ts.read.mapAsync(GPUMapMode.READ, 0, 16);
    const t = new BigInt64Array(ts.read.getMappedRange(0, 16).slice(0));
    ts.read.unmap();
    const ns = Number(t[1] - t[0]);
    if (ns > 0) return { source: 'timestamp-query', kernelMs: ns / 1e6 / repeats, submittedMs, repeats };
  }
  return { source: 'submitted-work-done', kernelMs: submittedMs, submittedMs, repeats };
}
