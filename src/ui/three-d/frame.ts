/**
 * The 3D mode's drawing: the canvas in the view (its renderer picked by the page's renderer choice: WebGPU with
 * depth and lighting, else Canvas2D), the orbit camera (and its reset), the lattice overlay, the axis indicator, and
 * at most one frame per animation frame. It keeps the control points' screen positions of the last frame (for picking and the handles).
 */
import { meshBounds, vertexNormals } from '../../core';
import { morphInto } from '../editor/compute/morph';
import type { AutoEvaluator } from '../../gpu';
import { t } from '../../i18n';
import { h } from '../dom';
import { picturePng } from '../picture';
import { DETECTING, REBUILDING, RendererChoice, STARTING, type RenderState, type RenderTarget } from '../renderer-choice';
import { AxisTriad } from './axis-triad';
import { eye, fitCamera, projectPoints, viewMatrix, viewProjection, type OrbitCamera, type Viewport } from './camera';
import type { Deformation } from './deformation';
import { LatticeOverlay } from './overlay';
import { CanvasMeshRenderer } from './render-canvas';
import { GpuMeshRenderer } from './render-gpu';
import type { Scene3D } from './scene3d';

/** The axis indicator's box, CSS px. */
const TRIAD_PX = { normal: 76, presentation: 110 } as const;

export type MeshRenderer = GpuMeshRenderer | CanvasMeshRenderer;

export interface FrameHost {
  evaluator(): AutoEvaluator | null;
  presentation(): boolean;
  wireframe(): boolean;
  /** The morph's t: the mesh and the lattice are drawn with the displacements scaled by t (1: deformed). */
  morph(): number;
  /** The evaluator changed since the last frame (map the mesh again with the new one). */
  evaluatorChanged(): void;
  /** After each frame (the status line). */
  drawn(render: RenderState): void;
}

export class ThreeDFrame implements RenderTarget<MeshRenderer> {
  readonly view: HTMLElement;
  readonly overlay: LatticeOverlay;
  readonly triad: AxisTriad;
  camera: OrbitCamera;
  renderer: MeshRenderer;
  destroyed = false;
  /** Screen positions (CSS px, flat xy) and depths (NDC z) of the control points in the last frame. */
  screen = new Float64Array(0);
  depth = new Float64Array(0);
  renderState: RenderState = { active: 'canvas2d', reason: DETECTING };
  private canvas: HTMLCanvasElement;
  private readonly choice: RendererChoice<MeshRenderer, ThreeDFrame>;
  private readonly resize: ResizeObserver;
  private frameId = 0;
  private lastEvaluator: AutoEvaluator | null;
  private readonly settledWaiters: (() => void)[] = [];
  /** The view size the camera was fitted to ('' before the view had a size): a first layout or a resize refits. */
  private fittedTo = '';
  /** The user moved the camera (orbit, pan, zoom): a resize keeps their view. */
  moved = false;
  /** The mesh and the control points as drawn at a morph's t < 1 (kept between frames). */
  private morphed = { positions: new Float64Array(0), normals: new Float32Array(0), control: new Float64Array(0) };

  constructor(
    private readonly scene: Scene3D,
    private readonly deformation: Deformation,
    private readonly host: FrameHost,
    label: string,
  ) {
    this.view = h('div', { class: 'ffd3d-view', tabindex: '0', 'aria-label': label });
    this.view.dataset.testid = '3d-view';
    this.canvas = meshCanvas();
    this.view.append(this.canvas);
    this.overlay = new LatticeOverlay(this.view);
    this.triad = new AxisTriad(this.view);
    this.renderer = new CanvasMeshRenderer(this.canvas);
    this.choice = new RendererChoice<MeshRenderer, ThreeDFrame>(
      { canvas2d: (c) => new CanvasMeshRenderer(c), webgpu: (gpu, c) => GpuMeshRenderer.create(gpu, c) },
      () => this.request(),
    );
    this.camera = fitCamera(this.frameBounds());
    this.lastEvaluator = host.evaluator();
    this.resize = new ResizeObserver(() => this.request());
    this.resize.observe(this.view);
  }

  /** The lattice's control points' bounds (what the camera fits). */
  frameBounds(): Float64Array {
    return meshBounds(this.scene.controlPoints());
  }

  /** Back to the initial camera: fitted to the lattice from the default direction (and resizes refit again). */
  resetView(): void {
    const vp = this.viewport();
    this.camera = fitCamera(this.frameBounds(), undefined, undefined, undefined, vp.width / vp.height);
    this.fittedTo = `${vp.width}x${vp.height}`;
    this.moved = false;
    this.request();
  }

  /** Fits the camera to the lattice again (to the view's shape), keeping its direction. */
  refit(): void {
    const vp = this.viewport();
    this.camera = fitCamera(this.frameBounds(), this.camera.yaw, this.camera.pitch, this.camera.fovY, vp.width / vp.height);
    this.fittedTo = `${vp.width}x${vp.height}`;
  }

  viewport(): Viewport {
    const r = this.view.getBoundingClientRect();
    return { width: Math.max(1, r.width), height: Math.max(1, r.height) };
  }

  useRenderer(renderer: MeshRenderer, canvas: HTMLCanvasElement): void {
    this.renderer.destroy();
    canvas.dataset.testid = '3d-canvas';
    this.canvas.replaceWith(canvas);
    this.canvas = canvas;
    this.renderer = renderer;
    this.upload(true);
  }

  /**
   * Uploads the deformed mesh to the renderer (`newMesh`: the triangles changed too); at a morph's t < 1 the mesh
   * undeformed + t·(deformed − undeformed), which is the FFD with displacements t·ΔP (FFD is linear in ΔP).
   */
  upload(newMesh: boolean): void {
    const d = this.deformation;
    const t = this.host.morph();
    const indices = this.scene.mesh.indices;
    if (newMesh) this.renderer.resetTopology();
    const undeformed = this.scene.mesh.positions;
    if (t === 1 || undeformed.length !== d.positions.length) {
      this.renderer.setMesh(d.positions, d.normals, indices);
      return;
    }
    const m = this.morphed;
    if (m.positions.length !== undeformed.length) {
      m.positions = new Float64Array(undeformed.length);
      m.normals = new Float32Array(undeformed.length);
    }
    for (let i = 0; i < undeformed.length; i++) m.positions[i] = undeformed[i] + t * (d.positions[i] - undeformed[i]);
    vertexNormals({ positions: m.positions, indices }, m.normals);
    this.renderer.setMesh(m.positions, m.normals, indices);
  }

  /** The mesh's vertices as drawn now (flat xyz; the morph applied). */
  shownPositions(): Float64Array {
    return this.host.morph() === 1 || this.morphed.positions.length !== this.deformation.positions.length ? this.deformation.positions : this.morphed.positions;
  }

  request(): void {
    if (!this.frameId && !this.destroyed) this.frameId = requestAnimationFrame(() => this.draw());
  }

  /** Resolves after a frame drawn with the mesh matching the lattice and the renderer settled. */
  whenSettled(): Promise<void> {
    return new Promise((res) => {
      this.settledWaiters.push(res);
      this.request();
    });
  }

  /** Draws a frame now (a picture of the view must copy the canvas in the task that drew it). */
  drawNow(): void {
    if (this.frameId) cancelAnimationFrame(this.frameId);
    this.draw();
  }

  /** The view (mesh canvas and lattice overlay) as drawn now, as a PNG at `scale` (see picture.ts). */
  picturePng(scale: number): Promise<Blob> {
    this.drawNow();
    return picturePng(this.view, [this.canvas, this.overlay.svg, this.triad.svg], scale);
  }

  destroy(): void {
    this.destroyed = true;
    if (this.frameId) cancelAnimationFrame(this.frameId);
    this.resize.disconnect();
    this.renderer.destroy();
    this.overlay.destroy();
  }

  /** The control points as drawn: deformed, or base + t·ΔP at a morph's t < 1. */
  private controlPoints(): Float64Array {
    const t = this.host.morph();
    if (t === 1) return this.scene.controlPoints();
    const l = this.scene.lattice;
    if (this.morphed.control.length !== l.base.length) this.morphed.control = new Float64Array(l.base.length);
    return morphInto(this.morphed.control, l.base, l.displacements, t);
  }

  private draw(): void {
    this.frameId = 0;
    const ev = this.host.evaluator();
    if (ev !== this.lastEvaluator) {
      this.lastEvaluator = ev;
      this.host.evaluatorChanged();
    }
    if (ev) this.choice.noGpuReason(ev.backend === 'webgpu' ? t('three.noGpu.device') : t('three.noGpu.reason', { reason: ev.reason ?? t('three.noGpu.unavailable') }));
    this.choice.ensure([this], ev?.backend === 'webgpu' ? ev.gpu : null);
    this.renderState = this.choice.state([this]);
    const vp = this.viewport();
    if (!this.moved && this.fittedTo !== `${vp.width}x${vp.height}`) this.refit();
    const dpr = window.devicePixelRatio || 1;
    const vpm = viewProjection(this.camera, vp);
    this.renderer.draw(vpm as Float32Array, eye(this.camera), this.host.wireframe(), vp.width * dpr, vp.height * dpr, dpr);
    const cps = this.controlPoints();
    const n = cps.length / 3;
    if (this.screen.length !== 2 * n) {
      this.screen = new Float64Array(2 * n);
      this.depth = new Float64Array(n);
    }
    projectPoints(vpm, vp, cps, this.screen, this.depth);
    this.overlay.draw(this.scene.lattice, cps, this.screen, this.depth, this.scene.selected, this.host.presentation(), vp.width, vp.height);
    this.triad.draw(viewMatrix(this.camera), this.host.presentation() ? TRIAD_PX.presentation : TRIAD_PX.normal);
    this.host.drawn(this.renderState);
    this.deformation.settle();
    const r = this.renderState;
    const starting = r.active === 'canvas2d' && (r.reason === STARTING || r.reason === DETECTING || r.reason === REBUILDING);
    if (this.deformation.settled && !starting) this.settledWaiters.splice(0).forEach((f) => f());
    else if (this.settledWaiters.length) this.request();
  }
}

function meshCanvas(): HTMLCanvasElement {
  const c = h('canvas');
  c.dataset.testid = '3d-canvas';
  return c;
}
