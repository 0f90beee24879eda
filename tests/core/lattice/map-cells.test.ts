// Point mapping by cells (map-cells.ts, span-polynomials.ts): the power-form cell polynomials and the grouped
// mapping against the per-point evaluation of the same map, on random lattices of every basis, 2D and 3D.
import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { basisFuns, controlCount, createLattice, evaluateAtNormalised, findSpan, mapPoints, worldToLocal, type Lattice } from '../../../src/core';
import { mapPointsByCells, POINTS_PER_CELL_TO_GROUP } from '../../../src/core/lattice/map-cells';
import { evaluationControl } from '../../../src/core/lattice/grid';
import { spanPolynomials } from '../../../src/core/lattice/span-polynomials';
import { extent, mulberry32, randomKnots, randomLattice } from '../../util/random-lattice';

const cells = (l: Lattice) => l.size.reduce((n, s, a) => n * (s - l.degree[a]), 1);

/** Points in and around the frame: local coordinates in [−0.2, 1.2], the border exactly, then to world. */
function points(l: Lattice, m: number, seed: number): Float64Array {
  const rand = mulberry32(seed);
  const dim = l.dim;
  const out = new Float64Array(m * dim);
  const loc = new Float64Array(dim);
  for (let i = 0; i < m; i++) {
    for (let a = 0; a < dim; a++) {
      const r = rand();
      loc[a] = i % 7 === 0 ? (r < 0.5 ? 0 : 1) : i % 11 === 0 ? -0.2 + 1.4 * r : r;
    }
    for (let c = 0; c < dim; c++) {
      let x = l.frame.origin[c];
      for (let a = 0; a < dim; a++) x += loc[a] * l.frame.axes[a * dim + c];
      out[i * dim + c] = x;
    }
  }
  return out;
}

/** The per-point reference: inside when every local coordinate is within 1e-12 of [0, 1], then evaluateAtNormalised. */
function reference(l: Lattice, pts: Float64Array): { points: Float64Array; inside: Uint8Array } {
  const dim = l.dim;
  const m = pts.length / dim;
  const out = Float64Array.from(pts);
  const inside = new Uint8Array(m);
  const loc = new Float64Array(3);
  for (let i = 0; i < m; i++) {
    worldToLocal(l.frame, pts, i * dim, loc, 0);
    const s = Array.from(loc.subarray(0, dim));
    if (!s.every((x) => x >= -1e-12 && x <= 1 + 1e-12)) continue;
    inside[i] = 1;
    out.set(evaluateAtNormalised(l, s.map((x) => Math.min(1, Math.max(0, x)))), i * dim);
  }
  return { points: out, inside };
}

describe('span polynomials', () => {
  it('equal the basis functions on every span, and sum to 1 (partition of unity)', () => {
    const rand = mulberry32(7);
    for (let p = 1; p <= 5; p++) {
      const n = p + 4;
      const knots = randomKnots(rand, n, p);
      const { coeffs } = spanPolynomials(knots, p, n);
      const w = p + 1;
      const values = new Float64Array(w);
      for (let k = p; k < n; k++) {
        const h = knots[k + 1] - knots[k];
        if (!(h > 0)) continue;
        const base = (k - p) * w * w;
        for (let e = 0; e <= p; e++) {
          let sum = 0;
          for (let r = 0; r <= p; r++) sum += coeffs[base + r * w + e];
          expect(sum).toBeCloseTo(e === 0 ? 1 : 0, 12);
        }
        for (const t of [0, 0.25, 0.5, 0.8, 0.999]) {
          const u = knots[k] + t * h;
          basisFuns(findSpan(knots, p, n, u), u, p, knots, values, 0);
          for (let r = 0; r <= p; r++) {
            let v = 0;
            for (let e = p; e >= 0; e--) v = v * t + coeffs[base + r * w + e];
            expect(Math.abs(v - values[r])).toBeLessThan(1e-13);
          }
        }
      }
    }
  });
});

describe('mapPoints by cells', () => {
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 })], { seed: 20261218, numRuns: 80 })(
    'random lattices (every basis, degree, knots, frame), points in and out of the frame: equal to the per-point map to 1e-12',
    (seed) => {
      const l = randomLattice(seed);
      const m = Math.max(300, 2 * POINTS_PER_CELL_TO_GROUP * cells(l));
      const pts = points(l, m, seed);
      const got = mapPoints(l, pts);
      const want = reference(l, pts);
      expect(Array.from(got.inside)).toEqual(Array.from(want.inside));
      const tol = 1e-12 * extent(l);
      for (let i = 0; i < pts.length; i++) expect(Math.abs(got.points[i] - want.points[i])).toBeLessThanOrEqual(tol);
    },
  );

  it('groups by cells only when there are enough points per cell, and both ways agree', () => {
    const l = createLattice({ dim: 3, size: [6, 5, 4], degree: [3, 2, 3], displacements: Array.from({ length: 360 }, (_, i) => 0.2 * Math.cos(i)) });
    const { ctrl, comps } = evaluationControl(l, 'deformed');
    const few = points(l, POINTS_PER_CELL_TO_GROUP * cells(l) - 1, 3);
    const many = points(l, POINTS_PER_CELL_TO_GROUP * cells(l), 3);
    const scratch = (p: Float64Array) => [new Float64Array(p.length), new Uint8Array(p.length / 3)] as const;
    expect(mapPointsByCells(l, ctrl, comps, few, ...scratch(few), 1e-12)).toBe(-1);
    const [out, inside] = scratch(many);
    const n = mapPointsByCells(l, ctrl, comps, many, out, inside, 1e-12);
    expect(n).toBe(inside.reduce((a, b) => a + b, 0));
    expect(n).toBeGreaterThan(many.length / 3 / 2);
    const a = mapPoints(l, few).points, b = reference(l, few).points;
    for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(1e-12 * extent(l));
  });

  it('maps in place (out = points) as it maps into a new array', () => {
    const l = randomLattice(99, { dim: 3, basis: 'nurbs' });
    const pts = points(l, 4000, 5);
    const fresh = mapPoints(l, pts).points;
    const copy = Float64Array.from(pts);
    mapPoints(l, copy, copy);
    expect(Array.from(copy)).toEqual(Array.from(fresh));
  });

  it('the identity lattice maps every inside point to itself (to rounding)', () => {
    const l = createLattice({ dim: 3, size: [6, 6, 6], frame: { origin: [1, -2, 0.5], axes: [[2, 0.3, 0], [0, 3, 0.1], [0.2, 0, 1.5]] }, placement: 'greville' });
    expect(controlCount(l)).toBe(216);
    const pts = points(l, 5000, 11);
    const { points: got, inside } = mapPoints(l, pts);
    for (let i = 0; i < inside.length; i++)
      for (let c = 0; c < 3; c++) expect(Math.abs(got[i * 3 + c] - pts[i * 3 + c])).toBeLessThan(1e-13 * 8);
  });
});
