/**
 * Point mapping: an undeformed world point → frame local coordinates (thesis eqs. 2.69–2.71) → deformed point
 * X_ffd = Σ N(s) P (eq. 2.73 with any basis). As in Sederberg–Parry, only points inside the frame's
 * parallelepiped are deformed; points outside are returned unchanged.
 */
import { FfdError } from '../errors';
import { worldToLocal } from './frame';
import { evaluateAtKnotParameters } from './eval-pointwise';
import { evaluationControl, knotParameter, type OutputKind } from './grid';
import type { Lattice } from './lattice';
import { mapPointsByCells } from './map-cells';

/** How far (in local units) outside [0, 1] a point may lie and still count as inside (rounding at the border). */
const INSIDE_TOLERANCE = 1e-12;

export interface MapResult {
  points: Float64Array;
  /** 1 where the point was inside the frame and deformed, 0 where it was left unchanged. */
  inside: Uint8Array;
}

/**
 * The normalised parameters of the world point points[off ..] in the lattice's frame: its local coordinates
 * clamped to [0, 1], written to out[oOff ..]. Returns whether the point is inside the frame (within
 * INSIDE_TOLERANCE); only inside points are deformed. Allocates nothing.
 */
export function frameParameters(lattice: Lattice, points: ArrayLike<number>, off: number, out: Float64Array, oOff: number): boolean {
  worldToLocal(lattice.frame, points, off, out, oOff);
  let ok = true;
  for (let a = 0; a < lattice.dim; a++) {
    const s = out[oOff + a];
    if (!(s >= -INSIDE_TOLERANCE && s <= 1 + INSIDE_TOLERANCE)) ok = false;
    out[oOff + a] = Math.min(1, Math.max(0, s));
  }
  return ok;
}

/**
 * Maps M points given as a flat M·dim array: grouped by lattice cell when there are enough of them (map-cells.ts),
 * else point by point. Allocates the result arrays (or writes `out` when given).
 */
export function mapPoints(lattice: Lattice, points: ArrayLike<number>, out?: Float64Array): MapResult {
  const dim = lattice.dim;
  if (points.length % dim !== 0)
    throw new FfdError('points', points.length, `must hold whole points of ${dim} coordinates`);
  const m = points.length / dim;
  const result = out ?? new Float64Array(points.length);
  const inside = new Uint8Array(m);
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  if (mapPointsByCells(lattice, ctrl, comps, points, result, inside, INSIDE_TOLERANCE) >= 0) {
    for (let i = 0; i < m; i++) if (!inside[i]) for (let c = 0; c < dim; c++) result[i * dim + c] = points[i * dim + c];
    return { points: result, inside };
  }
  const params = new Float64Array(3);
  for (let i = 0; i < m; i++) {
    const ok = frameParameters(lattice, points, i * dim, params, 0);
    if (ok) {
      for (let a = 0; a < dim; a++) params[a] = knotParameter(lattice, a, params[a]);
      evaluateAtKnotParameters(lattice, ctrl, comps, params, 0, result, i * dim);
      inside[i] = 1;
    } else for (let c = 0; c < dim; c++) result[i * dim + c] = points[i * dim + c];
  }
  return { points: result, inside };
}

/**
 * The lattice at normalised parameters uvw ∈ [0, 1]^dim. Allocates the control data and the result; use the
 * grid evaluators for many points.
 */
export function evaluateAtNormalised(lattice: Lattice, uvw: ArrayLike<number>, output: OutputKind = 'deformed'): Float64Array {
  const dim = lattice.dim;
  if (uvw.length !== dim) throw new FfdError('parameters', Array.from(uvw), `must have ${dim} entries`);
  const params = new Float64Array(dim);
  for (let a = 0; a < dim; a++) {
    const s = uvw[a];
    if (!(s >= 0 && s <= 1)) throw new FfdError(`parameters[${a}]`, s, 'must be a number in [0, 1]');
    params[a] = knotParameter(lattice, a, s);
  }
  const { ctrl, comps } = evaluationControl(lattice, output);
  const out = new Float64Array(dim);
  evaluateAtKnotParameters(lattice, ctrl, comps, params, 0, out, 0);
  return out;
}
