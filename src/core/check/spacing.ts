/**
 * Control displacements measured in units of the lattice spacing, the unit of the one-to-one bounds
 * (thesis Theorem 17; Lee et al. 1996; Choi & Lee 2000): component a of ΔP in the lattice's own coordinates,
 * where one step from control point i to i+1 along axis a has length 1.
 */
import { AXIS_NAMES, controlCount, controlMultiIndex, type Lattice } from '../lattice/lattice';

export interface LatticeSpacing {
  /**
   * `lattice`: the undeformed control points form an affine grid base₀ + Σ i_a·e_a (every `grid` placement, and
   * `greville` on uniform knots), e_a measured from the points. `frame-average`: they do not (clamped Greville,
   * explicit points), and e_a = frame axis a / (size_a − 1), the mean spacing.
   */
  kind: 'lattice' | 'frame-average';
  /** Spacing vector e_a of axis a at vectors[a*dim .. a*dim+dim−1]. */
  vectors: Float64Array;
  /** (E⁻¹) row-major dim×dim, E = [e_0 e_1 (e_2)] by columns: local = E⁻¹·ΔP. */
  inverse: Float64Array;
}

/** Relative tolerance for "the undeformed points form an affine grid". */
const GRID_TOLERANCE = 1e-9;

/**
 * Spacings computed before, by the undeformed control points they were computed from (a lattice's `base` never
 * changes; editing moves `displacements` only, and copies of a lattice share its base and frame). An interactive
 * solve then costs no pass over all control points to find them again.
 */
const spacingCache = new WeakMap<Float64Array, { frame: Lattice['frame']; spacing: LatticeSpacing }>();

/**
 * The spacing vectors of the lattice (see LatticeSpacing): computed once per undeformed lattice (base and frame),
 * then the same object. Do not modify the result.
 */
export function latticeSpacing(lattice: Lattice): LatticeSpacing {
  const cached = spacingCache.get(lattice.base);
  if (cached && cached.frame === lattice.frame) return cached.spacing;
  const spacing = computeSpacing(lattice);
  spacingCache.set(lattice.base, { frame: lattice.frame, spacing });
  return spacing;
}

function computeSpacing(lattice: Lattice): LatticeSpacing {
  const dim = lattice.dim;
  const base = lattice.base;
  const size = lattice.size;
  const vectors = new Float64Array(dim * dim);
  const strides = dim === 2 ? [size[1], 1] : [size[1] * size[2], size[2], 1];
  for (let a = 0; a < dim; a++)
    for (let c = 0; c < dim; c++) vectors[a * dim + c] = base[strides[a] * dim + c] - base[c];
  let scale = 0;
  for (let i = 0; i < base.length; i++) scale = Math.max(scale, Math.abs(base[i]));
  for (let i = 0; i < lattice.frame.axes.length; i++) scale = Math.max(scale, Math.abs(lattice.frame.axes[i]));
  const n = controlCount(lattice);
  let affine = true;
  const m = [0, 0, 0];
  for (let idx = 0; idx < n && affine; idx++) {
    // The multi-index of idx (first axis slowest), without allocating one per control point.
    let rest = idx;
    for (let a = dim - 1; a >= 0; a--) {
      m[a] = rest % size[a];
      rest = (rest - m[a]) / size[a];
    }
    for (let c = 0; c < dim; c++) {
      let expect = base[c];
      for (let a = 0; a < dim; a++) expect += m[a] * vectors[a * dim + c];
      if (Math.abs(base[idx * dim + c] - expect) > GRID_TOLERANCE * scale) {
        affine = false;
        break;
      }
    }
  }
  let inverse = affine ? invert(vectors, dim) : null;
  const kind = inverse ? 'lattice' : 'frame-average';
  if (!inverse) {
    const ax = lattice.frame.axes;
    for (let a = 0; a < dim; a++) for (let c = 0; c < dim; c++) vectors[a * dim + c] = ax[a * dim + c] / (size[a] - 1);
    inverse = invert(vectors, dim)!;
  }
  return { kind, vectors, inverse };
}

/** E⁻¹ for E with column a = vectors[a*dim ..]; null when singular. */
function invert(vectors: Float64Array, dim: number): Float64Array | null {
  const e = (r: number, c: number) => vectors[c * dim + r];
  const out = new Float64Array(dim * dim);
  if (dim === 2) {
    const det = e(0, 0) * e(1, 1) - e(0, 1) * e(1, 0);
    if (!(Math.abs(det) > 0)) return null;
    out[0] = e(1, 1) / det;
    out[1] = -e(0, 1) / det;
    out[2] = -e(1, 0) / det;
    out[3] = e(0, 0) / det;
    return out;
  }
  const det =
    e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) -
    e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
    e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
  if (!(Math.abs(det) > 0)) return null;
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) {
      // (E⁻¹)_rc = cofactor_cr / det
      const r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      out[r * 3 + c] = (e(r1, c1) * e(r2, c2) - e(r1, c2) * e(r2, c1)) / det;
    }
  return out;
}

/**
 * ΔP in spacing units: out[i*dim + a] = (E⁻¹ ΔP_i)_a. Reads `displacements` (default the lattice's); writes `out`
 * (allocated when omitted) and returns it; `out` may alias `displacements`.
 */
function displacementInSpacingUnits(
  lattice: Lattice,
  spacing: LatticeSpacing = latticeSpacing(lattice),
  displacements: Float64Array = lattice.displacements,
  out: Float64Array = new Float64Array(displacements.length),
): Float64Array {
  const dim = lattice.dim;
  const inv = spacing.inverse;
  for (let i = 0; i < displacements.length; i += dim) {
    const x = displacements[i], y = displacements[i + 1], z = dim === 3 ? displacements[i + 2] : 0;
    for (let a = 0; a < dim; a++) out[i + a] = spacingComponent(inv, dim, x, y, z, a);
  }
  return out;
}

/** Component a of the vector (x, y[, z]) in spacing units, (E⁻¹ v)_a, with `inverse` = LatticeSpacing.inverse. */
export function spacingComponent(inverse: Float64Array, dim: number, x: number, y: number, z: number, a: number): number {
  const r = a * dim;
  return dim === 2 ? inverse[r] * x + inverse[r + 1] * y : inverse[r] * x + inverse[r + 1] * y + inverse[r + 2] * z;
}

export interface MaxDisplacement {
  /** max over control points and axes of |ΔP| in spacing units (the ∞-norm of Theorem 17). */
  value: number;
  /** Flat index of the control point attaining it (−1 when every displacement is zero). */
  index: number;
  /** Its multi-index (i, j[, k]); empty when index = −1. */
  multiIndex: number[];
  /** Axis name of the component attaining it. */
  axis: string;
}

/** The largest control displacement in spacing units. Allocates one N·dim array. */
export function maxDisplacement(
  lattice: Lattice,
  spacing: LatticeSpacing = latticeSpacing(lattice),
  displacements: Float64Array = lattice.displacements,
): MaxDisplacement {
  const local = displacementInSpacingUnits(lattice, spacing, displacements);
  let value = 0;
  let at = -1;
  for (let i = 0; i < local.length; i++) {
    const v = Math.abs(local[i]);
    if (v > value) {
      value = v;
      at = i;
    }
  }
  const dim = lattice.dim;
  const index = at < 0 ? -1 : Math.floor(at / dim);
  return {
    value,
    index,
    multiIndex: index < 0 ? [] : controlMultiIndex(lattice, index),
    axis: at < 0 ? '' : AXIS_NAMES[at % dim],
  };
}
