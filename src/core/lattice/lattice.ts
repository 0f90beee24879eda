/**
 * The control lattice of a 2D or 3D FFD (thesis §2.3, §3.3; docs/mathematics.md#the-lattice).
 *
 * Index layout, used everywhere: control point (i, j) of a 2D lattice has its coordinates at
 * `(i * size[1] + j) * dim`, control point (i, j, k) of a 3D lattice at `((i * size[1] + j) * size[2] + k) * dim`
 * (first axis slowest). `weights` (NURBS) use the same index without the `* dim`.
 */
import { FfdError, formatValue } from '../errors';
import { MAX_CONTROL_POINTS, MAX_SIZE_PER_AXIS } from '../limits';
import {
  clampedUniformKnots,
  grevilleAbscissae,
  uniformKnots,
  validateDegreeAndSize,
  validateKnots,
} from '../basis/knots';
import { createFrame, defaultFrame, localToWorld, type Frame } from './frame';
import { validateWeights } from './weights';

export type BasisKind = 'bernstein' | 'bspline' | 'nurbs';
export type KnotKind = 'clamped' | 'uniform' | 'explicit';
export type Placement = 'grid' | 'greville';

export const BASIS_KINDS: readonly BasisKind[] = ['bernstein', 'bspline', 'nurbs'];
export const PLACEMENTS: readonly Placement[] = ['grid', 'greville'];
/** Upper bounds that keep a scene file from asking for unbounded memory. */
export const AXIS_NAMES = ['u', 'v', 'w'] as const;

export interface Lattice {
  readonly dim: 2 | 3;
  /** Control points per axis. */
  readonly size: readonly number[];
  /** Degree per axis (Bernstein: size − 1). */
  readonly degree: readonly number[];
  readonly basis: BasisKind;
  /** Knot vector per axis (Bernstein: the clamped Bézier vector). */
  readonly knots: readonly Float64Array[];
  readonly knotKind: KnotKind;
  /** NURBS weights, one per control point; null for the polynomial bases. */
  readonly weights: Float64Array | null;
  readonly frame: Frame;
  readonly placement: Placement;
  /** True when the undeformed control points were given explicitly instead of placed in the frame. */
  readonly explicitPoints: boolean;
  /** Undeformed control points, N·dim. */
  readonly base: Float64Array;
  /** Control displacements ΔP, N·dim (mutable contents: the editor writes here). */
  readonly displacements: Float64Array;
}

export interface LatticeOptions {
  dim?: 2 | 3;
  size: readonly number[];
  degree?: number | readonly number[];
  basis?: BasisKind;
  knots?: 'clamped' | 'uniform' | ArrayLike<ArrayLike<number>>;
  weights?: ArrayLike<number>;
  frame?: { origin: ArrayLike<number>; axes: ArrayLike<ArrayLike<number>> };
  placement?: Placement;
  /** Explicit undeformed control points: N rows of dim numbers, or a flat N·dim array. */
  points?: ArrayLike<ArrayLike<number>> | ArrayLike<number>;
  /** Control displacements: N rows of dim numbers, or a flat N·dim array. */
  displacements?: ArrayLike<ArrayLike<number>> | ArrayLike<number>;
}

/** Number of control points. */
export function controlCount(lattice: { size: readonly number[] }): number {
  let n = 1;
  for (const s of lattice.size) n *= s;
  return n;
}

/** Flat index of control point (i, j[, k]) — multiply by dim for the coordinate offset. */
export function controlIndex(lattice: { size: readonly number[] }, i: number, j: number, k = 0): number {
  return lattice.size.length === 2 ? i * lattice.size[1] + j : (i * lattice.size[1] + j) * lattice.size[2] + k;
}

/** Multi-index (i, j[, k]) of a flat control index. Allocates the result. */
export function controlMultiIndex(lattice: { size: readonly number[] }, index: number): number[] {
  const s = lattice.size;
  if (s.length === 2) return [Math.floor(index / s[1]), index % s[1]];
  const k = index % s[2];
  const ij = Math.floor(index / s[2]);
  return [Math.floor(ij / s[1]), ij % s[1], k];
}

/**
 * Builds and validates a lattice. Defaults: dim 2, basis `bspline` (Bernstein when asked), degree min(3, size−1)
 * (Bernstein: size − 1), clamped knots, the thesis's frame (origin 0, axis a of length size[a] − 1), `grid`
 * placement, no displacements. Throws FfdError naming the field, value and rule. Allocates the lattice.
 */
export function createLattice(options: LatticeOptions): Lattice {
  const dim = options.dim ?? (options.size.length === 3 ? 3 : 2);
  if (dim !== 2 && dim !== 3) throw new FfdError('dim', dim, 'must be 2 or 3');
  const basis = options.basis ?? 'bspline';
  if (!BASIS_KINDS.includes(basis)) throw new FfdError('basis', basis, `must be one of ${BASIS_KINDS.join(', ')}`);

  if (!Array.isArray(options.size) && !ArrayBuffer.isView(options.size))
    throw new FfdError('size', options.size, `must be a list of ${dim} integers`);
  if (options.size.length !== dim) throw new FfdError('size', options.size, `must have ${dim} entries (one per axis)`);
  const size = Array.from(options.size);
  for (let a = 0; a < dim; a++) {
    if (!Number.isInteger(size[a]) || size[a] < 2 || size[a] > MAX_SIZE_PER_AXIS)
      throw new FfdError(`size[${AXIS_NAMES[a]}]`, size[a], `must be an integer from 2 to ${MAX_SIZE_PER_AXIS}`);
  }
  const count = size.reduce((x, y) => x * y, 1);
  if (count > MAX_CONTROL_POINTS)
    throw new FfdError('size', size, `must give at most ${MAX_CONTROL_POINTS} control points (gives ${count})`);

  const degree = resolveDegree(options.degree, size, basis, dim);
  const knotOpt = options.knots ?? 'clamped';
  let knotKind: KnotKind;
  const knots: Float64Array[] = [];
  if (knotOpt === 'clamped' || knotOpt === 'uniform') {
    knotKind = knotOpt;
    if (basis === 'bernstein' && knotOpt === 'uniform')
      throw new FfdError('knots', knotOpt, 'must be "clamped" for the bernstein basis (a Bézier lattice)');
    for (let a = 0; a < dim; a++)
      knots.push(knotOpt === 'clamped' ? clampedUniformKnots(size[a], degree[a]) : uniformKnots(size[a], degree[a]));
  } else if (typeof knotOpt === 'object' && knotOpt !== null && typeof (knotOpt as ArrayLike<unknown>).length === 'number') {
    knotKind = 'explicit';
    if (basis === 'bernstein') throw new FfdError('knots', 'explicit', 'must be "clamped" for the bernstein basis');
    if (knotOpt.length !== dim) throw new FfdError('knots', knotOpt.length, `must list ${dim} knot vectors (one per axis)`);
    for (let a = 0; a < dim; a++) {
      const field = `knots[${AXIS_NAMES[a]}]`;
      const v = knotOpt[a];
      if (!v || typeof v.length !== 'number') throw new FfdError(field, v, 'must be a list of numbers');
      validateKnots(v, size[a], degree[a], field);
      knots.push(Float64Array.from(v));
    }
  } else {
    throw new FfdError('knots', knotOpt, 'must be "clamped", "uniform" or a list of knot vectors');
  }

  let weights: Float64Array | null = null;
  if (basis === 'nurbs') {
    weights = new Float64Array(count).fill(1);
    if (options.weights !== undefined) {
      if (options.weights.length !== count)
        throw new FfdError('weights', options.weights.length, `must have one weight per control point (${count})`);
      validateWeights(options.weights);
      weights.set(options.weights);
    }
  } else if (options.weights !== undefined) {
    throw new FfdError('weights', formatValue(options.weights), `apply to the nurbs basis only (basis is ${basis})`);
  }

  const frame = options.frame ? createFrame(dim, options.frame.origin, options.frame.axes) : defaultFrame(dim, size);
  const placement = options.placement ?? 'grid';
  if (!PLACEMENTS.includes(placement)) throw new FfdError('placement', placement, `must be one of ${PLACEMENTS.join(', ')}`);

  let base: Float64Array;
  const explicitPoints = options.points !== undefined;
  if (options.points !== undefined) base = readPoints(options.points, count, dim, 'points');
  else base = placeControlPoints(dim, size, degree, knots, frame, placement);
  const displacements =
    options.displacements !== undefined
      ? readPoints(options.displacements, count, dim, 'displacements')
      : new Float64Array(count * dim);

  return { dim, size, degree, basis, knots, knotKind, weights, frame, placement, explicitPoints, base, displacements };
}

function resolveDegree(opt: LatticeOptions['degree'], size: number[], basis: BasisKind, dim: number): number[] {
  const degree: number[] = [];
  for (let a = 0; a < dim; a++) {
    let p: unknown;
    if (opt === undefined) p = basis === 'bernstein' ? size[a] - 1 : Math.min(3, size[a] - 1);
    else if (typeof opt === 'number') p = opt;
    else {
      if (opt.length !== dim && opt.length !== 1)
        throw new FfdError('degree', Array.from(opt), `must have 1 or ${dim} entries (one per axis)`);
      p = opt.length === 1 ? opt[0] : opt[a];
    }
    const field = `[${AXIS_NAMES[a]}]`;
    validateDegreeAndSize(size[a], p as number, field);
    if (basis === 'bernstein' && p !== size[a] - 1)
      throw new FfdError(`degree${field}`, p, `must equal size − 1 = ${size[a] - 1} for the bernstein basis (a Bézier lattice)`);
    degree.push(p as number);
  }
  return degree;
}

function readPoints(
  src: ArrayLike<ArrayLike<number>> | ArrayLike<number>,
  count: number,
  dim: number,
  field: string,
): Float64Array {
  const out = new Float64Array(count * dim);
  if (src.length === count * dim && (src.length === 0 || typeof src[0] === 'number')) {
    for (let i = 0; i < count * dim; i++) {
      const v = (src as ArrayLike<number>)[i];
      if (typeof v !== 'number' || !Number.isFinite(v))
        throw new FfdError(`${field}[${Math.floor(i / dim)}][${i % dim}]`, v, 'must be a finite number');
      out[i] = v;
    }
    return out;
  }
  if (src.length !== count) throw new FfdError(field, src.length, `must list one point per control point (${count})`);
  for (let i = 0; i < count; i++) {
    const row = (src as ArrayLike<ArrayLike<number>>)[i];
    if (!row || typeof row !== 'object' || row.length !== dim)
      throw new FfdError(`${field}[${i}]`, row, `must be a point of ${dim} numbers`);
    for (let c = 0; c < dim; c++) {
      const v = row[c];
      if (typeof v !== 'number' || !Number.isFinite(v))
        throw new FfdError(`${field}[${i}][${c}]`, v, 'must be a finite number');
      out[i * dim + c] = v;
    }
  }
  return out;
}

/**
 * Undeformed control points in the frame. `grid`: X0 + Σ (i_a/(size_a − 1))·axis_a (thesis FFD1/FFD2; with
 * clamped knots the surface points then bunch at the border, fig. 3.6). `greville`: local coordinate = the
 * Greville abscissa normalised to the knot domain, so the undeformed map is the identity (linear precision).
 */
function placeControlPoints(
  dim: 2 | 3,
  size: readonly number[],
  degree: readonly number[],
  knots: readonly Float64Array[],
  frame: Frame,
  placement: Placement,
): Float64Array {
  const coords: Float64Array[] = [];
  for (let a = 0; a < dim; a++) {
    const n = size[a];
    const p = degree[a];
    const c = new Float64Array(n);
    if (placement === 'grid') for (let i = 0; i < n; i++) c[i] = i / (n - 1);
    else {
      grevilleAbscissae(knots[a], p, n, c);
      const lo = knots[a][p];
      const hi = knots[a][n];
      for (let i = 0; i < n; i++) c[i] = (c[i] - lo) / (hi - lo);
    }
    coords.push(c);
  }
  const count = size.reduce((x, y) => x * y, 1);
  const out = new Float64Array(count * dim);
  const local = new Float64Array(3);
  const nk = dim === 3 ? size[2] : 1;
  for (let i = 0; i < size[0]; i++)
    for (let j = 0; j < size[1]; j++)
      for (let k = 0; k < nk; k++) {
        local[0] = coords[0][i];
        local[1] = coords[1][j];
        if (dim === 3) local[2] = coords[2][k];
        const idx = dim === 2 ? i * size[1] + j : (i * size[1] + j) * size[2] + k;
        localToWorld(frame, local, 0, out, idx * dim);
      }
  return out;
}

/** Deformed control points P = base + ΔP. Writes out (N·dim) and returns it; allocates only when out is omitted. */
export function deformedControlPoints(lattice: Lattice, out = new Float64Array(lattice.base.length)): Float64Array {
  const b = lattice.base;
  const d = lattice.displacements;
  for (let i = 0; i < b.length; i++) out[i] = b[i] + d[i];
  return out;
}

/** True when every axis is a single Bézier segment (size = degree + 1 with clamped knots). */
export function isBezierLattice(lattice: Lattice): boolean {
  if (lattice.basis === 'bernstein') return true;
  if (lattice.knotKind === 'uniform') return false;
  for (let a = 0; a < lattice.dim; a++) {
    const n = lattice.size[a];
    const p = lattice.degree[a];
    if (n !== p + 1) return false;
    const k = lattice.knots[a];
    for (let i = 0; i <= p; i++) if (k[i] !== k[0] || k[p + 1 + i] !== k[k.length - 1]) return false;
  }
  return true;
}

/** Deep copy (the editor keeps undo history as copies). */
export function cloneLattice(lattice: Lattice): Lattice {
  return {
    ...lattice,
    size: [...lattice.size],
    degree: [...lattice.degree],
    knots: lattice.knots.map((k) => Float64Array.from(k)),
    weights: lattice.weights ? Float64Array.from(lattice.weights) : null,
    frame: { dim: lattice.frame.dim, origin: Float64Array.from(lattice.frame.origin), axes: Float64Array.from(lattice.frame.axes) },
    base: Float64Array.from(lattice.base),
    displacements: Float64Array.from(lattice.displacements),
  };
}
