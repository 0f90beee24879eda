/**
 * The WebGPU renderer of the 2D editor: the same layers and the same geometry as the Canvas2D renderer
 * (geometry.ts computes both), drawn with the evaluator's device — the warped picture and the heat map as textured
 * triangle meshes (the picture is resampled per fragment on the GPU), the ghost and surface grids as instanced
 * segment quads read straight from a storage buffer of the grid's points, the sample dots and fold markers as
 * instanced anti-aliased discs, the displacement arrows as segments and filled heads. 4× MSAA. Shaders:
 * shaders/render2d.wgsl (compiled through src/gpu, so messages name its lines).
 *
 * Buffers are uploaded when the arrays they come from change (the page makes a new array for every new grid), so a
 * frame that only moves the hover highlight uploads nothing. A validation or out-of-memory error in a frame calls
 * `onFailure` once; the page then goes back to Canvas2D and says why.
 */
import { WGSL_FILES, type GpuDevice } from '../../gpu';
import { ARROW_HEAD, displacementArrows, dotIndices, toScreen, dotRadius, dotShape, FOLD_COLOUR, foldRadius, gridSegments, heatAlpha, heatMesh, LINE_WIDTH, pictureTex } from './geometry';
import { MAX_GHOST_LINES_PER_AXIS, MAX_LINES_PER_AXIS, sizeBackingStore, type PaneScene, type Renderer } from './pane-scene';
import type { MeshTexture } from './textured-mesh';
import type { Viewport } from '../view/viewport';

const SAMPLES = 4;
/** Style slots per frame (each 256 bytes, the dynamic-offset alignment). */
const STYLE_SLOTS = 12;
const STYLE_STRIDE = 256;

interface Pipelines {
  readonly module: GPUShaderModule;
  readonly view: GPUBindGroupLayout;
  readonly points: GPUBindGroupLayout;
  readonly segs: GPUBindGroupLayout;
  readonly texture: GPUBindGroupLayout;
  readonly line: GPURenderPipeline;
  readonly dot: GPURenderPipeline;
  readonly fill: GPURenderPipeline;
  readonly tex: GPURenderPipeline;
}

/** A storage buffer of points that follows one source array (re-uploaded when the array changes). */
class PointBuffer {
  buffer: GPUBuffer | null = null;
  private source: ArrayLike<number> | null = null;
  count = 0;
  constructor(
    private readonly device: GPUDevice,
    private readonly label: string,
  ) {}
  /** Uploads `data` (x, y pairs) unless it is the array uploaded last time. */
  set(data: ArrayLike<number>): void {
    if (data === this.source && this.buffer) return;
    this.source = data;
    const f = data instanceof Float32Array ? data : Float32Array.from(data);
    const bytes = Math.max(16, f.byteLength);
    if (!this.buffer || this.buffer.size < bytes) {
      this.buffer?.destroy();
      this.buffer = this.device.createBuffer({ label: this.label, size: Math.ceil(bytes / 16) * 16, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
    }
    this.device.queue.writeBuffer(this.buffer, 0, f.buffer, f.byteOffset, f.byteLength);
    this.count = f.length / 2;
  }
  destroy(): void {
    this.buffer?.destroy();
    this.buffer = null;
    this.source = null;
  }
}

export class WebGpu2DRenderer implements Renderer {
  readonly kind = 'webgpu' as const;
  /** Called once when a frame fails on the GPU (the caller switches to Canvas2D). */
  onFailure: ((reason: string) => void) | null = null;
  private readonly device: GPUDevice;
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;
  private readonly viewUniform: GPUBuffer;
  private readonly styleUniform: GPUBuffer;
  private readonly styles = new Float32Array((STYLE_SLOTS * STYLE_STRIDE) / 4);
  private readonly viewBind: GPUBindGroup;
  private readonly sampler: GPUSampler;
  private msaa: GPUTexture | null = null;
  private dpr = 1;
  private failed = false;
  private readonly surface: PointBuffer;
  private readonly ghost: PointBuffer;
  private readonly folds: PointBuffer;
  private readonly shafts: PointBuffer;
  private readonly heads: PointBuffer;
  private segCache = new Map<string, { buffer: GPUBuffer; count: number }>();
  private identityBuf: { buffer: GPUBuffer; cap: number } | null = null;
  private pairsBuf: { buffer: GPUBuffer; cap: number } | null = null;
  /** Buffers replaced during a frame, destroyed once it is submitted. */
  private retired: GPUBuffer[] = [];
  private heatTex: GPUTexture | null = null;
  private picture: { image: CanvasImageSource; texture: GPUTexture } | null = null;
  private heatMeshBuf: { vertex: GPUBuffer; index: GPUBuffer; count: number } | null = null;
  private pictureMeshBuf: { vertex: GPUBuffer; index: GPUBuffer; count: number } | null = null;
  private bindCache = new WeakMap<GPUBuffer, WeakMap<object, GPUBindGroup>>();
  private textureBinds = new WeakMap<GPUTexture, GPUBindGroup>();
  private readonly colours = new Map<string, [number, number, number, number]>();

  /** Compiles the shaders and builds the pipelines; rejects (with the WGSL messages) when that fails. */
  static async create(gpu: GpuDevice, canvas: HTMLCanvasElement): Promise<WebGpu2DRenderer> {
    const device = gpu.device;
    const module = await gpu.compile('ffd-render2d', [WGSL_FILES.render2d]);
    const format = navigator.gpu.getPreferredCanvasFormat();
    device.pushErrorScope('validation');
    const p = await buildPipelines(device, module, format);
    const err = await device.popErrorScope();
    if (err) throw new Error(`the 2D render pipelines are invalid: ${err.message}`);
    return new WebGpu2DRenderer(device, canvas, format, p);
  }

  private constructor(
    device: GPUDevice,
    private readonly canvas: HTMLCanvasElement,
    format: GPUTextureFormat,
    private readonly p: Pipelines,
  ) {
    this.device = device;
    this.format = format;
    const ctx = canvas.getContext('webgpu');
    if (!ctx) throw new Error('the canvas gives no WebGPU context');
    this.context = ctx;
    ctx.configure({ device, format, alphaMode: 'opaque' });
    this.viewUniform = device.createBuffer({ label: 'ffd-2d-view', size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.styleUniform = device.createBuffer({ label: 'ffd-2d-styles', size: STYLE_SLOTS * STYLE_STRIDE, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.viewBind = device.createBindGroup({
      label: 'ffd-2d-view',
      layout: p.view,
      entries: [
        { binding: 0, resource: { buffer: this.viewUniform } },
        { binding: 1, resource: { buffer: this.styleUniform, size: 48 } },
      ],
    });
    this.sampler = device.createSampler({ label: 'ffd-2d-linear', magFilter: 'linear', minFilter: 'linear', addressModeU: 'clamp-to-edge', addressModeV: 'clamp-to-edge' });
    this.surface = new PointBuffer(device, 'ffd-2d-surface');
    this.ghost = new PointBuffer(device, 'ffd-2d-ghost');
    this.folds = new PointBuffer(device, 'ffd-2d-folds');
    this.shafts = new PointBuffer(device, 'ffd-2d-arrow-shafts');
    this.heads = new PointBuffer(device, 'ffd-2d-arrow-heads');
  }

  resize(width: number, height: number, dpr: number): void {
    this.dpr = dpr;
    sizeBackingStore(this.canvas, width, height, dpr);
  }

  draw(scene: PaneScene): void {
    if (this.failed) return;
    const device = this.device;
    device.pushErrorScope('out-of-memory');
    device.pushErrorScope('validation');
    try {
      this.encode(scene);
    } catch (e) {
      this.fail(e instanceof Error ? e.message : String(e));
    }
    const report = (e: GPUError | null) => {
      if (e) this.fail(e.message);
    };
    void device.popErrorScope().then(report, () => undefined);
    void device.popErrorScope().then(report, () => undefined);
  }

  destroy(): void {
    this.failed = true;
    for (const b of [this.surface, this.ghost, this.folds, this.shafts, this.heads]) b.destroy();
    for (const s of this.segCache.values()) s.buffer.destroy();
    this.segCache.clear();
    this.identityBuf?.buffer.destroy();
    this.pairsBuf?.buffer.destroy();
    for (const b of this.retired) b.destroy();
    for (const m of [this.heatMeshBuf, this.pictureMeshBuf]) {
      m?.vertex.destroy();
      m?.index.destroy();
    }
    this.heatTex?.destroy();
    this.picture?.texture.destroy();
    this.msaa?.destroy();
    this.viewUniform.destroy();
    this.styleUniform.destroy();
    try {
      this.context.unconfigure();
    } catch {
      /* the device may be gone already */
    }
  }

  private fail(reason: string): void {
    if (this.failed) return;
    this.failed = true;
    this.onFailure?.(reason);
  }

  private encode(scene: PaneScene): void {
    const device = this.device;
    const p = this.p;
    const vp = scene.viewport;
    const [nu, nv] = scene.counts;
    const ls = scene.palette.lineScale;
    const dpr = this.dpr;
    const w = this.canvas.width;
    const h = this.canvas.height;
    if (!this.msaa || this.msaa.width !== w || this.msaa.height !== h) {
      this.msaa?.destroy();
      this.msaa = device.createTexture({ label: 'ffd-2d-msaa', size: [w, h], sampleCount: SAMPLES, format: this.format, usage: GPUTextureUsage.RENDER_ATTACHMENT });
    }
    device.queue.writeBuffer(this.viewUniform, 0, new Float32Array([vp.ox * dpr, vp.oy * dpr, vp.scale * dpr, 0, w, h, 0, 0]));

    let slot = 0;
    const style = (colour: string, width: number, extra: { stroke?: string; strokeWidth?: number; alpha?: number; square?: boolean } = {}): number => {
      const o = (slot * STYLE_STRIDE) / 4;
      this.styles.set(this.rgba(colour), o);
      this.styles.set(extra.stroke ? this.rgba(extra.stroke) : [0, 0, 0, 0], o + 4);
      this.styles[o + 8] = width * dpr;
      this.styles[o + 9] = (extra.strokeWidth ?? 0) * dpr;
      this.styles[o + 10] = extra.alpha ?? 1;
      this.styles[o + 11] = extra.square ? 1 : 0;
      return slot++ * STYLE_STRIDE;
    };

    const enc = device.createCommandEncoder({ label: 'ffd-2d-frame' });
    const [r, g, b] = this.rgba(scene.palette.paper);
    const pass = enc.beginRenderPass({
      label: 'ffd-2d',
      colorAttachments: [
        { view: this.msaa.createView(), resolveTarget: this.context.getCurrentTexture().createView(), clearValue: { r, g, b, a: 1 }, loadOp: 'clear', storeOp: 'discard' },
      ],
    });

    if (scene.picture) {
      const { texture, mesh, meshCounts } = scene.picture;
      const [mu, mv] = meshCounts;
      const tex = this.pictureTexture(texture);
      this.pictureMeshBuf = this.texMesh(this.pictureMeshBuf, 'ffd-2d-picture-mesh', mesh, mu, mv, (a, b, out) => pictureTex(a, b, mu, mv, 1, 1, out));
      this.drawTexMesh(pass, this.pictureMeshBuf, tex, style('#000', 0, { alpha: 1 }));
    }

    if (scene.surface && scene.heat && nu > 1 && nv > 1) {
      const heat = scene.heat;
      const m = heatMesh(scene.surface, nu, nv, heat.width, heat.height);
      const tex = this.heatTexture(heat);
      this.heatMeshBuf = this.texMesh(this.heatMeshBuf, 'ffd-2d-heat-mesh', m.positions, m.mu, m.mv, (a, b, out) => {
        out[0] = m.tex[(a * m.mv + b) * 2] / heat.width;
        out[1] = m.tex[(a * m.mv + b) * 2 + 1] / heat.height;
      });
      this.drawTexMesh(pass, this.heatMeshBuf, tex, style('#000', 0, { alpha: heatAlpha(scene.picture !== null) }));
    }

    if (scene.ghost && scene.ghostVisible && nu > 0 && nv > 0) {
      this.ghost.set(scene.ghost);
      this.drawSegments(pass, this.ghost.buffer!, this.segments(nu, nv, MAX_GHOST_LINES_PER_AXIS), style(scene.palette.ghost, LINE_WIDTH.ghost * ls));
    }

    if (scene.surface && nu > 0 && nv > 0) {
      this.surface.set(scene.surface);
      if (scene.vectors && scene.ghost) {
        const arrows = this.arrowGeometry(scene.ghost, scene.surface, nu, nv, vp, ls);
        if (arrows.count > 0) {
          const s = style(scene.palette.vector, LINE_WIDTH.vector * ls);
          this.shafts.set(arrows.shafts);
          this.drawSegments(pass, this.shafts.buffer!, this.pairs(arrows.count), s);
          this.heads.set(arrows.heads);
          pass.setPipeline(p.fill);
          pass.setBindGroup(0, this.viewBind, [s]);
          pass.setVertexBuffer(0, this.heads.buffer!);
          pass.draw(arrows.count * 3);
        }
      }
      if (scene.style !== 'points')
        this.drawSegments(pass, this.surface.buffer!, this.segments(nu, nv, MAX_LINES_PER_AXIS), style(scene.surfaceColour, LINE_WIDTH.surface * ls));
      const dots = this.dotList(nu, nv, scene.style);
      if (dots.count > 0)
        this.drawDots(pass, this.surface.buffer!, dots, style(scene.surfaceColour, dotRadius(nu * nv, ls), { square: dotShape(dots.count) === 'square' }));
    }

    if (scene.folds && scene.folds.length >= 2) {
      this.folds.set(scene.folds);
      this.drawDots(pass, this.folds.buffer!, this.identity(this.folds.count), style(FOLD_COLOUR, foldRadius(ls), { stroke: '#ffffff', strokeWidth: 1 }));
    }

    pass.end();
    device.queue.writeBuffer(this.styleUniform, 0, this.styles, 0, (slot * STYLE_STRIDE) / 4);
    device.queue.submit([enc.finish()]);
    for (const b of this.retired) b.destroy();
    this.retired = [];
  }

  private drawSegments(pass: GPURenderPassEncoder, points: GPUBuffer, segs: { buffer: GPUBuffer; count: number }, styleOffset: number): void {
    if (segs.count === 0) return;
    pass.setPipeline(this.p.line);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    pass.setBindGroup(1, this.pointsBind(points, segs.buffer, 'lines'));
    pass.draw(6, segs.count);
  }

  private drawDots(pass: GPURenderPassEncoder, points: GPUBuffer, dots: { buffer: GPUBuffer; count: number }, styleOffset: number): void {
    pass.setPipeline(this.p.dot);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    pass.setBindGroup(1, this.pointsBind(points, dots.buffer, 'dots'));
    pass.draw(6, dots.count);
  }

  private drawTexMesh(pass: GPURenderPassEncoder, mesh: { vertex: GPUBuffer; index: GPUBuffer; count: number }, texture: GPUTexture, styleOffset: number): void {
    pass.setPipeline(this.p.tex);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    let bg = this.textureBinds.get(texture);
    if (!bg) {
      bg = this.device.createBindGroup({ label: 'ffd-2d-texture', layout: this.p.texture, entries: [{ binding: 2, resource: texture.createView() }, { binding: 3, resource: this.sampler }] });
      this.textureBinds.set(texture, bg);
    }
    pass.setBindGroup(1, bg);
    pass.setVertexBuffer(0, mesh.vertex);
    pass.setIndexBuffer(mesh.index, 'uint32');
    pass.drawIndexed(mesh.count);
  }

  /** The bind group of a point buffer with its segment (lines) or dot index buffer, cached per buffer pair. */
  private pointsBind(points: GPUBuffer, indices: GPUBuffer, kind: 'lines' | 'dots'): GPUBindGroup {
    let m = this.bindCache.get(points);
    if (!m) this.bindCache.set(points, (m = new WeakMap()));
    let bg = m.get(indices);
    if (!bg) {
      bg =
        kind === 'lines'
          ? this.device.createBindGroup({ label: 'ffd-2d-lines', layout: this.p.segs, entries: [{ binding: 0, resource: { buffer: points } }, { binding: 1, resource: { buffer: indices } }] })
          : this.device.createBindGroup({ label: 'ffd-2d-dots', layout: this.p.points, entries: [{ binding: 0, resource: { buffer: points } }, { binding: 4, resource: { buffer: indices } }] });
      m.set(indices, bg);
    }
    return bg;
  }

  /** The segment index buffer of the strided grid lines of an nu × nv grid (cached per size). */
  private segments(nu: number, nv: number, maxLines: number): { buffer: GPUBuffer; count: number } {
    return this.cachedIndices(`${nu}x${nv}/${maxLines}`, () => gridSegments(nu, nv, maxLines), 2);
  }

  /** The dot index buffer of a grid size and surface style (see dotIndices; cached). */
  private dotList(nu: number, nv: number, style: PaneScene['style']): { buffer: GPUBuffer; count: number } {
    return this.cachedIndices(`dots/${nu}x${nv}/${style}`, () => dotIndices(nu, nv, style), 1);
  }

  /** Indices 0 … n − 1 (fold markers: every point of their buffer); one buffer, grown by doubling. */
  private identity(n: number): { buffer: GPUBuffer; count: number } {
    this.identityBuf = this.counting(this.identityBuf, n, 1, 'identity');
    return { buffer: this.identityBuf.buffer, count: n };
  }

  /** A buffer of 0, 1, 2, … with room for at least n items of `per` indices (kept while it is large enough). */
  private counting(prev: { buffer: GPUBuffer; cap: number } | null, n: number, per: number, label: string): { buffer: GPUBuffer; cap: number } {
    if (prev && prev.cap >= n) return prev;
    if (prev) this.retired.push(prev.buffer);
    const cap = Math.max(64, 2 ** Math.ceil(Math.log2(Math.max(1, n))));
    return { buffer: this.indexBuffer(label, Uint32Array.from({ length: cap * per }, (_, i) => i)), cap };
  }

  private cachedIndices(key: string, make: () => Uint32Array<ArrayBuffer>, perItem: number): { buffer: GPUBuffer; count: number } {
    let s = this.segCache.get(key);
    if (!s) {
      const data = make();
      s = { buffer: this.indexBuffer(key, data), count: data.length / perItem };
      if (this.segCache.size > 16) {
        // Buffers of this frame may be among them: destroyed after the submit.
        for (const old of this.segCache.values()) this.retired.push(old.buffer);
        this.segCache.clear();
      }
      this.segCache.set(key, s);
    }
    return s;
  }

  /** Pairs (0, 1), (2, 3), … of n segments (the arrow shafts); one buffer, grown by doubling. */
  private pairs(n: number): { buffer: GPUBuffer; count: number } {
    this.pairsBuf = this.counting(this.pairsBuf, n, 2, 'pairs');
    return { buffer: this.pairsBuf.buffer, count: n };
  }

  private indexBuffer(label: string, data: Uint32Array<ArrayBuffer>): GPUBuffer {
    const buffer = this.device.createBuffer({ label: `ffd-2d-indices ${label}`, size: Math.max(16, Math.ceil(data.byteLength / 16) * 16), usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    if (data.length) this.device.queue.writeBuffer(buffer, 0, data);
    return buffer;
  }

  /** Displacement arrows in world coordinates (computed in screen pixels like Canvas2D, then mapped back). */
  private arrowGeometry(ghost: ArrayLike<number>, surface: ArrayLike<number>, nu: number, nv: number, vp: Viewport, ls: number) {
    const q = toScreen(ghost, vp, new Float64Array(ghost.length));
    const s = toScreen(surface, vp, new Float64Array(surface.length));
    const a = displacementArrows(q, s, nu, nv, ARROW_HEAD * ls);
    const back = (xy: Float64Array): Float32Array => {
      const out = new Float32Array(xy.length);
      for (let i = 0; i + 1 < xy.length; i += 2) {
        out[i] = (xy[i] - vp.ox) / vp.scale;
        out[i + 1] = (vp.oy - xy[i + 1]) / vp.scale;
      }
      return out;
    };
    return { shafts: back(a.shafts), heads: back(a.heads), count: a.count };
  }

  /** Interleaved (x, y, u, v) vertices and two triangles per cell of an mu × mv mesh (reuses the buffers when the size fits). */
  private texMesh(
    prev: { vertex: GPUBuffer; index: GPUBuffer; count: number } | null,
    label: string,
    positions: ArrayLike<number>,
    mu: number,
    mv: number,
    uv: (a: number, b: number, out: Float32Array) => void,
  ): { vertex: GPUBuffer; index: GPUBuffer; count: number } {
    const verts = new Float32Array(mu * mv * 4);
    const t = new Float32Array(2);
    for (let a = 0; a < mu; a++)
      for (let b = 0; b < mv; b++) {
        const k = a * mv + b;
        uv(a, b, t);
        verts[4 * k] = positions[2 * k];
        verts[4 * k + 1] = positions[2 * k + 1];
        verts[4 * k + 2] = t[0];
        verts[4 * k + 3] = t[1];
      }
    const count = Math.max(0, mu - 1) * Math.max(0, mv - 1) * 6;
    let m = prev;
    if (!m || m.count !== count || m.vertex.size < verts.byteLength) {
      prev?.vertex.destroy();
      prev?.index.destroy();
      const index = new Uint32Array(count);
      let o = 0;
      for (let a = 0; a + 1 < mu; a++)
        for (let b = 0; b + 1 < mv; b++) {
          const i00 = a * mv + b, i10 = (a + 1) * mv + b, i01 = a * mv + b + 1, i11 = (a + 1) * mv + b + 1;
          index.set([i00, i10, i11, i00, i11, i01], o);
          o += 6;
        }
      const vertex = this.device.createBuffer({ label, size: Math.max(16, verts.byteLength), usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
      const ib = this.device.createBuffer({ label: `${label} triangles`, size: Math.max(16, Math.ceil(index.byteLength / 4) * 4), usage: GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST });
      if (index.length) this.device.queue.writeBuffer(ib, 0, index);
      m = { vertex, index: ib, count };
    }
    this.device.queue.writeBuffer(m.vertex, 0, verts);
    return m;
  }

  private heatTexture(heat: MeshTexture): GPUTexture {
    if (!this.heatTex || this.heatTex.width !== heat.width || this.heatTex.height !== heat.height) {
      this.heatTex?.destroy();
      this.heatTex = this.device.createTexture({ label: 'ffd-2d-heat', size: [heat.width, heat.height], format: 'rgba8unorm', usage: TEXTURE_USAGE });
    }
    // The heat canvas is redrawn every frame: copy it every frame (at most 256 × 256).
    this.device.queue.copyExternalImageToTexture({ source: heat.image as GPUCopyExternalImageSource }, { texture: this.heatTex }, [heat.width, heat.height]);
    return this.heatTex;
  }

  private pictureTexture(pic: MeshTexture): GPUTexture {
    if (this.picture?.image === pic.image) return this.picture.texture;
    this.picture?.texture.destroy();
    const max = this.device.limits.maxTextureDimension2D;
    let source = pic.image as GPUCopyExternalImageSource;
    let w = pic.width;
    let h = pic.height;
    if (w > max || h > max) {
      // Larger than the device allows: scale down (the picture is stretched onto the lattice anyway).
      const k = max / Math.max(w, h);
      const c = document.createElement('canvas');
      c.width = Math.max(1, Math.floor(w * k));
      c.height = Math.max(1, Math.floor(h * k));
      c.getContext('2d')!.drawImage(pic.image, 0, 0, c.width, c.height);
      source = c;
      w = c.width;
      h = c.height;
    }
    const texture = this.device.createTexture({ label: 'ffd-2d-picture', size: [w, h], format: 'rgba8unorm', usage: TEXTURE_USAGE });
    this.device.queue.copyExternalImageToTexture({ source }, { texture }, [w, h]);
    this.picture = { image: pic.image, texture };
    return texture;
  }

  /** A CSS colour as RGBA in [0, 1] (resolved by the browser, cached). */
  private rgba(css: string): [number, number, number, number] {
    let c = this.colours.get(css);
    if (!c) {
      c = parseCssColour(css);
      this.colours.set(css, c);
    }
    return c;
  }
}

const TEXTURE_USAGE = GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT;

let colourCtx: CanvasRenderingContext2D | null = null;

/** Any CSS colour → RGBA in [0, 1], through a 1 × 1 canvas (so that every syntax the page's CSS uses works). */
export function parseCssColour(css: string): [number, number, number, number] {
  colourCtx ??= document.createElement('canvas').getContext('2d', { willReadFrequently: true });
  if (!colourCtx) return [0, 0, 0, 1];
  colourCtx.clearRect(0, 0, 1, 1);
  colourCtx.fillStyle = '#000';
  colourCtx.fillStyle = css;
  colourCtx.fillRect(0, 0, 1, 1);
  const d = colourCtx.getImageData(0, 0, 1, 1).data;
  const a = d[3] / 255;
  // getImageData is un-premultiplied already.
  return [d[0] / 255, d[1] / 255, d[2] / 255, a];
}

async function buildPipelines(device: GPUDevice, module: GPUShaderModule, format: GPUTextureFormat): Promise<Pipelines> {
  const VF = GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT;
  const view = device.createBindGroupLayout({
    label: 'ffd-2d-view',
    entries: [
      { binding: 0, visibility: VF, buffer: { type: 'uniform' } },
      { binding: 1, visibility: VF, buffer: { type: 'uniform', hasDynamicOffset: true, minBindingSize: 48 } },
    ],
  });
  const points = device.createBindGroupLayout({
    label: 'ffd-2d-dots',
    entries: [
      { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
      { binding: 4, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
    ],
  });
  const segs = device.createBindGroupLayout({
    label: 'ffd-2d-segments',
    entries: [
      { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
      { binding: 1, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
    ],
  });
  const texture = device.createBindGroupLayout({
    label: 'ffd-2d-texture',
    entries: [
      { binding: 2, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
      { binding: 3, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
    ],
  });
  // Premultiplied alpha (the fragment shaders output rgb·a, a), "source over" like Canvas2D.
  const blend: GPUBlendState = {
    color: { srcFactor: 'one', dstFactor: 'one-minus-src-alpha', operation: 'add' },
    alpha: { srcFactor: 'one', dstFactor: 'one-minus-src-alpha', operation: 'add' },
  };
  const make = (label: string, layouts: GPUBindGroupLayout[], vs: string, fs: string, buffers: GPUVertexBufferLayout[] = []) =>
    device.createRenderPipelineAsync({
      label: `ffd-2d-${label}`,
      layout: device.createPipelineLayout({ label: `ffd-2d-${label}`, bindGroupLayouts: layouts }),
      vertex: { module, entryPoint: vs, buffers },
      fragment: { module, entryPoint: fs, targets: [{ format, blend }] },
      primitive: { topology: 'triangle-list', cullMode: 'none' },
      multisample: { count: SAMPLES },
    });
  const [line, dot, fill, tex] = await Promise.all([
    make('line', [view, segs], 'vsLine', 'fsFlat'),
    make('dot', [view, points], 'vsDot', 'fsDot'),
    make('fill', [view], 'vsFill', 'fsFlat', [{ arrayStride: 8, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x2' }] }]),
    make('texture', [view, texture], 'vsTex', 'fsTex', [
      { arrayStride: 16, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x2' }, { shaderLocation: 1, offset: 8, format: 'float32x2' }] },
    ]),
  ]);
  return { module, view, points, segs, texture, line, dot, fill, tex };
}
