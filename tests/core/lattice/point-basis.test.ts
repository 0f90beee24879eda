/** pointBasis: the per-point spans, basis values and d/ds of a lattice (textbook values). */
import { describe, expect, it } from 'vitest';
import { createLattice } from '../../../src/core';
import { pointBasis, POINT_BASIS_STRIDE as STRIDE } from '../../../src/core/lattice/point-basis';

// The NURBS Book ex. 2.3 / 2.4: knots 0,0,0,1,2,3,4,4,5,5,5, p = 2, u = 2.5 → span 4, N = 1/8, 3/4, 1/8 and
// dN/du = −1/2, 0, 1/2; the domain [0, 5] makes d/ds = 5 · d/du. Axis v: one quadratic Bézier segment.
const lattice = createLattice({
  size: [8, 3],
  degree: 2,
  knots: [
    [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5],
    [0, 0, 0, 1, 1, 1],
  ],
});

describe('pointBasis', () => {
  it('writes the spans, the basis values and their d/ds per axis at its stride', () => {
    const spans = new Int32Array(3);
    const values = new Float64Array(3 * STRIDE);
    const derivs = new Float64Array(3 * STRIDE);
    pointBasis(lattice, [9, 0.5, 0.25], 1, spans, values, derivs);
    expect(Array.from(spans.subarray(0, 2))).toEqual([4, 2]);
    for (const [r, v] of [1 / 8, 3 / 4, 1 / 8].entries()) expect(values[r]).toBeCloseTo(v, 15);
    for (const [r, d] of [-2.5, 0, 2.5].entries()) expect(derivs[r]).toBeCloseTo(d, 14);
    // v = 1/4 on the Bézier segment: B(1/4) = 9/16, 6/16, 1/16; B'(1/4) = −3/2, 1, 1/2.
    for (const [r, v] of [9 / 16, 6 / 16, 1 / 16].entries()) expect(values[STRIDE + r]).toBeCloseTo(v, 15);
    for (const [r, d] of [-3 / 2, 1, 1 / 2].entries()) expect(derivs[STRIDE + r]).toBeCloseTo(d, 14);
  });

  it('values without derivatives are the same, and parameters outside [0, 1] are clamped', () => {
    const spans = new Int32Array(3);
    const a = new Float64Array(3 * STRIDE);
    const b = new Float64Array(3 * STRIDE);
    pointBasis(lattice, [0.5, 0.25], 0, spans, a, new Float64Array(3 * STRIDE));
    pointBasis(lattice, [0.5, 0.25], 0, spans, b);
    expect(Array.from(b)).toEqual(Array.from(a));
    pointBasis(lattice, [-0.5, 1.5], 0, spans, a);
    pointBasis(lattice, [0, 1], 0, spans, b);
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(Array.from(spans.subarray(0, 2))).toEqual([2, 2]);
    expect([a[0], a[1], a[2]]).toEqual([1, 0, 0]);
    expect([a[STRIDE], a[STRIDE + 1], a[STRIDE + 2]]).toEqual([0, 0, 1]);
  });
});
