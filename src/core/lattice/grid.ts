/**
 * Dense parameter grids and the control data the evaluators read.
 *
 * Parameters are normalised: u, v, w ∈ [0, 1] on every axis, mapped linearly onto the knot domain [U[p], U[n]].
 * A grid of counts (n_u, n_v[, n_w]) samples u = a/(n_u − 1); its output point (a, b[, c]) is at
 * `(a * n_v + b) * dim` (3D: `((a * n_v + b) * n_w + c) * dim`), first axis slowest like the control points.
 */
import { FfdError } from '../errors';
import { MAX_DENSITY, MAX_GRID_POINTS } from '../limits';
import { AXIS_NAMES, type Lattice } from './lattice';
import { powerOfTwoScale } from './weights';

export type OutputKind = 'deformed' | 'undeformed' | 'displacement';
export const OUTPUT_KINDS: readonly OutputKind[] = ['deformed', 'undeformed', 'displacement'];

/** The thesis's density rule: h per axis gives (size − 1)·h + 1 samples (FFD1: (3h+1)² on 4×4). */
export function gridCounts(lattice: { size: readonly number[] }, density: number | readonly number[]): number[] {
  const dim = lattice.size.length;
  const counts: number[] = [];
  for (let a = 0; a < dim; a++) {
    const h = typeof density === 'number' ? density : density.length === 1 ? density[0] : density[a];
    if (!Number.isInteger(h) || h < 1 || h > MAX_DENSITY)
      throw new FfdError(`density[${AXIS_NAMES[a]}]`, h, `must be an integer from 1 to ${MAX_DENSITY}`);
    counts.push((lattice.size[a] - 1) * h + 1);
  }
  return counts;
}

/** Throws unless counts has one integer ≥ 1 per axis and the grid is not absurdly large. */
export function validateCounts(lattice: Lattice, counts: readonly number[]): void {
  if (counts.length !== lattice.dim) throw new FfdError('grid', Array.from(counts), `must have ${lattice.dim} counts (one per axis)`);
  let total = 1;
  for (let a = 0; a < lattice.dim; a++) {
    if (!Number.isInteger(counts[a]) || counts[a] < 1)
      throw new FfdError(`grid[${AXIS_NAMES[a]}]`, counts[a], 'must be an integer of at least 1');
    total *= counts[a];
  }
  if (total > MAX_GRID_POINTS) throw new FfdError('grid', Array.from(counts), `must have at most ${MAX_GRID_POINTS} points (has ${total})`);
}

/** Normalised sample a/(n − 1) (0 for a single sample). */
export function sampleAt(a: number, n: number): number {
  return n === 1 ? 0 : a === n - 1 ? 1 : a / (n - 1);
}

/**
 * The normalised parameters of every sample of a grid of `counts`, flat in the grid's order (first axis slowest):
 * sample (a, b[, c]) holds (sampleAt(a, n_u), sampleAt(b, n_v)[, …]). Allocates the result (validate the counts
 * and the size first).
 */
export function gridParameters(counts: readonly number[]): Float64Array {
  const dim = counts.length;
  let total = 1;
  for (const n of counts) total *= n;
  const out = new Float64Array(total * dim);
  for (let p = 0; p < total; p++) {
    let rest = p;
    for (let a = dim - 1; a >= 0; a--) {
      out[p * dim + a] = sampleAt(rest % counts[a], counts[a]);
      rest = Math.floor(rest / counts[a]);
    }
  }
  return out;
}

/** Knot-domain parameter of the normalised parameter s on one axis; s = 1 maps exactly to the domain's end. */
export function knotParameter(lattice: Lattice, axis: number, s: number): number {
  const k = lattice.knots[axis];
  const lo = k[lattice.degree[axis]];
  const hi = k[lattice.size[axis]];
  if (s <= 0) return lo;
  if (s >= 1) return hi;
  return lo + s * (hi - lo);
}

/** Knot-domain parameters of the n grid samples on one axis. Allocates the result. */
export function axisParameters(lattice: Lattice, axis: number, n: number): Float64Array {
  const out = new Float64Array(n);
  for (let a = 0; a < n; a++) out[a] = knotParameter(lattice, axis, sampleAt(a, n));
  return out;
}

/** What evaluationControl returns: `comps` numbers per control point, in the lattice's control point order. */
export interface EvaluationControl {
  readonly ctrl: Float64Array;
  readonly comps: number;
}

/**
 * The control data an evaluator reads, for the requested output: `deformed` = base + ΔP, `undeformed` = base,
 * `displacement` = ΔP (the map is linear in the control points, so Σ N ΔP is deformed − undeformed; for NURBS
 * with the same weights Σ N w ΔP / Σ N w). Polynomial bases: comps = dim. NURBS: homogeneous (w·P, w),
 * comps = dim + 1, with the weights scaled exactly by a power of two so that the largest is in [1, 2) (weights.ts).
 * Allocates the result.
 */
export function evaluationControl(lattice: Lattice, output: OutputKind): EvaluationControl {
  const dim = lattice.dim;
  const n = lattice.base.length / dim;
  const w = lattice.weights;
  const comps = w ? dim + 1 : dim;
  const ctrl = new Float64Array(n * comps);
  const scale = w ? powerOfTwoScale(w) : 1;
  for (let i = 0; i < n; i++) writeControl(lattice, output, scale, ctrl, i);
  return { ctrl, comps };
}

/**
 * Writes again the entries of control points `points` (flat indices) into an evaluationControl array of the same
 * lattice and output, from the lattice's current displacements: the numbers evaluationControl would write now. For
 * a step that moves a few control points. Allocates nothing (NURBS: reads every weight once for their scale).
 */
export function updateEvaluationControl(lattice: Lattice, output: OutputKind, ctrl: Float64Array, points: readonly number[]): void {
  const scale = lattice.weights ? powerOfTwoScale(lattice.weights) : 1;
  for (const i of points) writeControl(lattice, output, scale, ctrl, i);
}

/** Control point i's entries of evaluationControl, the weights scaled by `scale`. */
function writeControl(lattice: Lattice, output: OutputKind, scale: number, ctrl: Float64Array, i: number): void {
  const dim = lattice.dim;
  const w = lattice.weights;
  const comps = w ? dim + 1 : dim;
  const b = lattice.base;
  const d = lattice.displacements;
  const useBase = output !== 'displacement';
  const useDisp = output !== 'undeformed';
  const wi = w ? w[i] * scale : 1;
  for (let c = 0; c < dim; c++) {
    const v = (useBase ? b[i * dim + c] : 0) + (useDisp ? d[i * dim + c] : 0);
    ctrl[i * comps + c] = v * wi;
  }
  if (w) ctrl[i * comps + dim] = wi;
}

/** Writes an evaluated homogeneous/affine point into out at o: divides by the weight when comps = dim + 1. */
export function storePoint(
  src: Float64Array,
  s: number,
  comps: number,
  dim: number,
  out: Float64Array | Float32Array,
  o: number,
): void {
  if (comps === dim) {
    for (let c = 0; c < dim; c++) out[o + c] = src[s + c];
  } else {
    const inv = 1 / src[s + dim];
    for (let c = 0; c < dim; c++) out[o + c] = src[s + c] * inv;
  }
}
