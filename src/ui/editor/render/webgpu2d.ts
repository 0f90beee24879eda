/**
 * The WebGPU renderer of the 2D editor: the same layers and the same geometry as the Canvas2D renderer
 * (geometry.ts computes both), drawn with the evaluator's device — the warped picture and the heat map as textured
 * triangle meshes (the picture is resampled per fragment on the GPU), the ghost and surface grids as instanced
 * segment quads read straight from a storage buffer of the grid's points, the sample dots and fold markers as
 * instanced anti-aliased discs, the displacement arrows as segments and filled heads. 4× MSAA. Shaders:
 * shaders/render2d.wgsl (compiled through src/gpu, so messages name its lines); pipelines in
 * webgpu2d-pipelines.ts, buffers in webgpu2d-buffers.ts, textures in webgpu2d-textures.ts.
 *
 * Buffers are uploaded when the arrays they come from change (the page makes a new array for every new grid), so a
 * frame that only moves the hover highlight uploads nothing; a grid the GPU computed (PaneScene.resident) is read
 * from its own buffers and never uploaded. A validation or out-of-memory error in a frame calls
 * `onFailure` once; the page then goes back to Canvas2D and says why.
 */
import { WGSL_FILES, type GpuDevice } from '../../../gpu';
import { ARROW_HEAD, displacementArrows, dotIndices, toScreen, dotRadius, dotShape, FOLD_COLOUR, foldRadius, gridSegments, heatAlpha, heatMesh, LINE_WIDTH, pictureTex } from './geometry';
import { MAX_GHOST_LINES_PER_AXIS, MAX_LINES_PER_AXIS, sizeBackingStore, type PaneScene, type Renderer } from './pane-scene';
import { CountingIndices, SourcedBuffer, TexturedMeshBuffers } from './webgpu2d-buffers';
import { buildPipelines, SAMPLES, type Pipelines } from './webgpu2d-pipelines';
import { PaneTextures } from './webgpu2d-textures';
import type { Viewport } from '../view/viewport';
import { t } from '../../../i18n';

/** Style slots per frame (each 256 bytes, the dynamic-offset alignment). */
const STYLE_SLOTS = 12;
const STYLE_STRIDE = 256;

interface StyleExtra {
  stroke?: string;
  strokeWidth?: number;
  alpha?: number;
  square?: boolean;
}

export class WebGpu2DRenderer implements Renderer {
  readonly kind = 'webgpu' as const;
  /** Called once when a frame fails on the GPU (the caller switches to Canvas2D). */
  onFailure: ((reason: string) => void) | null = null;
  private readonly device: GPUDevice;
  private readonly context: GPUCanvasContext;
  private readonly format: GPUTextureFormat;
  private readonly viewUniform: GPUBuffer;
  private readonly viewValues = new Float32Array(8);
  private readonly styleUniform: GPUBuffer;
  private readonly styles = new Float32Array((STYLE_SLOTS * STYLE_STRIDE) / 4);
  private styleSlot = 0;
  private readonly viewBind: GPUBindGroup;
  private msaa: GPUTexture | null = null;
  private dpr = 1;
  private failed = false;
  private readonly surface: SourcedBuffer;
  private readonly ghost: SourcedBuffer;
  private readonly folds: SourcedBuffer;
  private readonly shafts: SourcedBuffer;
  private readonly heads: SourcedBuffer;
  private readonly surfaceSegments: SourcedBuffer;
  private readonly ghostSegments: SourcedBuffer;
  private readonly dots: SourcedBuffer;
  private readonly identity: CountingIndices;
  private readonly pairs: CountingIndices;
  private readonly heatMesh: TexturedMeshBuffers;
  private readonly pictureMesh: TexturedMeshBuffers;
  private readonly textures: PaneTextures;
  private bindCache = new WeakMap<GPUBuffer, WeakMap<object, GPUBindGroup>>();
  private readonly colours = new Map<string, [number, number, number, number]>();

  /** Compiles the shaders and builds the pipelines; rejects (with the WGSL messages) when that fails. */
  static async create(gpu: GpuDevice, canvas: HTMLCanvasElement): Promise<WebGpu2DRenderer> {
    const device = gpu.device;
    const module = await gpu.compile('ffd-render2d', [WGSL_FILES.render2d]);
    const format = navigator.gpu.getPreferredCanvasFormat();
    device.pushErrorScope('validation');
    const p = await buildPipelines(device, module, format);
    const err = await device.popErrorScope();
    if (err) throw new Error(t('editor.render.pipelines', { error: err.message }));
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
    if (!ctx) throw new Error(t('editor.render.noWebgpu'));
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
    this.surface = new SourcedBuffer(device, 'ffd-2d-surface', 'vertex');
    this.ghost = new SourcedBuffer(device, 'ffd-2d-ghost', 'vertex');
    this.folds = new SourcedBuffer(device, 'ffd-2d-folds', 'vertex');
    this.shafts = new SourcedBuffer(device, 'ffd-2d-arrow-shafts', 'vertex');
    this.heads = new SourcedBuffer(device, 'ffd-2d-arrow-heads', 'vertex');
    this.surfaceSegments = new SourcedBuffer(device, 'ffd-2d-indices-surface-segments', 'storage');
    this.ghostSegments = new SourcedBuffer(device, 'ffd-2d-indices-ghost-segments', 'storage');
    this.dots = new SourcedBuffer(device, 'ffd-2d-indices-dots', 'storage');
    this.identity = new CountingIndices(device, 'ffd-2d-indices-identity');
    this.pairs = new CountingIndices(device, 'ffd-2d-indices-pairs');
    this.heatMesh = new TexturedMeshBuffers(device, 'ffd-2d-heat-mesh');
    this.pictureMesh = new TexturedMeshBuffers(device, 'ffd-2d-picture-mesh');
    this.textures = new PaneTextures(device, p.texture);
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
    for (const b of [this.surface, this.ghost, this.folds, this.shafts, this.heads, this.surfaceSegments, this.ghostSegments, this.dots]) b.destroy();
    for (const b of [this.identity, this.pairs, this.heatMesh, this.pictureMesh, this.textures]) b.destroy();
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
    this.viewValues.set([vp.ox * dpr, vp.oy * dpr, vp.scale * dpr, 0, w, h, 0, 0]);
    device.queue.writeBuffer(this.viewUniform, 0, this.viewValues);
    this.styleSlot = 0;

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
      const bind = this.textures.picture(texture);
      this.pictureMesh.set(mesh, mu, mv, (a, b, out) => pictureTex(a, b, mu, mv, 1, 1, out));
      this.drawTexMesh(pass, this.pictureMesh, bind, this.style('#000', 0, { alpha: 1 }));
    }

    if (scene.surface && scene.heat && nu > 1 && nv > 1) {
      const heat = scene.heat;
      const m = heatMesh(scene.surface, nu, nv, heat.width, heat.height);
      const bind = this.textures.heat(heat);
      this.heatMesh.set(m.positions, m.mu, m.mv, (a, b, out) => {
        out[0] = m.tex[(a * m.mv + b) * 2] / heat.width;
        out[1] = m.tex[(a * m.mv + b) * 2 + 1] / heat.height;
      });
      this.drawTexMesh(pass, this.heatMesh, bind, this.style('#000', 0, { alpha: heatAlpha(scene.picture !== null) }));
    }

    // A grid computed on this device is drawn from the buffers it was computed in (no upload).
    const resident = scene.resident;
    const ghostPoints = !scene.ghostVisible || nu === 0 || nv === 0 ? null : resident ? resident.ghost : scene.ghost ? this.ghost.points(scene.ghost) : null;
    if (ghostPoints) {
      const segs = this.ghostSegments.indices(`${nu}x${nv}/${MAX_GHOST_LINES_PER_AXIS}`, () => gridSegments(nu, nv, MAX_GHOST_LINES_PER_AXIS), 2);
      this.drawSegments(pass, ghostPoints, segs, this.ghostSegments.count, this.style(scene.palette.ghost, LINE_WIDTH.ghost * ls));
    }

    const points = nu === 0 || nv === 0 ? null : resident ? resident.surface : scene.surface ? this.surface.points(scene.surface) : null;
    if (points) {
      if (scene.vectors && scene.ghost && scene.surface) {
        const arrows = this.arrowGeometry(scene.ghost, scene.surface, nu, nv, vp, ls);
        if (arrows.count > 0) {
          const s = this.style(scene.palette.vector, LINE_WIDTH.vector * ls);
          this.drawSegments(pass, this.shafts.points(arrows.shafts), this.pairs.upTo(2 * arrows.count), arrows.count, s);
          const heads = this.heads.points(arrows.heads);
          pass.setPipeline(p.fill);
          pass.setBindGroup(0, this.viewBind, [s]);
          pass.setVertexBuffer(0, heads);
          pass.draw(arrows.count * 3);
        }
      }
      if (scene.style !== 'points') {
        const segs = this.surfaceSegments.indices(`${nu}x${nv}/${MAX_LINES_PER_AXIS}`, () => gridSegments(nu, nv, MAX_LINES_PER_AXIS), 2);
        this.drawSegments(pass, points, segs, this.surfaceSegments.count, this.style(scene.surfaceColour, LINE_WIDTH.surface * ls));
      }
      const dots = this.dots.indices(`${nu}x${nv}/${scene.style}`, () => dotIndices(nu, nv, scene.style), 1);
      const count = this.dots.count;
      if (count > 0)
        this.drawDots(pass, points, dots, count, this.style(scene.surfaceColour, dotRadius(nu * nv, ls), { square: dotShape(count) === 'square' }));
    }

    if (scene.folds && scene.folds.length >= 2) {
      const points = this.folds.points(scene.folds);
      const n = this.folds.count;
      this.drawDots(pass, points, this.identity.upTo(n), n, this.style(FOLD_COLOUR, foldRadius(ls), { stroke: '#ffffff', strokeWidth: 1 }));
    }

    pass.end();
    device.queue.writeBuffer(this.styleUniform, 0, this.styles, 0, (this.styleSlot * STYLE_STRIDE) / 4);
    device.queue.submit([enc.finish()]);
  }

  /** Writes the next style slot of this frame and returns its dynamic offset. */
  private style(colour: string, width: number, extra: StyleExtra = {}): number {
    const dpr = this.dpr;
    const o = (this.styleSlot * STYLE_STRIDE) / 4;
    this.styles.set(this.rgba(colour), o);
    this.styles.set(extra.stroke ? this.rgba(extra.stroke) : [0, 0, 0, 0], o + 4);
    this.styles[o + 8] = width * dpr;
    this.styles[o + 9] = (extra.strokeWidth ?? 0) * dpr;
    this.styles[o + 10] = extra.alpha ?? 1;
    this.styles[o + 11] = extra.square ? 1 : 0;
    return this.styleSlot++ * STYLE_STRIDE;
  }

  private drawSegments(pass: GPURenderPassEncoder, points: GPUBuffer, segments: GPUBuffer, count: number, styleOffset: number): void {
    if (count === 0) return;
    pass.setPipeline(this.p.line);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    pass.setBindGroup(1, this.pointsBind(points, segments, 'lines'));
    pass.draw(6, count);
  }

  private drawDots(pass: GPURenderPassEncoder, points: GPUBuffer, indices: GPUBuffer, count: number, styleOffset: number): void {
    pass.setPipeline(this.p.dot);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    pass.setBindGroup(1, this.pointsBind(points, indices, 'dots'));
    pass.draw(6, count);
  }

  private drawTexMesh(pass: GPURenderPassEncoder, mesh: TexturedMeshBuffers, texture: GPUBindGroup, styleOffset: number): void {
    pass.setPipeline(this.p.tex);
    pass.setBindGroup(0, this.viewBind, [styleOffset]);
    pass.setBindGroup(1, texture);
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

let colourCtx: CanvasRenderingContext2D | null = null;

/** Any CSS colour → RGBA in [0, 1], through a 1 × 1 canvas (so that every syntax the page's CSS uses works). */
function parseCssColour(css: string): [number, number, number, number] {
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
