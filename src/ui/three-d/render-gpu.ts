/**
 * The WebGPU mesh renderer of the 3D mode: depth-tested triangles with two-sided Lambert lighting from a light at
 * the eye, and an optional wireframe (line list of the triangle edges) drawn over them. It shares the evaluator's
 * device; its shader (shaders/mesh3d.wgsl) is compiled through the device helper of src/gpu, so compilation
 * messages name the file's lines and are recorded with the compute shaders'. Its buffers grow on demand
 * (GrowableBuffer). A shader that does not compile or invalid pipelines reject `create`; a validation or
 * out-of-memory error in a frame calls `onFailure` once, with the reason; the view then draws with Canvas2D (the
 * renderer choice, ui/renderer-choice.ts) and says why.
 */
import { GrowableBuffer, WGSL_FILES, type GpuDevice } from '../../gpu';
import { t } from '../../i18n';

/** Unique undirected edges of a triangle list as a line-list index array. Allocates. */
export function edgeIndices(indices: ArrayLike<number>): Uint32Array {
  const seen = new Set<number>();
  const out: number[] = [];
  const n = indices.length / 3;
  for (let t = 0; t < n; t++)
    for (let k = 0; k < 3; k++) {
      const a = indices[3 * t + k], b = indices[3 * t + ((k + 1) % 3)];
      const lo = Math.min(a, b), hi = Math.max(a, b);
      const key = lo * 4294967296 + hi;
      if (seen.has(key)) continue;
      seen.add(key);
      out.push(lo, hi);
    }
  return Uint32Array.from(out);
}

export class GpuMeshRenderer {
  readonly kind = 'webgpu' as const;
  private readonly device: GPUDevice;
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;
  private readonly solid: GPURenderPipeline;
  private readonly lines: GPURenderPipeline;
  private readonly uniform: GPUBuffer;
  private readonly uniformValues = new Float32Array(24);
  private readonly bindGroup: GPUBindGroup;
  private readonly vertex: GrowableBuffer;
  private readonly index: GrowableBuffer;
  private readonly edges: GrowableBuffer;
  /** Interleaved positions and normals before upload (6 floats per vertex), grown on demand. */
  private interleaved = new Float32Array(0);
  private depth: GPUTexture | null = null;
  private triCount = -1;
  private edgeCount = 0;
  private failed = false;

  /** Called once when a frame fails on the GPU (set by the renderer choice). */
  onFailure: ((reason: string) => void) | null = null;
  /** Settles once the shader's compilation and the pipelines' validity are known (rejects with the reason). */
  private readonly checked: Promise<void>;

  /** Compiles the shader and builds the pipelines; rejects (with the WGSL messages) when that fails. */
  static async create(gpu: GpuDevice, canvas: HTMLCanvasElement): Promise<GpuMeshRenderer> {
    const r = new GpuMeshRenderer(gpu, canvas);
    try {
      await r.checked;
    } catch (e) {
      r.destroy();
      throw e;
    }
    return r;
  }

  private constructor(
    gpu: GpuDevice,
    private readonly canvas: HTMLCanvasElement,
  ) {
    const device = gpu.device;
    this.device = device;
    const ctx = canvas.getContext('webgpu');
    if (!ctx) throw new Error(t('three.render.noWebgpuContext'));
    this.context = ctx;
    this.format = navigator.gpu.getPreferredCanvasFormat();
    ctx.configure({ device, format: this.format, alphaMode: 'opaque' });
    const { module, checked } = gpu.createModule('ffd-3d-mesh', [WGSL_FILES.mesh3d]);
    device.pushErrorScope('validation');
    const layout = device.createBindGroupLayout({
      label: 'ffd-3d-view',
      entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } }],
    });
    const pipelineLayout = device.createPipelineLayout({ label: 'ffd-3d', bindGroupLayouts: [layout] });
    const buffers: GPUVertexBufferLayout[] = [
      { arrayStride: 24, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x3' }, { shaderLocation: 1, offset: 12, format: 'float32x3' }] },
    ];
    const make = (topology: GPUPrimitiveTopology, fs: string, bias: number): GPURenderPipeline =>
      device.createRenderPipeline({
        label: `ffd-3d-${fs}`,
        layout: pipelineLayout,
        vertex: { module, entryPoint: 'vs', buffers },
        fragment: { module, entryPoint: fs, targets: [{ format: this.format }] },
        primitive: { topology, cullMode: 'none' },
        depthStencil: { format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less-equal', depthBias: bias, depthBiasSlopeScale: bias ? 1 : 0 },
      });
    this.solid = make('triangle-list', 'fsSolid', 2);
    this.lines = make('line-list', 'fsLine', 0);
    const invalid = device.popErrorScope();
    this.checked = Promise.all([checked, invalid]).then(([, err]) => {
      if (err) throw new Error(t('three.render.pipelinesInvalid', { message: err.message }));
    });
    this.uniform = device.createBuffer({ label: 'ffd-3d-view', size: 96, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.bindGroup = device.createBindGroup({ label: 'ffd-3d-view', layout, entries: [{ binding: 0, resource: { buffer: this.uniform } }] });
    const max = device.limits.maxBufferSize;
    this.vertex = new GrowableBuffer(device, 'ffd-3d-vertices', GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST, max);
    this.index = new GrowableBuffer(device, 'ffd-3d-triangles', GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST, max);
    this.edges = new GrowableBuffer(device, 'ffd-3d-edges', GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST, max);
  }

  /**
   * Uploads the deformed mesh: positions and normals (3 floats per vertex each) and, when their count changed (or
   * after resetTopology), the triangles and their edges.
   */
  setMesh(positions: ArrayLike<number>, normals: ArrayLike<number>, indices: Uint32Array): void {
    const n = positions.length / 3;
    if (this.interleaved.length < n * 6) this.interleaved = new Float32Array(n * 6);
    const inter = this.interleaved;
    for (let v = 0; v < n; v++)
      for (let c = 0; c < 3; c++) {
        inter[6 * v + c] = positions[3 * v + c];
        inter[6 * v + 3 + c] = normals[3 * v + c];
      }
    this.device.queue.writeBuffer(this.vertex.ensure(n * 24), 0, inter.buffer, 0, n * 24);
    if (this.triCount !== indices.length / 3) {
      const e = edgeIndices(indices);
      this.upload(this.index, indices);
      this.upload(this.edges, e);
      this.triCount = indices.length / 3;
      this.edgeCount = e.length / 2;
    }
  }

  /** Forgets the triangles so that the next setMesh uploads them (a new model with the same triangle count). */
  resetTopology(): void {
    this.triCount = -1;
  }

  draw(viewProj: Float32Array, eye: ArrayLike<number>, wireframe: boolean, widthPx: number, heightPx: number): void {
    if (this.failed) return;
    const device = this.device;
    device.pushErrorScope('out-of-memory');
    device.pushErrorScope('validation');
    try {
      this.encode(viewProj, eye, wireframe, widthPx, heightPx);
    } catch (e) {
      this.fail(e instanceof Error ? e.message : String(e));
    }
    const report = (e: GPUError | null) => {
      if (e) this.fail(t('three.render.failed', { message: e.message }));
    };
    void device.popErrorScope().then(report, () => undefined);
    void device.popErrorScope().then(report, () => undefined);
  }

  destroy(): void {
    this.failed = true;
    this.vertex.destroy();
    this.index.destroy();
    this.edges.destroy();
    this.depth?.destroy();
    this.uniform.destroy();
    this.context.unconfigure();
  }

  private fail(reason: string): void {
    if (this.failed) return;
    this.failed = true;
    this.onFailure?.(reason);
  }

  private encode(viewProj: Float32Array, eye: ArrayLike<number>, wireframe: boolean, widthPx: number, heightPx: number): void {
    const device = this.device;
    const w = Math.max(1, Math.round(widthPx)), h = Math.max(1, Math.round(heightPx));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    if (!this.depth || this.depth.width !== w || this.depth.height !== h) {
      this.depth?.destroy();
      this.depth = device.createTexture({ label: 'ffd-3d-depth', size: [w, h], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT });
    }
    const u = this.uniformValues;
    u.set(viewProj, 0);
    u[16] = eye[0];
    u[17] = eye[1];
    u[18] = eye[2];
    u[19] = 1;
    u.set(MESH_COLOUR, 20);
    device.queue.writeBuffer(this.uniform, 0, u);
    const enc = device.createCommandEncoder({ label: 'ffd-3d-frame' });
    const pass = enc.beginRenderPass({
      label: 'ffd-3d-frame',
      colorAttachments: [{ view: this.context.getCurrentTexture().createView(), clearValue: { r: 0.97, g: 0.97, b: 0.98, a: 1 }, loadOp: 'clear', storeOp: 'store' }],
      depthStencilAttachment: { view: this.depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' },
    });
    if (this.triCount >= 0) {
      pass.setBindGroup(0, this.bindGroup);
      pass.setVertexBuffer(0, this.vertex.buffer);
      pass.setPipeline(this.solid);
      pass.setIndexBuffer(this.index.buffer, 'uint32');
      pass.drawIndexed(this.triCount * 3);
      if (wireframe) {
        pass.setPipeline(this.lines);
        pass.setIndexBuffer(this.edges.buffer, 'uint32');
        pass.drawIndexed(this.edgeCount * 2);
      }
    }
    pass.end();
    device.queue.submit([enc.finish({ label: 'ffd-3d-frame commands' })]);
  }

  private upload(target: GrowableBuffer, data: Uint32Array): void {
    const buffer = target.ensure(data.byteLength);
    if (data.byteLength) this.device.queue.writeBuffer(buffer, 0, data.buffer, data.byteOffset, data.byteLength);
  }
}

/** The mesh's base colour (RGBA in [0, 1]). */
const MESH_COLOUR = [0.62, 0.72, 0.86, 1];
