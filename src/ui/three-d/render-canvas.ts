/**
 * The Canvas2D fallback of the 3D mode (no WebGPU): the deformed mesh as flat-shaded triangles sorted back to front
 * (painter's algorithm) and its wireframe. Above PAINT_LIMIT triangles only the wireframe is drawn.
 */
import { t } from '../../i18n';
import { projectPoints, type Viewport } from './camera';

export const PAINT_LIMIT = 60_000;

export class CanvasMeshRenderer {
  readonly kind = 'canvas2d' as const;
  private readonly ctx: CanvasRenderingContext2D;
  private positions: ArrayLike<number> = [];
  private indices: Uint32Array = new Uint32Array(0);

  constructor(readonly canvas: HTMLCanvasElement) {
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error(t('three.render.no2dContext'));
    this.ctx = ctx;
  }

  setMesh(positions: ArrayLike<number>, _normals: ArrayLike<number>, indices: Uint32Array): void {
    this.positions = positions;
    this.indices = indices;
  }

  resetTopology(): void {}

  draw(viewProj: Float32Array, eye: ArrayLike<number>, wireframe: boolean, widthPx: number, heightPx: number, dpr = 1): void {
    const w = Math.max(1, Math.round(widthPx)), h = Math.max(1, Math.round(heightPx));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#f7f7fa';
    ctx.fillRect(0, 0, w, h);
    const vp: Viewport = { width: w, height: h };
    const p = this.positions;
    const nv = p.length / 3;
    const screen = new Float64Array(nv * 2);
    const depth = new Float64Array(nv);
    projectPoints(viewProj as unknown as Parameters<typeof projectPoints>[0], vp, p, screen, depth);
    const ind = this.indices;
    const nt = ind.length / 3;
    const paint = nt <= PAINT_LIMIT;
    if (paint) {
      const order = new Uint32Array(nt);
      const key = new Float64Array(nt);
      for (let t = 0; t < nt; t++) {
        order[t] = t;
        key[t] = depth[ind[3 * t]] + depth[ind[3 * t + 1]] + depth[ind[3 * t + 2]];
      }
      order.sort((a, b) => key[b] - key[a]);
      for (let k = 0; k < nt; k++) {
        const t = order[k];
        const a = ind[3 * t], b = ind[3 * t + 1], c = ind[3 * t + 2];
        if (!(depth[a] <= 1 && depth[b] <= 1 && depth[c] <= 1)) continue;
        const shade = lambert(p, a, b, c, eye);
        const r = Math.round(158 * shade), g = Math.round(184 * shade), bl = Math.round(219 * shade);
        ctx.fillStyle = ctx.strokeStyle = `rgb(${r},${g},${bl})`;
        ctx.lineWidth = 0.6;
        ctx.beginPath();
        ctx.moveTo(screen[2 * a], screen[2 * a + 1]);
        ctx.lineTo(screen[2 * b], screen[2 * b + 1]);
        ctx.lineTo(screen[2 * c], screen[2 * c + 1]);
        ctx.closePath();
        ctx.fill();
        if (!wireframe) ctx.stroke();
      }
    }
    if (wireframe || !paint) {
      ctx.strokeStyle = 'rgba(30, 40, 56, 0.75)';
      ctx.lineWidth = dpr;
      ctx.beginPath();
      for (let t = 0; t < nt; t++)
        for (let k = 0; k < 3; k++) {
          const a = ind[3 * t + k], b = ind[3 * t + ((k + 1) % 3)];
          if (a > b) continue;
          if (!(depth[a] <= 1 && depth[b] <= 1)) continue;
          ctx.moveTo(screen[2 * a], screen[2 * a + 1]);
          ctx.lineTo(screen[2 * b], screen[2 * b + 1]);
        }
      ctx.stroke();
    }
  }

  destroy(): void {}
}

/** 0.25 + 0.75·|n·l| for the triangle's face normal and the direction to the eye. */
function lambert(p: ArrayLike<number>, a: number, b: number, c: number, eye: ArrayLike<number>): number {
  const ax = p[3 * a], ay = p[3 * a + 1], az = p[3 * a + 2];
  const ux = p[3 * b] - ax, uy = p[3 * b + 1] - ay, uz = p[3 * b + 2] - az;
  const vx = p[3 * c] - ax, vy = p[3 * c + 1] - ay, vz = p[3 * c + 2] - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const lx = eye[0] - ax, ly = eye[1] - ay, lz = eye[2] - az;
  const nl = Math.hypot(nx, ny, nz) * Math.hypot(lx, ly, lz);
  if (!(nl > 0)) return 0.25;
  return 0.25 + 0.75 * Math.abs((nx * lx + ny * ly + nz * lz) / nl);
}
