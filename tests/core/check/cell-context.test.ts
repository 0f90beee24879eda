// The cells of the certified det J test (check/lattice-cells.ts, as check/jacobian-patch.ts's cellContext holds
// them): each axis's non-empty spans, their boxes in normalised parameters and their scales, from definitions
// written here; and the axes' cells kept between certificates are always those of the knots asked about (two
// lattices alike but for their knots, knots changed in place).
import { describe, expect, it } from 'vitest';
import { cellContext } from '../../../src/core/check/jacobian-patch';
import { createLattice, type Lattice } from '../../../src/core';

function withKnots(knots: number[], p: number): Lattice {
  const n = knots.length - p - 1;
  return createLattice({ dim: 2, size: [n, 3], degree: [p, 2], knots: [knots, [0, 0, 0, 1, 1, 1]] });
}

/** Axis 0's cells by definition: spans k with U[k] < U[k+1] inside [U[p], U[n]]. */
function expected(knots: number[], p: number) {
  const n = knots.length - p - 1;
  const lo = knots[p], len = knots[n] - knots[p];
  const spans: number[] = [];
  for (let k = p; k < n; k++) if (knots[k] < knots[k + 1]) spans.push(k);
  return {
    spans,
    boxLo: spans.map((k) => (knots[k] - lo) / len),
    boxHi: spans.map((k) => (k + 1 === n ? 1 : (knots[k + 1] - lo) / len)),
    scale: spans.map((k) => len / (knots[k + 1] - knots[k])),
  };
}

function axis0(l: Lattice) {
  const c = cellContext(l);
  return { spans: c.spans[0], boxLo: c.boxLo[0], boxHi: c.boxHi[0], scale: c.scale[0] };
}

describe('cellContext', () => {
  it('has the non-empty spans of each axis, their boxes and scales (a double knot leaves an empty span out)', () => {
    const k = [0, 0, 0, 0, 1, 1, 2.5, 3, 3, 3, 3];
    expect(axis0(withKnots(k, 3))).toEqual(expected(k, 3));
    expect(expected(k, 3).spans).toEqual([3, 5, 6]);
  });

  it('kept axes are those of the knots asked about: two lattices alike but for their knots, and knots changed in place', () => {
    const ka = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3];
    const kb = [0, 0, 0, 0, 0.5, 2.5, 3, 3, 3, 3];
    const a = withKnots(ka, 3);
    const b = withKnots(kb, 3);
    expect(axis0(a)).toEqual(expected(ka, 3));
    expect(axis0(b)).toEqual(expected(kb, 3));
    expect(cellContext(a).boxLo[0]).toBe(cellContext(a).boxLo[0]); // kept, not built again
    expect(axis0(a)).toEqual(expected(ka, 3));
    // A knot vector written in place is another key: the cells follow the new values.
    const c = withKnots(ka, 3);
    const before = cellContext(c).boxLo[0];
    (c.knots[0] as Float64Array)[4] = 1.5;
    const after = axis0(c);
    expect(after.boxLo).not.toBe(before);
    expect(after).toEqual(expected([0, 0, 0, 0, 1.5, 2, 3, 3, 3, 3], 3));
  });
});
