import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { createLattice, evaluateAtNormalised, FfdError, invertPoint, sampleJacobian, type Lattice } from '../../../src/core';
import { extent, mulberry32, randomLattice } from '../../util/random-lattice';

const SEED = 20171101;
const seedArb = fc.integer({ min: 1, max: 2 ** 31 - 1 });

/** A random lattice with gentle displacements (a tenth of the random ones), so that it does not fold. */
function gentle(seed: number, dim: 2 | 3): Lattice {
  const l = randomLattice(seed, { dim, maxSize: dim === 2 ? 7 : 4 });
  for (let i = 0; i < l.displacements.length; i++) l.displacements[i] *= 0.1;
  return l;
}

/** Where the sampled det J keeps one sign (with a margin), the preimage is unique: the parameters come back. */
function clearlyUnfolded(l: Lattice): boolean {
  const jac = sampleJacobian(l, { density: 4 });
  return jac.foldedSamples === 0 && jac.min * jac.orientation > 1e-3 * Math.abs(jac.max);
}

const roundTripArbs = [seedArb, fc.constantFrom<2 | 3>(2, 3)] as const;
const ROUND_TRIP_RUNS = { seed: SEED, numRuns: 120 };

describe('invertPoint', () => {
  test.prop([...roundTripArbs], ROUND_TRIP_RUNS)(
    'round trip (u, v[, w]) → X = F(u) → u on random unfolded lattices of every basis',
    (seed, dim) => {
      const l = gentle(seed, dim);
      const rand = mulberry32(seed ^ 0x1234);
      const u = Array.from({ length: dim }, () => rand());
      const X = evaluateAtNormalised(l, u);
      const r = invertPoint(l, X);
      expect(r.converged).toBe(true);
      expect(r.status).toBe('converged');
      expect(r.distance).toBeLessThanOrEqual(1e-12 * extent(l));
      expect(Math.hypot(...Array.from(evaluateAtNormalised(l, r.params), (x, c) => x - X[c]))).toBeLessThanOrEqual(1e-12 * extent(l));
      if (clearlyUnfolded(l)) for (let a = 0; a < dim; a++) expect(Math.abs(r.params[a] - u[a])).toBeLessThan(1e-8);
    },
  );
  it('most lattices above were unfolded, so parameters were compared', () => {
    // The same cases as the property (fc.sample draws them from the same seed).
    const cases = fc.sample(fc.tuple(...roundTripArbs), ROUND_TRIP_RUNS);
    expect(cases.length).toBe(120);
    expect(cases.filter(([seed, dim]) => clearlyUnfolded(gentle(seed, dim))).length).toBeGreaterThan(90);
  });
  it('exact at the corners of the domain and on a thesis lattice', () => {
    const l = createLattice({ size: [4, 4], basis: 'bernstein', displacements: Array.from({ length: 32 }, (_, i) => (i === 10 ? 0.9 : i === 11 ? 0.6 : 0)) });
    for (const u of [[0, 0], [1, 0], [0, 1], [1, 1], [0.37, 0.81]]) {
      const r = invertPoint(l, evaluateAtNormalised(l, u));
      expect(r.converged).toBe(true);
      expect(Math.abs(r.params[0] - u[0]) + Math.abs(r.params[1] - u[1])).toBeLessThan(1e-10);
    }
  });
  it('a point outside the deformed domain is reported as outside, with the closest point found', () => {
    const l = createLattice({ size: [4, 4] });
    const r = invertPoint(l, [10, 1.5]);
    expect(r.converged).toBe(false);
    expect(r.status).toBe('outside');
    expect(r.params[0]).toBe(1);
    expect(r.params[1]).toBeCloseTo(0.5, 6);
    expect(r.distance).toBeCloseTo(7, 6);
  });
  it('a good start converges from itself (few iterations, no coarse samples); a bad one falls back to the coarse samples', () => {
    const l = createLattice({ size: [64, 64], displacements: Array.from({ length: 64 * 64 * 2 }, (_, i) => 0.3 * Math.sin(0.7 * i)) });
    const u = [0.37, 0.61];
    const x = evaluateAtNormalised(l, u);
    const near = invertPoint(l, x, { start: [0.369, 0.611] });
    const plain = invertPoint(l, x);
    expect(near.converged).toBe(true);
    expect(near.iterations).toBeLessThanOrEqual(6);
    expect(Math.abs(near.params[0] - u[0]) + Math.abs(near.params[1] - u[1])).toBeLessThan(1e-10);
    expect(Math.abs(near.params[0] - plain.params[0]) + Math.abs(near.params[1] - plain.params[1])).toBeLessThan(1e-10);
    // A start at the far corner of a gently deformed lattice still ends at u (from itself or from the coarse samples).
    const mild = createLattice({ size: [64, 64], displacements: Array.from({ length: 64 * 64 * 2 }, (_, i) => 0.05 * Math.sin(0.7 * i)) });
    const y = evaluateAtNormalised(mild, u);
    const far = invertPoint(mild, y, { start: [1, 0] });
    expect(far.converged).toBe(true);
    expect(Math.abs(far.params[0] - u[0]) + Math.abs(far.params[1] - u[1])).toBeLessThan(1e-10);
  });
  it('rejects malformed points and options', () => {
    const l = createLattice({ size: [4, 4] });
    expect(() => invertPoint(l, [1, NaN])).toThrow(FfdError);
    expect(() => invertPoint(l, [1])).toThrow(/point must be 2 coordinates/);
    expect(() => invertPoint(l, [1, 1], { start: [2, 0] })).toThrow(/start\[0\] must be a number in \[0, 1\]/);
  });
});
