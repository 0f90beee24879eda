/** det J of the world map at given points (src/core/check/jacobian-points.ts): the grid's det J, finite differences, 1 outside. */
import { describe, expect, it } from 'vitest';
import { createLattice, jacobianAtPoints, jacobianGrid, mapPoints } from '../../../src/core';
import { mulberry32, randomLattice } from '../../util/random-lattice';

describe('jacobianAtPoints', () => {
  it('equals jacobianGrid (world) at the grid samples, for every basis, 2D and 3D', () => {
    for (const seed of [1, 2, 3, 4, 5, 6, 7, 8]) {
      const lat = randomLattice(seed * 6151, { dim: seed % 2 ? 2 : 3, maxSize: 5 });
      const counts = lat.size.map((s) => s + 1);
      // The world points of the grid's samples: local (a/(n − 1), …) through the frame.
      const n = counts.reduce((x, y) => x * y, 1);
      const dim = lat.dim;
      const world = new Float64Array(n * dim);
      for (let i = 0; i < n; i++) {
        const idx = dim === 2 ? [Math.floor(i / counts[1]), i % counts[1]] : [Math.floor(i / (counts[1] * counts[2])), Math.floor(i / counts[2]) % counts[1], i % counts[2]];
        for (let c = 0; c < dim; c++) {
          let v = lat.frame.origin[c];
          for (let a = 0; a < dim; a++) v += (idx[a] / (counts[a] - 1)) * lat.frame.axes[a * dim + c];
          world[i * dim + c] = v;
        }
      }
      const grid = jacobianGrid(lat, counts, { respectTo: 'world' });
      const got = jacobianAtPoints(lat, world, mapPoints(lat, world).inside);
      for (let i = 0; i < n; i++) expect(got[i]).toBeCloseTo(grid[i], 9);
    }
  });

  it('equals det of central finite differences of mapPoints inside the frame', () => {
    const rand = mulberry32(5);
    const lat = createLattice({ size: [4, 3, 3], displacements: Array.from({ length: 36 * 3 }, () => (rand() - 0.5) * 0.4) });
    const h = 1e-6;
    for (let t = 0; t < 20; t++) {
      const x = [0.2 + 2.6 * rand(), 0.2 + 1.6 * rand(), 0.2 + 1.6 * rand()];
      const J: number[][] = [[], [], []];
      for (let a = 0; a < 3; a++) {
        const p = [...x], m = [...x];
        p[a] += h;
        m[a] -= h;
        const fp = mapPoints(lat, p).points, fm = mapPoints(lat, m).points;
        for (let c = 0; c < 3; c++) J[c][a] = (fp[c] - fm[c]) / (2 * h);
      }
      const det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) + J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
      expect(jacobianAtPoints(lat, x, [1])[0]).toBeCloseTo(det, 6);
    }
  });

  it('is 1 where the point lies outside the frame, and checks its inputs', () => {
    const lat = createLattice({ size: [3, 3], displacements: Array.from({ length: 18 }, (_, i) => 0.1 * (i % 3)) });
    const pts = [5, 5, 1, 1];
    const { inside } = mapPoints(lat, pts);
    expect(Array.from(inside)).toEqual([0, 1]);
    expect(jacobianAtPoints(lat, pts, inside)[0]).toBe(1);
    expect(() => jacobianAtPoints(lat, [1, 2, 3], [1])).toThrow('points must hold whole points of 2 coordinates (got 3)');
    expect(() => jacobianAtPoints(lat, pts, [1])).toThrow('inside must have one flag per point (2) (got 1)');
  });
});
