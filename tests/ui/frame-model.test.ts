/** The frame model (src/ui/editor/compute/frame-model.ts): what each pane shows, against the core evaluators directly. */
import { describe, expect, it } from 'vitest';
import { controlIndex, createLattice, evaluateGrid, gridCounts } from '../../src/core';
import { computeFrame, EXACT_DISPLACEMENT_POINTS, MAX_REFERENCE_POINTS, viewCounts, type GridOverride } from '../../src/ui/editor/compute/frame-model';
import { presetById } from '../../src/ui/state/presets';
import { Store } from '../../src/ui/state/store';
import { MAX_GRID_AXIS } from '../../src/ui/state/view';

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

describe('viewCounts', () => {
  it('gives the thesis density: (size − 1)·h + 1 samples per axis', () => {
    const s = store('fig-3-8'); // 10×12
    expect(viewCounts(s.lattice, 4)).toEqual([37, 45]);
    expect(viewCounts(s.lattice, 1)).toEqual([10, 12]);
  });

  it('refuses a density whose grid the page cannot draw, naming the axis and the limit', () => {
    const s = store('fig-3-8');
    const h = Math.ceil(MAX_GRID_AXIS / 9) + 1; // u: 9·h + 1 > 2049
    expect(() => viewCounts(s.lattice, h)).toThrow(new RegExp(`density.*gives ${9 * h + 1} samples along u; at most ${MAX_GRID_AXIS} per axis`));
  });
});

describe('computeFrame', () => {
  it('Compare mode: de Boor and Bernstein sides equal the core evaluators; their difference is round-off', () => {
    const s = store('table-3-1');
    const counts = viewCounts(s.lattice, s.view.density);
    expect(counts).toEqual([7, 7]);
    const f = computeFrame(s, counts, false);
    expect(f.sides.map((x) => x.key)).toEqual(['deboor', 'bernstein']);
    const [a, b] = f.sides;
    expect(Array.from(a.surface!)).toEqual(Array.from(evaluateGrid(s.lattice, counts, { method: 'deboor' })));
    expect(Array.from(b.surface!)).toEqual(Array.from(evaluateGrid(s.lattice, counts, { method: 'bernstein' })));
    // Small grids: the displacements are Σ N ΔP itself (what `ffd eval --output displacements` prints).
    expect(counts[0] * counts[1]).toBeLessThanOrEqual(EXACT_DISPLACEMENT_POINTS);
    expect(Array.from(a.displacement!)).toEqual(Array.from(evaluateGrid(s.lattice, counts, { method: 'deboor', output: 'displacement' })));
    expect(f.difference!.max).toBeLessThan(1e-14);
    expect(f.folds).toBeNull();
    // The thesis's cell [1;1] of table 3.1 is 0.11;0.07.
    const o = (1 * 7 + 1) * 2;
    expect([a.displacement![o], a.displacement![o + 1]].map((x) => Math.round(x * 100) / 100)).toEqual([0.11, 0.07]);
  });

  it('a Bernstein side on a lattice that is not Bézier reads the same control points as a Bézier lattice of degree size − 1', () => {
    const s = store('fig-3-3');
    const moved = createLattice({ size: [6, 8] });
    moved.displacements[2 * controlIndex(moved, 2, 3)] = 0.5;
    moved.displacements[2 * controlIndex(moved, 4, 6) + 1] = -0.4;
    s.replaceLattice(moved);
    s.setView((v) => {
      v.mode = 'compare';
      v.compare.left = 'bernstein';
      v.compare.right = 'deboor';
    });
    const counts = viewCounts(s.lattice, 2);
    const f = computeFrame(s, counts, false);
    const [b, d] = f.sides;
    expect(b.error).toBeNull();
    expect(b.label).toBe('Bernstein as a Bézier lattice of degree 5×7');
    expect(d.label).toBe('de Boor');
    const bezier = createLattice({ size: [6, 8], basis: 'bernstein', points: moved.base, displacements: moved.displacements });
    expect(Array.from(b.surface!)).toEqual(Array.from(evaluateGrid(bezier, counts, { method: 'bernstein' })));
    // The Bézier patch of the same control points is another surface: the difference says how far apart.
    expect(f.difference!.max).toBeGreaterThan(1e-3);
    // A NURBS scene keeps its weights: a rational Bézier patch, equal to de Boor on that rational Bézier lattice.
    const w = Array.from({ length: 48 }, (_, k) => 1 + (k % 3) / 2);
    s.replaceLattice(createLattice({ size: [6, 8], basis: 'nurbs', points: moved.base, displacements: moved.displacements, weights: w }));
    const g = computeFrame(s, counts, false);
    const rational = createLattice({ size: [6, 8], basis: 'nurbs', degree: [5, 7], points: moved.base, displacements: moved.displacements, weights: w });
    expect(g.sides[0].label).toBe('Bernstein as a Bézier lattice of degree 5×7');
    expect(maxAbsDiff(g.sides[0].surface!, evaluateGrid(rational, counts, { method: 'deboor' }))).toBeLessThan(1e-12);
    // On a Bézier lattice it is the scene itself, and says nothing more.
    const t = store('table-3-1');
    t.setView((v) => (v.compare.left = 'bernstein'));
    expect(computeFrame(t, viewCounts(t.lattice, 2), false).sides[0].label).toBe('Bernstein');
  });

  it('a Bernstein side beyond the largest Bézier degree says so and names the ways forward', () => {
    const s = store('fig-3-8'); // 10×12: degree 11 along v
    s.setView((v) => {
      v.mode = 'compare';
      v.compare.left = 'bernstein';
    });
    const f = computeFrame(s, viewCounts(s.lattice, 2), false);
    expect(f.sides[0].surface).toBeNull();
    expect(f.sides[0].label).toBe('Bernstein');
    expect(f.sides[0].error).toBe(
      'Bernstein side reads the control points as one Bézier patch of degree size − 1, at most 10 per axis (size 12 along v); pick de Boor or separable for this side, or a size of at most 11 per axis (got "10×12")',
    );
    expect(f.differenceNote).toBe('one side has no surface');
  });

  it('Lattice mode on a large grid: displacement = deformed − undeformed, folds when asked', () => {
    const s = store('fig-3-8');
    const counts = viewCounts(s.lattice, 16); // 145×177
    expect(counts[0] * counts[1]).toBeGreaterThan(EXACT_DISPLACEMENT_POINTS);
    const f = computeFrame(s, counts, true);
    expect(f.sides).toHaveLength(1);
    const side = f.sides[0];
    expect(side.key).toBe('deboor');
    const exact = evaluateGrid(s.lattice, counts, { method: 'fast', output: 'displacement' });
    expect(maxAbsDiff(side.displacement!, exact)).toBeLessThan(1e-13);
    expect(f.folds).not.toBeNull();
    expect(f.folds!.folded).toBe(0);
    expect(f.folds!.min).toBeGreaterThan(0);
  });

  it('a folded lattice has folded det J samples', () => {
    const s = store('fig-3-2');
    s.setView((v) => (v.mode = 'lattice'));
    s.edit(() => {
      const o = controlIndex(s.lattice, 1, 1) * 2;
      s.lattice.displacements[o] = -2.5; // [1;1] to x = −1.5, past the border column: ∂x/∂u < 0 at u = 0
    });
    const f = computeFrame(s, gridCounts(s.lattice, 8), true);
    expect(f.folds!.folded).toBeGreaterThan(0);
    expect(f.folds!.min).toBeLessThanOrEqual(0);
  });

  it('a GPU grid stands in for the primary side (key webgpu), the scene lattice kept for the table', () => {
    const s = store('fig-3-8');
    const counts = [3, 3];
    const zeros = () => new Float32Array(18);
    const override: GridOverride = { surface: zeros(), ghost: zeros(), displacement: zeros(), evalMs: 1.5, label: 'WebGPU (f32)', detail: 'test' };
    const f = computeFrame(s, counts, false, override);
    expect(f.sides[0].key).toBe('webgpu');
    expect(f.sides[0].surface).toBe(override.surface);
    expect(f.sides[0].lattice).toBe(s.lattice);
    expect(f.sides[0].evalMs).toBe(1.5);
  });

  it('the difference layer: against de Boor up to its limit, and says why otherwise', () => {
    const s = store('fig-3-8');
    s.setView((v) => {
      v.method = 'fast';
      v.layers.heat = 'difference';
    });
    const small = computeFrame(s, viewCounts(s.lattice, 4), false);
    expect(small.difference!.max).toBeLessThan(1e-13);
    const big = [1001, 1001];
    expect(big[0] * big[1]).toBeGreaterThan(MAX_REFERENCE_POINTS);
    const f = computeFrame(s, big, false);
    expect(f.difference).toBeNull();
    expect(f.differenceNote).toMatch(/de Boor reference is computed up to 200,000 samples \(this grid has 1,002,001\)/);
    s.setView((v) => (v.method = 'deboor'));
    expect(computeFrame(s, viewCounts(s.lattice, 2), false).differenceNote).toMatch(/the evaluator is de Boor itself/);
  });
});
