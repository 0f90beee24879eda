import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import {
  applyDirectManipulation,
  basisRow,
  bernstein,
  borderControlMask,
  boundaryControlMask,
  cloneLattice,
  controlCount,
  controlIndex,
  createLattice,
  evaluateAtNormalised,
  FfdError,
  pinMask,
  solveDirectManipulation,
  type Lattice,
  type ManipConstraint,
} from '../../../src/core';
import { matrix, multiply, pinv, type Matrix } from '../../../src/core/linalg/index';
import { extent, mulberry32, randomLattice } from '../../util/random-lattice';

const SEED = 20171031;
const seedArb = fc.integer({ min: 1, max: 2 ** 31 - 1 });

function pointAt(l: Lattice, at: ArrayLike<number>): Float64Array {
  return evaluateAtNormalised(l, at);
}

/** k constraints at well separated random parameters (a jittered grid, so that B is well conditioned). */
function randomConstraints(l: Lattice, rand: () => number, k: number, useTo: boolean): ManipConstraint[] {
  const out: ManipConstraint[] = [];
  const cells = 4;
  const used = new Set<string>();
  while (out.length < k) {
    const cellIdx = Array.from({ length: l.dim }, () => Math.floor(rand() * cells));
    const key = cellIdx.join(',');
    if (used.has(key)) continue;
    used.add(key);
    const at = cellIdx.map((c) => (c + 0.2 + 0.6 * rand()) / cells);
    const by = Array.from({ length: l.dim }, () => rand() - 0.5);
    if (useTo && out.length % 2 === 1) {
      const p = pointAt(l, at);
      out.push({ at, to: Array.from(p, (x, c) => x + by[c]) });
    } else out.push({ at, by });
  }
  return out;
}

describe('basisRow', () => {
  test.prop([seedArb], { seed: SEED, numRuns: 80 })('partition of unity and F(u) = Σ b_i(u) P_i for every basis, 2D and 3D', (seed) => {
    const l = randomLattice(seed);
    const rand = mulberry32(seed ^ 0x5bd1e995);
    const at = Array.from({ length: l.dim }, () => rand());
    const row = basisRow(l, at);
    const sum = row.reduce((a, b) => a + b, 0);
    expect(Math.abs(sum - 1)).toBeLessThan(1e-13);
    expect(Math.min(...row)).toBeGreaterThanOrEqual(0);
    const p = new Float64Array(l.dim);
    for (let i = 0; i < row.length; i++) for (let c = 0; c < l.dim; c++) p[c] += row[i] * (l.base[i * l.dim + c] + l.displacements[i * l.dim + c]);
    const q = pointAt(l, at);
    for (let c = 0; c < l.dim; c++) expect(Math.abs(p[c] - q[c])).toBeLessThan(1e-12 * extent(l));
  });
  it('rejects NaN and parameters outside [0, 1]', () => {
    const l = createLattice({ size: [4, 4] });
    expect(() => basisRow(l, [NaN, 0.5])).toThrow(FfdError);
    expect(() => basisRow(l, [0.5, 1.2])).toThrow(/parameters\[1\] must be a number in \[0, 1\] \(got 1.2\)/);
    expect(() => basisRow(l, [0.5])).toThrow(/must be 2 normalised parameters/);
  });
});

/** The random case of the property below: a lattice and k constraints drawn from the seed. */
function randomCase(seed: number, k: number, useTo: boolean): { l: Lattice; cons: ManipConstraint[] } {
  const l = randomLattice(seed);
  return { l, cons: randomConstraints(l, mulberry32(seed ^ 0x9e3779b9), k, useTo) };
}

const landArbs = [seedArb, fc.integer({ min: 1, max: 4 }), fc.boolean()] as const;
const LAND_RUNS = { seed: SEED + 1, numRuns: 150 };

describe('solveDirectManipulation: the constrained points land where asked', () => {
  test.prop([...landArbs], LAND_RUNS)(
    'random lattices (all bases, 2D and 3D), random constraints, "by" and "to": |F_new(u_c) − target_c| ≤ 1e-10',
    (seed, k, useTo) => {
      const { l, cons } = randomCase(seed, k, useTo);
      const before = cons.map((c) => pointAt(l, c.at));
      const targets = cons.map((c, i) => (c.to ? Float64Array.from(c.to) : before[i].map((x, a) => x + c.by![a])));
      const r = solveDirectManipulation(l, cons);
      expect(r.rank).toBeLessThanOrEqual(Math.min(k, r.unknowns));
      if (r.rank < k) return; // dependent constraints (e.g. degree 1 on few spans): checked in the conflict tests
      expect(r.exact).toBe(true);
      expect(r.conflicts).toEqual([]);
      const moved = cloneLattice(l);
      moved.displacements.set(r.displacements);
      const tol = 1e-10 * extent(moved);
      cons.forEach((c, i) => {
        const p = pointAt(moved, c.at);
        for (let a = 0; a < l.dim; a++) expect(Math.abs(p[a] - targets[i][a])).toBeLessThanOrEqual(tol);
      });
    },
  );
  it('most random cases had full row rank (the property above was not vacuous)', () => {
    // The same cases as the property (fc.sample draws them from the same seed).
    const cases = fc.sample(fc.tuple(...landArbs), LAND_RUNS);
    expect(cases.length).toBe(150);
    const fullRank = cases.filter(([seed, k, useTo]) => {
      const { l, cons } = randomCase(seed, k, useTo);
      return solveDirectManipulation(l, cons).rank === k;
    });
    expect(fullRank.length).toBeGreaterThan(120);
  });
  it('3D NURBS with non-unit weights hits its targets exactly (weights fixed ⇒ the map is linear in P)', () => {
    const l = createLattice({
      size: [4, 3, 5],
      degree: [3, 2, 2],
      basis: 'nurbs',
      weights: Array.from({ length: 60 }, (_, i) => 0.5 + (i % 7) * 0.25),
    });
    const cons = [
      { at: [0.2, 0.3, 0.4], by: [0.1, -0.2, 0.3] },
      { at: [0.8, 0.6, 0.1], to: [2.5, 1.2, 3.1] },
    ];
    applyDirectManipulation(l, cons);
    const p0 = pointAt(l, cons[1].at);
    expect(Array.from(p0).map((x) => +x.toFixed(12))).toEqual([2.5, 1.2, 3.1]);
  });
});

describe('one constraint is thesis eq. 3.14', () => {
  test.prop([fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })], {
    seed: SEED + 2,
    numRuns: 100,
  })('4×4 Bernstein: ΔP_ij = B_i(u)B_j(v) ΔQ / Σ_k Σ_l (B_k(u)B_l(v))²', (u, v, dx, dy) => {
    const l = createLattice({ size: [4, 4], basis: 'bernstein' });
    const r = solveDirectManipulation(l, [{ at: [u, v], by: [dx, dy] }]);
    let s = 0;
    for (let k = 0; k < 4; k++) for (let m = 0; m < 4; m++) s += (bernstein(3, k, u) * bernstein(3, m, v)) ** 2;
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        const b = bernstein(3, i, u) * bernstein(3, j, v);
        const o = (i * 4 + j) * 2;
        expect(Math.abs(r.delta[o] - (b * dx) / s)).toBeLessThan(1e-14);
        expect(Math.abs(r.delta[o + 1] - (b * dy) / s)).toBeLessThan(1e-14);
      }
    expect(r.rank).toBe(1);
  });
  test.prop([seedArb], { seed: SEED + 3, numRuns: 60 })('any lattice: ΔP_i = b_i ΔQ / ‖b‖² (B⁺ = Bᵀ/(BBᵀ))', (seed) => {
    const l = randomLattice(seed);
    const rand = mulberry32(seed);
    const at = Array.from({ length: l.dim }, () => rand());
    const by = Array.from({ length: l.dim }, () => rand() - 0.5);
    const b = basisRow(l, at);
    const bb = b.reduce((s, x) => s + x * x, 0);
    const r = solveDirectManipulation(l, [{ at, by }]);
    for (let i = 0; i < b.length; i++)
      for (let c = 0; c < l.dim; c++) expect(Math.abs(r.delta[i * l.dim + c] - (b[i] * by[c]) / bb)).toBeLessThan(1e-13);
  });
  it('the thesis FFD3 case: the centre of the 4×4 lattice moved by (0.3, 0.2) moves [1,1] by 0.3·B₁(½)²/Σ', () => {
    const l = createLattice({ size: [4, 4], basis: 'bernstein' });
    const r = applyDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.3, 0.2] }]);
    // B(½) = (1, 3, 3, 1)/8; Σ_k Σ_l (B_k B_l)² = (20/64)² ; B₁B₁ = 9/64 ⇒ ΔP_11 = 0.3 · (9/64)/(400/4096) = 0.432
    expect(r.delta[(1 * 4 + 1) * 2]).toBeCloseTo(0.432, 14);
    expect(r.delta[(1 * 4 + 1) * 2 + 1]).toBeCloseTo(0.288, 14);
    expect(r.delta[0]).toBeCloseTo((0.3 * (1 / 64)) / (400 / 4096), 14);
    expect(Array.from(pointAt(l, [0.5, 0.5])).map((x) => +x.toFixed(13))).toEqual([1.8, 1.7]);
  });
});

describe('minimum norm', () => {
  test.prop([seedArb, fc.integer({ min: 1, max: 3 })], { seed: SEED + 4, numRuns: 60 })(
    'no other solution of the same constraints has a smaller Frobenius norm (random null-space perturbations)',
    (seed, k) => {
      const l = randomLattice(seed);
      const rand = mulberry32(seed ^ 77);
      const cons = randomConstraints(l, rand, k, false);
      const r = solveDirectManipulation(l, cons);
      const N = controlCount(l);
      const B = matrix(k, N);
      cons.forEach((c, i) => B.data.set(basisRow(l, c.at), i * N));
      const X = matrix(N, l.dim, r.delta.slice());
      const P = multiply(pinv(B), B); // projector onto the row space
      const norm = (m: Matrix) => Math.sqrt(m.data.reduce((s, x) => s + x * x, 0));
      const base = norm(X);
      // ΔP lies in the row space of B: (I − B⁺B)ΔP = 0.
      const PX = multiply(P, X);
      for (let i = 0; i < X.data.length; i++) expect(Math.abs(PX.data[i] - X.data[i])).toBeLessThan(1e-10 * Math.max(1, base));
      for (let trial = 0; trial < 5; trial++) {
        const W = matrix(N, l.dim, Array.from({ length: N * l.dim }, () => rand() - 0.5));
        const PW = multiply(P, W);
        const Y = matrix(N, l.dim, X.data.map((x, i) => x + W.data[i] - PW.data[i]));
        // Y solves the same system …
        const BX = multiply(B, X), BY = multiply(B, Y);
        for (let i = 0; i < BX.data.length; i++) expect(Math.abs(BX.data[i] - BY.data[i])).toBeLessThan(1e-10 * Math.max(1, base));
        // … and is not shorter.
        expect(norm(Y)).toBeGreaterThanOrEqual(base * (1 - 1e-12));
      }
    },
  );
});

describe('pinned control points', () => {
  test.prop([seedArb, fc.constantFrom<'border' | 'boundary' | 'list'>('border', 'boundary', 'list')], { seed: SEED + 5, numRuns: 60 })(
    'pinned points do not move; the rest still meets the constraints when the system stays full rank',
    (seed, kind) => {
      const l = randomLattice(seed, { maxSize: 7 });
      const rand = mulberry32(seed ^ 4242);
      const N = controlCount(l);
      const list = Array.from({ length: Math.floor(N / 3) }, () => Math.floor(rand() * N));
      const pin = kind === 'list' ? list : kind;
      const mask = pinMask(l, pin);
      if (mask.every((m) => m === 1)) return;
      const cons = randomConstraints(l, rand, 2, false);
      const r = solveDirectManipulation(l, cons, { pin });
      for (let i = 0; i < N; i++) if (mask[i]) for (let c = 0; c < l.dim; c++) expect(r.delta[i * l.dim + c]).toBe(0);
      expect(r.pinned).toBe(mask.reduce((a, b) => a + b, 0));
      if (r.rank === 2) {
        expect(r.exact).toBe(true);
        expect(r.residual).toBeLessThan(1e-10);
      } else expect(r.exact || r.conflicts.length > 0).toBe(true);
    },
  );
  it('border and boundary sets: clamped = the outer layer; uniform cubic = three layers per side', () => {
    const clamped = createLattice({ size: [5, 6] });
    const b = borderControlMask(clamped);
    expect(b.reduce((x, y) => x + y, 0)).toBe(5 * 6 - 3 * 4);
    expect(Array.from(boundaryControlMask(clamped))).toEqual(Array.from(b));
    const uniform = createLattice({ size: [7, 7], knots: 'uniform' });
    const u = boundaryControlMask(uniform);
    expect(u.reduce((x, y) => x + y, 0)).toBe(48);
    expect(u[controlIndex(uniform, 3, 3)]).toBe(0);
  });
  it('boundaryControlMask in 3D: the border for clamped knots, three layers per side for uniform cubic knots', () => {
    const clamped = createLattice({ dim: 3, size: [4, 5, 6], degree: [3, 2, 1] });
    expect(Array.from(boundaryControlMask(clamped))).toEqual(Array.from(borderControlMask(clamped)));
    const size = [7, 8, 9];
    const uniform = createLattice({ dim: 3, size, knots: 'uniform' });
    const mask = boundaryControlMask(uniform);
    const layer = (i: number, n: number) => i < 3 || i >= n - 3;
    for (let i = 0; i < size[0]; i++)
      for (let j = 0; j < size[1]; j++)
        for (let k = 0; k < size[2]; k++)
          expect(mask[controlIndex(uniform, i, j, k)], `[${i};${j};${k}]`).toBe(layer(i, size[0]) || layer(j, size[1]) || layer(k, size[2]) ? 1 : 0);
  });
  it('pinBorder combines with an explicit list', () => {
    const l = createLattice({ size: [5, 5] });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.1, 0.1] }], { pinBorder: true, pin: [[2, 2]] });
    expect(r.pinned).toBe(17);
    expect(r.delta[controlIndex(l, 2, 2) * 2]).toBe(0);
    expect(r.delta[controlIndex(l, 1, 1) * 2]).toBeGreaterThan(0);
    expect(r.exact).toBe(true);
  });
});

describe('conflicts and rank deficiency are reported, never hidden', () => {
  it('the same parameters with different targets: both constraints named, least squares = the mean', () => {
    const l = createLattice({ size: [5, 5] });
    const r = solveDirectManipulation(l, [
      { at: [0.4, 0.6], by: [0.2, 0] },
      { at: [0.1, 0.9], by: [0, 0.1] },
      { at: [0.4, 0.6], by: [0, 0.2] },
    ]);
    expect(r.rank).toBe(2);
    expect(r.exact).toBe(false);
    expect(r.conflicts.length).toBe(1);
    expect(r.conflicts[0].constraints).toEqual([0, 2]);
    expect(r.conflicts[0].reason).toMatch(/same point \(0.4, 0.6\)/);
    expect(r.achieved[0]).toBeCloseTo(0.1, 13);
    expect(r.achieved[1]).toBeCloseTo(0.1, 13);
    expect(r.residuals[1]).toBeLessThan(1e-13);
    expect(r.residuals[0]).toBeCloseTo(Math.SQRT2 * 0.1, 13);
    expect(r.residual).toBeCloseTo(0.2, 13);
  });
  it('the same parameters with the same target: consistent, rank 1, exact, no conflict', () => {
    const l = createLattice({ size: [4, 4] });
    const r = solveDirectManipulation(l, [
      { at: [0.3, 0.3], by: [0.1, 0.2] },
      { at: [0.3, 0.3], by: [0.1, 0.2] },
    ]);
    expect(r.rank).toBe(1);
    expect(r.exact).toBe(true);
    expect(r.conflicts).toEqual([]);
  });
  it('a point whose whole support is pinned: reported, the others still met', () => {
    const l = createLattice({ size: [6, 6] });
    const r = solveDirectManipulation(l, [{ at: [0, 0], by: [0.1, 0] }, { at: [0.5, 0.5], by: [0.1, 0] }], { pin: 'border' });
    expect(r.conflicts).toEqual([{ constraints: [0], reason: expect.stringMatching(/no free control point influences the point at \(0, 0\)/) }]);
    expect(r.residuals[1]).toBeLessThan(1e-13);
    expect(r.residuals[0]).toBeCloseTo(0.1, 15);
  });
  it('more constraints than unknowns (bilinear 2×2 has 4): rank 4 < 5, the inconsistent ones are listed', () => {
    const l = createLattice({ size: [2, 2], degree: 1 });
    const cons = [
      { at: [0.1, 0.2], by: [0.1, 0] },
      { at: [0.9, 0.3], by: [0, 0.1] },
      { at: [0.4, 0.8], by: [0.2, 0.1] },
      { at: [0.7, 0.6], by: [-0.1, 0] },
      { at: [0.5, 0.5], by: [0.3, 0.3] },
    ];
    const r = solveDirectManipulation(l, cons);
    expect(r.unknowns).toBe(4);
    expect(r.rank).toBe(4);
    expect(r.exact).toBe(false);
    expect(r.conflicts.length).toBe(1);
    expect(r.conflicts[0].reason).toMatch(/rank 4 < 5/);
    expect(r.conflicts[0].constraints.length).toBeGreaterThan(1);
    // The least-squares property: the residual is orthogonal to the columns of B.
    const N = 4;
    for (let j = 0; j < N; j++)
      for (let c = 0; c < 2; c++) {
        let s = 0;
        cons.forEach((con, i) => (s += basisRow(l, con.at)[j] * (r.achieved[i * 2 + c] - r.requested[i * 2 + c])));
        expect(Math.abs(s)).toBeLessThan(1e-13);
      }
  });
});

describe('the displacement limit', () => {
  it('report: lists the violating control points, the maximum, and proves infeasibility where it can', () => {
    const l = createLattice({ size: [4, 4] });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.3, 0.2] }], { pin: 'border', limit: 0.48 });
    expect(r.limit!.status).toBe('exceeds');
    expect(r.limit!.max).toBeCloseTo(0.3 / (4 * 0.375 ** 4) * 0.375 ** 2, 13); // b ΔQ/‖b‖², b = 0.375² on 4 points
    expect(r.limit!.violatingCount).toBe(4);
    expect(r.limit!.violating.map((v) => v.multiIndex)).toEqual([[1, 1], [1, 2], [2, 1], [2, 2]]);
    // With the border pinned Σ b_i ≤ 4·0.140625 = 0.5625, so |ΔQ_x| ≤ 0.48·0.5625 = 0.27 < 0.3: provably infeasible.
    expect(r.limit!.infeasible).toEqual([{ constraint: 0, axis: 'u', needed: 0.3, reachable: [-0.27, 0.27] }]);
    expect(r.exact).toBe(true);
  });
  it('scale: shrinks ΔP until the largest total displacement equals the limit; the point moves by s·ΔQ', () => {
    const l = createLattice({ size: [5, 5], displacements: Array.from({ length: 50 }, (_, i) => (i === 24 ? 0.1 : 0)) });
    const by = [0.6, -0.4];
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by }], { limit: 0.4, onLimit: 'scale' });
    expect(r.limit!.status).toBe('scaled');
    expect(r.limit!.scale).toBeGreaterThan(0);
    expect(r.limit!.scale).toBeLessThan(1);
    expect(r.maxDisplacement.value).toBeCloseTo(0.4, 13);
    expect(r.achieved[0]).toBeCloseTo(r.limit!.scale * by[0], 13);
    expect(r.achieved[1]).toBeCloseTo(r.limit!.scale * by[1], 13);
    expect(r.exact).toBe(false);
  });
  it('scale cannot repair a displacement that was beyond the limit before the request: exceeds, not scaled', () => {
    const l = createLattice({ size: [5, 5], displacements: Array.from({ length: 50 }, (_, i) => (i === 24 ? 0.6 : 0)) });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.05, 0] }], { limit: 0.48, onLimit: 'scale' });
    expect(r.limit!.status).toBe('exceeds');
    expect(r.limit!.violating[0].multiIndex).toEqual([2, 2]);
    expect(r.limit!.scale).toBe(0); // moving [2,2] further out is not allowed
  });
  it('within: the solution respects the limit and says so', () => {
    const l = createLattice({ size: [6, 6] });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.05, 0.05] }], { limit: 0.48 });
    expect(r.limit!.status).toBe('within');
    expect(r.limit!.violatingCount).toBe(0);
    expect(r.limit!.max).toBeLessThan(0.48);
    expect(r.limit!.infeasible).toEqual([]);
  });
  it('measures in lattice spacings: a frame twice as wide halves the u-component', () => {
    const l = createLattice({ size: [4, 4], frame: { origin: [0, 0], axes: [[6, 0], [0, 3]] } });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.2, 0] }]);
    const raw = Math.max(...Array.from(r.delta).map(Math.abs));
    expect(r.maxDisplacement.value).toBeCloseTo(raw / 2, 14);
  });
});

describe('errors and mutation', () => {
  const l = createLattice({ size: [4, 4] });
  it('rejects malformed constraints with FfdError naming the field', () => {
    expect(() => solveDirectManipulation(l, [{ at: [0.5, NaN], by: [0, 0] }])).toThrow(/constraints\[0\]\.at\[1\] must be a number in \[0, 1\] \(got NaN\)/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0, 0] }, { at: [-0.1, 0.5], by: [0, 0] }])).toThrow(/constraints\[1\]\.at\[0\]/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5] }])).toThrow(/exactly one of "by"/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0, 0], to: [1, 1] }])).toThrow(/exactly one of "by"/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0, Infinity] }])).toThrow(/constraints\[0\]\.by\[1\] must be a finite number/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], to: [0] }])).toThrow(/constraints\[0\]\.to must be 2 numbers/);
    expect(() => solveDirectManipulation(l, [])).toThrow(/at least one constraint/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0, 0] }], { limit: -1 })).toThrow(/limit must be a positive number/);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0, 0] }], { pin: [[4, 0]] })).toThrow(/pin\[0\]\[0\] must be an integer from 0 to 3/);
  });
  it('an empty free set is an error', () => {
    const all = Array.from({ length: 16 }, (_, i) => i);
    expect(() => solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.1, 0] }], { pin: all })).toThrow('pin leaves no free control point to move (got "16 of 16 control points")');
    const tiny = createLattice({ size: [2, 2], degree: 1 });
    expect(() => solveDirectManipulation(tiny, [{ at: [0.5, 0.5], by: [0.1, 0] }], { pin: 'border' })).toThrow(FfdError);
  });
  it('solve returns a copy; apply adds to the lattice in place', () => {
    const a = createLattice({ size: [4, 4], displacements: Array.from({ length: 32 }, (_, i) => (i === 10 ? 0.25 : 0)) });
    const before = a.displacements.slice();
    const r = solveDirectManipulation(a, [{ at: [0.5, 0.5], by: [0.1, 0] }]);
    expect(Array.from(a.displacements)).toEqual(Array.from(before));
    for (let i = 0; i < 32; i++) expect(r.displacements[i]).toBe(before[i] + r.delta[i]);
    const r2 = applyDirectManipulation(a, [{ at: [0.5, 0.5], by: [0.1, 0] }]);
    expect(Array.from(a.displacements)).toEqual(Array.from(r2.displacements));
    expect(a.displacements[10]).toBeCloseTo(0.25 + r.delta[10], 15);
  });
});
