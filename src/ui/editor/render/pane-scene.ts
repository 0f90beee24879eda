/** What a renderer draws in one pane: the evaluated grids in world coordinates and the layers to show. */
import type { SurfaceStyle } from '../../state/view';
import type { Viewport } from '../view/viewport';
import type { Palette } from './palette';
import type { MeshTexture } from './textured-mesh';

export interface PaneScene {
  readonly viewport: Viewport;
  /** Samples per axis (n_u, n_v) of `surface` and `ghost`. */
  readonly counts: readonly number[];
  /** Deformed surface points, flat (a * n_v + b) * 2; null when the scheme could not evaluate. */
  readonly surface: Float64Array | Float32Array | null;
  /** Undeformed surface points, same layout (drawn when `ghostVisible`). */
  readonly ghost: Float64Array | Float32Array | null;
  /**
   * The same two grids as GPU buffers (packed f32 x, y pairs) when the GPU computed them: the WebGPU renderer
   * draws them from there; `surface` and `ghost` are then null unless their CPU copy was made.
   */
  readonly resident: { readonly surface: GPUBuffer; readonly ghost: GPUBuffer } | null;
  readonly ghostVisible: boolean;
  readonly style: SurfaceStyle;
  readonly vectors: boolean;
  /** Heat map texture in parameter space (see heat-texture.ts for its coordinates). */
  readonly heat: MeshTexture | null;
  /** Warped picture: the texture and its deformed mesh (world coordinates, counts meshCounts). */
  readonly picture: { texture: MeshTexture; mesh: Float64Array; meshCounts: readonly number[] } | null;
  /** World positions of folded samples (σ·det J ≤ 0), drawn red on top of everything; null when not shown. */
  readonly folds: Float64Array | null;
  readonly palette: Palette;
  /** Colour of this pane's surface (Compare mode tells the sides apart). */
  readonly surfaceColour: string;
}

export interface Renderer {
  readonly kind: 'canvas2d' | 'webgpu';
  /** Sets the drawing buffer to width × height CSS pixels at device pixel ratio dpr. */
  resize(width: number, height: number, dpr: number): void;
  draw(scene: PaneScene): void;
  destroy(): void;
}

/**
 * At most this many surface grid lines per axis are stroked (every line keeps all its samples: the curves stay
 * exact, only the spacing between drawn lines grows on dense grids); the ghost grid gets fewer.
 */
export const MAX_LINES_PER_AXIS = 65;
export const MAX_GHOST_LINES_PER_AXIS = 33;
/**
 * Surface samples drawn as dots, per axis: style 'points' (the thesis plots) every sample up to 201 per axis, then
 * an even subset; style 'both' the samples where the drawn grid lines cross (all of them up to 65 per axis).
 */
export const MAX_POINT_DOTS_PER_AXIS = 201;
/** Heat maps are drawn on a mesh of at most this many vertices per axis. */
export const MAX_HEAT_MESH = 49;

/** The sample indices 0..n−1 to use when at most `max` are wanted: every k-th, always including the last. */
export function strideIndices(n: number, max: number): number[] {
  if (n <= max) return Array.from({ length: n }, (_, i) => i);
  const k = Math.ceil((n - 1) / (max - 1));
  const out: number[] = [];
  for (let i = 0; i < n - 1; i += k) out.push(i);
  out.push(n - 1);
  return out;
}

/** Sets a canvas's backing store to width × height CSS pixels at device pixel ratio dpr (untouched when equal). */
export function sizeBackingStore(canvas: HTMLCanvasElement, width: number, height: number, dpr: number): void {
  const w = Math.max(1, Math.round(width * dpr));
  const h = Math.max(1, Math.round(height * dpr));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
}
