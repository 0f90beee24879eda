/**
 * The morph (src/ui/editor/compute/morph.ts, src/ui/morph-control.ts): the surface at t is the FFD with the
 * displacements scaled by t, checked against the core evaluating a lattice whose ΔP is t·ΔP; t = 0 is the
 * undeformed grid, t = 1 the frame model itself; the buffers are reused between frames; the play and step rules.
 */
import { cloneLattice, evaluateGrid } from '../../src/core';
import { describe, expect, it } from 'vitest';
import { computeFrame, viewCounts } from '../../src/ui/editor/compute/frame-model';
import { Morph, morphInto, scaleInto } from '../../src/ui/editor/compute/morph';
import { MORPH_MS, MORPH_STEP, morphAdvance, morphStep } from '../../src/ui/morph-control';
import { presetById } from '../../src/ui/state/presets';
import { Store } from '../../src/ui/state/store';

function store(id: string): Store {
  const { lattice, name, view } = presetById(id)!.build();
  return new Store(lattice, name, view);
}

const maxAbsDiff = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};

describe('morphInto / scaleInto', () => {
  it('write base + t·delta and t·delta into out, and return out', () => {
    const out = new Float64Array(3);
    expect(morphInto(out, [1, 2, 3], [10, -20, 0.5], 0.5)).toBe(out);
    expect(Array.from(out)).toEqual([6, -8, 3.25]);
    expect(Array.from(scaleInto(new Float64Array(2), [4, -2], 0.25))).toEqual([1, -0.5]);
  });
});

describe('Morph.frame', () => {
  for (const id of ['fig-3-4', 'fig-3-8']) {
    it(`${id}: at t the surface is the FFD with displacements t·ΔP (linear in ΔP); t = 0 undeformed, t = 1 the model`, () => {
      const s = store(id);
      const counts = viewCounts(s.lattice, 4);
      const model = computeFrame(s, counts, false);
      const morph = new Morph();
      expect(morph.frame(model, 1)).toBe(model);
      const zero = morph.frame(model, 0)!;
      zero.sides.forEach((side, i) => expect(maxAbsDiff(side.surface!, model.sides[i].ghost!)).toBe(0));
      for (const t of [0.25, 0.5, 0.8]) {
        const shown = morph.frame(model, t)!;
        shown.sides.forEach((side, i) => {
          const scaled = cloneLattice(model.sides[i].lattice!);
          for (let k = 0; k < scaled.displacements.length; k++) scaled.displacements[k] *= t;
          const ref = evaluateGrid(scaled, counts, { method: model.sides[i].method });
          expect(maxAbsDiff(side.surface!, ref)).toBeLessThan(1e-12);
          expect(maxAbsDiff(side.displacement!, Array.from(model.sides[i].displacement!, (d) => t * d))).toBe(0);
        });
      }
      // Midpoint: 0.5·(undeformed + deformed), sample by sample.
      const mid = morph.frame(model, 0.5)!.sides[0].surface!;
      const { ghost, surface } = model.sides[0];
      expect(maxAbsDiff(mid, Array.from(ghost!, (g, k) => 0.5 * (g + surface![k])))).toBeLessThan(1e-12);
    });
  }

  it('reuses its buffers between frames of one model and leaves the model and the lattice unchanged', () => {
    const s = store('fig-3-4');
    const before = Array.from(s.lattice.displacements);
    const model = computeFrame(s, viewCounts(s.lattice, 4), false);
    const surface = Array.from(model.sides[0].surface!);
    const morph = new Morph();
    const a = morph.frame(model, 0.3)!;
    const buffer = a.sides[0].surface;
    const b = morph.frame(model, 0.7)!;
    expect(b).toBe(a);
    expect(b.sides[0].surface).toBe(buffer);
    expect(Array.from(model.sides[0].surface!)).toEqual(surface);
    expect(Array.from(s.lattice.displacements)).toEqual(before);
  });

  it('controlPoints: base + t·ΔP in one kept buffer', () => {
    const morph = new Morph();
    const base = Float64Array.from([0, 0, 1, 1]);
    const d = Float64Array.from([0.2, -0.4, 0, 1]);
    const p = morph.controlPoints(base, d, 0.5);
    expect(Array.from(p)).toEqual([0.1, -0.2, 1, 1.5]);
    expect(morph.controlPoints(base, d, 0)).toBe(p);
    expect(Array.from(p)).toEqual([0, 0, 1, 1]);
  });
});

describe('Store.setMorph', () => {
  it('is a view value: notifies `morph` only, refuses t outside [0, 1] naming the rule', () => {
    const s = store('fig-3-4');
    const seen: string[][] = [];
    s.subscribe((c) => seen.push([...c]));
    expect(s.morph).toBe(1);
    s.setMorph(0.5);
    expect(s.morph).toBe(0.5);
    expect(seen).toEqual([['morph']]);
    expect(s.undoDepth).toBe(0);
    expect(() => s.setMorph(1.5)).toThrow('morph t must be a number from 0 to 1, got 1.5');
    expect(() => s.setMorph(NaN)).toThrow(RangeError);
  });
});

describe('the play and step rules', () => {
  it('playing advances t by elapsed / MORPH_MS and stops at 1', () => {
    expect(morphAdvance(0, MORPH_MS / 4)).toBe(0.25);
    expect(morphAdvance(0.9, MORPH_MS)).toBe(1);
  });
  it('a reduced-motion press steps to the next multiple of MORPH_STEP, and from 1 back to 0', () => {
    expect(MORPH_STEP).toBe(0.25);
    expect(morphStep(0)).toBe(0.25);
    expect(morphStep(0.25)).toBe(0.5);
    expect(morphStep(0.3)).toBe(0.5);
    expect(morphStep(0.75)).toBe(1);
    expect(morphStep(1)).toBe(0);
  });
});
