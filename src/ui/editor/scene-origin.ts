/**
 * Where the scene came from: a thesis preset, unchanged since it was loaded, or a named scene edited since (a
 * file, a link). Loading a preset, and the caption under the plot that says what the scene is.
 */
import { sceneToObject, type Lattice } from '../../core';
import type { FrameModel } from './compute/frame-model';
import { presetById, PRESETS, type Preset } from '../state/presets';
import type { Change, Store } from '../state/store';

export class SceneOrigin {
  /** The thesis preset the scene is, unchanged since it was loaded (null once edited, or for any other scene). */
  private preset: Preset | null;
  private loading = false;

  constructor(
    private readonly store: Store,
    initial: Preset | null,
  ) {
    this.preset = initial;
  }

  /** Loads preset `id` as one undo step (the picture layer and the decimal separator stay as they are). */
  load(id: string): Preset | null {
    const p = presetById(id);
    if (!p) return null;
    const { lattice, name, view } = p.build();
    this.loading = true;
    try {
      this.store.batch(() => {
        this.store.replaceLattice(lattice, name);
        const keep = this.store.view;
        view.layers.picture = keep.layers.picture;
        view.decimal = keep.decimal;
        this.store.replaceView(view);
        this.store.select(null);
      });
    } finally {
      this.loading = false;
    }
    this.preset = p;
    return p;
  }

  /** A scene opened from a link: it is a preset when it equals one exactly. */
  opened(name: string | undefined, lattice: Lattice): void {
    this.preset = presetFor(name, lattice);
  }

  /** Follows the store: an edit of the lattice makes the scene no longer the preset. */
  changed(c: ReadonlySet<Change>): void {
    if ((c.has('structure') || c.has('values')) && !this.loading) this.preset = null;
  }

  /** The caption under the plot: the preset or the scene's name, the grid, and the lattice in words. */
  caption(model: FrameModel | null, density: number): string {
    const l = this.store.lattice;
    const basis = l.basis === 'bernstein' ? 'Bernstein (Bézier)' : l.basis === 'nurbs' ? 'NURBS' : 'B-spline';
    const knots = l.knotKind === 'explicit' ? 'custom' : l.knotKind;
    const what = `${l.size.join('×')} ${basis} lattice, degree ${l.degree.join(',')}, ${knots} knots, ${l.placement} placement`;
    const grid = model ? `Density ${density} gives ${model.counts.join('×')} surface points; ` : '';
    const name = this.preset ? `${this.preset.caption} ` : this.store.name ? `Edited from “${this.store.name}”. ` : '';
    return `${name}${grid}${what}.`;
  }
}

/** The preset this scene is, unchanged (null for any other scene). */
function presetFor(name: string | undefined, lattice: Lattice): Preset | null {
  const p = PRESETS.find((x) => x.label === name);
  if (!p) return null;
  const built = p.build();
  return JSON.stringify(sceneToObject(built.lattice, built.name)) === JSON.stringify(sceneToObject(lattice, name)) ? p : null;
}
