// The axis basis tables (basis-table.ts): the runs of equal spans the `fast` kernels walk, and the tables kept
// between calls, which must be exactly the tables of the lattice asked about (keyed by the knots' values).
import { describe, expect, it } from 'vitest';
import { axisBasisTable, basisFuns, createLattice, findSpan, sampleAt, type Lattice } from '../../../src/core';
import { mulberry32, randomKnots } from '../../util/random-lattice';

/** A 2D lattice whose first axis has the given knots (degree p, n = knots.length − p − 1 control points). */
function withKnots(knots: number[], p: number): Lattice {
  const n = knots.length - p - 1;
  return createLattice({ dim: 2, size: [n, 3], degree: [p, 2], knots: [knots, [0, 0, 0, 1, 1, 1]] });
}

/** Span and basis values of sample a of n on axis 0, computed here from findSpan and basisFuns. */
function direct(l: Lattice, a: number, n: number): { span: number; values: number[] } {
  const k = l.knots[0];
  const p = l.degree[0];
  const size = l.size[0];
  const s = sampleAt(a, n);
  const u = s <= 0 ? k[p] : s >= 1 ? k[size] : k[p] + s * (k[size] - k[p]);
  const span = findSpan(k, p, size, u);
  const values = new Float64Array(p + 1);
  basisFuns(span, u, p, k, values, 0);
  return { span, values: Array.from(values) };
}

describe('axis basis tables', () => {
  it('runs: maximal runs of samples on one span, from 0 to n, on random knots with multiplicities', () => {
    const rand = mulberry32(11);
    for (let trial = 0; trial < 40; trial++) {
      const p = 1 + (trial % 5);
      const l = withKnots(randomKnots(rand, p + 2 + (trial % 6), p), p);
      const n = 1 + Math.floor(rand() * 300);
      const { spans, runs } = axisBasisTable(l, 0, n);
      expect(runs[0]).toBe(0);
      expect(runs[runs.length - 1]).toBe(n);
      for (let r = 0; r + 1 < runs.length; r++) {
        expect(runs[r + 1]).toBeGreaterThan(runs[r]);
        for (let b = runs[r]; b < runs[r + 1]; b++) expect(spans[b]).toBe(spans[runs[r]]);
        if (r + 2 < runs.length) expect(spans[runs[r + 1]]).not.toBe(spans[runs[r]]);
      }
    }
  });

  it('a kept table is the table of the knots asked about: two lattices alike but for their knots, and knots changed in place', () => {
    const p = 3;
    const a = withKnots([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], p);
    const b = withKnots([0, 0, 0, 0, 0.5, 2.5, 3, 3, 3, 3], p);
    const n = 61;
    const check = (l: Lattice) => {
      const t = axisBasisTable(l, 0, n);
      for (const s of [0, 7, 30, 45, 60]) {
        const d = direct(l, s, n);
        expect(t.spans[s]).toBe(d.span);
        expect(Array.from(t.values.subarray(s * (p + 1), (s + 1) * (p + 1)))).toEqual(d.values);
      }
      return t;
    };
    const ta = check(a);
    const tb = check(b);
    expect(tb).not.toBe(ta);
    expect(axisBasisTable(a, 0, n)).toBe(ta); // kept, not built again
    expect(axisBasisTable(a, 0, n + 1)).not.toBe(ta); // another sample count
    expect(axisBasisTable(a, 0, n, true).derivs).not.toBeNull(); // with derivatives: its own table
    expect(ta.derivs).toBeNull();
    // A knot vector written in place is another key: the table follows the new values.
    const c = withKnots([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], p);
    const before = axisBasisTable(c, 0, n);
    (c.knots[0] as Float64Array)[4] = 1.5;
    const after = check(c);
    expect(after).not.toBe(before);
  });
});
