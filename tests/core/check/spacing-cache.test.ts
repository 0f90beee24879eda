// latticeSpacing is computed once per undeformed lattice (its base and frame) and reused by the interactive solves;
// a lattice with other undeformed points or another frame gets its own, and the numbers are those of the lattice.
import { describe, expect, it } from 'vitest';
import { createLattice, latticeSpacing } from '../../../src/core';

describe('latticeSpacing cache', () => {
  it('a copy of a lattice (same base and frame, other displacements) gets the same spacing object', () => {
    const l = createLattice({ size: [6, 5], frame: { origin: [1, 2], axes: [[5, 1], [0, 4]] } });
    const copy = { ...l, displacements: new Float64Array(l.displacements.length).fill(0.3) };
    const s = latticeSpacing(l);
    expect(latticeSpacing(copy)).toBe(s);
    expect(s.kind).toBe('lattice');
    // One step along u is axis u / 5, along v axis v / 4 (measured from the points, to rounding).
    [1, 0.2, 0, 1].forEach((x, i) => expect(s.vectors[i]).toBeCloseTo(x, 14));
  });

  it('another frame or other undeformed points give their own spacing', () => {
    const l = createLattice({ size: [5, 5] });
    const s = latticeSpacing(l);
    const wider = createLattice({ size: [5, 5], frame: { origin: [0, 0], axes: [[8, 0], [0, 4]] } });
    expect(latticeSpacing(wider)).not.toBe(s);
    expect(Array.from(latticeSpacing(wider).vectors)).toEqual([2, 0, 0, 1]);
    const sameBaseOtherFrame = { ...l, frame: wider.frame };
    expect(latticeSpacing(sameBaseOtherFrame)).not.toBe(s);
    const explicit = createLattice({ size: [3, 3], points: [[0, 0], [0, 1], [0, 3], [1, 0], [1, 1], [1, 3], [2, 0], [2, 1], [2, 3]] });
    expect(latticeSpacing(explicit).kind).toBe('frame-average');
  });
});
