/** Lattices and requests whose `norm` solves were saved (fixtures/direct-norm-baseline.json) before the energies came. */
import type { LatticeOptions, ManipConstraint, ManipOptions } from '../../../src/core';

export interface NormCase {
  name: string;
  lattice: LatticeOptions;
  constraints: ManipConstraint[];
  options: ManipOptions;
}

export const NORM_CASES: NormCase[] = [
  { name: 'thesis 4x4 one point', lattice: { size: [4, 4] }, constraints: [{ at: [0.5, 0.5], by: [0.3, 0.2] }], options: {} },
  {
    name: '6x5 bspline two points, border pinned',
    lattice: { size: [6, 5], basis: 'bspline', degree: 3 },
    constraints: [{ at: [0.3, 0.4], by: [0.2, -0.1] }, { at: [0.7, 0.6], to: [3.1, 2.2] }],
    options: { pinBorder: true },
  },
  {
    name: '8x8 uniform cubic, boundary pinned, limit',
    lattice: { size: [8, 8], basis: 'bspline', knots: 'uniform', degree: 3 },
    constraints: [{ at: [0.45, 0.55], by: [0.4, 0.3] }, { at: [0.2, 0.8], by: [0, 0] }],
    options: { pin: 'boundary', limit: 0.48, onLimit: 'scale' },
  },
  {
    name: '5x4 nurbs with weights, three points',
    lattice: { size: [5, 4], basis: 'nurbs', degree: 2, weights: Array.from({ length: 20 }, (_, i) => 1 + 0.1 * (i % 3)) },
    constraints: [{ at: [0.1, 0.2], by: [0.1, 0.1] }, { at: [0.5, 0.5], by: [-0.2, 0.05] }, { at: [0.9, 0.7], by: [0.05, -0.3] }],
    options: { pin: [[0, 0], [4, 3]] },
  },
  {
    name: '4x4x4 bernstein 3D',
    lattice: { dim: 3, size: [4, 4, 4] },
    constraints: [{ at: [0.5, 0.5, 0.5], by: [0.1, 0.2, 0.3] }, { at: [0.2, 0.7, 0.4], by: [0, 0, -0.1] }],
    options: {},
  },
  {
    name: '5x5x4 bspline 3D, border pinned, conflicting',
    lattice: { dim: 3, size: [5, 5, 4], basis: 'bspline', degree: [2, 2, 3] },
    constraints: [{ at: [0.5, 0.5, 0.5], by: [0.1, 0, 0] }, { at: [0.5, 0.5, 0.5], by: [-0.1, 0, 0] }],
    options: { pinBorder: true },
  },
];
