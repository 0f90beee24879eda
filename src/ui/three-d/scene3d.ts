/**
 * The 3D mode's model: the undeformed mesh, the lattice fitted around it, the selection and the undo history.
 * Edits change `lattice.displacements` (and NURBS weights); each finished edit is one history step. DOM-free.
 */
import {
  cloneLattice,
  controlCount,
  createLattice,
  displacementBound,
  frameAroundBounds,
  meshBounds,
  sampleJacobian,
  FfdError,
  directManipulationSolver,
  type DirectManipulationSolver,
  type ManipOptions,
  worldToLocal,
  type BasisKind,
  type Lattice,
  type Mesh,
  type NoFoldReport,
} from '../../core';
import { t } from '../../i18n';
import { errorMessage } from '../../i18n/errors';

export interface LatticeShape {
  size: [number, number, number];
  basis: BasisKind;
  /** Knot vectors (B-spline/NURBS): clamped (the frame's corners interpolated) or uniform (the 3D bound applies). */
  knots: 'clamped' | 'uniform';
  /** Requested degree (B-spline/NURBS); clamped to size − 1 per axis. Ignored for Bernstein. */
  degree: number;
}

export const DEFAULT_SHAPE: LatticeShape = { size: [4, 4, 4], basis: 'bspline', knots: 'clamped', degree: 3 };
/** Margin of the fitted frame, relative to the model's extent on each side. */
export const FRAME_MARGIN = 0.1;

/**
 * A lattice of the given shape whose frame fits the mesh's bounding box with the margin. Control points at the
 * Greville abscissae, so that the undeformed lattice is the identity map for every basis and knot kind. Allocates.
 */
export function fitLattice(mesh: Mesh, shape: LatticeShape): Lattice {
  const frame = frameAroundBounds(meshBounds(mesh.positions), FRAME_MARGIN);
  const degree = shape.basis === 'bernstein' ? undefined : shape.size.map((s) => Math.min(shape.degree, s - 1));
  const knots = shape.basis === 'bernstein' ? 'clamped' : shape.knots;
  return createLattice({ dim: 3, size: shape.size, basis: shape.basis, degree, knots, frame, placement: 'greville' });
}

interface Snapshot {
  displacements: Float64Array;
  weights: Float64Array | null;
}

export interface Warnings {
  bound: { applicable: boolean; bound: number | null; max: number; holds: boolean | null; reason: string };
  detJ: { min: number; max: number; folded: number; samples: number };
  /** The fold-free guard of the last Direct drag (core/manip/no-fold.ts), or null before one. */
  fold: NoFoldReport | null;
}

export class Scene3D {
  lattice: Lattice;
  /** Selected control indices (flat), in selection order. */
  selected: number[] = [];
  private undoStack: Snapshot[] = [];
  private redoStack: Snapshot[] = [];
  private pending: Snapshot | null = null;
  /** The guard's report of the last Direct drag step (directFromStart), or null. */
  lastFold: NoFoldReport | null = null;

  constructor(public mesh: Mesh, lattice: Lattice) {
    this.lattice = lattice;
  }

  get count(): number {
    return controlCount(this.lattice);
  }

  /** Deformed position of control point i (base + ΔP). Allocates. */
  controlPoint(i: number): [number, number, number] {
    const b = this.lattice.base, d = this.lattice.displacements;
    return [b[3 * i] + d[3 * i], b[3 * i + 1] + d[3 * i + 1], b[3 * i + 2] + d[3 * i + 2]];
  }

  /** All deformed control points, flat. Allocates. */
  controlPoints(): Float64Array {
    const out = new Float64Array(this.lattice.base.length);
    for (let k = 0; k < out.length; k++) out[k] = this.lattice.base[k] + this.lattice.displacements[k];
    return out;
  }

  select(i: number, additive: boolean): void {
    if (i < 0) {
      if (!additive) this.selected = [];
      return;
    }
    if (!additive) this.selected = [i];
    else if (this.selected.includes(i)) this.selected = this.selected.filter((j) => j !== i);
    else this.selected = [...this.selected, i];
  }

  /** Starts an edit: the state before it becomes one undo step when commit() is called. */
  begin(): void {
    this.pending ??= this.snapshot();
  }

  commit(): void {
    if (!this.pending) return;
    const changed = !equal(this.pending, this.snapshot());
    if (changed) {
      this.undoStack.push(this.pending);
      if (this.undoStack.length > 200) this.undoStack.shift();
      this.redoStack = [];
    }
    this.pending = null;
  }

  /** Moves the selected points by delta from the displacements saved at begin() (a drag's running total). */
  moveSelectedFromStart(delta: readonly number[]): void {
    const start = this.pending?.displacements ?? this.lattice.displacements.slice();
    for (const i of this.selected)
      for (let c = 0; c < 3; c++) this.lattice.displacements[3 * i + c] = start[3 * i + c] + delta[c];
  }

  /** One finished move of the selection by delta (keyboard nudge). */
  nudge(delta: readonly number[]): void {
    if (this.selected.length === 0) return;
    this.begin();
    for (const i of this.selected) for (let c = 0; c < 3; c++) this.lattice.displacements[3 * i + c] += delta[c];
    this.commit();
  }

  /** Sets coordinate c of the deformed control point i (numeric entry); one history step. */
  setCoordinate(i: number, c: number, value: number): void {
    if (!Number.isFinite(value)) throw new RangeError(t('three.coordinate.finite', { axis: 'xyz'[c], value }));
    this.begin();
    this.lattice.displacements[3 * i + c] = value - this.lattice.base[3 * i + c];
    this.commit();
  }

  /** Sets the NURBS weight of control point i; one history step. */
  setWeight(i: number, w: number): void {
    if (!this.lattice.weights) throw new RangeError(t('three.weight.nurbsOnly'));
    if (!(w > 0) || !Number.isFinite(w)) throw new RangeError(t('three.weight.positive', { value: w }));
    this.begin();
    this.lattice.weights[i] = w;
    this.commit();
  }

  /** Replaces the lattice (new shape or a loaded scene); one history step is not kept across shapes. */
  replaceLattice(l: Lattice): void {
    this.lattice = l;
    this.selected = this.selected.filter((i) => i < controlCount(l));
    this.undoStack = [];
    this.redoStack = [];
    this.pending = null;
  }

  resetDisplacements(): void {
    this.begin();
    this.lattice.displacements.fill(0);
    this.commit();
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }
  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }
  undo(): boolean {
    const s = this.undoStack.pop();
    if (!s) return false;
    this.redoStack.push(this.snapshot());
    this.restore(s);
    return true;
  }
  redo(): boolean {
    const s = this.redoStack.pop();
    if (!s) return false;
    this.undoStack.push(this.snapshot());
    this.restore(s);
    return true;
  }

  /**
   * The frame-local parameters (u, v, w) of an undeformed world point, clamped to [0, 1]; null when it is outside
   * the frame (it is then not deformed and cannot be grabbed).
   */
  parametersOf(point: readonly number[]): [number, number, number] | null {
    const local = worldToLocal(this.lattice.frame, point, 0, new Float64Array(3));
    for (let a = 0; a < 3; a++) if (!(local[a] >= -1e-9 && local[a] <= 1 + 1e-9)) return null;
    return [clamp01(local[0]), clamp01(local[1]), clamp01(local[2])];
  }

  /** The Direct tool's solve options (energy, mirror, continuity, lock), set from the section's state. */
  directOptions: ManipOptions = {};
  /** Why the last Direct solve was refused (the lattice then stays), or null. */
  directError: string | null = null;
  /**
   * The Direct drag's solver: one per drag (its start), lattice and options, so that a drag's steps share its
   * per-lattice work (core/manip/direct-solver.ts) instead of redoing it on every move.
   */
  private direct: { solver: DirectManipulationSolver; lattice: Lattice; options: ManipOptions; start: Float64Array } | null = null;

  /**
   * Direct manipulation: the surface point at parameters `at` moves by `by` from the state saved at begin()
   * (minimum-norm ΔP, Moore–Penrose, or the options' energy and constraints), guarded: only the largest fraction
   * proven fold-free is applied (the 3D bound where it applies and holds, else the certified det J test;
   * docs/mathematics.md#fold-free-direct-manipulation), so a drag never shows a folded model. Returns the solve's
   * residual (Infinity when the options refuse the lattice: directError says why); the guard's report is `lastFold`.
   */
  directFromStart(at: readonly number[], by: readonly number[]): number {
    const start = this.pending?.displacements ?? this.lattice.displacements.slice();
    try {
      const d = this.direct;
      if (!d || d.start !== start || d.lattice !== this.lattice || d.options !== this.directOptions) {
        const l = cloneLattice(this.lattice);
        l.displacements.set(start);
        this.direct = { solver: directManipulationSolver(l, { ...this.directOptions, noFold: true }), lattice: this.lattice, options: this.directOptions, start };
      }
      const r = this.direct!.solver.solve([{ at, by }]);
      this.directError = null;
      this.lattice.displacements.set(r.displacements);
      this.lastFold = r.fold;
      return r.residual;
    } catch (e) {
      if (!(e instanceof FfdError)) throw e;
      this.directError = errorMessage(e);
      return Infinity;
    }
  }

  warnings(): Warnings {
    const b = displacementBound(this.lattice);
    const j = sampleJacobian(this.lattice, { counts: this.lattice.size.map((s) => Math.min(24, 2 * s + 1)), maxLocations: 1 });
    return {
      bound: { applicable: b.applicable, bound: b.bound, max: b.maxDisplacement.value, holds: b.holds, reason: b.reason },
      detJ: { min: j.min, max: j.max, folded: j.foldedSamples, samples: j.samples },
      fold: this.lastFold,
    };
  }

  private snapshot(): Snapshot {
    return { displacements: this.lattice.displacements.slice(), weights: this.lattice.weights?.slice() ?? null };
  }
  private restore(s: Snapshot): void {
    this.lattice.displacements.set(s.displacements);
    if (s.weights && this.lattice.weights) this.lattice.weights.set(s.weights);
  }
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

function equal(a: Snapshot, b: Snapshot): boolean {
  for (let i = 0; i < a.displacements.length; i++) if (a.displacements[i] !== b.displacements[i]) return false;
  if (a.weights && b.weights) for (let i = 0; i < a.weights.length; i++) if (a.weights[i] !== b.weights[i]) return false;
  return true;
}
