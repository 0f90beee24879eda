/**
 * det J on a grid (src/core/check/jacobian-grid.ts), both summation orders, against finite differences, closed
 * forms and each other; the separable world form is the GPU Jacobian pass's f64 reference.
 */
import { describe, expect, it } from 'vitest';
import { createLattice, evaluateAtNormalised, frameDeterminant, jacobianAt, jacobianGrid, sampleAt, sampleJacobian, type JacobianSummation, type Lattice } from '../../../src/core';
import { randomLattice } from '../../util/random-lattice';

const SUMMATIONS: JacobianSummation[] = ['pointwise', 'separable'];

/**
 * det(∂X/∂x) at normalised parameters s by one-sided second-order differences of evaluateAtNormalised, taken towards
 * the inside of the span the evaluators use (U[k] ≤ u < U[k+1]: the right-hand derivative, left-hand at s = 1),
 * so that a C0 knot gives the same one-sided derivative.
 */
function finiteDifferenceJacobian(l: Lattice, s: number[]): number {
  const dim = l.dim;
  const cols: number[][] = [];
  const h = 1e-5;
  for (let a = 0; a < dim; a++) {
    const dir = s[a] >= 1 ? -1 : 1;
    const at = (k: number) => evaluateAtNormalised(l, s.map((v, b) => (b === a ? v + dir * k * h : v)));
    const [x0, x1, x2] = [at(0), at(1), at(2)];
    cols.push(Array.from(x0, (v, c) => (dir * (-3 * v + 4 * x1[c] - x2[c])) / (2 * h)));
  }
  const m = l.frame.axes;
  let det: number;
  let frame: number;
  if (dim === 2) {
    det = cols[0][0] * cols[1][1] - cols[1][0] * cols[0][1];
    frame = m[0] * m[3] - m[1] * m[2];
  } else {
    const [a, b, c] = cols;
    det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    frame = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  }
  return det / frame;
}

for (const summation of SUMMATIONS)
describe(`jacobianGrid, ${summation}, with respect to the world point`, () => {
  const worldGrid = (l: Lattice, counts: number[], out?: Float64Array | Float32Array) =>
    jacobianGrid(l, counts, { respectTo: 'world', summation, out });

  it('is 1 on the identity map (Greville placement, polynomial basis) in 2D and 3D', () => {
    for (const size of [[5, 4], [4, 5, 6]]) {
      const axes = size.map((_, a) => size.map((__, c) => (a === c ? 2 + a : 0.3)));
      const l = createLattice({ size, placement: 'greville', knots: 'uniform', frame: { origin: size.map(() => 1), axes } });
      const j = worldGrid(l, size.map(() => 7));
      for (const v of j) expect(v).toBeCloseTo(1, 12);
    }
  });

  it('is constant for an affine deformation: the determinant of the linear part', () => {
    const l = createLattice({ size: [4, 5], degree: [2, 3], placement: 'greville' });
    // X ↦ A X with A = [[1.5, 0.2], [-0.1, 0.8]]: det 1.22.
    for (let i = 0; i < l.base.length; i += 2) {
      const [x, y] = [l.base[i], l.base[i + 1]];
      l.displacements[i] = 1.5 * x + 0.2 * y - x;
      l.displacements[i + 1] = -0.1 * x + 0.8 * y - y;
    }
    for (const v of worldGrid(l, [9, 9])) expect(v).toBeCloseTo(1.22, 12);
  });

  it('matches finite differences on random lattices of every basis, 2D and 3D, at grid edges too', () => {
    for (let seed = 1; seed <= 60; seed++) {
      const l = randomLattice(seed);
      const counts = l.dim === 2 ? [5, 4] : [3, 4, 3];
      const j = worldGrid(l, counts);
      let o = 0;
      const nw = l.dim === 3 ? counts[2] : 1;
      let scale = 0;
      for (const v of j) scale = Math.max(scale, Math.abs(v));
      for (let a = 0; a < counts[0]; a++)
        for (let b = 0; b < counts[1]; b++)
          for (let c = 0; c < nw; c++) {
            const s = [sampleAt(a, counts[0]), sampleAt(b, counts[1]), sampleAt(c, nw)].slice(0, l.dim);
            // O(h²) differences (h = 1e-5) of an f64 map: 1e-6 of the largest |J|.
            expect(Math.abs(j[o++] - finiteDifferenceJacobian(l, s)), `seed ${seed} at ${s.join(',')}`).toBeLessThan(1e-6 * Math.max(1, scale));
          }
    }
  });

  it('NURBS with unit weights equals the B-spline', () => {
    const opts = { size: [5, 6], degree: [3, 2], knots: 'uniform' as const, displacements: Array.from({ length: 60 }, (_, i) => 0.2 * Math.sin(i)) };
    const b = worldGrid(createLattice(opts), [8, 9]);
    const n = worldGrid(createLattice({ ...opts, basis: 'nurbs' }), [8, 9]);
    for (let i = 0; i < b.length; i++) expect(n[i]).toBeCloseTo(b[i], 12);
  });

  it('writes into out and checks its size', () => {
    const l = createLattice({ size: [4, 4] });
    const out = new Float32Array(16);
    expect(worldGrid(l, [4, 4], out)).toBe(out);
    expect(() => worldGrid(l, [5, 4], out)).toThrow(/room for 20/);
  });
});

describe('jacobianGrid: the two summations, the two measures, the sampled report', () => {
  it('pointwise is jacobianAt at every sample, bit for bit; separable agrees to 1e-12 of the largest |det J|', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const l = randomLattice(seed);
      const counts = l.dim === 2 ? [6, 5] : [3, 4, 3];
      const pointwise = jacobianGrid(l, counts);
      const separable = jacobianGrid(l, counts, { summation: 'separable' });
      const nw = l.dim === 3 ? counts[2] : 1;
      let scale = 0;
      for (const v of pointwise) scale = Math.max(scale, Math.abs(v));
      let o = 0;
      for (let a = 0; a < counts[0]; a++)
        for (let b = 0; b < counts[1]; b++)
          for (let c = 0; c < nw; c++, o++) {
            const s = [sampleAt(a, counts[0]), sampleAt(b, counts[1]), sampleAt(c, nw)].slice(0, l.dim);
            expect(pointwise[o], `seed ${seed} at ${s.join(',')}`).toBe(jacobianAt(l, s).det);
            expect(Math.abs(separable[o] - pointwise[o])).toBeLessThanOrEqual(1e-12 * Math.max(1, scale));
          }
    }
  });

  it('world = parameters / det(frame)', () => {
    const l = randomLattice(7);
    const counts = l.size.map(() => 5);
    const p = jacobianGrid(l, counts);
    const w = jacobianGrid(l, counts, { respectTo: 'world' });
    const inv = 1 / frameDeterminant(l.frame);
    for (let i = 0; i < p.length; i++) expect(w[i]).toBe(p[i] * inv);
  });

  it('sampleJacobian reports the range of the pointwise grid', () => {
    const l = randomLattice(11);
    const counts = l.size.map((n) => 2 * n + 1);
    const r = sampleJacobian(l, { counts });
    const g = Array.from(jacobianGrid(l, counts));
    expect(r.min).toBe(Math.min(...g));
    expect(r.max).toBe(Math.max(...g));
    expect(r.samples).toBe(g.length);
  });

  it('refuses bad options naming the field', () => {
    const l = createLattice({ size: [4, 4] });
    expect(() => jacobianGrid(l, [4, 4], { summation: 'fast' as JacobianSummation })).toThrow(/summation must be one of pointwise, separable/);
    expect(() => jacobianGrid(l, [4, 4], { respectTo: 'frame' as 'world' })).toThrow(/respectTo must be parameters or world/);
    expect(() => jacobianGrid(l, [4])).toThrow(/grid must have 2 counts/);
  });
});
