// The fast evaluator's written-out sums (eval-fast-kernels.ts, degrees 1–5; degree 6 takes the generic loop):
// every degree, 2D and 3D, clamped and uniform knots, against the tensor-product sum written here from the
// Cox–de Boor recursion (an independent evaluation of the same map), on grids whose samples share spans.
import { describe, expect, it } from 'vitest';
import { coxDeBoor, createLattice, deformedControlPoints, evaluateGrid, sampleAt, type Lattice } from '../../../src/core';

/** Spans of uneven width: clamped, interior knots at 0.13 and 0.71 of the domain (size = degree + 3). */
function unevenKnots(degree: number): number[] {
  return [...new Array<number>(degree + 1).fill(0), 0.13, 0.71, ...new Array<number>(degree + 1).fill(1)];
}

function lattice(dim: 2 | 3, degree: number, knots: 'clamped' | 'uniform' | 'uneven'): Lattice {
  const size = new Array<number>(dim).fill(degree + 3);
  const n = size.reduce((a, b) => a * b, 1);
  const kv = knots === 'uneven' ? size.map(() => unevenKnots(degree)) : knots;
  return createLattice({ dim, size, degree, knots: kv, displacements: Array.from({ length: n * dim }, (_, i) => 0.4 * Math.sin(2.3 * i + 1)) });
}

/** The largest difference between the fast grid and the Cox–de Boor sum over every sample of `counts`. */
function worstDifference(l: Lattice, counts: number[]): number {
  const dim = l.dim;
  const got = evaluateGrid(l, counts, { method: 'fast' });
  const nw = dim === 3 ? counts[2] : 1;
  let o = 0, worst = 0;
  for (let a = 0; a < counts[0]; a++)
    for (let b = 0; b < counts[1]; b++)
      for (let c = 0; c < nw; c++, o += dim) {
        const s = [sampleAt(a, counts[0]), sampleAt(b, counts[1]), sampleAt(c, nw)].slice(0, dim);
        const want = reference(l, s);
        for (let k = 0; k < dim; k++) worst = Math.max(worst, Math.abs(got[o + k] - want[k]));
      }
  expect(o).toBe(got.length);
  return worst;
}

/** Σ N_i(u) N_j(v) [N_k(w)] P_ijk at normalised parameters, from coxDeBoor. */
function reference(l: Lattice, s: number[]): number[] {
  const dim = l.dim;
  const params = s.map((x, a) => {
    const k = l.knots[a];
    return k[l.degree[a]] + x * (k[l.size[a]] - k[l.degree[a]]);
  });
  const basis = (a: number, i: number) => coxDeBoor(l.knots[a], i, l.degree[a], params[a], l.size[a]);
  const ctrl = deformedControlPoints(l);
  const out = new Array<number>(dim).fill(0);
  const [nu, nv] = l.size;
  const nw = dim === 3 ? l.size[2] : 1;
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++)
      for (let k = 0; k < nw; k++) {
        const w = basis(0, i) * basis(1, j) * (dim === 3 ? basis(2, k) : 1);
        const idx = ((i * nv + j) * nw + k) * dim;
        for (let c = 0; c < dim; c++) out[c] += w * ctrl[idx + c];
      }
  return out;
}

describe('fast evaluator, every degree', () => {
  for (const dim of [2, 3] as const)
    for (const knots of ['clamped', 'uniform', 'uneven'] as const)
      for (let degree = 1; degree <= 6; degree++)
        it(`${dim}D, degree ${degree}, ${knots} knots: equals the Cox–de Boor tensor sum to 1e-13`, () => {
          const l = lattice(dim, degree, knots);
          // The kernels take two, four or eight samples of a span per pass: runs of many samples, of 1, 2 and 3 (the
          // last axis has 3 spans), and a single sample. 31 samples make runs of 10, 10, 11, 19 runs of 6, 6, 7 and 13
          // runs of 4, 4, 5 (a four-sample pass with every rest, 0–3; eight-sample passes with rests 2, 3, 4, 5); on the
          // uneven knots 31 samples make runs of 4, 18, 9 and 19 runs of 3, 10, 6.
          for (const counts of dim === 2 ? [[23, 31], [3, 13], [5, 4], [4, 2], [3, 1]] : [[7, 6, 19], [2, 3, 13], [3, 3, 4], [2, 2, 2], [2, 1, 1]])
            expect(worstDifference(l, counts)).toBeLessThan(1e-13 * (degree + 3));
        });

  it('degree 1 (forward differences along the last axis): one span of 4097 samples, uneven spans of 1001, to 1e-13', () => {
    // A run's points are A + j·B from its first point: on a long run the error must still not grow with j.
    const one3 = createLattice({ dim: 3, size: [2, 2, 2], degree: 1, displacements: Array.from({ length: 24 }, (_, i) => 0.7 * Math.cos(1.9 * i)) });
    expect(worstDifference(one3, [2, 3, 4097])).toBeLessThan(1e-13);
    expect(worstDifference(lattice(3, 1, 'uneven'), [2, 2, 1001])).toBeLessThan(1e-13);
    const one2 = createLattice({ size: [2, 2], degree: 1, displacements: [0.3, -0.2, 0.9, 0.1, -0.4, 0.6, 0.2, 0.8] });
    expect(worstDifference(one2, [3, 4097])).toBeLessThan(1e-13);
    expect(worstDifference(lattice(2, 1, 'uneven'), [3, 1001])).toBeLessThan(1e-13);
  });

  it('3D degree 1 along w: mixed degrees equal the Cox–de Boor sum; a row range and a Float32Array output are the whole f64 grid', () => {
    // Degree 1 along v and w with runs of 3 samples or more (23 and 29 samples on 3 spans) takes the run form
    // (linearRunForm, sum3d1Pair), every other case the line kernel (sum3d1): degree 2–4 along v, 4 samples on 3
    // spans, a single sample.
    for (const degree of [[1, 1, 1], [3, 1, 1], [1, 2, 1], [2, 3, 1], [5, 4, 1]]) {
      const size = [degree[0] + 3, degree[1] + 2, 4];
      const n = size[0] * size[1] * size[2];
      const l = createLattice({ dim: 3, size, degree, knots: 'clamped', displacements: Array.from({ length: n * 3 }, (_, i) => 0.5 * Math.sin(1.3 * i + 0.7)) });
      for (const counts of [[7, 9, 23], [3, 2, 4], [2, 1, 1]]) expect(worstDifference(l, counts)).toBeLessThan(1e-13 * 6);
      const counts = [9, 7, 29];
      const whole = evaluateGrid(l, counts) as Float64Array;
      const line = 7 * 29 * 3;
      // A row range forms only the control slabs its rows read (the first from su[start] − p).
      for (const [start, end] of [[3, 7], [0, 1], [8, 9]]) {
        const rows = evaluateGrid(l, counts, { rows: { start, end } });
        expect(Array.from(rows)).toEqual(Array.from(whole.subarray(start * line, end * line)));
      }
      const f32 = evaluateGrid(l, counts, { out: new Float32Array(whole.length) });
      expect(Array.from(f32)).toEqual(Array.from(whole, Math.fround));
    }
  });
});
