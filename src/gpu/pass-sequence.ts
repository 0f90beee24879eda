/**
 * The one chunked compute-pass sequence of the grid, Jacobian and point-mapping passes. Work that exceeds one storage
 * binding (or one dispatch) is split into chunks of items (output rows, or points; see chunks.ts); each chunk gets
 * its own uniform struct at an aligned offset of one uniform buffer, its own bind group (cached until a buffer or
 * the plan changes) and a 2D dispatch folded within the adapter's per-dimension limit. Encoding issues the chunks in
 * order in one compute pass; submission runs inside validation and out-of-memory error scopes.
 */
import { alignUp, type GrowableBuffer } from './buffers';
import { foldDispatch, planChunks, type Chunk } from './chunks';
import { writeStruct, type StructLayout, type StructValues } from './layout';
import type { Resources } from './resources';

/** What one chunked pass dispatches: a pipeline, and one bind group and one 2D dispatch per chunk. */
export interface PassSequence {
  readonly label: string;
  readonly pipeline: GPUComputePipeline;
  readonly bindGroups: readonly GPUBindGroup[];
  readonly dispatches: readonly (readonly [number, number])[];
}

/** How a pass splits into chunks and what each chunk binds. */
interface ChunkedPass<L extends StructLayout> {
  /** 'grid', 'jacobian' or 'map' (in labels). */
  readonly name: string;
  /** What an item is, in bind group labels: 'rows' or 'points'. */
  readonly unit: string;
  /** The bind-group cache slot (one per pass and output buffer). */
  readonly slot: string;
  readonly pipeline: GPUComputePipeline;
  readonly layout: GPUBindGroupLayout;
  /** The uniform struct at binding 0, one per chunk. */
  readonly params: L;
  readonly items: number;
  /** Bytes per item of every array a chunk binds a slice of. */
  readonly bytesPerItem: readonly number[];
  /** The most items one dispatch covers. */
  readonly maxPerChunk: number;
  /** Every buffer the bind groups reference besides the uniforms (their versions key the cache), ensured already. */
  readonly buffers: readonly GrowableBuffer[];
  /** Workgroups one chunk needs. */
  groups(chunk: Chunk): number;
  /** The chunk's uniform struct; dispatchX is the x size of its folded dispatch. */
  values(chunk: Chunk, dispatchX: number): StructValues<L>;
  /** The chunk's bindings after binding 0. */
  entries(chunk: Chunk): GPUBindGroupEntry[];
}

/**
 * Plans the chunks, writes their uniform structs to the uniform buffer and returns what to dispatch. The bind
 * groups are made again only when a buffer was replaced or the plan changed. Allocates the plan.
 */
export function planPasses<L extends StructLayout>(r: Resources, pass: ChunkedPass<L>): PassSequence {
  const device = r.device;
  const limits = device.limits;
  const maxWg = limits.maxComputeWorkgroupsPerDimension;
  const chunks = planChunks(pass.items, pass.bytesPerItem, r.bindingLimit, limits.minStorageBufferOffsetAlignment, pass.maxPerChunk);
  const uStride = alignUp(pass.params.size, limits.minUniformBufferOffsetAlignment);
  const uBuf = r.uniforms.ensure(chunks.length * uStride);
  const params = new ArrayBuffer(chunks.length * uStride);
  const view = new DataView(params);
  const dispatches: [number, number][] = [];
  chunks.forEach((c, i) => {
    const [dx, dy] = foldDispatch(pass.groups(c), maxWg);
    dispatches.push([dx, dy]);
    writeStruct(pass.params, view, i * uStride, pass.values(c, dx));
  });
  device.queue.writeBuffer(uBuf, 0, params);

  const versions = [r.uniforms, ...pass.buffers].map((b) => b.version).join('.');
  const plan = chunks.map((c) => `${c.start}+${c.count}`).join(',');
  const bindGroups = r.bindGroupsFor(pass.slot, `${versions}|${pass.bytesPerItem.join(',')}|${plan}`, () =>
    chunks.map((c, i) =>
      device.createBindGroup({
        label: `ffd ${pass.name} bind group (${pass.unit} ${c.start}..${c.start + c.count - 1})`,
        layout: pass.layout,
        entries: [{ binding: 0, resource: { buffer: uBuf, offset: i * uStride, size: pass.params.size } }, ...pass.entries(c)],
      }),
    ),
  );
  return { label: `ffd ${pass.name} pass`, pipeline: pass.pipeline, bindGroups, dispatches };
}

/** Encodes the sequence `repeats` times in one compute pass (with timestamp writes at its ends, when given). */
export function encodePasses(enc: GPUCommandEncoder, seq: PassSequence, repeats: number, timestampWrites?: GPUComputePassTimestampWrites): void {
  const pass = enc.beginComputePass({ label: seq.label, ...(timestampWrites ? { timestampWrites } : {}) });
  pass.setPipeline(seq.pipeline);
  for (let k = 0; k < repeats; k++)
    for (let c = 0; c < seq.bindGroups.length; c++) {
      pass.setBindGroup(0, seq.bindGroups[c]);
      const [x, y] = seq.dispatches[c];
      pass.dispatchWorkgroups(x, y);
    }
  pass.end();
}

/**
 * Encodes (fill) and submits one command buffer inside validation and out-of-memory error scopes; rejects with the
 * first error the scopes caught ("WebGPU validation error: …").
 */
export async function submitScoped(device: GPUDevice, label: string, fill: (enc: GPUCommandEncoder) => void): Promise<void> {
  device.pushErrorScope('out-of-memory');
  device.pushErrorScope('validation');
  try {
    const enc = device.createCommandEncoder({ label });
    fill(enc);
    device.queue.submit([enc.finish({ label: `${label} commands` })]);
  } finally {
    const validation = device.popErrorScope();
    const memory = device.popErrorScope();
    const [v, m] = await Promise.all([validation, memory]);
    const err = v ?? m;
    if (err) throw new Error(`WebGPU ${v ? 'validation' : 'out-of-memory'} error: ${err.message}`);
  }
}

/** The first `bytes` of a MAP_READ buffer, copied out (the buffer is unmapped again). */
export async function readMapped(buffer: GPUBuffer, bytes: number): Promise<ArrayBuffer> {
  await buffer.mapAsync(GPUMapMode.READ, 0, bytes);
  const data = buffer.getMappedRange(0, bytes).slice(0);
  buffer.unmap();
  return data;
}
