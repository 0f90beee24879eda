/**
 * The 2D WebGPU renderer's buffers, all on the shared GrowableBuffer (src/gpu/buffers.ts): contents that follow a
 * source (a point array, uploaded again only when another array comes; an index list, when its key changes), the
 * index lists 0, 1, 2, … of the fold markers and arrow shafts, and the textured meshes. A buffer is replaced only
 * when it has to grow, and each is written once per frame before that frame uses it, so the one it replaces was
 * used only by frames already submitted.
 */
import { GrowableBuffer } from '../../../gpu';

const U = GPUBufferUsage;

/** A buffer whose content follows its source: uploads only when the source changes. */
export class SourcedBuffer {
  private readonly store: GrowableBuffer;
  private source: unknown = null;
  private scratch = new Float32Array(0);
  /** Items of the current content. */
  count = 0;

  /** `vertex`: also usable as a vertex buffer (the arrow heads); `index`: an index buffer (the meshes' triangles). */
  constructor(
    private readonly device: GPUDevice,
    label: string,
    usage: 'storage' | 'vertex' | 'index',
  ) {
    const flags = usage === 'index' ? U.INDEX : usage === 'vertex' ? U.STORAGE | U.VERTEX : U.STORAGE;
    this.store = new GrowableBuffer(device, label, flags | U.COPY_DST, device.limits.maxBufferSize);
  }

  /** The buffer; throws before the first upload. */
  get buffer(): GPUBuffer {
    return this.store.buffer;
  }

  /**
   * Points (x, y pairs) as f32, unless `data` is the array uploaded last time. Allocates only for a larger f64 array
   * than any before.
   */
  points(data: ArrayLike<number>): GPUBuffer {
    if (data === this.source) return this.store.buffer;
    let f: Float32Array;
    if (data instanceof Float32Array) f = data;
    else {
      if (this.scratch.length < data.length) this.scratch = new Float32Array(data.length);
      f = this.scratch.subarray(0, data.length);
      for (let i = 0; i < data.length; i++) f[i] = data[i];
    }
    this.upload(data, f, 2);
    return this.store.buffer;
  }

  /** make()'s indices (perItem per item), unless `key` names the content uploaded last time. */
  indices(key: string, make: () => Uint32Array<ArrayBuffer>, perItem: number): GPUBuffer {
    if (key !== this.source) this.upload(key, make(), perItem);
    return this.store.buffer;
  }

  destroy(): void {
    this.store.destroy();
    this.source = null;
  }

  private upload(source: unknown, data: Float32Array | Uint32Array, perItem: number): void {
    const buffer = this.store.ensure(data.byteLength);
    if (data.length) this.device.queue.writeBuffer(buffer, 0, data.buffer, data.byteOffset, data.byteLength);
    this.source = source;
    this.count = data.length / perItem;
  }
}

/** Indices 0, 1, 2, … (for drawing every point of a buffer, or every pair): written only when the buffer grows. */
export class CountingIndices {
  private readonly store: GrowableBuffer;

  constructor(
    private readonly device: GPUDevice,
    label: string,
  ) {
    this.store = new GrowableBuffer(device, label, U.STORAGE | U.COPY_DST, device.limits.maxBufferSize);
  }

  /** A storage buffer holding at least 0 … n − 1. */
  upTo(n: number): GPUBuffer {
    const before = this.store.version;
    const buffer = this.store.ensure(n * 4);
    if (this.store.version !== before) {
      const all = new Uint32Array(this.store.capacity / 4);
      for (let i = 0; i < all.length; i++) all[i] = i;
      this.device.queue.writeBuffer(buffer, 0, all);
    }
    return buffer;
  }

  destroy(): void {
    this.store.destroy();
  }
}

/** Two triangles per cell of an mu × mv vertex grid (vertex a·mv + b). Allocates. */
function meshTriangles(mu: number, mv: number): Uint32Array<ArrayBuffer> {
  const index = new Uint32Array(Math.max(0, mu - 1) * Math.max(0, mv - 1) * 6);
  let o = 0;
  for (let a = 0; a + 1 < mu; a++)
    for (let b = 0; b + 1 < mv; b++) {
      const i00 = a * mv + b, i10 = (a + 1) * mv + b, i01 = a * mv + b + 1, i11 = (a + 1) * mv + b + 1;
      index[o++] = i00;
      index[o++] = i10;
      index[o++] = i11;
      index[o++] = i00;
      index[o++] = i11;
      index[o++] = i01;
    }
  return index;
}

/** A textured triangle mesh: interleaved (x, y, u, v) vertices, rewritten per call, and its triangles. */
export class TexturedMeshBuffers {
  private readonly vertices: GrowableBuffer;
  private readonly triangles: SourcedBuffer;
  private scratch = new Float32Array(0);
  private readonly uv = new Float32Array(2);

  constructor(
    private readonly device: GPUDevice,
    label: string,
  ) {
    this.vertices = new GrowableBuffer(device, label, U.VERTEX | U.COPY_DST, device.limits.maxBufferSize);
    this.triangles = new SourcedBuffer(device, `${label} triangles`, 'index');
  }

  get vertex(): GPUBuffer {
    return this.vertices.buffer;
  }
  get index(): GPUBuffer {
    return this.triangles.buffer;
  }
  /** Indices to draw. */
  get count(): number {
    return this.triangles.count;
  }

  /** Writes an mu × mv mesh: world positions (x, y pairs) and uv(a, b, out) texture coordinates per vertex. */
  set(positions: ArrayLike<number>, mu: number, mv: number, uv: (a: number, b: number, out: Float32Array) => void): void {
    const n = mu * mv * 4;
    if (this.scratch.length < n) this.scratch = new Float32Array(n);
    const verts = this.scratch;
    const t = this.uv;
    for (let a = 0; a < mu; a++)
      for (let b = 0; b < mv; b++) {
        const k = a * mv + b;
        uv(a, b, t);
        verts[4 * k] = positions[2 * k];
        verts[4 * k + 1] = positions[2 * k + 1];
        verts[4 * k + 2] = t[0];
        verts[4 * k + 3] = t[1];
      }
    const buffer = this.vertices.ensure(n * 4);
    this.device.queue.writeBuffer(buffer, 0, verts.buffer, 0, n * 4);
    this.triangles.indices(`${mu}x${mv}`, () => meshTriangles(mu, mv), 1);
  }

  destroy(): void {
    this.vertices.destroy();
    this.triangles.destroy();
  }
}
