/**
 * The lattice frame: the Sederberg–Parry parallelepiped X0 + sS + tT (+ uU) (thesis §2.3.1, eq. 2.68; local coordinates eqs. 2.69–2.71).
 * Layout: `origin` has dim entries; `axes` holds axis a's vector at axes[a*dim .. a*dim+dim−1].
 */
import { FfdError } from '../errors';

/** The smallest positive normal double, 2⁻¹⁰²²: below it a determinant has lost its relative precision. */
const MIN_NORMAL = 2 ** -1022;

export interface Frame {
  readonly dim: 2 | 3;
  readonly origin: Float64Array;
  readonly axes: Float64Array;
}

/**
 * Builds and validates a frame; the axes must be finite, linearly independent (tested on the unit axes, so the test
 * does not depend on their lengths) and span a volume whose determinant is a normal double. Allocates the frame.
 */
export function createFrame(dim: 2 | 3, origin: ArrayLike<number>, axes: ArrayLike<ArrayLike<number>>): Frame {
  if (origin.length !== dim) throw new FfdError('frame.origin', Array.from(origin), `must have ${dim} coordinates`);
  if (axes.length !== dim) throw new FfdError('frame.axes', axes.length, `must list ${dim} axis vectors`);
  const o = new Float64Array(dim);
  const ax = new Float64Array(dim * dim);
  for (let c = 0; c < dim; c++) {
    if (typeof origin[c] !== 'number' || !Number.isFinite(origin[c]))
      throw new FfdError(`frame.origin[${c}]`, origin[c], 'must be a finite number');
    o[c] = origin[c];
  }
  for (let a = 0; a < dim; a++) {
    const v = axes[a];
    if (!v || v.length !== dim) throw new FfdError(`frame.axes[${a}]`, v, `must be a vector of ${dim} numbers`);
    for (let c = 0; c < dim; c++) {
      if (typeof v[c] !== 'number' || !Number.isFinite(v[c]))
        throw new FfdError(`frame.axes[${a}][${c}]`, v[c], 'must be a finite number');
      ax[a * dim + c] = v[c];
    }
  }
  const frame: Frame = { dim, origin: o, axes: ax };
  // Independence is scale-free: the determinant of the unit axes (|sin| of the angle in 2D) must exceed 1e-12.
  const unit = new Float64Array(dim * dim);
  const lengths: number[] = [];
  for (let a = 0; a < dim; a++) {
    const len = dim === 2 ? Math.hypot(ax[a * 2], ax[a * 2 + 1]) : Math.hypot(ax[a * 3], ax[a * 3 + 1], ax[a * 3 + 2]);
    lengths.push(len);
    for (let c = 0; c < dim; c++) unit[a * dim + c] = len > 0 ? ax[a * dim + c] / len : 0;
  }
  const axesValue = () => Array.from(axes, (v) => Array.from(v));
  if (!(Math.abs(frameDeterminant({ dim, origin: o, axes: unit })) > 1e-12))
    throw new FfdError('frame.axes', axesValue(), 'must be linearly independent (the parallelepiped has no volume)');
  const det = Math.abs(frameDeterminant(frame));
  if (!(det >= MIN_NORMAL && det < Infinity))
    throw new FfdError(
      'frame.axes',
      axesValue(),
      det === Infinity
        ? `must span a volume a double holds: the axes are independent, but their lengths (${lengths.map((l) => l.toPrecision(3)).join(', ')}) give a determinant that overflows (scale the coordinates down)`
        : `must span a volume a double holds: the axes are independent, but their lengths (${lengths.map((l) => l.toPrecision(3)).join(', ')}) give a determinant that underflows (scale the coordinates up)`,
    );
  return frame;
}

/** Axis-aligned frame of the thesis: origin 0, axis a = (size[a] − 1) lattice units along coordinate a. */
export function defaultFrame(dim: 2 | 3, size: readonly number[]): Frame {
  const axes: number[][] = [];
  for (let a = 0; a < dim; a++) {
    const v = new Array<number>(dim).fill(0);
    v[a] = size[a] - 1;
    axes.push(v);
  }
  return createFrame(dim, new Array<number>(dim).fill(0), axes);
}

/** det[S T] (2D) or S·(T×U) (3D). */
export function frameDeterminant(frame: Frame): number {
  const a = frame.axes;
  if (frame.dim === 2) return a[0] * a[3] - a[1] * a[2];
  return (
    a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6])
  );
}

/**
 * Local coordinates (s, t[, u]) of the world point x (thesis eqs. 2.69–2.71):
 * s = (T×U)·(X−X0) / ((T×U)·S), t = (S×U)·(X−X0) / ((S×U)·T), u = (S×T)·(X−X0) / ((S×T)·U);
 * in 2D the same by Cramer's rule. Reads x[xOffset ..], writes out[outOffset ..]. Allocates nothing.
 */
export function worldToLocal(
  frame: Frame,
  x: ArrayLike<number>,
  xOffset: number,
  out: Float64Array,
  outOffset = 0,
): Float64Array {
  const o = frame.origin;
  const a = frame.axes;
  if (frame.dim === 2) {
    const dx = x[xOffset] - o[0];
    const dy = x[xOffset + 1] - o[1];
    const det = a[0] * a[3] - a[1] * a[2];
    out[outOffset] = (dx * a[3] - dy * a[2]) / det;
    out[outOffset + 1] = (a[0] * dy - a[1] * dx) / det;
    return out;
  }
  const dx = x[xOffset] - o[0];
  const dy = x[xOffset + 1] - o[1];
  const dz = x[xOffset + 2] - o[2];
  const sx = a[0], sy = a[1], sz = a[2];
  const tx = a[3], ty = a[4], tz = a[5];
  const ux = a[6], uy = a[7], uz = a[8];
  // T×U, S×U, S×T
  const tuX = ty * uz - tz * uy, tuY = tz * ux - tx * uz, tuZ = tx * uy - ty * ux;
  const suX = sy * uz - sz * uy, suY = sz * ux - sx * uz, suZ = sx * uy - sy * ux;
  const stX = sy * tz - sz * ty, stY = sz * tx - sx * tz, stZ = sx * ty - sy * tx;
  out[outOffset] = (tuX * dx + tuY * dy + tuZ * dz) / (tuX * sx + tuY * sy + tuZ * sz);
  out[outOffset + 1] = (suX * dx + suY * dy + suZ * dz) / (suX * tx + suY * ty + suZ * tz);
  out[outOffset + 2] = (stX * dx + stY * dy + stZ * dz) / (stX * ux + stY * uy + stZ * uz);
  return out;
}

/** World point X0 + Σ local[a]·axis_a. Writes out[outOffset ..]. Allocates nothing. */
export function localToWorld(
  frame: Frame,
  local: ArrayLike<number>,
  localOffset: number,
  out: Float64Array,
  outOffset = 0,
): Float64Array {
  const dim = frame.dim;
  for (let c = 0; c < dim; c++) {
    let v = frame.origin[c];
    for (let a = 0; a < dim; a++) v += local[localOffset + a] * frame.axes[a * dim + c];
    out[outOffset + c] = v;
  }
  return out;
}
