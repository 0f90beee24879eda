/**
 * The reduced unknowns of direct manipulation (docs/mathematics.md#smooth-direct-manipulation): ΔP = T y, where
 * the columns of T span the displacements the options allow — pinned control points do not move, locked axes do
 * not move, and with a mirror plane ΔP_m(i) = R ΔP_i (a point on the plane moves within it). Column p moves its
 * representative control point by the vector t_p and the mirror partner by R t_p. Per control point (or mirrored
 * pair) the allowed vectors are the null space of a few rows: locked axes e_a of i, R's rows for the locked axes
 * of m(i), and n for a point on the plane. An axis-aligned plane keeps them coordinate vectors (exact); an
 * oblique one uses the numerical null space I − C⁺C (linalg/pinv.ts).
 */
import { controlCount, type Lattice } from '../lattice/lattice';
import { matrix, multiply } from '../linalg/matrix';
import { pinv } from '../linalg/pinv';
import type { Mirror } from './symmetry';

export interface ReducedUnknowns {
  /** Number of columns of T. */
  count: number;
  /** Representative control point of each column, and its mirror partner (−1: none, or itself on the plane). */
  point: Int32Array;
  partner: Int32Array;
  /** t_p (dim numbers per column) at the representative, R t_p at the partner. */
  vec: Float64Array;
  mirrorVec: Float64Array;
  /** Control points with at least one column (free to move somehow). */
  freePoints: number;
}

/** The oblique case: an orthonormal basis of {x : C x = 0} in R^dim, as rows. Allocates. */
function nullSpace(rows: number[][], dim: number): number[][] {
  if (rows.length === 0) return Array.from({ length: dim }, (_, a) => Array.from({ length: dim }, (_, b) => (a === b ? 1 : 0)));
  const C = matrix(rows.length, dim, rows.flat());
  const PC = multiply(pinv(C), C);
  const basis: number[][] = [];
  for (let b = 0; b < dim; b++) {
    const v = Array.from({ length: dim }, (_, a) => (a === b ? 1 : 0) - PC.data[a * dim + b]);
    for (const u of basis) {
      let d = 0;
      for (let a = 0; a < dim; a++) d += u[a] * v[a];
      for (let a = 0; a < dim; a++) v[a] -= d * u[a];
    }
    const len = Math.hypot(...v);
    if (len > 1e-8) basis.push(v.map((x) => x / len));
  }
  return basis;
}

/**
 * T for the pinned mask (N flags), the lock mask (N·dim flags, 1 = free; null: none) and the mirror (null: none).
 * Allocates.
 */
export function reducedUnknowns(lattice: Lattice, pinned: Uint8Array, lock: Uint8Array | null, mirror: Mirror | null): ReducedUnknowns {
  const dim = lattice.dim;
  const N = controlCount(lattice);
  const point: number[] = [], partner: number[] = [], vec: number[] = [], mirrorVec: number[] = [];
  const R = mirror?.reflection;
  const n = mirror?.normal;
  const axisNormal = n ? n.findIndex((x) => x !== 0 && Math.abs(x) === 1) : -1;
  const aligned = !!n && axisNormal >= 0;
  const free = (i: number, a: number) => !lock || lock[i * dim + a] === 1;
  let freePoints = 0;
  for (let i = 0; i < N; i++) {
    const j = mirror ? mirror.partner[i] : -1;
    if (j >= 0 && j < i) continue;
    if (pinned[i] || (j >= 0 && pinned[j])) continue;
    let basis: number[][];
    if (!mirror || aligned) {
      basis = [];
      for (let a = 0; a < dim; a++) {
        if (!free(i, a) || (j >= 0 && !free(j, a)) || (j === i && a === axisNormal)) continue;
        basis.push(Array.from({ length: dim }, (_, b) => (a === b ? 1 : 0)));
      }
    } else {
      const rows: number[][] = [];
      for (let a = 0; a < dim; a++) if (!free(i, a)) rows.push(Array.from({ length: dim }, (_, b) => (a === b ? 1 : 0)));
      if (j !== i) for (let a = 0; a < dim; a++) if (!free(j, a)) rows.push(Array.from(R!.subarray(a * dim, (a + 1) * dim)));
      if (j === i) rows.push(Array.from(n!));
      basis = nullSpace(rows, dim);
    }
    if (basis.length > 0) freePoints += j >= 0 && j !== i ? 2 : 1;
    for (const t of basis) {
      point.push(i);
      partner.push(j === i ? -1 : j);
      vec.push(...t);
      for (let a = 0; a < dim; a++) {
        let s = 0;
        if (R && j !== i) for (let b = 0; b < dim; b++) s += R[a * dim + b] * t[b];
        mirrorVec.push(s);
      }
    }
  }
  // Coordinate columns in axis-major order: W ⊗ I does not couple axes, so W_r is then block diagonal and banded
  // (the envelope Cholesky of linalg/cholesky.ts skips the zeros).
  const order = Array.from(point, (_, p) => p);
  if (!mirror || aligned) {
    const axis = (p: number) => vec.slice(p * dim, (p + 1) * dim).findIndex((x) => x !== 0);
    const key = order.map(axis);
    order.sort((p, q) => key[p] - key[q] || p - q);
  }
  const pick = (src: number[], w: number) => order.flatMap((p) => src.slice(p * w, (p + 1) * w));
  return {
    count: point.length,
    point: Int32Array.from(pick(point, 1)),
    partner: Int32Array.from(pick(partner, 1)),
    vec: Float64Array.from(pick(vec, dim)),
    mirrorVec: Float64Array.from(pick(mirrorVec, dim)),
    freePoints,
  };
}

/**
 * ΔP = T y, written into delta (N·dim, zeroed first): the representatives' displacements summed from the
 * columns, the partners' as R times them (so the result is mirror-symmetric to one rounding; a point with several
 * columns is mirrored once per column, the same value each time), locked
 * coordinates exactly 0. Allocates nothing.
 */
export function expandReduced(T: ReducedUnknowns, y: Float64Array, dim: number, lock: Uint8Array | null, mirror: Mirror | null, delta: Float64Array): void {
  delta.fill(0);
  for (let p = 0; p < T.count; p++) {
    const i = T.point[p];
    for (let a = 0; a < dim; a++) delta[i * dim + a] += y[p] * T.vec[p * dim + a];
  }
  if (mirror) {
    const R = mirror.reflection;
    for (let p = 0; p < T.count; p++) {
      const i = T.point[p], j = T.partner[p];
      if (j < 0) continue;
      for (let a = 0; a < dim; a++) {
        let s = 0;
        for (let b = 0; b < dim; b++) s += R[a * dim + b] * delta[i * dim + b];
        delta[j * dim + a] = s;
      }
    }
  }
  if (lock) for (let e = 0; e < delta.length; e++) if (!lock[e]) delta[e] = 0;
}
