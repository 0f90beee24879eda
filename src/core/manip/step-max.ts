/**
 * The largest total control displacement after a step that moves only a few control points, equal to
 * check/spacing.ts's maxDisplacement of the whole array. The points the step leaves keep their start displacement:
 * a tournament tree over their per-point maxima (spacing units, |·|∞, the larger value and then the lower index
 * winning, as maxDisplacement's scan in index order) gives the best of them with the moved points knocked out in
 * O(moved · log N); only the moved points are measured again.
 */
import { spacingComponent, type LatticeSpacing, type MaxDisplacement } from '../check/spacing';
import { AXIS_NAMES, controlMultiIndex, type Lattice } from '../lattice/lattice';

export interface StartMaxima {
  /** Per control point: max over axes of |start displacement| in spacing units, and the first axis attaining it. */
  readonly value: Float64Array;
  readonly axis: Uint8Array;
  /** Winner of each node (−1: none); node 1 is the root, leaf of point i at `leaves` + i. */
  readonly tree: Int32Array;
  readonly leaves: number;
}

/** The larger of two points' maxima, the lower index on a tie; −1 is nobody. */
function better(value: Float64Array, i: number, j: number): number {
  if (i < 0) return j;
  if (j < 0) return i;
  return value[j] > value[i] || (value[j] === value[i] && j < i) ? j : i;
}

function update(m: StartMaxima, leaf: number): void {
  const { tree, value } = m;
  for (let node = leaf >> 1; node >= 1; node >>= 1) tree[node] = better(value, tree[2 * node], tree[2 * node + 1]);
}

/** The first axis attaining the last pointMax. */
const axisScratch = new Uint8Array(1);

/** Largest |component| in spacing units of point i of d; the first axis attaining it goes to axisScratch[0]. */
function pointMax(inv: Float64Array, dim: number, d: Float64Array, i: number): number {
  const o = i * dim;
  const x = d[o], y = d[o + 1], z = dim === 3 ? d[o + 2] : 0;
  let best = 0;
  axisScratch[0] = 0;
  for (let a = 0; a < dim; a++) {
    const v = Math.abs(spacingComponent(inv, dim, x, y, z, a));
    if (v > best) {
      best = v;
      axisScratch[0] = a;
    }
  }
  return best;
}

/** The per-point maxima of lattice.displacements (the start of the steps) and their tree. Allocates; O(N). */
export function startMaxima(lattice: Lattice, spacing: LatticeSpacing): StartMaxima {
  const dim = lattice.dim;
  const n = lattice.displacements.length / dim;
  let leaves = 1;
  while (leaves < n) leaves *= 2;
  const value = new Float64Array(n);
  const axis = new Uint8Array(n);
  const tree = new Int32Array(2 * leaves).fill(-1);
  for (let i = 0; i < n; i++) {
    value[i] = pointMax(spacing.inverse, dim, lattice.displacements, i);
    axis[i] = axisScratch[0];
    tree[leaves + i] = i;
  }
  for (let node = leaves - 1; node >= 1; node--) tree[node] = better(value, tree[2 * node], tree[2 * node + 1]);
  return { value, axis, tree, leaves };
}

/**
 * maxDisplacement(lattice, spacing, displacements) when `displacements` equals the start (lattice.displacements,
 * as measured by `start`) plus a step that is zero outside the `count` distinct points moved[0 ..]. Allocates the
 * answer only.
 */
export function stepMaxDisplacement(
  lattice: Lattice,
  spacing: LatticeSpacing,
  start: StartMaxima,
  displacements: Float64Array,
  moved: Int32Array,
  count: number,
): MaxDisplacement {
  const dim = lattice.dim;
  const { tree, leaves } = start;
  for (let e = 0; e < count; e++) {
    tree[leaves + moved[e]] = -1;
    update(start, leaves + moved[e]);
  }
  let index = tree[1];
  let value = index < 0 ? 0 : start.value[index];
  let axis = index < 0 ? 0 : start.axis[index];
  for (let e = 0; e < count; e++) {
    const i = moved[e];
    tree[leaves + i] = i;
    update(start, leaves + i);
    const v = pointMax(spacing.inverse, dim, displacements, i);
    if (v > value || (v === value && i < index)) {
      value = v;
      index = i;
      axis = axisScratch[0];
    }
  }
  if (!(value > 0)) return { value: 0, index: -1, multiIndex: [], axis: '' };
  return { value, index, multiIndex: controlMultiIndex(lattice, index), axis: AXIS_NAMES[axis] };
}
