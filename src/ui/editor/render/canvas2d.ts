/**
 * The Canvas2D renderer: the surface grid (lines and/or points), the undeformed ghost grid, surface displacement
 * vectors, heat maps and the warped picture, in the same geometry as the SVG overlay (one Viewport). Crisp at any
 * device pixel ratio: the backing store is CSS size × dpr and every coordinate goes through the same transform.
 */
import { ARROW_HEAD, displacementArrows, dotIndices, toScreen, dotRadius, dotShape, FOLD_COLOUR, foldRadius, heatAlpha, heatMesh, LINE_WIDTH, pictureTex } from './geometry';
import { MAX_GHOST_LINES_PER_AXIS, MAX_LINES_PER_AXIS, sizeBackingStore, strideIndices, type PaneScene, type Renderer } from './pane-scene';
import { drawTexturedMesh } from './textured-mesh';
import type { Viewport } from '../view/viewport';
import { t } from '../../../i18n';

export class Canvas2DRenderer implements Renderer {
  readonly kind = 'canvas2d' as const;
  private readonly ctx: CanvasRenderingContext2D;
  private dpr = 1;
  private width = 1;
  private height = 1;
  private screen = new Float64Array(0);
  private dotKey = '';
  private dotList = new Uint32Array(0);

  constructor(private readonly canvas: HTMLCanvasElement) {
    // A CPU-backed canvas (willReadFrequently): thousands of polyline segments and clipped triangles rasterise
    // faster in Skia's CPU path than through a GPU command stream, and tests read pixels back without a stall.
    const ctx = canvas.getContext('2d', { alpha: false, willReadFrequently: true });
    if (!ctx) throw new Error(t('editor.render.no2d'));
    this.ctx = ctx;
  }

  resize(width: number, height: number, dpr: number): void {
    this.width = width;
    this.height = height;
    this.dpr = dpr;
    sizeBackingStore(this.canvas, width, height, dpr);
  }

  draw(scene: PaneScene): void {
    const ctx = this.ctx;
    const vp = scene.viewport;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.clearRect(0, 0, this.width, this.height);
    ctx.fillStyle = scene.palette.paper;
    ctx.fillRect(0, 0, this.width, this.height);
    const [nu, nv] = scene.counts;
    const ls = scene.palette.lineScale;

    if (scene.picture) {
      const { texture, mesh, meshCounts } = scene.picture;
      const [mu, mv] = meshCounts;
      const scr = toScreen(mesh, vp, new Float64Array(mesh.length));
      ctx.imageSmoothingEnabled = true;
      drawTexturedMesh(ctx, texture, scr, mu, mv, (a, b, out) => pictureTex(a, b, mu, mv, texture.width, texture.height, out));
    }

    if (scene.surface && scene.heat && nu > 1 && nv > 1) {
      const m = heatMesh(scene.surface, nu, nv, scene.heat.width, scene.heat.height);
      const scr = toScreen(m.positions, vp, m.positions);
      ctx.imageSmoothingEnabled = true;
      ctx.globalAlpha = heatAlpha(scene.picture !== null);
      drawTexturedMesh(ctx, scene.heat, scr, m.mu, m.mv, (a, b, out) => {
        out[0] = m.tex[(a * m.mv + b) * 2];
        out[1] = m.tex[(a * m.mv + b) * 2 + 1];
      });
      ctx.globalAlpha = 1;
    }

    if (scene.ghost && scene.ghostVisible) {
      const g = this.project(scene.ghost, vp);
      ctx.strokeStyle = scene.palette.ghost;
      ctx.lineWidth = LINE_WIDTH.ghost * ls;
      strokeGrid(ctx, g, nu, nv, MAX_GHOST_LINES_PER_AXIS);
    }

    if (scene.surface) {
      const p = this.project(scene.surface, vp);
      if (scene.vectors && scene.ghost) {
        const q = toScreen(scene.ghost, vp, new Float64Array(scene.ghost.length));
        const arrows = displacementArrows(q, p, nu, nv, ARROW_HEAD * ls);
        ctx.strokeStyle = scene.palette.vector;
        ctx.fillStyle = scene.palette.vector;
        ctx.lineWidth = LINE_WIDTH.vector * ls;
        const { shafts, heads } = arrows;
        ctx.beginPath();
        for (let i = 0; i < arrows.count; i++) {
          ctx.moveTo(shafts[4 * i], shafts[4 * i + 1]);
          ctx.lineTo(shafts[4 * i + 2], shafts[4 * i + 3]);
        }
        ctx.stroke();
        ctx.beginPath();
        for (let i = 0; i < arrows.count; i++) {
          ctx.moveTo(heads[6 * i], heads[6 * i + 1]);
          ctx.lineTo(heads[6 * i + 2], heads[6 * i + 3]);
          ctx.lineTo(heads[6 * i + 4], heads[6 * i + 5]);
          ctx.closePath();
        }
        ctx.fill();
      }
      if (scene.style !== 'points') {
        ctx.strokeStyle = scene.surfaceColour;
        ctx.lineWidth = LINE_WIDTH.surface * ls;
        ctx.lineJoin = 'round';
        strokeGrid(ctx, p, nu, nv, MAX_LINES_PER_AXIS);
      }
      const dots = this.dots(nu, nv, scene.style);
      if (dots.length > 0) {
        ctx.fillStyle = scene.surfaceColour;
        const r = dotRadius(nu * nv, ls);
        const square = dotShape(dots.length) === 'square';
        ctx.beginPath();
        for (const i of dots) {
          if (square) ctx.rect(p[2 * i] - r, p[2 * i + 1] - r, 2 * r, 2 * r);
          else {
            ctx.moveTo(p[2 * i] + r, p[2 * i + 1]);
            ctx.arc(p[2 * i], p[2 * i + 1], r, 0, 2 * Math.PI);
          }
        }
        ctx.fill();
      }
    }
    if (scene.folds) this.drawFolds(scene.folds, vp, ls);
  }

  destroy(): void {}

  /** Red dots on the folded samples: where det J ≤ 0 the surface overlaps itself, so the heat map alone hides them. */
  private drawFolds(folds: Float64Array, vp: Viewport, ls: number): void {
    const ctx = this.ctx;
    const r = foldRadius(ls);
    ctx.fillStyle = FOLD_COLOUR;
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let i = 0; i + 1 < folds.length; i += 2) {
      const x = vp.sx(folds[i]);
      const y = vp.sy(folds[i + 1]);
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
    ctx.stroke();
  }

  /** The dot indices of a grid size and style (cached: they change only with them). */
  private dots(nu: number, nv: number, style: PaneScene['style']): Uint32Array {
    const key = `${nu}x${nv}/${style}`;
    if (key !== this.dotKey) {
      this.dotKey = key;
      this.dotList = dotIndices(nu, nv, style);
    }
    return this.dotList;
  }

  private project(world: Float64Array | Float32Array, vp: Viewport): Float64Array {
    if (this.screen.length < world.length) this.screen = new Float64Array(world.length);
    return toScreen(world, vp, this.screen);
  }
}

/** Strokes the u- and v-lines of a screen-space grid (at most `maxLines` each, all samples per line). */
function strokeGrid(ctx: CanvasRenderingContext2D, p: Float64Array, nu: number, nv: number, maxLines: number): void {
  ctx.beginPath();
  for (const a of strideIndices(nu, maxLines)) {
    const o = a * nv * 2;
    ctx.moveTo(p[o], p[o + 1]);
    for (let b = 1; b < nv; b++) ctx.lineTo(p[o + 2 * b], p[o + 2 * b + 1]);
  }
  for (const b of strideIndices(nv, maxLines)) {
    ctx.moveTo(p[2 * b], p[2 * b + 1]);
    for (let a = 1; a < nu; a++) {
      const o = (a * nv + b) * 2;
      ctx.lineTo(p[o], p[o + 1]);
    }
  }
  ctx.stroke();
}
