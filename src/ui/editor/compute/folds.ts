/**
 * det J of the map (u, v) ↦ S(u, v) on a grid of normalised parameters, from the analytic Jacobian of
 * src/core/check (basis derivatives, NURBS by the quotient rule), signed by the frame's orientation σ: a sample
 * with σ·det J ≤ 0 is folded (the map is not one-to-one near it). A sampled test: a fold narrower than the grid
 * spacing can slip between samples (the core's certifyJacobian proves; this layer shows).
 */
import { evaluateJacobian, evaluationControl, frameOrientation, type Lattice } from '../../../core';

/** The field is sampled on at most this many points per axis (the heat texture is 256² at most). */
export const MAX_FOLD_SAMPLES = 257;

export interface FoldField {
  /** σ·det J per sample, flat (a * counts[1] + b). */
  readonly det: Float64Array;
  readonly counts: readonly [number, number];
  readonly folded: number;
  readonly samples: number;
  readonly min: number;
  readonly max: number;
}

/** σ·det J on min(counts, MAX_FOLD_SAMPLES) samples per axis. Allocates the field; the loop allocates nothing. */
export function foldField(lattice: Lattice, counts: readonly number[]): FoldField {
  const nu = Math.max(2, Math.min(counts[0], MAX_FOLD_SAMPLES));
  const nv = Math.max(2, Math.min(counts[1], MAX_FOLD_SAMPLES));
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  const sigma = frameOrientation(lattice);
  const det = new Float64Array(nu * nv);
  const uv = new Float64Array(2);
  const point = new Float64Array(2);
  const jac = new Float64Array(4);
  let folded = 0;
  let min = Infinity;
  let max = -Infinity;
  for (let a = 0; a < nu; a++) {
    uv[0] = a / (nu - 1);
    for (let b = 0; b < nv; b++) {
      uv[1] = b / (nv - 1);
      const d = sigma * evaluateJacobian(lattice, ctrl, comps, uv, 0, point, 0, jac, 0);
      det[a * nv + b] = d;
      if (d <= 0) folded++;
      if (d < min) min = d;
      if (d > max) max = d;
    }
  }
  return { det, counts: [nu, nv], folded, samples: nu * nv, min, max };
}
