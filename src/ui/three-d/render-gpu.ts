/**
 * The WebGPU mesh renderer of the 3D mode: depth-tested triangles with two-sided Lambert lighting from a light at
 * the eye, and an optional wireframe (line list of the triangle edges) drawn over them. It shares the evaluator's
 * device. Shaders: shaders/mesh3d.wgsl (through src/gpu, the only importer of WGSL).
 */
import { WGSL_FILES } from '../../gpu';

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
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;
  private readonly solid: GPURenderPipeline;
  private readonly lines: GPURenderPipeline;
  private readonly uniform: GPUBuffer;
  private readonly bindGroup: GPUBindGroup;
  private depth: GPUTexture | null = null;
  private vertex: GPUBuffer | null = null;
  private index: GPUBuffer | null = null;
  private edges: GPUBuffer | null = null;
  private triCount = 0;
  private edgeCount = 0;
  private vertexCount = 0;

  constructor(
    readonly device: GPUDevice,
    readonly canvas: HTMLCanvasElement,
  ) {
    const ctx = canvas.getContext('webgpu');
    if (!ctx) throw new Error('the canvas has no WebGPU context');
    this.context = ctx;
    this.format = navigator.gpu.getPreferredCanvasFormat();
    ctx.configure({ device, format: this.format, alphaMode: 'opaque' });
    const module = device.createShaderModule({ label: 'ffd-3d-mesh', code: WGSL_FILES.mesh3d.code });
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
    this.uniform = device.createBuffer({ label: 'ffd-3d-view', size: 96, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.bindGroup = device.createBindGroup({ label: 'ffd-3d-view', layout, entries: [{ binding: 0, resource: { buffer: this.uniform } }] });
  }

  /** Uploads the deformed mesh: positions and normals (3 floats per vertex each) and the triangles. */
  setMesh(positions: ArrayLike<number>, normals: ArrayLike<number>, indices: Uint32Array): void {
    const n = positions.length / 3;
    const inter = new Float32Array(n * 6);
    for (let v = 0; v < n; v++)
      for (let c = 0; c < 3; c++) {
        inter[6 * v + c] = positions[3 * v + c];
        inter[6 * v + 3 + c] = normals[3 * v + c];
      }
    if (!this.vertex || this.vertexCount !== n) {
      this.vertex?.destroy();
      this.vertex = this.device.createBuffer({ label: 'ffd-3d-vertices', size: Math.max(24, inter.byteLength), usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
      this.vertexCount = n;
    }
    this.device.queue.writeBuffer(this.vertex, 0, inter);
    if (this.triCount !== indices.length / 3 || !this.index) {
      this.index?.destroy();
      this.edges?.destroy();
      this.index = this.indexBuffer('ffd-3d-triangles', indices);
      const e = edgeIndices(indices);
      this.edges = this.indexBuffer('ffd-3d-edges', e);
      this.triCount = indices.length / 3;
      this.edgeCount = e.length / 2;
    }
  }

  /** Forgets the triangles so that the next setMesh uploads them (a new model with the same triangle count). */
  resetTopology(): void {
    this.triCount = -1;
  }

  draw(viewProj: Float32Array, eye: ArrayLike<number>, wireframe: boolean, widthPx: number, heightPx: number): void {
    const w = Math.max(1, Math.round(widthPx)), h = Math.max(1, Math.round(heightPx));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    if (!this.depth || this.depth.width !== w || this.depth.height !== h) {
      this.depth?.destroy();
      this.depth = this.device.createTexture({ label: 'ffd-3d-depth', size: [w, h], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT });
    }
    const u = new Float32Array(24);
    u.set(viewProj, 0);
    u.set([eye[0], eye[1], eye[2], 1], 16);
    u.set([0.62, 0.72, 0.86, 1], 20);
    this.device.queue.writeBuffer(this.uniform, 0, u);
    const enc = this.device.createCommandEncoder({ label: 'ffd-3d-frame' });
    const pass = enc.beginRenderPass({
      label: 'ffd-3d-frame',
      colorAttachments: [{ view: this.context.getCurrentTexture().createView(), clearValue: { r: 0.97, g: 0.97, b: 0.98, a: 1 }, loadOp: 'clear', storeOp: 'store' }],
      depthStencilAttachment: { view: this.depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' },
    });
    if (this.vertex && this.index && this.edges) {
      pass.setBindGroup(0, this.bindGroup);
      pass.setVertexBuffer(0, this.vertex);
      pass.setPipeline(this.solid);
      pass.setIndexBuffer(this.index, 'uint32');
      pass.drawIndexed(this.triCount * 3);
      if (wireframe) {
        pass.setPipeline(this.lines);
        pass.setIndexBuffer(this.edges, 'uint32');
        pass.drawIndexed(this.edgeCount * 2);
      }
    }
    pass.end();
    this.device.queue.submit([enc.finish()]);
  }

  destroy(): void {
    this.vertex?.destroy();
    this.index?.destroy();
    this.edges?.destroy();
    this.depth?.destroy();
    this.uniform.destroy();
    this.context.unconfigure();
  }

  private indexBuffer(label: string, data: Uint32Array): GPUBuffer {
    const b = this.device.createBuffer({ label, size: Math.max(4, Math.ceil(data.byteLength / 4) * 4), usage: GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST });
    if (data.byteLength) this.device.queue.writeBuffer(b, 0, data as Uint32Array<ArrayBuffer>);
    return b;
  }
}
