/**
 * NURBS weights are scale-invariant: all weights 1e-110, 1e±300 or 1e308 give the B-spline scene's values and
 * verdicts; a ratio no double can carry is refused; and a mirrored lattice is injective, not "folded".
 */
import { describe, expect, it } from 'vitest';
import {
  certifyJacobian,
  checkInjectivity,
  createLattice,
  evaluateGrid,
  FfdError,
  MAX_WEIGHT_RATIO,
  sampleJacobian,
  solveDirectManipulation,
  type Lattice,
} from '../../../src/core';

const moved = (l: Lattice, k: number, d: [number, number]) => {
  l.displacements[k * 2] += d[0];
  l.displacements[k * 2 + 1] += d[1];
  return l;
};
const scene = (weights?: number) =>
  moved(moved(createLattice({ size: [4, 4], ...(weights === undefined ? {} : { basis: 'nurbs' as const, weights: new Array(16).fill(weights) }) }), 5, [0.3, 0.2]), 10, [-0.2, 0.1]);
/** Control points [1;1] and [2;1] moved 5 across each other: det J < 0 near them. */
const folded = (weights?: number) => moved(moved(scene(weights), 5, [5, 0]), 9, [-5, 0]);

describe('extreme weights', () => {
  const spline = scene();
  const ref = checkInjectivity(spline, { density: 4 });
  it('the B-spline scene is proven injective, the crossed one folded', () => {
    expect(ref.certified.verdict).toBe('proven-injective-locally');
    expect(certifyJacobian(folded()).verdict).toBe('folded');
  });
  for (const w of [1e-110, 1e-300, 1e300, 1e308, 5e-324]) {
    it(`weights all ${w}: the same surface, det J and certified verdict as the B-spline scene`, () => {
      const l = scene(w);
      const a = evaluateGrid(spline, [7, 7]);
      const b = evaluateGrid(l, [7, 7]);
      for (let i = 0; i < a.length; i++) expect(Math.abs(b[i] - a[i])).toBeLessThan(1e-14);
      const r = checkInjectivity(l, { density: 4 });
      expect(r.jacobian.foldedSamples).toBe(0);
      expect(Math.abs(r.jacobian.min - ref.jacobian.min)).toBeLessThan(1e-12 * ref.jacobian.min);
      expect(r.certified.verdict).toBe('proven-injective-locally');
      const f = certifyJacobian(folded(w));
      expect(f.verdict).toBe('folded');
      expect(Number.isFinite(f.value)).toBe(true);
      expect(f.value!).toBeLessThanOrEqual(0);
      expect(f.value!).toBeCloseTo(certifyJacobian(folded()).value!, 9);
      const dm = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.1, 0] }]);
      expect(dm.residual).toBeLessThan(1e-12);
    });
  }
  it('mixed weights: scaling them all changes nothing but rounding', () => {
    const weights = Array.from({ length: 16 }, (_, i) => 0.5 + (i % 5) * 0.7);
    const a = moved(createLattice({ size: [4, 4], basis: 'nurbs', weights }), 5, [0.3, 0.2]);
    const b = moved(createLattice({ size: [4, 4], basis: 'nurbs', weights: weights.map((w) => w * 1e-250) }), 5, [0.3, 0.2]);
    const ga = evaluateGrid(a, [9, 9]), gb = evaluateGrid(b, [9, 9]);
    for (let i = 0; i < ga.length; i++) expect(Math.abs(gb[i] - ga[i])).toBeLessThan(1e-14);
    expect(certifyJacobian(b).verdict).toBe(certifyJacobian(a).verdict);
    expect(sampleJacobian(b).min).toBeCloseTo(sampleJacobian(a).min, 12);
  });
  it(`a largest-to-smallest ratio above ${MAX_WEIGHT_RATIO} is refused`, () => {
    const weights = new Array(16).fill(1);
    weights[3] = 1e-60;
    expect(() => createLattice({ size: [4, 4], basis: 'nurbs', weights })).toThrow(FfdError);
    expect(() => createLattice({ size: [4, 4], basis: 'nurbs', weights })).toThrow(/^weights must have a largest-to-smallest ratio of at most 1e\+50/);
    weights[3] = 1e-49;
    expect(createLattice({ size: [4, 4], basis: 'nurbs', weights }).weights![3]).toBe(1e-49);
  });
});

describe('orientation', () => {
  it('a mirrored explicit-points lattice is one-to-one: orientation −1 against the frame, nothing folded', () => {
    const points: number[][] = [];
    for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) points.push([3 - i, j]);
    const l = createLattice({ size: [4, 4], points });
    const s = sampleJacobian(l);
    expect(s.orientation).toBe(-1);
    expect(s.frameOrientation).toBe(1);
    expect(s.foldedSamples).toBe(0);
    expect(s.foldedFraction).toBe(0);
    expect(s.max).toBeLessThan(0);
    expect(certifyJacobian(l).verdict).toBe('proven-injective-locally');
  });
  it('a placed lattice keeps the frame orientation: a fold through the centre is still the fold', () => {
    const l = moved(createLattice({ size: [3, 3], degree: 1 }), 4, [1.5, 0]);
    const s = sampleJacobian(l);
    expect(s.orientation).toBe(1);
    expect(s.foldedSamples).toBeGreaterThan(0);
    expect(certifyJacobian(l).verdict).toBe('folded');
  });
});
