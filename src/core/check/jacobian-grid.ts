/**
 * det J on a dense grid of normalised parameters: the one home of the sampled Jacobian determinant, used by
 * `ffd check` (sampleJacobian), the page's fold layer, the CPU evaluator backend and the GPU parity tests. The
 * grid is evaluateGrid's: counts samples per axis at u = a/(n − 1), one number per sample, first axis slowest.
 * A sampled test: a fold narrower than the grid spacing can slip between samples (certifyJacobian proves).
 */
import { FfdError } from '../errors';
import { MAX_JACOBIAN_SAMPLES } from '../limits';
import { axisBasisTable } from '../lattice/basis-table';
import { frameDeterminant } from '../lattice/frame';
import { evaluationControl, gridCounts, sampleAt, validateCounts } from '../lattice/grid';
import type { Lattice } from '../lattice/lattice';
import { frameOrientation, jacobianOfLoadedBasis, loadTableSample, mapOrientation } from './jacobian';
import { separableJacobianGrid } from './jacobian-separable';

/**
 * `pointwise`: per sample the tensor sum of jacobianAt (the sampled check's numbers); `separable`: rows collapsed
 * once, as the `fast` evaluator and the GPU Jacobian pass do (jacobian-separable.ts). They agree to ~1e-15
 * relative and round differently.
 */
export type JacobianSummation = 'pointwise' | 'separable';
const JACOBIAN_SUMMATIONS: readonly JacobianSummation[] = ['pointwise', 'separable'];

export interface JacobianGridOptions {
  /**
   * `parameters` (default): det ∂x/∂u with respect to the normalised parameters; `world`: det ∂X/∂x of the map
   * from the undeformed world point, i.e. that divided by det(frame axes) — 1 for the identity map, ≤ 0 at a fold
   * whatever the frame's orientation (what the GPU Jacobian pass returns).
   */
  readonly respectTo?: 'parameters' | 'world';
  /** Default `pointwise`. */
  readonly summation?: JacobianSummation;
  /** Caller's buffer of at least counts-product numbers; allocated (Float64Array) when omitted. */
  readonly out?: Float64Array | Float32Array;
}

/**
 * det J at every sample of a counts grid (one number per sample, the order of evaluateGrid). Returns `out`.
 * Allocates the basis tables (and, separable, the homogeneous control points and a row buffer); the loops
 * allocate nothing.
 */
export function jacobianGrid(lattice: Lattice, counts: readonly number[], options: JacobianGridOptions = {}): Float64Array | Float32Array {
  const respectTo = options.respectTo ?? 'parameters';
  if (respectTo !== 'parameters' && respectTo !== 'world') throw new FfdError('respectTo', respectTo, 'must be parameters or world');
  const summation = options.summation ?? 'pointwise';
  if (!JACOBIAN_SUMMATIONS.includes(summation)) throw new FfdError('summation', summation, `must be one of ${JACOBIAN_SUMMATIONS.join(', ')}`);
  validateCounts(lattice, counts);
  const total = counts.reduce((a, b) => a * b, 1);
  const out = options.out ?? new Float64Array(total);
  if (out.length < total) throw new FfdError('out', out.length, `must have room for ${total} numbers`);
  const scale = respectTo === 'world' ? 1 / frameDeterminant(lattice.frame) : 1;
  if (summation === 'separable') separableJacobianGrid(lattice, counts, scale, out);
  else pointwiseJacobianGrid(lattice, counts, scale, out);
  return out;
}

function pointwiseJacobianGrid(lattice: Lattice, counts: readonly number[], scale: number, out: Float64Array | Float32Array): void {
  const dim = lattice.dim;
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  const tables = counts.map((n, a) => axisBasisTable(lattice, a, n, true));
  const nw = dim === 3 ? counts[2] : 1;
  const jac = new Float64Array(9);
  const point = new Float64Array(3);
  let i = 0;
  for (let a = 0; a < counts[0]; a++) {
    loadTableSample(tables[0], a, 0);
    for (let b = 0; b < counts[1]; b++) {
      loadTableSample(tables[1], b, 1);
      for (let c = 0; c < nw; c++, i++) {
        if (dim === 3) loadTableSample(tables[2], c, 2);
        const d = jacobianOfLoadedBasis(lattice, ctrl, comps, point, 0, jac, 0);
        out[i] = d * scale;
      }
    }
  }
}

export interface FoldedSample {
  /** Normalised parameters of the sample. */
  params: number[];
  det: number;
}

export interface JacobianSampleOptions {
  /** Thesis density rule: (size − 1)·H + 1 samples per axis (default 8). Ignored when `counts` is given. */
  density?: number;
  /** Samples per axis (≥ 2 each), instead of `density`. */
  counts?: readonly number[];
  /** Orientation σ (default: mapOrientation — the frame's, or its opposite for a mirrored lattice). */
  orientation?: 1 | -1;
  /** How many folded samples to list (default 20). */
  maxLocations?: number;
}

export interface JacobianSampleReport {
  counts: number[];
  samples: number;
  /** σ: folded samples are those with σ·det J ≤ 0. */
  orientation: 1 | -1;
  /** The frame's orientation; σ = −frameOrientation means the map mirrors the frame (no fold). */
  frameOrientation: 1 | -1;
  /** Smallest and largest det J over the samples (raw, not multiplied by σ). */
  min: number;
  max: number;
  minAt: number[];
  maxAt: number[];
  /** Samples with σ·det J ≤ 0. */
  foldedSamples: number;
  foldedFraction: number;
  /** Grid cells (between neighbouring samples) with at least one folded corner. */
  cells: number;
  foldedCells: number;
  foldedCellFraction: number;
  /** The first `maxLocations` folded samples, in grid order. */
  locations: FoldedSample[];
}

/**
 * det J on a dense grid of normalised parameters (jacobianGrid, pointwise): its range, and the fraction and
 * location of folded samples and cells. A sampled test: it can miss a fold between samples (see certifyJacobian
 * for a proof). Allocates the determinants (one number per sample) and the report.
 */
export function sampleJacobian(lattice: Lattice, options: JacobianSampleOptions = {}): JacobianSampleReport {
  const dim = lattice.dim;
  let counts: number[];
  if (options.counts !== undefined) {
    counts = Array.from(options.counts);
    validateCounts(lattice, counts);
    counts.forEach((c, a) => {
      if (c < 2) throw new FfdError(`counts[${a}]`, c, 'must be at least 2 (the grid must have cells)');
    });
  } else counts = gridCounts(lattice, options.density ?? 8);
  const samples = counts.reduce((a, b) => a * b, 1);
  if (samples > MAX_JACOBIAN_SAMPLES)
    throw new FfdError(
      options.counts !== undefined ? 'counts' : 'density',
      options.counts !== undefined ? counts.join('x') : (options.density ?? 8),
      `gives ${counts.join('×')} = ${samples} det J samples, more than the ${MAX_JACOBIAN_SAMPLES} the sampled test computes (MAX_JACOBIAN_SAMPLES): sample fewer points`,
    );
  const sigma = options.orientation ?? mapOrientation(lattice);
  if (sigma !== 1 && sigma !== -1) throw new FfdError('orientation', sigma, 'must be 1 or -1');
  const maxLocations = options.maxLocations ?? 20;
  const det = jacobianGrid(lattice, counts);
  const nw = dim === 3 ? counts[2] : 1;
  const total = det.length;
  const folded = (i: number): boolean => !(sigma * det[i] > 0);
  let min = Infinity, max = -Infinity, minI = 0, maxI = 0, nFolded = 0;
  const locations: FoldedSample[] = [];
  for (let i = 0; i < total; i++) {
    const d = det[i];
    if (d < min) {
      min = d;
      minI = i;
    }
    if (d > max) {
      max = d;
      maxI = i;
    }
    if (folded(i)) {
      nFolded++;
      if (locations.length < maxLocations) locations.push({ params: sampleParams(counts, i), det: d });
    }
  }
  let cells = 0, foldedCells = 0;
  const cw = dim === 3 ? counts[2] - 1 : 1;
  for (let a = 0; a + 1 < counts[0]; a++)
    for (let b = 0; b + 1 < counts[1]; b++)
      for (let c = 0; c < cw; c++) {
        cells++;
        let any = false;
        for (let corner = 0; corner < (dim === 3 ? 8 : 4) && !any; corner++) {
          const aa = a + (corner & 1), bb = b + ((corner >> 1) & 1), cc = dim === 3 ? c + ((corner >> 2) & 1) : 0;
          any = folded((aa * counts[1] + bb) * nw + cc);
        }
        if (any) foldedCells++;
      }
  return {
    counts,
    samples: total,
    orientation: sigma,
    frameOrientation: frameOrientation(lattice),
    min,
    max,
    minAt: sampleParams(counts, minI),
    maxAt: sampleParams(counts, maxI),
    foldedSamples: nFolded,
    foldedFraction: nFolded / total,
    cells,
    foldedCells,
    foldedCellFraction: foldedCells / cells,
    locations,
  };
}

function sampleParams(counts: readonly number[], i: number): number[] {
  if (counts.length === 2) return [sampleAt(Math.floor(i / counts[1]), counts[0]), sampleAt(i % counts[1], counts[1])];
  const c = i % counts[2];
  const ab = Math.floor(i / counts[2]);
  return [sampleAt(Math.floor(ab / counts[1]), counts[0]), sampleAt(ab % counts[1], counts[1]), sampleAt(c, counts[2])];
}
