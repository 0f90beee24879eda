/** A lattice resize (src/ui/editor/edit/resize.ts, rebuildLattice): kept displacements by index, and the note. */
import { describe, expect, it } from 'vitest';
import { controlIndex, createLattice } from '../../../src/core';
import { rebuildLattice } from '../../../src/ui/editor/edit/control-ops';
import { resizeNote, resizeSummary } from '../../../src/ui/editor/edit/resize';
import { Store } from '../../../src/ui/state/store';
import { defaultView } from '../../../src/ui/state/view';

/** A 4×4 lattice with ΔP[i;j] = (i + 1, j + 1)/10 on the points of `moved`. */
function displaced(moved: [number, number][], basis: 'bspline' | 'nurbs' = 'bspline') {
  const l = createLattice({ size: [4, 4], basis });
  for (const [i, j] of moved) {
    const k = controlIndex(l, i, j);
    l.displacements[2 * k] = (i + 1) / 10;
    l.displacements[2 * k + 1] = (j + 1) / 10;
  }
  return l;
}

describe('lattice resize', () => {
  it('keeps ΔP of every point [i;j] with i < size u, j < size v, and leaves the new points undisplaced', () => {
    const l = displaced([[0, 0], [1, 2], [3, 0], [3, 1], [2, 3]]);
    const next = rebuildLattice(l, { size: [3, 5], degree: [2, 3] });
    expect(next.size).toEqual([3, 5]);
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 5; j++) {
        const k = controlIndex(next, i, j);
        const old = j < 4 ? controlIndex(l, i, j) : -1;
        const want = old < 0 ? [0, 0] : [l.displacements[2 * old], l.displacements[2 * old + 1]];
        expect([next.displacements[2 * k], next.displacements[2 * k + 1]], `[${i};${j}]`).toEqual(want);
      }
    expect([next.displacements[2 * controlIndex(next, 1, 2)], next.displacements[2 * controlIndex(next, 1, 2) + 1]]).toEqual([0.2, 0.3]);
    expect(resizeSummary(l, [3, 5])).toEqual({ kept: 3, dropped: [[3, 0], [3, 1]] });
  });

  it('keeps the NURBS weights of the points that still exist', () => {
    const l = displaced([], 'nurbs');
    l.weights![controlIndex(l, 1, 1)] = 2.5;
    l.weights![controlIndex(l, 3, 3)] = 4;
    const next = rebuildLattice(l, { size: [3, 3], degree: [2, 2] });
    expect(next.weights![controlIndex(next, 1, 1)]).toBe(2.5);
    expect(Array.from(next.weights!).filter((w) => w !== 1)).toEqual([2.5]);
    expect(resizeSummary(l, [3, 3])).toEqual({ kept: 1, dropped: [[3, 3]] });
  });

  it('says what it kept and dropped, naming the dropped points', () => {
    const l = displaced([[0, 0], [1, 1], [2, 2], [3, 0], [3, 1], [3, 3]]);
    expect(resizeNote(l, [3, 4])).toBe('Size 3×4: kept 3 displacements, dropped 3 (points [3;0], [3;1], [3;3]); Undo brings them back');
    expect(resizeNote(l, [5, 4])).toBe('Size 5×4: kept 6 displacements, dropped none');
    expect(resizeNote(displaced([]), [3, 3])).toBeNull();
    const many = displaced(Array.from({ length: 8 }, (_, n) => [3, n % 4] as [number, number]).concat([[2, 0]]));
    expect(resizeNote(many, [2, 2])).toBe('Size 2×2: kept 0 displacements, dropped 5 (points [2;0], [3;0], [3;1], [3;2], [3;3]); Undo brings them back');
  });

  it('is one undo step: Undo restores the old size and every displacement', () => {
    const l = displaced([[3, 3], [1, 1]]);
    const s = new Store(l, undefined, defaultView());
    s.replaceLattice(rebuildLattice(s.lattice, { size: [3, 3], degree: [2, 2] }));
    expect(s.lattice.size).toEqual([3, 3]);
    s.undo();
    expect(s.lattice.size).toEqual([4, 4]);
    expect(Array.from(s.lattice.displacements)).toEqual(Array.from(l.displacements));
  });
});
