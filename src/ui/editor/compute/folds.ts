/**
 * det J of the map (u, v) ↦ S(u, v) on a grid of normalised parameters, the core's jacobianGrid (analytic basis
 * derivatives, NURBS by the quotient rule), signed by the frame's orientation σ: a sample with σ·det J ≤ 0 is
 * folded (the map is not one-to-one near it). A sampled test: a fold narrower than the grid spacing can slip
 * between samples (the core's certifyJacobian proves; this layer shows).
 */
import { frameOrientation, jacobianGrid, type Lattice } from '../../../core';

/** The field is sampled on at most this many points per axis (the heat texture is 256² at most). */
const MAX_FOLD_SAMPLES = 257;

export interface FoldField {
  /** σ·det J per sample, flat (a * counts[1] + b). */
  readonly det: Float64Array;
  readonly counts: readonly [number, number];
  readonly folded: number;
  readonly samples: number;
  readonly min: number;
  readonly max: number;
}

/** σ·det J on min(counts, MAX_FOLD_SAMPLES) samples per axis (the core's jacobianGrid). Allocates the field. */
export function foldField(lattice: Lattice, counts: readonly number[]): FoldField {
  const nu = Math.max(2, Math.min(counts[0], MAX_FOLD_SAMPLES));
  const nv = Math.max(2, Math.min(counts[1], MAX_FOLD_SAMPLES));
  const det = new Float64Array(nu * nv);
  jacobianGrid(lattice, [nu, nv], { out: det });
  const sigma = frameOrientation(lattice);
  let folded = 0;
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < det.length; i++) {
    const d = sigma * det[i];
    det[i] = d;
    if (d <= 0) folded++;
    if (d < min) min = d;
    if (d > max) max = d;
  }
  return { det, counts: [nu, nv], folded, samples: nu * nv, min, max };
}
