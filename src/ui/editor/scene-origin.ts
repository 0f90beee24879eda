/**
 * Where the scene came from: a thesis preset (unchanged since it was loaded, or edited since), or a named scene
 * edited since (a file, a link). Loading a preset, and the caption under the plot that says what the scene is.
 */
import { sceneToObject, type Lattice } from '../../core';
import type { FrameModel } from './compute/frame-model';
import { presetById, PRESETS, type Preset } from '../state/presets';
import type { Change, Store } from '../state/store';
import { language, point, t, type MessageKey } from '../../i18n';

/** The caption's words for the lattice's knots and placement. */
const CAPTION_KNOTS: Record<Lattice['knotKind'], MessageKey> = {
  clamped: 'editor.caption.knots.clamped',
  uniform: 'editor.caption.knots.uniform',
  explicit: 'editor.caption.knots.explicit',
};
const CAPTION_PLACEMENT: Record<Lattice['placement'], MessageKey> = { grid: 'editor.caption.placement.grid', greville: 'editor.caption.placement.greville' };

/** The preset the scene came from and whether it differs from it now. */
export interface PresetState {
  readonly preset: Preset;
  readonly edited: boolean;
}

export class SceneOrigin {
  /** The thesis preset the scene was loaded or opened as (null for any other scene). */
  private preset: Preset | null;
  /** The preset's scene as loaded (scene JSON), to tell an edit from an Undo back to it. */
  private loadedKey = '';
  private edited = false;
  private loading = false;

  constructor(
    private readonly store: Store,
    initial: Preset | null,
  ) {
    this.preset = initial;
    this.loadedKey = sceneKey(store.lattice, store.name);
  }

  /** The preset the scene came from and whether it is edited; null for any other scene. */
  get state(): PresetState | null {
    return this.preset ? { preset: this.preset, edited: this.edited } : null;
  }

  /** "Fig. 3.4 — … (edited)" once the loaded preset was edited, its label while it is as loaded; null: no preset. */
  label(): string | null {
    return this.preset ? (this.edited ? t('editor.origin.edited', { label: this.preset.label }) : this.preset.label) : null;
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
    this.loadedKey = sceneKey(this.store.lattice, this.store.name);
    this.edited = false;
    return p;
  }

  /** A scene opened from a link: it is a preset when it equals one exactly. */
  opened(name: string | undefined, lattice: Lattice): void {
    this.preset = presetFor(name, lattice);
    this.loadedKey = sceneKey(lattice, name);
    this.edited = false;
  }

  /**
   * Follows the store: an edit of the lattice makes the scene an edited preset, an Undo back to the scene as loaded
   * makes it the preset again. Returns whether `edited` flipped.
   */
  changed(c: ReadonlySet<Change>): boolean {
    if (!this.preset || this.loading || !(c.has('structure') || c.has('values'))) return false;
    // Within a drag an edited scene stays edited (Escape and Undo end the gesture and are checked).
    if (this.edited && this.store.inGesture) return false;
    const edited = sceneKey(this.store.lattice, this.store.name) !== this.loadedKey;
    if (edited === this.edited) return false;
    this.edited = edited;
    return true;
  }

  /** The caption under the plot: the preset or the scene's name, the grid, and the lattice in words. */
  caption(model: FrameModel | null, density: number): string {
    const l = this.store.lattice;
    const basis = l.basis === 'bernstein' ? t('editor.lattice.basis.bernstein') : l.basis === 'nurbs' ? 'NURBS' : 'B-spline';
    // The degrees per axis: "3,3" in English; in Czech, whose comma is the decimal one, the thesis's "[3; 3]".
    const degree = language() === 'en' ? l.degree.join(',') : point(l.degree.map(String));
    const what = t('editor.caption.lattice', { size: l.size.join('×'), basis, degree, knots: t(CAPTION_KNOTS[l.knotKind]), placement: t(CAPTION_PLACEMENT[l.placement]) });
    const grid = model ? `${t('editor.caption.grid', { density, counts: model.counts.join('×') })} ` : '';
    const name = this.preset
      ? this.edited
        ? `${t('editor.origin.edited', { label: this.preset.label })}. `
        : `${this.preset.caption} `
      : this.store.name
        ? `${t('editor.caption.editedFrom', { name: this.store.name })} `
        : '';
    return `${name}${grid}${what}.`;
  }
}

/** The scene as text, to compare two scenes (allocates; once per edit, not per frame). */
function sceneKey(lattice: Lattice, name: string | undefined): string {
  return JSON.stringify(sceneToObject(lattice, name));
}

/** The preset this scene is, unchanged (null for any other scene). */
function presetFor(name: string | undefined, lattice: Lattice): Preset | null {
  const p = PRESETS.find((x) => x.name === name);
  if (!p) return null;
  const built = p.build();
  return sceneKey(built.lattice, built.name) === sceneKey(lattice, name) ? p : null;
}
