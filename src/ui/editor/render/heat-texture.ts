/** Heat-map textures: the surface samples resampled to at most MAX_HEAT_TEXTURE pixels per axis. */
import { foldColour, sequential } from './colormap';
import type { MeshTexture } from './textured-mesh';

export const MAX_HEAT_TEXTURE = 256;

/**
 * A texture of W × H pixels (W = min(nu, 256), H = min(nv, 256)): pixel (i, H − 1 − j) shows the sample nearest to
 * the parameters (i/(W − 1), j/(H − 1)) of `values` (flat a * nv + b). Sample (a, b) is therefore at texture
 * coordinates (a/(nu − 1)·(W − 1) + 0.5, (H − 1) − b/(nv − 1)·(H − 1) + 0.5). kind `sequential`: t = value / max;
 * `folds`: det J, red where ≤ 0. Reuses `reuse` (a canvas) when given.
 */
export function heatTexture(
  values: ArrayLike<number>,
  nu: number,
  nv: number,
  max: number,
  kind: 'sequential' | 'folds',
  reuse: HTMLCanvasElement | null,
): MeshTexture & { image: HTMLCanvasElement } {
  const w = Math.max(1, Math.min(nu, MAX_HEAT_TEXTURE));
  const hh = Math.max(1, Math.min(nv, MAX_HEAT_TEXTURE));
  const canvas = reuse ?? document.createElement('canvas');
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== hh) canvas.height = hh;
  const ctx = canvas.getContext('2d');
  if (!ctx) return { image: canvas, width: w, height: hh };
  const img = ctx.createImageData(w, hh);
  const d = img.data;
  for (let i = 0; i < w; i++) {
    const a = w === 1 ? 0 : Math.round((i / (w - 1)) * (nu - 1));
    for (let j = 0; j < hh; j++) {
      const b = hh === 1 ? 0 : Math.round((j / (hh - 1)) * (nv - 1));
      const v = values[a * nv + b];
      const o = ((hh - 1 - j) * w + i) * 4;
      if (kind === 'folds') foldColour(v, max, d, o);
      else sequential(max > 0 ? v / max : 0, d, o);
    }
  }
  ctx.putImageData(img, 0, 0);
  return { image: canvas, width: w, height: hh };
}
