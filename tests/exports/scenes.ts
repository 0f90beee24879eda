/** Scenes the export tests share: the thesis's examples (docs/thesis.md#figures-as-presets) and a few awkward cases. */
import { controlIndex, createLattice, evaluateGrid, gridCounts, type Lattice, type Method } from '../../src/core';

/** Moves control point (i, j[, k]) by d, adding up like `--move`. */
export function move(lat: Lattice, index: number[], d: number[]): Lattice {
  const o = controlIndex(lat, index[0], index[1], index[2] ?? 0) * lat.dim;
  d.forEach((v, c) => (lat.displacements[o + c] += v));
  return lat;
}

/** Thesis tables 3.1/3.2: 4×4 lattice, [1;1] moved by (0.9, 0.6), density 2 (7×7), displacements. */
export function thesisDisplacements(method: Method = 'fast', density = 2) {
  const lat = move(createLattice({ size: [4, 4] }), [1, 1], [0.9, 0.6]);
  const counts = gridCounts(lat, density);
  return { lat, counts, values: evaluateGrid(lat, counts, { method, output: 'displacement' }) };
}

/** Fig. 3.3: [1;1] by (0.3, 0.4), density 4. */
export function fig33(): Lattice {
  return move(createLattice({ size: [4, 4] }), [1, 1], [0.3, 0.4]);
}

/** Fig. 3.8: 10×12 cubic lattice, [6;8] by (0.8, 0.6) and [8;9] by (−0.8, −0.9). */
export function fig38(): Lattice {
  return move(move(createLattice({ size: [10, 12] }), [6, 8], [0.8, 0.6]), [8, 9], [-0.8, -0.9]);
}
