import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import {
  basisRow,
  certifyJacobian,
  createLattice,
  evaluateAtNormalised,
  FfdError,
  frameDeterminant,
  jacobianAt,
  sampleJacobian,
  type CertifiedReport,
  type Lattice,
} from '../../../src/core';
import { evaluatePatch } from '../../../src/core/check/bernstein-patch';
import { jacobianDeterminantPatch } from '../../../src/core/check/jacobian-patch';
import { cellCounts } from '../../../src/core/check/lattice-cells';
import { extent, mulberry32, randomLattice } from '../../util/random-lattice';

const SEED = 20171103;
const seedArb = fc.integer({ min: 1, max: 2 ** 31 - 1 });

/** W(u) = Σ N_i(u) w_i (1 for polynomial lattices). */
function weightAt(l: Lattice, u: number[]): number {
  if (!l.weights) return 1;
  const row = basisRow({ ...l, weights: null }, u);
  return row.reduce((s, b, i) => s + b * l.weights![i], 0);
}

/**
 * det J just inside the box where the certified test found a fold (det J may jump across a knot line of a lattice
 * with reduced continuity, and the location is a corner of the box).
 */
function inside(l: Lattice, c: CertifiedReport): number {
  const u = c.location!.map((x, a) => x + 1e-9 * ((c.box!.lo[a] + c.box!.hi[a]) / 2 - x));
  return jacobianAt(l, u).det;
}

describe('the analytic Jacobian', () => {
  test.prop([seedArb], { seed: SEED, numRuns: 120 })('agrees with central finite differences for every basis, 2D and 3D', (seed) => {
    const l = randomLattice(seed);
    const rand = mulberry32(seed ^ 31);
    const h = 1e-6;
    const u = Array.from({ length: l.dim }, () => h + (1 - 2 * h) * rand());
    const J = jacobianAt(l, u);
    const P = evaluateAtNormalised(l, u);
    for (let c = 0; c < l.dim; c++) expect(Math.abs(J.point[c] - P[c])).toBeLessThan(1e-13 * extent(l));
    let scale = 1;
    for (const x of J.jacobian) scale = Math.max(scale, Math.abs(x));
    for (let a = 0; a < l.dim; a++) {
      const up = [...u], dn = [...u];
      up[a] += h;
      dn[a] -= h;
      const fp = evaluateAtNormalised(l, up), fm = evaluateAtNormalised(l, dn);
      for (let c = 0; c < l.dim; c++) {
        const fd = (fp[c] - fm[c]) / (2 * h);
        // A knot inside [u − h, u + h] makes the difference quotient meaningless; skip those rare cases.
        const k = l.knots[a], p = l.degree[a], n = l.size[a];
        const t = k[p] + u[a] * (k[n] - k[p]);
        const nearKnot = Array.from(k).some((x) => Math.abs(x - t) < 2 * h * (k[n] - k[p]));
        if (!nearKnot) expect(Math.abs(fd - J.jacobian[c * l.dim + a])).toBeLessThan(1e-6 * scale * extent(l));
      }
    }
  });
  it('identity (Greville) lattices: det J = det of the frame, constant, for B-spline, Bernstein, NURBS with equal weights, 2D and 3D', () => {
    const lattices = [
      createLattice({ size: [6, 5], degree: [3, 2], placement: 'greville', frame: { origin: [1, -2], axes: [[4, 1], [-1, 3]] } }),
      createLattice({ size: [4, 5], basis: 'bernstein', frame: { origin: [0, 0], axes: [[2, 0], [0.5, 3]] } }),
      createLattice({ size: [5, 5], basis: 'nurbs', weights: new Array(25).fill(3), placement: 'greville' }),
      createLattice({ size: [4, 5, 3], degree: [2, 3, 1], placement: 'greville', frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0.3, 1, 0], [0, 0.2, 4]] } }),
    ];
    for (const l of lattices) {
      const want = frameDeterminant(l.frame);
      const r = sampleJacobian(l, { density: 3 });
      expect(Math.abs(r.min - want)).toBeLessThan(1e-12 * Math.abs(want));
      expect(Math.abs(r.max - want)).toBeLessThan(1e-12 * Math.abs(want));
      expect(r.foldedSamples).toBe(0);
      const c = certifyJacobian(l);
      expect(c.verdict).toBe('proven-injective-locally');
      expect(c.globallyInjective).toBe(true);
    }
  });
  it('a left-handed frame is not "folded": the orientation is the frame determinant’s sign', () => {
    const l = createLattice({ size: [4, 4], frame: { origin: [0, 0], axes: [[0, 3], [3, 0]] } });
    const r = sampleJacobian(l);
    expect(r.orientation).toBe(-1);
    expect(r.max).toBeLessThan(0);
    expect(r.foldedSamples).toBe(0);
    expect(certifyJacobian(l).verdict).toBe('proven-injective-locally');
  });
  it('rejects bad parameters and grids', () => {
    const l = createLattice({ size: [4, 4] });
    expect(() => jacobianAt(l, [0.5, 2])).toThrow(/parameters\[1\] must be a number in \[0, 1\] \(got 2\)/);
    expect(() => sampleJacobian(l, { counts: [1, 5] })).toThrow(FfdError);
    expect(() => sampleJacobian(l, { density: 0 })).toThrow(/density\[u\]/);
  });
});

describe('folded lattices', () => {
  it('bilinear: a control point pushed past its neighbour folds; sampled cells and the certified location agree', () => {
    const l = createLattice({ size: [3, 3], degree: 1 });
    l.displacements[(1 * 3 + 1) * 2] = 1.5; // [1,1] from (1,1) to (2.5,1), past [2,1] = (2,1)
    const s = sampleJacobian(l, { density: 8 });
    expect(s.foldedSamples).toBeGreaterThan(0);
    expect(s.foldedFraction).toBeCloseTo(s.foldedSamples / s.samples, 15);
    expect(s.foldedCells).toBeGreaterThan(0);
    expect(s.foldedCells).toBeLessThan(s.cells);
    expect(s.min).toBeLessThan(0);
    for (const loc of s.locations) expect(jacobianAt(l, loc.params).det).toBeLessThanOrEqual(0);
    // x = 2u + 1.5·φ(u, v), φ the hat function of [1,1]: on u > ½ x_u = 2 − 1.5·2·(hat in v) < 0 near v = ½.
    expect(jacobianAt(l, [0.75, 0.5]).det).toBeCloseTo((2 - 3) * 2, 12);
    const c = certifyJacobian(l);
    expect(c.verdict).toBe('folded');
    expect(inside(l, c)).toBeLessThanOrEqual(0);
    expect(c.value).toBeCloseTo(inside(l, c), 6);
  });
  it('cubic Bernstein: [1,1] moved by (8, 0) folds; by (5, 0) it does not (det = 3(3 + δ B₁′(u)B₁(v)) ≥ 3(3 − 4δ/9))', () => {
    const make = (d: number) => createLattice({ size: [4, 4], basis: 'bernstein', displacements: Array.from({ length: 32 }, (_, i) => (i === 10 ? d : 0)) });
    const bad = make(8);
    expect(sampleJacobian(bad).foldedSamples).toBeGreaterThan(0);
    expect(certifyJacobian(bad).verdict).toBe('folded');
    const ok = make(5);
    expect(sampleJacobian(ok).min).toBeCloseTo(3 * (3 - (4 * 5) / 9), 2);
    expect(certifyJacobian(ok).verdict).toBe('proven-injective-locally');
    // Bézier coefficients alone are inconclusive here: without subdivision the answer is "undecided".
    const zero = certifyJacobian(ok, { maxSubdivisions: 0 });
    expect(zero.verdict).toBe('undecided');
    expect(zero.claim).toMatch(/undecided after 0 subdivisions/);
  });
  it('det J = 0 at a corner (a control point moved onto its neighbour) is reported as degenerate, value 0', () => {
    const l = createLattice({ size: [2, 2], degree: 1 });
    l.displacements[0] = 1; // [0,0] onto [1,0]: x_u = 0 at u = v = 0
    const c = certifyJacobian(l);
    expect(c.verdict).toBe('folded');
    expect(c.location).toEqual([0, 0]);
    expect(c.value).toBe(0);
    expect(c.claim).toMatch(/det J = 0 \(within rounding\) at parameters \(0, 0\): the map degenerates there/);
    expect(jacobianAt(l, [0, 0]).det).toBe(0);
    expect(jacobianAt(l, [0.5, 0.5]).det).toBeGreaterThan(0);
  });
  it('3D: a Bernstein 4×4×4 lattice with a crossed control point folds, the identity is proven', () => {
    const id = createLattice({ size: [4, 4, 4], basis: 'bernstein' });
    expect(certifyJacobian(id)).toMatchObject({ verdict: 'proven-injective-locally', degree: [8, 8, 8], globallyInjective: true });
    const bad = createLattice({ size: [4, 4, 4], basis: 'bernstein' });
    bad.displacements[((1 * 4 + 1) * 4 + 1) * 3] = 30; // x_u = 3 + 30·B₁′(u)B₁(v)B₁(w) ≥ 3 − 30·16/81 < 0
    expect(sampleJacobian(bad, { density: 2 }).foldedSamples).toBeGreaterThan(0);
    const c = certifyJacobian(bad);
    expect(c.verdict).toBe('folded');
    expect(inside(bad, c)).toBeLessThanOrEqual(0);
  });
});

describe('the certified test', () => {
  test.prop([seedArb], { seed: SEED + 1, numRuns: 60 })(
    'the Bernstein form of det J equals det J (NURBS: W^(dim+1)·det J) inside every cell, for every basis, 2D and 3D',
    (seed) => {
      const l = randomLattice(seed, { maxSize: 5 });
      const rand = mulberry32(seed ^ 99);
      const counts = cellCounts(l);
      const cell = counts.map((c) => Math.floor(rand() * c));
      const { patch, lo, hi } = jacobianDeterminantPatch(l, cell);
      expect(patch.d.slice(0, l.dim)).toEqual(l.degree.map((p) => (l.weights ? l.dim + 1 : l.dim) * p - 1));
      for (let t = 0; t < 3; t++) {
        const s = [rand(), rand(), rand()];
        const u = lo.map((x, a) => x + s[a] * (hi[a] - x));
        const want = jacobianAt(l, u).det * weightAt(l, u) ** (l.dim + 1);
        const got = evaluatePatch(patch, s[0], s[1], l.dim === 3 ? s[2] : 0);
        expect(Math.abs(got - want)).toBeLessThan(1e-9 * Math.max(1, Math.abs(want), patch.m.reduce((a, b) => Math.max(a, b), 0)));
      }
    },
  );
  test.prop([seedArb], { seed: SEED + 2, numRuns: 60 })('certified and sampled verdicts never contradict each other', (seed) => {
    const l = randomLattice(seed, { maxSize: 5 });
    for (let i = 0; i < l.displacements.length; i++) l.displacements[i] *= seed % 3 === 0 ? 0.1 : 1;
    const s = sampleJacobian(l, { density: 4 });
    const c = certifyJacobian(l, { maxSubdivisions: 5 });
    if (c.verdict === 'proven-injective-locally') {
      expect(s.foldedSamples).toBe(0);
      expect(s.min * s.orientation).toBeGreaterThan(0);
    }
    if (s.foldedSamples > 0) expect(c.verdict).toBe('folded');
    if (c.verdict === 'folded') {
      const d = inside(l, c) * s.orientation;
      expect(d).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(s.max)));
    }
  });
  it('global injectivity needs the boundary undeformed: interior move yes, border move no, uniform knots count 3 layers', () => {
    const inner = createLattice({ size: [5, 5] });
    inner.displacements[(2 * 5 + 2) * 2] = 0.3;
    const a = certifyJacobian(inner);
    expect(a.verdict).toBe('proven-injective-locally');
    expect(a.globallyInjective).toBe(true);
    expect(a.claim).toMatch(/globally injective/);
    const border = createLattice({ size: [5, 5] });
    border.displacements[(0 * 5 + 2) * 2 + 1] = 0.1;
    const b = certifyJacobian(border);
    expect(b.verdict).toBe('proven-injective-locally');
    expect(b.globallyInjective).toBe(false);
    expect(b.claim).toMatch(/locally injective.*shape the domain boundary/);
    const uniform = createLattice({ size: [7, 7], knots: 'uniform' });
    uniform.displacements[(1 * 7 + 3) * 2] = 0.1; // second layer: still shapes the boundary of a uniform cubic domain
    expect(certifyJacobian(uniform).globallyInjective).toBe(false);
    const centre = createLattice({ size: [7, 7], knots: 'uniform' });
    centre.displacements[(3 * 7 + 3) * 2] = 0.1;
    expect(certifyJacobian(centre).globallyInjective).toBe(true);
  });
  it('rejects bad options and cells', () => {
    const l = createLattice({ size: [5, 5] });
    expect(() => certifyJacobian(l, { maxSubdivisions: -1 })).toThrow(/maxSubdivisions/);
    expect(() => jacobianDeterminantPatch(l, [2, 0])).toThrow(/cell\[0\] must be an integer from 0 to 1/);
  });
});
