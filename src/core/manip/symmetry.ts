/**
 * Mirror symmetry of direct manipulation (docs/mathematics.md#smooth-direct-manipulation): a plane (2D: a line)
 * n·x = c in world coordinates; every control point i is tied to the control point m(i) whose undeformed position
 * is the mirror image of its own, ΔP_m(i) = R ΔP_i with R = I − 2nnᵀ, and a point on the plane (m(i) = i) moves
 * only within it (n·ΔP_i = 0). The solve runs on the reduced unknowns (reduced-unknowns.ts), so the result is
 * symmetric to round-off. A lattice that is not symmetric about the plane (a control point, or a NURBS weight,
 * without a mirror within the tolerance) is refused.
 */
import { FfdError } from '../errors';
import { controlCount, controlMultiIndex, type Lattice } from '../lattice/lattice';

const AXES = ['x', 'y', 'z'] as const;

/** A mirror plane: the world plane axis = at (default: through the frame's centre), or by a point and a normal. */
export type SymmetrySpec = { axis: 'x' | 'y' | 'z'; at?: number } | { point: ArrayLike<number>; normal: ArrayLike<number> };

export interface Mirror {
  /** m(i): the mirror control point of each control point (i itself on the plane). */
  partner: Int32Array;
  /** Unit normal n (dim numbers) and offset c of the plane n·x = c. */
  normal: Float64Array;
  offset: number;
  /** R = I − 2nnᵀ, dim×dim row-major. */
  reflection: Float64Array;
}

/** Relative tolerance (of the frame's diameter) within which a mirror image counts as a control point. */
export const MIRROR_TOLERANCE = 1e-9;

function frameCentre(lattice: Lattice): Float64Array {
  const dim = lattice.dim;
  const c = Float64Array.from(lattice.frame.origin);
  for (let a = 0; a < dim; a++) for (let k = 0; k < dim; k++) c[k] += lattice.frame.axes[a * dim + k] / 2;
  return c;
}

/** The plane of a spec: unit normal and offset. Throws FfdError naming the field. */
function plane(lattice: Lattice, spec: SymmetrySpec): { n: Float64Array; c: number } {
  const dim = lattice.dim;
  if (!spec || typeof spec !== 'object') throw new FfdError('symmetry', spec, 'must be {axis: "x" | "y" | "z", at?} or {point, normal}');
  if ('axis' in spec) {
    const a = AXES.indexOf(spec.axis);
    if (a < 0 || a >= dim) throw new FfdError('symmetry.axis', spec.axis, `must be one of ${AXES.slice(0, dim).join(', ')}`);
    if (spec.at !== undefined && (typeof spec.at !== 'number' || !Number.isFinite(spec.at)))
      throw new FfdError('symmetry.at', spec.at, 'must be a finite number (the plane\'s world coordinate)');
    const n = new Float64Array(dim);
    n[a] = 1;
    return { n, c: spec.at ?? frameCentre(lattice)[a] };
  }
  const { point, normal } = spec as { point: ArrayLike<number>; normal: ArrayLike<number> };
  for (const [f, v] of [['symmetry.point', point], ['symmetry.normal', normal]] as const) {
    if (!v || typeof v !== 'object' || v.length !== dim) throw new FfdError(f, v, `must be ${dim} numbers`);
    for (let k = 0; k < dim; k++) if (typeof v[k] !== 'number' || !Number.isFinite(v[k])) throw new FfdError(`${f}[${k}]`, v[k], 'must be a finite number');
  }
  let len = 0;
  for (let k = 0; k < dim; k++) len += normal[k] * normal[k];
  len = Math.sqrt(len);
  if (!(len > 0)) throw new FfdError('symmetry.normal', Array.from(normal), 'must not be the zero vector');
  const n = new Float64Array(dim);
  let c = 0;
  for (let k = 0; k < dim; k++) {
    n[k] = normal[k] / len;
    c += n[k] * point[k];
  }
  return { n, c };
}

/**
 * The mirror pairing of the lattice's control points about the plane of `spec`. Throws FfdError naming the
 * first control point (multi-index and position) whose mirror image is no control point within
 * MIRROR_TOLERANCE·diameter, or whose partner has another NURBS weight. Allocates; O(N²).
 */
export function mirrorOf(lattice: Lattice, spec: SymmetrySpec): Mirror {
  const dim = lattice.dim;
  const N = controlCount(lattice);
  const { n, c } = plane(lattice, spec);
  const R = new Float64Array(dim * dim);
  for (let r = 0; r < dim; r++) for (let k = 0; k < dim; k++) R[r * dim + k] = (r === k ? 1 : 0) - 2 * n[r] * n[k];
  const base = lattice.base;
  let diam = 0;
  for (let a = 0; a < dim; a++) for (let k = 0; k < dim; k++) diam += lattice.frame.axes[a * dim + k] ** 2;
  const tol = MIRROR_TOLERANCE * Math.max(1, Math.sqrt(diam));
  const partner = new Int32Array(N).fill(-1);
  const img = new Float64Array(dim);
  for (let i = 0; i < N; i++) {
    let s = 0;
    for (let k = 0; k < dim; k++) s += n[k] * base[i * dim + k];
    for (let k = 0; k < dim; k++) img[k] = base[i * dim + k] - 2 * (s - c) * n[k];
    let best = -1, bestD = Infinity;
    for (let j = 0; j < N; j++) {
      let d = 0;
      for (let k = 0; k < dim; k++) d += (base[j * dim + k] - img[k]) ** 2;
      if (d < bestD) {
        bestD = d;
        best = j;
      }
    }
    const where = `control point [${controlMultiIndex(lattice, i).join(',')}] at (${Array.from(base.subarray(i * dim, (i + 1) * dim)).join(', ')})`;
    if (Math.sqrt(bestD) > tol)
      throw new FfdError('symmetry', describe(spec), `needs a lattice symmetric about the plane: ${where} has no mirror image among the control points (nearest at distance ${Math.sqrt(bestD)} > ${tol})`);
    const w = lattice.weights;
    if (w && Math.abs(w[i] - w[best]) > 1e-12 * Math.max(w[i], w[best]))
      throw new FfdError('symmetry', describe(spec), `needs symmetric NURBS weights: ${where} has weight ${w[i]}, its mirror [${controlMultiIndex(lattice, best).join(',')}] ${w[best]}`);
    partner[i] = best;
  }
  return { partner, normal: n, offset: c, reflection: R };
}

/** The spec as plain values, for messages and reports. */
export function describe(spec: SymmetrySpec): string {
  if ('axis' in spec) return `mirror ${spec.axis}${spec.at === undefined ? ' (through the frame centre)' : ` = ${spec.at}`}`;
  return `mirror through (${Array.from(spec.point).join(', ')}) normal (${Array.from(spec.normal).join(', ')})`;
}
