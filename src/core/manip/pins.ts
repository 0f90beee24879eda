/**
 * Sets of control points by role: the lattice border, the control points that shape the boundary of the
 * deformed domain, and the rings that give C⁰/C¹/C² continuity with the undeformed space around the frame. One
 * flag per control point (flat index, lattice/lattice.ts layout), 1 = in the set.
 */
import { basisFuns, findSpan } from '../basis/bspline';
import { FfdError } from '../errors';
import { controlCount, controlIndex, controlMultiIndex, type Lattice } from '../lattice/lattice';

/** The outermost layer of control points: some index i_a is 0 or size_a − 1. Allocates the mask. */
export function borderControlMask(lattice: Lattice): Uint8Array {
  const n = controlCount(lattice);
  const mask = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const m = controlMultiIndex(lattice, i);
    for (let a = 0; a < lattice.dim; a++) if (m[a] === 0 || m[a] === lattice.size[a] - 1) mask[i] = 1;
  }
  return mask;
}

/**
 * The control points whose basis function is non-zero somewhere on the boundary of the parameter domain: index
 * i_a with N_(i_a)(U[p]) ≠ 0 or N_(i_a)(U[n]) ≠ 0 on some axis a. If all of them keep their undeformed position,
 * the deformed map equals the undeformed one on the whole boundary. Clamped knots (and Bernstein): the border;
 * uniform cubic knots: three layers on each side. Allocates the mask.
 */
export function boundaryControlMask(lattice: Lattice): Uint8Array {
  const dim = lattice.dim;
  const touches: Uint8Array[] = [];
  const vals = new Float64Array(12);
  for (let a = 0; a < dim; a++) {
    const n = lattice.size[a];
    const p = lattice.degree[a];
    const k = lattice.knots[a];
    const t = new Uint8Array(n);
    for (const u of [k[p], k[n]]) {
      const span = findSpan(k, p, n, u);
      basisFuns(span, u, p, k, vals, 0);
      for (let r = 0; r <= p; r++) if (vals[r] !== 0) t[span - p + r] = 1;
    }
    touches.push(t);
  }
  const mask = new Uint8Array(controlCount(lattice));
  // Flat index (i·size[1] + j)·size[2] + k (lattice/lattice.ts), walked in order without a multi-index per point.
  const [n0, n1] = lattice.size;
  const n2 = dim === 3 ? lattice.size[2] : 1;
  const t2 = dim === 3 ? touches[2] : new Uint8Array(1);
  for (let i = 0, f = 0; i < n0; i++)
    for (let j = 0; j < n1; j++)
      for (let k = 0; k < n2; k++, f++) mask[f] = touches[0][i] | touches[1][j] | t2[k];
  return mask;
}

/** Which control points are pinned: a named set, flat indices, or multi-indices (i, j[, k]). */
export type PinSpec = 'border' | 'boundary' | readonly number[] | readonly (readonly number[])[];

/** The pin mask of a spec (empty spec → nothing pinned). Throws FfdError naming a bad index. Allocates the mask. */
export function pinMask(lattice: Lattice, pin: PinSpec | undefined, field = 'pin'): Uint8Array {
  if (pin === undefined) return new Uint8Array(controlCount(lattice));
  if (pin === 'border') return borderControlMask(lattice);
  if (pin === 'boundary') return boundaryControlMask(lattice);
  if (typeof pin === 'string') throw new FfdError(field, pin, 'must be "border", "boundary" or a list of control-point indices');
  if (!Array.isArray(pin)) throw new FfdError(field, pin, 'must be "border", "boundary" or a list of control-point indices');
  const count = controlCount(lattice);
  const mask = new Uint8Array(count);
  for (let e = 0; e < pin.length; e++) {
    const item = pin[e] as number | readonly number[];
    let idx: number;
    if (typeof item === 'number') {
      if (!Number.isInteger(item) || item < 0 || item >= count)
        throw new FfdError(`${field}[${e}]`, item, `must be a control-point index from 0 to ${count - 1}`);
      idx = item;
    } else {
      if (!Array.isArray(item) || item.length !== lattice.dim)
        throw new FfdError(`${field}[${e}]`, item, `must be a multi-index of ${lattice.dim} integers`);
      for (let a = 0; a < lattice.dim; a++)
        if (!Number.isInteger(item[a]) || item[a] < 0 || item[a] >= lattice.size[a])
          throw new FfdError(`${field}[${e}][${a}]`, item[a], `must be an integer from 0 to ${lattice.size[a] - 1}`);
      idx = controlIndex(lattice, item[0], item[1], item[2] ?? 0);
    }
    mask[idx] = 1;
  }
  return mask;
}

/** The sides of the parameter box: u0 is u = 0, u1 is u = 1, and so on. */
export const SIDES = ['u0', 'u1', 'v0', 'v1', 'w0', 'w1'] as const;
export type Side = (typeof SIDES)[number];

/** Continuity order with the undeformed space outside the frame: one for every side, or per side (absent: free). */
export type ContinuitySpec = 0 | 1 | 2 | Partial<Record<Side, 0 | 1 | 2>>;

/**
 * Along one axis, the order of the first non-zero derivative of each control index's basis function at the end
 * of the domain (side 0: U[p], side 1: U[n]) from inside; Infinity when the function is zero near that end.
 * N_j with U[p] inside its support is non-zero there (order 0); one whose support starts at U[p] vanishes to
 * order p + 1 − m, m the multiplicity of U[p] among its knots U[j..j+p+1] (NURBS Book §2.3, P2.5); the right end
 * alike. Allocates.
 */
function vanishingOrder(knots: Float64Array, p: number, n: number, side: 0 | 1): Float64Array {
  const ord = new Float64Array(n).fill(Infinity);
  const u = side === 0 ? knots[p] : knots[n];
  for (let j = 0; j < n; j++) {
    const lo = knots[j], hi = knots[j + p + 1];
    if (side === 0 ? !(lo <= u && u < hi) : !(lo < u && u <= hi)) continue;
    if (lo < u && u < hi) ord[j] = 0;
    else {
      let m = 0;
      for (let r = j; r <= j + p + 1; r++) if (knots[r] === u) m++;
      ord[j] = p + 1 - m;
    }
  }
  return ord;
}

/**
 * The control points to pin for C^c continuity of the deformation with the undeformed space across each side
 * (docs/mathematics.md#smooth-direct-manipulation): those whose basis function has a non-zero derivative of
 * order ≤ c on that side. Clamped knots and Bernstein: the outer c + 1 rings; uniform cubic knots: three rings for
 * every c ≤ 2. Throws FfdError naming the field. Allocates the mask.
 */
export function continuityMask(lattice: Lattice, spec: ContinuitySpec): Uint8Array {
  const dim = lattice.dim;
  const orders = new Array<number>(2 * dim).fill(-1);
  const check = (v: unknown, field: string): number => {
    if (v !== 0 && v !== 1 && v !== 2) throw new FfdError(field, v, 'must be 0, 1 or 2 (C⁰, C¹ or C² continuity)');
    return v;
  };
  if (typeof spec === 'number') orders.fill(check(spec, 'continuity'));
  else if (spec && typeof spec === 'object') {
    for (const key of Object.keys(spec)) {
      const s = SIDES.indexOf(key as Side);
      if (s < 0 || s >= 2 * dim) throw new FfdError('continuity', key, `must name sides among ${SIDES.slice(0, 2 * dim).join(', ')}`);
      orders[s] = check(spec[key as Side], `continuity.${key}`);
    }
  } else throw new FfdError('continuity', spec, 'must be 0, 1, 2 or per side {u0, u1, v0, …}');
  const ring: Uint8Array[] = [];
  for (let a = 0; a < dim; a++) {
    const n = lattice.size[a], p = lattice.degree[a];
    const t = new Uint8Array(n);
    for (const side of [0, 1] as const) {
      const c = orders[2 * a + side];
      if (c < 0) continue;
      const ord = vanishingOrder(lattice.knots[a], p, n, side);
      for (let j = 0; j < n; j++) if (ord[j] <= c) t[j] = 1;
    }
    ring.push(t);
  }
  const count = controlCount(lattice);
  const mask = new Uint8Array(count);
  for (let i = 0; i < count; i++) {
    const m = controlMultiIndex(lattice, i);
    for (let a = 0; a < dim; a++) if (ring[a][m[a]]) mask[i] = 1;
  }
  return mask;
}
