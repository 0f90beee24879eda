/**
 * det J of the map from undeformed world points, at given points: det ∂X/∂x = det(∂x/∂u) / det(frame axes)
 * (docs/mathematics.md#sampled-jacobian: the parameter Jacobian of jacobian.ts over the frame's), 1 for the identity map.
 * Points outside the frame are left in place by the map (lattice/map.ts), so their det J is 1.
 */
import { FfdError } from '../errors';
import { frameDeterminant, worldToLocal } from '../lattice/frame';
import { evaluationControl } from '../lattice/grid';
import type { Lattice } from '../lattice/lattice';
import { evaluateJacobian } from './jacobian';

/**
 * det J at M world points (flat M·dim), `inside` the flags mapPoints returned for them (1: deformed). Writes one
 * number per point into `out` and returns it; allocates the control data (and `out` when omitted), the loop nothing.
 */
export function jacobianAtPoints(lattice: Lattice, points: ArrayLike<number>, inside: ArrayLike<number>, out?: Float64Array): Float64Array {
  const dim = lattice.dim;
  const m = points.length / dim;
  if (!Number.isInteger(m)) throw new FfdError('points', points.length, `must hold whole points of ${dim} coordinates`);
  if (inside.length !== m) throw new FfdError('inside', inside.length, `must have one flag per point (${m})`);
  const result = out ?? new Float64Array(m);
  if (result.length < m) throw new FfdError('out', result.length, `must have room for ${m} numbers`);
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  const scale = 1 / frameDeterminant(lattice.frame);
  const local = new Float64Array(3);
  const point = new Float64Array(3);
  const jac = new Float64Array(9);
  for (let i = 0; i < m; i++) {
    if (!inside[i]) {
      result[i] = 1;
      continue;
    }
    worldToLocal(lattice.frame, points, i * dim, local, 0);
    result[i] = evaluateJacobian(lattice, ctrl, comps, local, 0, point, 0, jac, 0) * scale;
  }
  return result;
}
