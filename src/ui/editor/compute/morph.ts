/**
 * The morph of the editor: the surface at t ∈ [0, 1] between the undeformed (t = 0) and the deformed map (t = 1).
 * FFD is linear in the control displacements — x(u, v) = Σ N·P + Σ N·ΔP, and with NURBS weights Σ wN(P + ΔP) / Σ wN
 * = Σ wN·P / Σ wN + Σ wN·ΔP / Σ wN — so the FFD with displacements t·ΔP is undeformed + t·displacement, sample by
 * sample (docs/mathematics.md#linearity-in-the-displacements). The morph writes that into buffers it keeps (filled
 * again each frame, reallocated only when a grid's length changes); t = 1 is the frame model itself.
 */
import type { FrameModel, SideResult } from './frame-model';

/** out[i] = base[i] + t·delta[i]: the map with displacements scaled by t. Writes out and returns it. */
export function morphInto(out: Float64Array, base: ArrayLike<number>, delta: ArrayLike<number>, t: number): Float64Array {
  for (let i = 0; i < out.length; i++) out[i] = base[i] + t * delta[i];
  return out;
}

/** out[i] = t·delta[i]. Writes out and returns it. */
export function scaleInto(out: Float64Array, delta: ArrayLike<number>, t: number): Float64Array {
  for (let i = 0; i < out.length; i++) out[i] = t * delta[i];
  return out;
}

export class Morph {
  /** The control points at t (flat, dim per point). */
  private control = new Float64Array(0);
  private surfaces: Float64Array[] = [];
  private displacements: Float64Array[] = [];
  private source: FrameModel | null = null;
  private shown: FrameModel | null = null;

  /** The deformed control points at t: base + t·ΔP, in a buffer the morph keeps (valid until the next call). */
  controlPoints(base: Float64Array, displacements: Float64Array, t: number): Float64Array {
    if (this.control.length !== base.length) this.control = new Float64Array(base.length);
    return morphInto(this.control, base, displacements, t);
  }

  /**
   * The frame model as drawn at t: each side's surface ghost + t·displacement and its displacement t·displacement
   * (t = 1 or no model: the model itself). The sides are built once per model; their buffers are refilled per call.
   */
  frame(model: FrameModel | null, t: number): FrameModel | null {
    if (!model || t === 1) return model;
    if (this.source !== model) {
      this.source = model;
      this.shown = { ...model, sides: model.sides.map((s, i) => this.side(s, i)) };
    }
    model.sides.forEach((s, i) => {
      if (!s.surface || !s.ghost || !s.displacement) return;
      morphInto(this.surfaces[i], s.ghost, s.displacement, t);
      scaleInto(this.displacements[i], s.displacement, t);
    });
    return this.shown;
  }

  private side(s: SideResult, i: number): SideResult {
    if (!s.surface || !s.ghost || !s.displacement) {
      // A grid on the GPU is morphed from its CPU copy: until that arrives (the frame is then computed again) the
      // deformed grid stays drawn.
      s.resident?.requestCopy();
      return s;
    }
    const n = s.surface.length;
    if (this.surfaces[i]?.length !== n) {
      this.surfaces[i] = new Float64Array(n);
      this.displacements[i] = new Float64Array(n);
    }
    // The morphed arrays are drawn, not the GPU's deformed grid.
    return { ...s, surface: this.surfaces[i], displacement: this.displacements[i], resident: null };
  }
}
