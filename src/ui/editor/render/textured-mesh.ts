/**
 * A picture warped by the deformation on a Canvas2D: the parameter square is cut into a triangle mesh, each
 * triangle drawn with the affine map that takes its texture corners to its deformed screen corners
 * (a piecewise-affine approximation of the FFD, exact at the mesh vertices). Triangles are grown by half a pixel
 * so that anti-aliased edges do not leave hairline seams.
 */

export interface MeshTexture {
  readonly image: CanvasImageSource;
  readonly width: number;
  readonly height: number;
}

/**
 * Draws the texture over the mesh. `screen` holds the deformed mesh vertices in CSS pixels, flat
 * (a * nv + b) * 2 for a = 0..nu−1 (u), b = 0..nv−1 (v); `tex(a, b, out)` writes the texture pixel coordinates of
 * vertex (a, b). Allocates nothing per triangle.
 */
export function drawTexturedMesh(
  ctx: CanvasRenderingContext2D,
  texture: MeshTexture,
  screen: ArrayLike<number>,
  nu: number,
  nv: number,
  tex: (a: number, b: number, out: Float64Array) => void,
): void {
  const t = new Float64Array(8);
  const tt = new Float64Array(2);
  for (let a = 0; a + 1 < nu; a++)
    for (let b = 0; b + 1 < nv; b++) {
      const i00 = (a * nv + b) * 2;
      const i10 = ((a + 1) * nv + b) * 2;
      const i01 = (a * nv + b + 1) * 2;
      const i11 = ((a + 1) * nv + b + 1) * 2;
      tex(a, b, tt);
      t[0] = tt[0];
      t[1] = tt[1];
      tex(a + 1, b, tt);
      t[2] = tt[0];
      t[3] = tt[1];
      tex(a, b + 1, tt);
      t[4] = tt[0];
      t[5] = tt[1];
      tex(a + 1, b + 1, tt);
      t[6] = tt[0];
      t[7] = tt[1];
      triangle(ctx, texture, screen, i00, i10, i11, t, 0, 2, 6);
      triangle(ctx, texture, screen, i00, i11, i01, t, 0, 6, 4);
    }
}

function triangle(
  ctx: CanvasRenderingContext2D,
  texture: MeshTexture,
  p: ArrayLike<number>,
  i0: number,
  i1: number,
  i2: number,
  t: Float64Array,
  j0: number,
  j1: number,
  j2: number,
): void {
  const x0 = p[i0], y0 = p[i0 + 1], x1 = p[i1], y1 = p[i1 + 1], x2 = p[i2], y2 = p[i2 + 1];
  const u0 = t[j0], v0 = t[j0 + 1], u1 = t[j1], v1 = t[j1 + 1], u2 = t[j2], v2 = t[j2 + 1];
  const det = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
  if (det === 0) return;
  // Affine map M with M(u_k, v_k) = (x_k, y_k): x = a·u + c·v + e, y = b·u + d·v + f.
  const a = ((x1 - x0) * (v2 - v0) - (x2 - x0) * (v1 - v0)) / det;
  const c = ((x2 - x0) * (u1 - u0) - (x1 - x0) * (u2 - u0)) / det;
  const b = ((y1 - y0) * (v2 - v0) - (y2 - y0) * (v1 - v0)) / det;
  const d = ((y2 - y0) * (u1 - u0) - (y1 - y0) * (u2 - u0)) / det;
  const e = x0 - a * u0 - c * v0;
  const f = y0 - b * u0 - d * v0;
  // Grow the screen triangle by ~0.5 px about its centroid against seams.
  const cx = (x0 + x1 + x2) / 3;
  const cy = (y0 + y1 + y2) / 3;
  ctx.save();
  ctx.beginPath();
  grow(ctx, x0, y0, cx, cy, true);
  grow(ctx, x1, y1, cx, cy, false);
  grow(ctx, x2, y2, cx, cy, false);
  ctx.closePath();
  ctx.clip();
  ctx.transform(a, b, c, d, e, f);
  const su0 = Math.max(0, Math.floor(Math.min(u0, u1, u2)) - 1);
  const sv0 = Math.max(0, Math.floor(Math.min(v0, v1, v2)) - 1);
  const su1 = Math.min(texture.width, Math.ceil(Math.max(u0, u1, u2)) + 1);
  const sv1 = Math.min(texture.height, Math.ceil(Math.max(v0, v1, v2)) + 1);
  if (su1 > su0 && sv1 > sv0) ctx.drawImage(texture.image, su0, sv0, su1 - su0, sv1 - sv0, su0, sv0, su1 - su0, sv1 - sv0);
  ctx.restore();
}

function grow(ctx: CanvasRenderingContext2D, x: number, y: number, cx: number, cy: number, first: boolean): void {
  const dx = x - cx;
  const dy = y - cy;
  const len = Math.hypot(dx, dy) || 1;
  const k = (len + 0.6) / len;
  if (first) ctx.moveTo(cx + dx * k, cy + dy * k);
  else ctx.lineTo(cx + dx * k, cy + dy * k);
}
