/** Frames of extreme size: independence is tested scale-free; a volume no double holds is named as such. */
import { describe, expect, it } from 'vitest';
import { createFrame, createLattice, evaluateGrid, worldToLocal } from '../../../src/core';

describe('frame scale', () => {
  it('axes of length 1e200 are independent; their determinant overflows, and the message says that', () => {
    const big = () => createFrame(2, [0, 0], [[1e200, 0], [0, 1e200]]);
    expect(big).toThrow(/^frame\.axes must span a volume a double holds: the axes are independent, but their lengths \(1\.00e\+200, 1\.00e\+200\) give a determinant that overflows \(scale the coordinates down\)/);
    expect(big).not.toThrow(/linearly independent/);
    expect(() => createFrame(3, [0, 0, 0], [[1e-120, 0, 0], [0, 1e-120, 0], [0, 0, 1e-120]])).toThrow(/determinant that underflows \(scale the coordinates up\)/);
  });
  it('dependent axes are refused at any scale, independent ones accepted and used exactly', () => {
    for (const L of [1e-100, 1, 1e100]) {
      expect(() => createFrame(2, [0, 0], [[L, 2 * L], [2 * L, 4 * L]])).toThrow(/must be linearly independent/);
      const f = createFrame(2, [L, 0], [[L, 0], [0, 2 * L]]);
      expect(Array.from(worldToLocal(f, [2 * L, L], 0, new Float64Array(2)))).toEqual([1, 0.5]);
    }
    const l = createLattice({ size: [3, 3], frame: { origin: [0, 0], axes: [[1e150, 0], [0, 1e150]] }, placement: 'greville' });
    expect(Array.from(evaluateGrid(l, [2, 2]))).toEqual([0, 0, 0, 1e150, 1e150, 0, 1e150, 1e150]);
  });
});
