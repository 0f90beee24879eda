/**
 * directManipulationSolver (src/core/manip/direct-solver.ts): the solves of one drag, whose minimum-norm path
 * measures only the moved control points, equal the one-shot solveDirectManipulation exactly, and an independent
 * dense reference — ΔP = B⁺ΔQ over all N columns (pinned ones zeroed), the limit checked on every control point,
 * the largest displacement by check/spacing.ts's scan — to 1e-12.
 */
import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import {
  basisRow,
  borderControlMask,
  boundaryControlMask,
  continuityMask,
  controlCount,
  controlMultiIndex,
  createLattice,
  directManipulationSolver,
  latticeSpacing,
  maxDisplacement,
  solveDirectManipulation,
  type BasisKind,
  type Lattice,
  type ManipConstraint,
  type ManipOptions,
  type ManipResult,
} from '../../../src/core';
import { matrix, multiply, pinv } from '../../../src/core/linalg/index';
import { startMaxima, stepMaxDisplacement } from '../../../src/core/manip/step-max';
import { mulberry32, randomLattice } from '../../util/random-lattice';

const SEED = 20260815;
const seedArb = fc.integer({ min: 1, max: 2 ** 31 - 1 });

/** k constraints in distinct cells of a 3^dim jittered grid (a well-conditioned B). */
function requests(l: Lattice, rand: () => number, k: number): ManipConstraint[] {
  const used = new Set<string>();
  const out: ManipConstraint[] = [];
  while (out.length < k) {
    const cell = Array.from({ length: l.dim }, () => Math.floor(rand() * 3));
    if (used.has(cell.join())) continue;
    used.add(cell.join());
    out.push({ at: cell.map((c) => (c + 0.25 + 0.5 * rand()) / 3), by: Array.from({ length: l.dim }, () => rand() - 0.5) });
  }
  return out;
}

/** The option sets of the minimum-norm path the property draws from. */
function minNormOptions(rand: () => number): ManipOptions {
  const limit = 0.2 + 0.6 * rand();
  const all: ManipOptions[] = [
    {},
    { pinBorder: true },
    { pin: 'boundary' },
    { continuity: { u0: 1 } },
    { limit },
    { limit, onLimit: 'scale' },
    { limit, onLimit: 'scale', pinBorder: true },
  ];
  return all[Math.floor(rand() * all.length)];
}

/** The dense reference: pins, ΔP = B⁺ΔQ over all N columns, the limit on every point, the largest displacement. */
function reference(l: Lattice, cons: ManipConstraint[], o: ManipOptions) {
  const N = controlCount(l), dim = l.dim, k = cons.length;
  // The pin sets come from the library (pins.ts has its own tests); the rest is computed here.
  const pinned = new Uint8Array(N);
  const sets = [o.pinBorder ? borderControlMask(l) : null, o.pin === 'boundary' ? boundaryControlMask(l) : null, o.continuity !== undefined ? continuityMask(l, o.continuity) : null];
  for (const m of sets) if (m) m.forEach((v, i) => (pinned[i] |= v));
  const B = matrix(k, N);
  cons.forEach((c, r) => basisRow(l, c.at).forEach((b, i) => (B.data[r * N + i] = pinned[i] ? 0 : b)));
  const Q = matrix(k, dim, cons.flatMap((c) => Array.from(c.by!)));
  const delta = Float64Array.from(multiply(pinv(B), Q).data);
  const inv = latticeSpacing(l).inverse;
  const local = (v: ArrayLike<number>, i: number, a: number) => {
    let s = 0;
    for (let c = 0; c < dim; c++) s += inv[a * dim + c] * v[i * dim + c];
    return s;
  };
  const worst = (d: Float64Array, i: number) => Math.max(...Array.from({ length: dim }, (_, a) => Math.abs(local(l.displacements, i, a) + local(d, i, a))));
  let limit = null as null | { violatingCount: number; violating: number[]; scale: number };
  if (o.limit !== undefined) {
    const L = o.limit;
    const violating: number[] = [];
    for (let i = 0; i < N; i++) if (worst(delta, i) > L) violating.push(i);
    let scale = 1;
    if (o.onLimit === 'scale' && violating.length > 0)
      for (let i = 0; i < N; i++)
        for (let a = 0; a < dim; a++) {
          const old = local(l.displacements, i, a), step = local(delta, i, a);
          if (step === 0) continue;
          const bound = Math.max(L, Math.abs(old));
          scale = Math.min(scale, Math.max(0, ((step > 0 ? bound : -bound) - old) / step));
        }
    for (let e = 0; e < delta.length; e++) delta[e] *= scale;
    limit = { violatingCount: violating.length, violating: violating.slice(0, 50), scale };
  }
  const displacements = Float64Array.from(l.displacements, (d, e) => d + delta[e]);
  return { delta, displacements, limit, max: maxDisplacement(l, latticeSpacing(l), displacements) };
}

function expectSame(got: ManipResult, want: ManipResult): void {
  expect(got.delta).toEqual(want.delta);
  expect(got.displacements).toEqual(want.displacements);
  expect({ ...got, delta: null, displacements: null }).toEqual({ ...want, delta: null, displacements: null });
}

function checkAgainstReference(l: Lattice, cons: ManipConstraint[], o: ManipOptions, r: ManipResult): void {
  const ref = reference(l, cons, o);
  const scale = Math.max(1, ...Array.from(ref.delta, Math.abs));
  for (let e = 0; e < ref.delta.length; e++) expect(Math.abs(r.delta[e] - ref.delta[e])).toBeLessThanOrEqual(1e-12 * scale);
  for (let e = 0; e < ref.delta.length; e++) expect(r.displacements[e]).toBe(l.displacements[e] + r.delta[e]);
  expect(Math.abs(r.maxDisplacement.value - ref.max.value)).toBeLessThanOrEqual(1e-12 * Math.max(1, ref.max.value));
  if (ref.limit) {
    expect(r.limit).not.toBeNull();
    expect(Math.abs(r.limit!.scale - ref.limit.scale)).toBeLessThanOrEqual(1e-12);
    expect(r.limit!.violatingCount).toBe(ref.limit.violatingCount);
    expect(r.limit!.violating.map((v) => v.index)).toEqual(ref.limit.violating);
    for (const v of r.limit!.violating) expect(v.multiIndex).toEqual(controlMultiIndex(l, v.index));
  } else expect(r.limit).toBeNull();
}

describe('directManipulationSolver: the solves of one drag', () => {
  for (const [dim, basis] of [[2, 'bspline'], [2, 'nurbs'], [2, 'bernstein'], [3, 'bspline'], [3, 'nurbs'], [3, 'bernstein']] as const)
    test.prop([seedArb], { seed: SEED + dim * 10 + basis.length, numRuns: 25 })(
      `${dim}D ${basis}: four solves from one start equal the one-shot solve exactly and the dense B⁺ΔQ to 1e-12`,
      (seed) => {
        const l = randomLattice(seed, { dim, basis: basis as BasisKind, maxSize: basis === 'bernstein' ? (dim === 2 ? 9 : 5) : dim === 2 ? 12 : 6 });
        const rand = mulberry32(seed ^ 0x2545f491);
        const o = minNormOptions(rand);
        let solver;
        try {
          solver = directManipulationSolver(l, o);
        } catch {
          return; // every control point pinned (a small lattice with its border pinned): refused alike by both
        }
        for (let step = 0; step < 4; step++) {
          const cons = requests(l, rand, 1 + Math.floor(rand() * 2));
          const r = solver.solve(cons);
          const once = solveDirectManipulation(l, cons, o);
          expectSame(r, once);
          if (r.rank === cons.length) checkAgainstReference(l, cons, o, r);
        }
      },
    );
  it('the weighted path (energy, lock, mirror) reuses its reduced unknowns: each solve equals the one-shot solve', () => {
    const l = createLattice({ size: [7, 6], basis: 'bspline', degree: 3, displacements: Array.from({ length: 84 }, (_, e) => 0.05 * Math.sin(e)) });
    const flat = createLattice({ size: [7, 6], basis: 'bspline', degree: 3 });
    const rand = mulberry32(SEED);
    const cases: [Lattice, ManipOptions][] = [
      [l, { energy: { kind: 'bending' }, limit: 0.3, onLimit: 'scale' }],
      [l, { lock: 'x' }],
      [flat, { symmetry: { axis: 'x' } }],
    ];
    for (const [lat, o] of cases) {
      const solver = directManipulationSolver(lat, o);
      for (let step = 0; step < 3; step++) {
        const cons = requests(lat, rand, 1 + step);
        expectSame(solver.solve(cons), solveDirectManipulation(lat, cons, o));
      }
    }
  });
  it('a "to" target is measured from the start, every solve (the deformed control points are kept)', () => {
    const l = createLattice({ size: [6, 6], basis: 'nurbs', degree: 2, weights: Array.from({ length: 36 }, (_, i) => 1 + 0.2 * (i % 4)) });
    const solver = directManipulationSolver(l, { pinBorder: true });
    for (const to of [[2.4, 2.6], [2.6, 2.4], [2.5, 2.5]]) {
      const cons = [{ at: [0.5, 0.5], to }];
      expectSame(solver.solve(cons), solveDirectManipulation(l, cons, { pinBorder: true }));
    }
  });
  it('the start beyond the limit: its violations outside the moved points are listed in index order with the moved ones', () => {
    const N = 100;
    const d = Array.from({ length: 2 * N }, (_, e) => (e % 7 === 0 ? 0.6 : 0.01 * Math.cos(e)));
    const l = createLattice({ size: [10, 10], basis: 'bspline', degree: 3, knots: 'uniform', displacements: d });
    const o: ManipOptions = { limit: 0.48, onLimit: 'scale' };
    const solver = directManipulationSolver(l, o);
    for (const by of [[0.1, 0], [2, 1], [-3, 0.5]]) {
      const cons = [{ at: [0.5, 0.45], by }];
      const r = solver.solve(cons);
      expectSame(r, solveDirectManipulation(l, cons, o));
      checkAgainstReference(l, cons, o, r);
      expect(r.limit!.status).toBe('exceeds');
    }
  });
});

describe('stepMaxDisplacement: the largest displacement from the moved points and the start', () => {
  test.prop([seedArb], { seed: SEED + 99, numRuns: 200 })('equals maxDisplacement of the whole array, ties to the lowest index included', (seed) => {
    const rand = mulberry32(seed);
    const dim = rand() < 0.5 ? 2 : 3;
    const size = Array.from({ length: dim }, () => 2 + Math.floor(rand() * 6));
    const N = size.reduce((a, b) => a * b, 1);
    // Quantised values: many ties, zeros and whole zero starts.
    const q = () => (rand() < 0.2 ? 0 : Math.round(8 * (rand() - 0.5)) / 8);
    const start = rand() < 0.1 ? new Array(N * dim).fill(0) : Array.from({ length: N * dim }, q);
    const l = createLattice({ dim, size, basis: 'bspline', degree: 1, displacements: start });
    const spacing = latticeSpacing(l);
    const maxima = startMaxima(l, spacing);
    for (let step = 0; step < 4; step++) {
      const moved = Int32Array.from(new Set(Array.from({ length: Math.floor(rand() * Math.min(N, 9)) }, () => Math.floor(rand() * N)))).sort();
      const d = Float64Array.from(l.displacements);
      for (const i of moved) for (let a = 0; a < dim; a++) d[i * dim + a] = q();
      expect(stepMaxDisplacement(l, spacing, maxima, d, moved, moved.length)).toEqual(maxDisplacement(l, spacing, d));
    }
  });
});
