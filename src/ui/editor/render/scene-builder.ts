/**
 * What each pane draws in a frame (a PaneScene): the frame model's grids, the heat-map texture of the chosen layer
 * (|displacement|, the difference of methods, det J), the warped picture's mesh and the folded samples — and the
 * legend of the heat layer. Keeps the heat canvases between frames and the picture the user chose.
 */
import { evaluateGrid } from '../../../core';
import { displacementMagnitude, hasSurface, type FrameModel } from '../compute/frame-model';
import type { HeatLegend } from '../panels/legend';
import type { ViewState } from '../../state/view';
import type { Viewport } from '../view/viewport';
import { heatTexture } from './heat-texture';
import type { Palette } from './palette';
import type { PaneScene, Renderer } from './pane-scene';
import type { MeshTexture } from './textured-mesh';
import { t } from '../../../i18n';

/** Mesh of the deformable picture: vertices per axis. */
const PICTURE_MESH = 33;

export class SceneBuilder {
  private readonly heatCanvases: (HTMLCanvasElement | null)[] = [null, null];

  /** The picture the deformable-picture layer warps (built-in or the user's). */
  constructor(public picture: { texture: MeshTexture; name: string }) {}

  /** The values of the heat layer on pane idx, on a grid of `counts` samples (the surface grid unless said). */
  private heatValues(idx: number, model: FrameModel, view: ViewState): { values: ArrayLike<number>; max: number; kind: 'sequential' | 'folds'; counts?: readonly number[] } | null {
    const heat = view.layers.heat;
    const side = model.sides[idx];
    if (!side?.surface) {
      // The values (and the heat mesh's positions) of a grid on the GPU come with its CPU copy: ask for it.
      side?.resident?.requestCopy();
      return null;
    }
    if (heat === 'displacement') {
      const m = displacementMagnitude(side);
      return m ? { values: m.values, max: m.max, kind: 'sequential' } : null;
    }
    if (heat === 'difference') return model.difference ? { values: model.difference.values, max: model.difference.max, kind: 'sequential' } : null;
    if (heat === 'jacobian') {
      const f = model.sideFolds[idx];
      return f ? { values: f.det, max: f.max, kind: 'folds', counts: f.counts } : null;
    }
    return null;
  }

  heatLegend(model: FrameModel | null, view: ViewState): HeatLegend | null {
    if (!model) return null;
    const heat = view.layers.heat;
    if (heat === 'none') return null;
    const hv = this.heatValues(0, model, view);
    if (heat === 'difference' && !hv) return { kind: 'sequential', title: t('editor.heat.difference'), max: 0, note: model.differenceNote ?? t('editor.notAvailable') };
    if (!hv) return null;
    const title = heat === 'displacement' ? t('editor.heat.displacement') : heat === 'difference' ? (view.mode === 'compare' ? t('editor.heat.leftRight') : t('editor.heat.fromDeBoor', { side: model.sides[0].label })) : t('editor.heat.jacobian');
    return { kind: hv.kind, title, max: hv.max };
  }

  /**
   * What pane idx draws this frame with `renderer`. A grid that lies on the GPU is passed as its buffers; what
   * needs its values on the CPU — Canvas2D, the heat map, the arrows, the fold markers — asks for its copy.
   */
  paneScene(viewport: Viewport, idx: number, model: FrameModel | null, v: ViewState, palette: Palette, renderer: Renderer['kind']): PaneScene {
    const side = model?.sides[idx] ?? null;
    // A grid of a lost device is not drawn (its buffers are gone); it is evaluated again.
    const resident = side?.resident?.live() ? side.resident : null;
    if (resident && !side?.surface && (renderer !== 'webgpu' || v.layers.vectors)) resident.requestCopy();
    let heat: MeshTexture | null = null;
    if (model && hasSurface(side) && v.layers.heat !== 'none') {
      const hv = this.heatValues(idx, model, v);
      if (hv) {
        const [hu, hv2] = hv.counts ?? model.counts;
        const tex = heatTexture(hv.values, hu, hv2, hv.max, hv.kind, this.heatCanvases[idx]);
        this.heatCanvases[idx] = tex.image;
        heat = tex;
      }
    }
    let picture: PaneScene['picture'] = null;
    if (v.layers.picture && side?.lattice && !side.error) {
      const mesh = evaluateGrid(side.lattice, [PICTURE_MESH, PICTURE_MESH], { method: 'fast' }) as Float64Array;
      picture = { texture: this.picture.texture, mesh, meshCounts: [PICTURE_MESH, PICTURE_MESH] };
    }
    let folds: Float64Array | null = null;
    const ff = model?.sideFolds[idx];
    if (ff && ff.folded > 0 && !side?.surface && (v.layers.heat === 'jacobian' || v.mode === 'direct')) resident?.requestCopy();
    else if (ff && ff.folded > 0 && side?.surface && model && (v.layers.heat === 'jacobian' || v.mode === 'direct')) {
      // Folded samples of the det J grid, placed at the nearest surface sample.
      const [fu, fv] = ff.counts;
      const [nu, nv] = model.counts;
      const pts: number[] = [];
      for (let a = 0; a < fu; a++)
        for (let b = 0; b < fv; b++)
          if (ff.det[a * fv + b] <= 0) {
            const s = (Math.round((a / (fu - 1)) * (nu - 1)) * nv + Math.round((b / (fv - 1)) * (nv - 1))) * 2;
            pts.push(side.surface[s], side.surface[s + 1]);
          }
      folds = Float64Array.from(pts);
    }
    return {
      viewport,
      counts: model?.counts ?? [0, 0],
      folds,
      surface: side?.surface ?? null,
      ghost: side?.ghost ?? null,
      resident: resident ? { surface: resident.surface.buffer, ghost: resident.ghost.buffer } : null,
      ghostVisible: v.layers.ghost,
      style: v.layers.surface,
      vectors: v.layers.vectors,
      heat,
      picture,
      palette: palette,
      surfaceColour: idx === 1 ? palette.surfaceB : palette.surface,
    };
  }
}
