/**
 * The geometry both canvas renderers draw, computed once here so that the Canvas2D fallback and the WebGPU
 * renderer show identical pictures: which grid lines are stroked, the heat-map mesh and its texture coordinates,
 * the displacement arrows. Pure (no DOM); grids are flat (a * n_v + b) * 2 as everywhere in the page.
 */
import type { Viewport } from '../view/viewport';
import { MAX_HEAT_MESH, MAX_LINES_PER_AXIS, MAX_POINT_DOTS_PER_AXIS, strideIndices, type PaneScene } from './pane-scene';

/** World → CSS pixel coordinates of a flat 2D point list. Writes out and returns it. */
export function toScreen(world: ArrayLike<number>, vp: Viewport, out: Float64Array): Float64Array {
  const k = vp.scale;
  for (let i = 0; i + 1 < world.length; i += 2) {
    out[i] = vp.ox + world[i] * k;
    out[i + 1] = vp.oy - world[i + 1] * k;
  }
  return out;
}

/**
 * The segments of the stroked grid lines as pairs of point indices: the u-lines (fixed a, every b) of the
 * strided rows, then the v-lines (fixed b, every a) of the strided columns — the polylines strokeGrid draws.
 */
export function gridSegments(nu: number, nv: number, maxLines: number): Uint32Array<ArrayBuffer> {
  const rows = nu > 0 && nv > 1 ? strideIndices(nu, maxLines) : [];
  const cols = nv > 0 && nu > 1 ? strideIndices(nv, maxLines) : [];
  const out = new Uint32Array((rows.length * Math.max(0, nv - 1) + cols.length * Math.max(0, nu - 1)) * 2);
  let o = 0;
  for (const a of rows)
    for (let b = 0; b + 1 < nv; b++) {
      out[o++] = a * nv + b;
      out[o++] = a * nv + b + 1;
    }
  for (const b of cols)
    for (let a = 0; a + 1 < nu; a++) {
      out[o++] = a * nv + b;
      out[o++] = (a + 1) * nv + b;
    }
  return out;
}

export interface HeatMesh {
  /** World positions of the mesh vertices, flat (a * mv + b) * 2. */
  readonly positions: Float64Array;
  /** Texture pixel coordinates of each vertex (same layout); divide by the texture size for [0, 1]. */
  readonly tex: Float64Array;
  readonly mu: number;
  readonly mv: number;
}

/**
 * The heat map's mesh: at most MAX_HEAT_MESH surface samples per axis, with the texture coordinates that
 * heat-texture.ts promises for sample (a, b) of a texW × texH texture.
 */
export function heatMesh(surface: ArrayLike<number>, nu: number, nv: number, texW: number, texH: number): HeatMesh {
  const iu = strideIndices(nu, MAX_HEAT_MESH);
  const iv = strideIndices(nv, MAX_HEAT_MESH);
  const positions = new Float64Array(iu.length * iv.length * 2);
  const tex = new Float64Array(positions.length);
  const tw = texW - 1;
  const th = texH - 1;
  let o = 0;
  for (const a of iu)
    for (const b of iv) {
      const s = (a * nv + b) * 2;
      positions[o] = surface[s];
      positions[o + 1] = surface[s + 1];
      tex[o] = (nu > 1 ? (a / (nu - 1)) * tw : 0) + 0.5;
      tex[o + 1] = th - (nv > 1 ? (b / (nv - 1)) * th : 0) + 0.5;
      o += 2;
    }
  return { positions, tex, mu: iu.length, mv: iv.length };
}

/** Texture pixel coordinates of the picture mesh vertex (a, b) of mu × mv: u to the right, v up. */
export function pictureTex(a: number, b: number, mu: number, mv: number, width: number, height: number, out: Float64Array | Float32Array): void {
  out[0] = (a / (mu - 1)) * width;
  out[1] = (1 - b / (mv - 1)) * height;
}

/** Arrows from the undeformed to the deformed sample, on at most this many samples per axis. */
export const MAX_ARROWS_PER_AXIS = 25;
/** Arrows shorter than this (CSS px) are not drawn. */
const MIN_ARROW_PX = 1.5;

export interface Arrows {
  /** Shafts in screen pixels: x0, y0, x1, y1 per arrow. */
  readonly shafts: Float64Array;
  /** Heads in screen pixels: three corners (x, y) per arrow. */
  readonly heads: Float64Array;
  readonly count: number;
}

/**
 * Displacement arrows in screen pixels from `from` (undeformed) to `to` (deformed), both screen-space grids of
 * nu × nv samples; `head` is the head length in pixels (at most half the arrow).
 */
export function displacementArrows(from: ArrayLike<number>, to: ArrayLike<number>, nu: number, nv: number, head: number): Arrows {
  const iu = strideIndices(nu, MAX_ARROWS_PER_AXIS);
  const iv = strideIndices(nv, MAX_ARROWS_PER_AXIS);
  const shafts = new Float64Array(iu.length * iv.length * 4);
  const heads = new Float64Array(iu.length * iv.length * 6);
  let n = 0;
  for (const a of iu)
    for (const b of iv) {
      const s = (a * nv + b) * 2;
      const x0 = from[s], y0 = from[s + 1], x1 = to[s], y1 = to[s + 1];
      const dx = x1 - x0;
      const dy = y1 - y0;
      const len = Math.hypot(dx, dy);
      if (!(len >= MIN_ARROW_PX)) continue;
      const ux = dx / len;
      const uy = dy / len;
      const hl = Math.min(head, len * 0.5);
      shafts.set([x0, y0, x1 - ux * hl * 0.8, y1 - uy * hl * 0.8], n * 4);
      heads.set([x1, y1, x1 - ux * hl - uy * hl * 0.5, y1 - uy * hl + ux * hl * 0.5, x1 - ux * hl + uy * hl * 0.5, y1 - uy * hl - ux * hl * 0.5], n * 6);
      n++;
    }
  return { shafts: shafts.subarray(0, n * 4), heads: heads.subarray(0, n * 6), count: n };
}

/** Above this many samples the dots are small, and above this many drawn dots they are squares (see dotShape). */
const DENSE_DOTS = 4000;

/**
 * The samples drawn as dots (flat indices a * nv + b) for the surface style: none for 'lines'; for 'points' every
 * sample, or an even subset of at most MAX_POINT_DOTS_PER_AXIS per axis; for 'both' the crossings of the drawn
 * grid lines (every sample while the lines are not strided).
 */
export function dotIndices(nu: number, nv: number, style: PaneScene['style']): Uint32Array<ArrayBuffer> {
  if (style === 'lines' || nu < 1 || nv < 1) return new Uint32Array(0);
  const max = style === 'points' ? MAX_POINT_DOTS_PER_AXIS : MAX_LINES_PER_AXIS;
  const iu = strideIndices(nu, max);
  const iv = strideIndices(nv, max);
  const out = new Uint32Array(iu.length * iv.length);
  let o = 0;
  for (const a of iu) for (const b of iv) out[o++] = a * nv + b;
  return out;
}

/** Radius (CSS px) of the surface sample dots: smaller on dense grids; presentation mode thickens up to 1.5×. */
export function dotRadius(samples: number, lineScale: number): number {
  return (samples > DENSE_DOTS ? 1.2 : 2.2) * Math.min(lineScale, 1.5);
}

/**
 * Round dots, except when thousands of small ones are drawn (style 'points' on a dense grid): squares of side 2r,
 * which look the same at 1.2–1.8 px and which Canvas2D fills several times faster (35 721 arcs took ~25 ms a frame).
 */
export function dotShape(drawn: number): 'disc' | 'square' {
  return drawn > DENSE_DOTS ? 'square' : 'disc';
}

/** Fill of the fold markers (outlined white). */
export const FOLD_COLOUR = 'rgb(220, 38, 38)';

/** Radius (CSS px) of the red fold markers. */
export function foldRadius(lineScale: number): number {
  return 3.2 * Math.min(lineScale, 1.6);
}

/** Line widths (CSS px, before the presentation scale) of the drawn layers. */
export const LINE_WIDTH = { ghost: 1, surface: 1.4, vector: 1.25 } as const;
/** Head length (CSS px, before the presentation scale) of the displacement arrows. */
export const ARROW_HEAD = 5;
/** Opacity of the heat map (lower over the picture, so that the picture shows through). */
export function heatAlpha(withPicture: boolean): number {
  return withPicture ? 0.7 : 0.85;
}
