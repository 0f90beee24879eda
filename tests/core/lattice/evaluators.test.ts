import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import {
  bernstein,
  controlIndex,
  coxDeBoor,
  controlMultiIndex,
  createLattice,
  evaluateGrid,
  evaluateAtNormalised,
  gridCounts,
  localToWorld,
  sampleAt,
  type Lattice,
} from '../../../src/core';
import { extent, maxAbsDiff, randomLattice } from '../../util/random-lattice';

const SEED = 20170525;
const smallCounts = (l: Lattice) => (l.dim === 2 ? [9, 7] : [5, 4, 6]);

describe('index layout', () => {
  it('controlIndex and controlMultiIndex are inverse, first axis slowest', () => {
    const l2 = { size: [3, 5] };
    expect(controlIndex(l2, 2, 4)).toBe(14);
    expect(controlMultiIndex(l2, 14)).toEqual([2, 4]);
    const l3 = { size: [3, 4, 5] };
    expect(controlIndex(l3, 1, 2, 3)).toBe((1 * 4 + 2) * 5 + 3);
    for (let i = 0; i < 60; i++) expect(controlIndex(l3, ...(controlMultiIndex(l3, i) as [number, number, number]))).toBe(i);
  });
  it('grid output point (a, b) sits at (a * n_v + b) * dim', () => {
    const lat = createLattice({ size: [4, 4], placement: 'greville' });
    const pos = evaluateGrid(lat, [5, 3]);
    // Identity map on a 0..3 square: point (a, b) = (3a/4, 3b/2).
    for (let a = 0; a < 5; a++)
      for (let b = 0; b < 3; b++) {
        expect(pos[(a * 3 + b) * 2]).toBeCloseTo((3 * a) / 4, 14);
        expect(pos[(a * 3 + b) * 2 + 1]).toBeCloseTo((3 * b) / 2, 14);
      }
  });
});

describe('all evaluators agree', () => {
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED, numRuns: 120 })(
    'deboor ≡ fast ≡ pointwise on random lattices (every basis, degree, knots, 2D and 3D)',
    (seed) => {
      const lat = randomLattice(seed);
      const counts = smallCounts(lat);
      const ref = evaluateGrid(lat, counts, { method: 'deboor' });
      const tol = 1e-12 * extent(lat);
      expect(maxAbsDiff(evaluateGrid(lat, counts, { method: 'fast' }), ref)).toBeLessThan(tol);
      expect(maxAbsDiff(evaluateGrid(lat, counts, { method: 'pointwise' }), ref)).toBeLessThan(tol);
      for (const output of ['undeformed', 'displacement'] as const) {
        const r = evaluateGrid(lat, counts, { method: 'deboor', output });
        expect(maxAbsDiff(evaluateGrid(lat, counts, { method: 'fast', output }), r)).toBeLessThan(tol);
      }
    },
  );

  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED + 1, numRuns: 60 })(
    'bernstein tables ≡ de Boor on Bézier lattices (size = degree + 1), rational included',
    (seed) => {
      const lat = randomLattice(seed, { basis: seed % 2 ? 'bernstein' : 'nurbs', maxSize: 6 });
      if (lat.basis === 'nurbs' && lat.knotKind !== 'clamped') return;
      if (lat.size.some((n, a) => n !== lat.degree[a] + 1)) return;
      const counts = smallCounts(lat);
      const ref = evaluateGrid(lat, counts, { method: 'deboor' });
      expect(maxAbsDiff(evaluateGrid(lat, counts, { method: 'bernstein' }), ref)).toBeLessThan(1e-12 * extent(lat));
    },
  );

  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED + 2, numRuns: 60 })(
    'displacement output = deformed − undeformed',
    (seed) => {
      const lat = randomLattice(seed);
      const c = smallCounts(lat);
      const def = evaluateGrid(lat, c, { method: 'fast' });
      const und = evaluateGrid(lat, c, { method: 'fast', output: 'undeformed' });
      const dis = evaluateGrid(lat, c, { method: 'fast', output: 'displacement' });
      const diff = def.map((v, i) => v - und[i]);
      expect(maxAbsDiff(diff, dis)).toBeLessThan(1e-12 * extent(lat));
    },
  );

  it('writes into a caller Float32Array and returns it', () => {
    const lat = randomLattice(7, { dim: 2, basis: 'bspline' });
    const out = new Float32Array(9 * 7 * 2);
    const r = evaluateGrid(lat, [9, 7], { method: 'fast', out });
    expect(r).toBe(out);
    const ref = evaluateGrid(lat, [9, 7], { method: 'deboor' });
    expect(maxAbsDiff(out, ref)).toBeLessThan(1e-6 * extent(lat));
  });
});

describe('identity lattices map every point to itself', () => {
  const check = (lat: Lattice) => {
    const counts = smallCounts(lat);
    for (const method of ['deboor', 'fast', 'pointwise'] as const) {
      const pos = evaluateGrid(lat, counts, { method, output: 'undeformed' });
      const local = new Float64Array(3);
      const expected = new Float64Array(lat.dim);
      let i = 0;
      for (let a = 0; a < counts[0]; a++)
        for (let b = 0; b < counts[1]; b++)
          for (let c = 0; c < (lat.dim === 3 ? counts[2] : 1); c++, i++) {
            local[0] = sampleAt(a, counts[0]);
            local[1] = sampleAt(b, counts[1]);
            local[2] = lat.dim === 3 ? sampleAt(c, counts[2]) : 0;
            localToWorld(lat.frame, local, 0, expected, 0);
            for (let k = 0; k < lat.dim; k++) expect(Math.abs(pos[i * lat.dim + k] - expected[k])).toBeLessThan(1e-12 * extent(lat));
          }
    }
  };
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED + 3, numRuns: 60 })(
    'Greville placement, any polynomial B-spline knots (clamped, uniform, explicit), 2D and 3D',
    (seed) => {
      const base = randomLattice(seed, { basis: 'bspline' });
      check(
        createLattice({
          dim: base.dim,
          size: base.size,
          degree: base.degree,
          knots: base.knotKind === 'explicit' ? base.knots : base.knotKind,
          frame: { origin: base.frame.origin, axes: Array.from({ length: base.dim }, (_, a) => base.frame.axes.subarray(a * base.dim, (a + 1) * base.dim)) },
          placement: 'greville',
        }),
      );
    },
  );
  it('Bernstein lattice on the grid (linear precision of Bernstein, Sederberg–Parry)', () => {
    check(createLattice({ size: [4, 4], basis: 'bernstein' }));
    check(createLattice({ size: [3, 6, 2], basis: 'bernstein', frame: { origin: [1, 2, 3], axes: [[2, 0.5, 0], [0.3, 3, 0.2], [0.1, 0.2, 1.5]] } }));
  });
  it('uniform cubic B-spline (Lee et al.) with Greville placement: control points extend one spacing beyond the frame', () => {
    const lat = createLattice({ size: [7, 7], knots: 'uniform', placement: 'greville', frame: { origin: [0, 0], axes: [[4, 0], [0, 4]] } });
    expect(lat.base[0]).toBeCloseTo(-1, 14); // index −1 of the thesis's [−1, m+1] numbering
    expect(lat.base[controlIndex(lat, 6, 6) * 2]).toBeCloseTo(5, 14);
    check(lat);
  });
  it('grid placement with clamped knots is not the identity: surface points bunch at the border (fig. 3.6)', () => {
    const lat = createLattice({ size: [8, 8] });
    const counts = gridCounts(lat, 1);
    const pos = evaluateGrid(lat, counts, { output: 'undeformed' });
    // Second sample of the first row: u = 0, v = 1/7; an identity map would put it at y = 1.
    const y = pos[1 * 2 + 1];
    let expected = 0;
    for (let j = 0; j < 8; j++) expected += j * coxDeBoor(lat.knots[1], j, 3, 1 / 7, 8);
    expect(y).toBeCloseTo(expected, 13);
    // The control points at j sit farther from the border than the Greville abscissae (7·1/15 for j = 1),
    // so the first samples are pushed inwards and spacing is uneven near the border.
    expect(y).toBeGreaterThan(1.5);
    const spacingBorder = pos[1 * 2 + 1] - pos[1];
    const spacingMiddle = pos[4 * 2 + 1] - pos[3 * 2 + 1];
    expect(spacingBorder / spacingMiddle).toBeGreaterThan(1.3);
  });
});

describe('special cases', () => {
  it('clamped B-spline with size = degree + 1 ≡ Bernstein basis', () => {
    const a = createLattice({ size: [5, 3], degree: [4, 2] });
    const b = createLattice({ size: [5, 3], basis: 'bernstein' });
    for (let i = 0; i < a.displacements.length; i++) a.displacements[i] = b.displacements[i] = Math.cos(i);
    expect(maxAbsDiff(evaluateGrid(a, [11, 9], { method: 'deboor' }), evaluateGrid(b, [11, 9], { method: 'bernstein' }))).toBeLessThan(1e-13);
  });
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED + 4, numRuns: 40 })('NURBS with unit weights ≡ B-spline', (seed) => {
    const b = randomLattice(seed, { basis: 'bspline' });
    const n = createLattice({
      dim: b.dim, size: b.size, degree: b.degree, basis: 'nurbs', knots: b.knotKind === 'explicit' ? b.knots : b.knotKind,
      points: b.base, displacements: b.displacements,
    });
    const c = smallCounts(b);
    expect(maxAbsDiff(evaluateGrid(n, c, { method: 'deboor' }), evaluateGrid(b, c, { method: 'deboor' }))).toBeLessThan(1e-12 * extent(b));
  });
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: SEED + 5, numRuns: 40 })('affine invariance: S(A·P + t) = A·S(P) + t', (seed) => {
    const lat = randomLattice(seed);
    const dim = lat.dim;
    const A = Array.from({ length: dim * dim }, (_, i) => Math.sin(seed + i) + (i % (dim + 1) === 0 ? 2 : 0));
    const t = Array.from({ length: dim }, (_, i) => Math.cos(seed * 3 + i) * 5);
    const apply = (src: ArrayLike<number>, off: number, out: Float64Array, o: number) => {
      for (let r = 0; r < dim; r++) {
        let v = t[r];
        for (let c = 0; c < dim; c++) v += A[r * dim + c] * src[off + c];
        out[o + r] = v;
      }
    };
    const moved = new Float64Array(lat.base.length);
    for (let i = 0; i < lat.base.length; i += dim) {
      const p = new Float64Array(dim);
      for (let c = 0; c < dim; c++) p[c] = lat.base[i + c] + lat.displacements[i + c];
      apply(p, 0, moved, i);
    }
    const img = createLattice({
      dim, size: lat.size, degree: lat.degree, basis: lat.basis, knots: lat.knotKind === 'explicit' ? lat.knots : lat.knotKind,
      weights: lat.weights ?? undefined, points: moved,
    });
    const c = smallCounts(lat);
    const s = evaluateGrid(lat, c, { method: 'fast' });
    const expected = new Float64Array(s.length);
    for (let i = 0; i < s.length; i += dim) apply(s, i, expected, i);
    expect(maxAbsDiff(evaluateGrid(img, c, { method: 'fast' }), expected)).toBeLessThan(1e-11 * extent(img));
  });
  it('the right end u = 1 evaluates on the last non-empty span (clamped: the corner control point)', () => {
    const lat = createLattice({ size: [6, 5], degree: [3, 2] });
    lat.displacements[controlIndex(lat, 5, 4) * 2] = 0.25;
    for (const method of ['deboor', 'fast', 'pointwise'] as const) {
      const pos = evaluateGrid(lat, [6, 5], { method });
      const last = (6 * 5 - 1) * 2;
      expect(pos[last]).toBe(5.25);
      expect(pos[last + 1]).toBe(4);
    }
    expect(Array.from(evaluateAtNormalised(lat, [1, 1]))).toEqual([5.25, 4]);
  });
  it('FFD1 4×4 cubic: the displacement of [1;1] spreads as Δ·B1(u)·B1(v) (Bézier patch)', () => {
    const lat = createLattice({ size: [4, 4] });
    lat.displacements[controlIndex(lat, 1, 1) * 2] = 0.3;
    lat.displacements[controlIndex(lat, 1, 1) * 2 + 1] = 0.4;
    const d = evaluateAtNormalised(lat, [0.25, 0.6], 'displacement');
    const w = bernstein(3, 1, 0.25) * bernstein(3, 1, 0.6);
    expect(d[0]).toBeCloseTo(0.3 * w, 15);
    expect(d[1]).toBeCloseTo(0.4 * w, 15);
  });
  it('rejects bad evaluation requests with the field, the value and the rule', () => {
    const lat = createLattice({ size: [6, 6] });
    expect(() => evaluateGrid(lat, [4, 4], { method: 'bernstein' })).toThrow(/method needs a Bézier lattice.*axis u has size 6 and degree 3.*"bernstein"/);
    expect(() => evaluateGrid(lat, [4], {})).toThrow(/grid must have 2 counts/);
    expect(() => evaluateGrid(lat, [4, 0], {})).toThrow(/grid\[v\] must be an integer of at least 1 \(got 0\)/);
    expect(() => evaluateGrid(lat, [4, 4], { method: 'magic' as never })).toThrow(/method must be one of deboor, bernstein, fast, pointwise \(got "magic"\)/);
    expect(() => evaluateGrid(lat, [4, 4], { out: new Float64Array(3) })).toThrow(/out must have room for 32 numbers \(got 3\)/);
    expect(() => gridCounts(lat, 0)).toThrow(/density\[u\] must be an integer from 1 to 4096 \(got 0\)/);
    expect(() => evaluateAtNormalised(lat, [0.5, 1.5])).toThrow(/parameters\[1\] must be a number in \[0, 1\] \(got 1.5\)/);
  });
});
