/**
 * Point mapping by cells (docs/mathematics.md#point-mapping-by-cells): many points through one lattice. Inside a
 * cell (one knot span per axis) the map is one polynomial of degree (p, q[, r]) in the span-local t's, so
 *   1. every cell's (p+1)(q+1)[(r+1)] control points are turned once into that polynomial's power-form
 *      coefficients (the span polynomials of span-polynomials.ts applied along each axis): a table of
 *      cells × coefficients;
 *   2. each point, in the order given: its local frame coordinates, per axis its span and t (on a uniform domain
 *      straight from the normalised parameter: t = s·cells − span, no search, no division), then a nested Horner
 *      evaluation in its t's with its cell's coefficients: no basis functions, no divisions (NURBS: one, by the
 *      homogeneous weight).
 * The points are read and written in order (a mesh's vertices stay where they are in memory); the table is small
 * for the lattices one maps meshes with (6×6×6 cubic: 27 cells, 41 KB). The numbers equal the per-point
 * evaluation (eval-pointwise.ts) to rounding (tests: 1e-12 of the lattice's extent). With few points per cell, or a
 * table over MAX_CELL_TABLE numbers, mapPoints evaluates point by point instead. Allocates the table once per
 * call; the loop allocates nothing.
 */
import { findSpan } from '../basis/bspline';
import { hasUniformDomain } from '../basis/knots';
import { MAX_DEGREE } from '../limits';
import type { Frame } from './frame';
import { knotParameter } from './grid';
import type { Lattice } from './lattice';
import { spanPolynomials, type SpanPolynomials } from './span-polynomials';

const P1 = MAX_DEGREE + 1;
/** Scratch of the cell transforms: (MAX_DEGREE + 1)³ coefficients of up to 4 components. */
const t1 = new Float64Array(P1 * P1 * P1 * 4);
const t2 = new Float64Array(P1 * P1 * P1 * 4);

/** Points per cell from which building the table pays (a cubic 3D cell costs about as much as 8 points). */
export const POINTS_PER_CELL_TO_GROUP = 4;
/** Numbers of the coefficient table at most (2²¹ = 16 MiB); larger lattices map point by point. */
export const MAX_CELL_TABLE = 1 << 21;

/** worldToLocal's cross products T×U, S×U, S×T and their denominators, once per call (3D). */
function frameCross(frame: Frame): Float64Array {
  const c = new Float64Array(12);
  if (frame.dim !== 3) return c;
  const a = frame.axes;
  const sx = a[0], sy = a[1], sz = a[2];
  const tx = a[3], ty = a[4], tz = a[5];
  const ux = a[6], uy = a[7], uz = a[8];
  const rows = [
    [ty * uz - tz * uy, tz * ux - tx * uz, tx * uy - ty * ux, sx, sy, sz],
    [sy * uz - sz * uy, sz * ux - sx * uz, sx * uy - sy * ux, tx, ty, tz],
    [sy * tz - sz * ty, sz * tx - sx * tz, sx * ty - sy * tx, ux, uy, uz],
  ];
  rows.forEach(([x, y, z, ax, ay, az], r) => c.set([x, y, z, x * ax + y * ay + z * az], r * 4));
  return c;
}

/**
 * Maps the points of `points` (M·dim) that lie inside the frame (within `tolerance`) into `result` and marks them
 * in `inside`; leaves the others to the caller and returns how many were inside. `ctrl`/`comps` as
 * evaluationControl gives them. Returns −1 without writing anything when the points are too few per cell for the
 * table to pay, or the table would pass MAX_CELL_TABLE.
 */
export function mapPointsByCells(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  points: ArrayLike<number>,
  result: Float64Array,
  inside: Uint8Array,
  tolerance: number,
): number {
  const dim = lattice.dim;
  const m = inside.length;
  const size = lattice.size;
  const deg = lattice.degree;
  const cellsPer = [size[0] - deg[0], size[1] - deg[1], dim === 3 ? size[2] - deg[2] : 1];
  const cellCount = cellsPer[0] * cellsPer[1] * cellsPer[2];
  const perCell = (deg[0] + 1) * (deg[1] + 1) * (dim === 3 ? deg[2] + 1 : 1) * comps;
  if (m < POINTS_PER_CELL_TO_GROUP * cellCount || cellCount * perCell > MAX_CELL_TABLE) return -1;
  const polys = [0, 1, 2].map((a) => (a < dim ? spanPolynomials(lattice.knots[a], deg[a], size[a]) : null));
  const table = new Float64Array(cellCount * perCell);
  for (let ku = 0, c = 0; ku < cellsPer[0]; ku++)
    for (let kv = 0; kv < cellsPer[1]; kv++)
      for (let kw = 0; kw < cellsPer[2]; kw++, c++)
        if (dim === 2) cellCoefficients2(lattice, ctrl, comps, polys[0]!, polys[1]!, ku, kv, table, c * perCell);
        else cellCoefficients3(lattice, ctrl, comps, polys as SpanPolynomials[], ku, kv, kw, table, c * perCell);
  const axes = [0, 1, 2].map((a): AxisCells => ({ cells: cellsPer[a], uniform: a < dim && hasUniformDomain(lattice.knots[a], deg[a], size[a]) }));
  return dim === 2
    ? mapCells2(lattice, axes, table, perCell, comps, points, result, inside, tolerance)
    : mapCells3(lattice, axes, table, perCell, comps, points, result, inside, tolerance);
}

/** One axis of the cell table: how many cells, and whether they are equal (then a point's cell needs no search). */
interface AxisCells {
  readonly cells: number;
  readonly uniform: boolean;
}

/** The cell-local t of the last knotCell call (a second return value, so the point loops keep their t's in locals). */
const cellT = new Float64Array(1);

/** The cell of the normalised parameter s ∈ [0, 1] on an axis of unequal spans (findSpan); its t goes to cellT[0]. */
function knotCell(lattice: Lattice, axis: number, s: number): number {
  const knots = lattice.knots[axis];
  const p = lattice.degree[axis];
  const u = knotParameter(lattice, axis, s);
  const k = findSpan(knots, p, lattice.size[axis], u);
  cellT[0] = (u - knots[k]) / (knots[k + 1] - knots[k]);
  return k - p;
}

/** The cell of g = s·cells on an axis of equal spans (t = g − cell): no search, no division. */
function uniformCell(g: number, cells: number): number {
  return g >= cells ? cells - 1 : Math.floor(g);
}

/**
 * The 3D point loop: each point's frame coordinates (worldToLocal's operations, its cross products once per call,
 * so the same bits), its cell and t's per axis, then the cell's Horner sum; everything per point in locals.
 */
function mapCells3(
  lattice: Lattice, axes: readonly AxisCells[], table: Float64Array, perCell: number, comps: number,
  points: ArrayLike<number>, result: Float64Array, inside: Uint8Array, tolerance: number,
): number {
  const [p, q, r] = lattice.degree;
  const cross = frameCross(lattice.frame);
  const [c0x, c0y, c0z, d0, c1x, c1y, c1z, d1, c2x, c2y, c2z, d2] = cross;
  const [o0, o1, o2] = lattice.frame.origin;
  const n0 = axes[0].cells, n1 = axes[1].cells, n2 = axes[2].cells;
  const uni0 = axes[0].uniform, uni1 = axes[1].uniform, uni2 = axes[2].uniform;
  const lo = -tolerance, hi = 1 + tolerance;
  const m = inside.length;
  let count = 0;
  for (let i = 0; i < m; i++) {
    const dx = points[3 * i] - o0, dy = points[3 * i + 1] - o1, dz = points[3 * i + 2] - o2;
    const l0 = (c0x * dx + c0y * dy + c0z * dz) / d0;
    const l1 = (c1x * dx + c1y * dy + c1z * dz) / d1;
    const l2 = (c2x * dx + c2y * dy + c2z * dz) / d2;
    if (!(l0 >= lo && l0 <= hi && l1 >= lo && l1 <= hi && l2 >= lo && l2 <= hi)) continue;
    const s0 = Math.min(1, Math.max(0, l0)), s1 = Math.min(1, Math.max(0, l1)), s2 = Math.min(1, Math.max(0, l2));
    const g0 = s0 * n0, g1 = s1 * n1, g2 = s2 * n2;
    const k0 = uni0 ? uniformCell(g0, n0) : knotCell(lattice, 0, s0);
    const t0 = uni0 ? g0 - k0 : cellT[0];
    const k1 = uni1 ? uniformCell(g1, n1) : knotCell(lattice, 1, s1);
    const t1 = uni1 ? g1 - k1 : cellT[0];
    const k2 = uni2 ? uniformCell(g2, n2) : knotCell(lattice, 2, s2);
    const t2 = uni2 ? g2 - k2 : cellT[0];
    // The cell's last coefficient: the Horner sums walk its coefficients from there backwards.
    const last = ((k0 * n1 + k1) * n2 + k2 + 1) * perCell - comps;
    if (comps === 3) horner3(p, q, r, table, last, t0, t1, t2, result, 3 * i);
    else horner3h(p, q, r, table, last, t0, t1, t2, result, 3 * i);
    inside[i] = 1;
    count++;
  }
  return count;
}

/** The 2D point loop (mapCells3 with two axes; worldToLocal's 2D operations). */
function mapCells2(
  lattice: Lattice, axes: readonly AxisCells[], table: Float64Array, perCell: number, comps: number,
  points: ArrayLike<number>, result: Float64Array, inside: Uint8Array, tolerance: number,
): number {
  const [p, q] = lattice.degree;
  const [o0, o1] = lattice.frame.origin;
  const [a0, a1, a2, a3] = lattice.frame.axes;
  const det = a0 * a3 - a1 * a2;
  const n0 = axes[0].cells, n1 = axes[1].cells;
  const uni0 = axes[0].uniform, uni1 = axes[1].uniform;
  const lo = -tolerance, hi = 1 + tolerance;
  const m = inside.length;
  let count = 0;
  for (let i = 0; i < m; i++) {
    const dx = points[2 * i] - o0, dy = points[2 * i + 1] - o1;
    const l0 = (dx * a3 - dy * a2) / det;
    const l1 = (a0 * dy - a1 * dx) / det;
    if (!(l0 >= lo && l0 <= hi && l1 >= lo && l1 <= hi)) continue;
    const s0 = Math.min(1, Math.max(0, l0)), s1 = Math.min(1, Math.max(0, l1));
    const g0 = s0 * n0, g1 = s1 * n1;
    const k0 = uni0 ? uniformCell(g0, n0) : knotCell(lattice, 0, s0);
    const t0 = uni0 ? g0 - k0 : cellT[0];
    const k1 = uni1 ? uniformCell(g1, n1) : knotCell(lattice, 1, s1);
    const t1 = uni1 ? g1 - k1 : cellT[0];
    horner2(p, q, comps, table, (k0 * n1 + k1 + 1) * perCell - comps, t0, t1, result, 2 * i);
    inside[i] = 1;
    count++;
  }
  return count;
}

/** dst[at + (eu·(q+1) + ev)·comps + c] = Σ_r Σ_s Mu[r][eu] Mv[s][ev] P[ku+r][kv+s][c]. */
function cellCoefficients2(
  lattice: Lattice, ctrl: Float64Array, comps: number, pu: SpanPolynomials, pv: SpanPolynomials, ku: number, kv: number, dst: Float64Array, at: number,
): void {
  const [p, q] = lattice.degree;
  const nv = lattice.size[1];
  const mu = pu.coeffs, mv = pv.coeffs;
  const bu = ku * (p + 1) * (p + 1), bv = kv * (q + 1) * (q + 1);
  for (let r = 0; r <= p; r++)
    for (let ev = 0; ev <= q; ev++)
      for (let c = 0; c < comps; c++) {
        let x = 0;
        for (let s = 0; s <= q; s++) x += mv[bv + s * (q + 1) + ev] * ctrl[((ku + r) * nv + kv + s) * comps + c];
        t1[(r * (q + 1) + ev) * comps + c] = x;
      }
  for (let eu = 0; eu <= p; eu++)
    for (let ev = 0; ev <= q; ev++)
      for (let c = 0; c < comps; c++) {
        let x = 0;
        for (let r = 0; r <= p; r++) x += mu[bu + r * (p + 1) + eu] * t1[(r * (q + 1) + ev) * comps + c];
        dst[at + (eu * (q + 1) + ev) * comps + c] = x;
      }
}

/** The 3D cell: the span polynomials applied along w, then v, then u (three small tensor products). */
function cellCoefficients3(
  lattice: Lattice, ctrl: Float64Array, comps: number, polys: SpanPolynomials[], ku: number, kv: number, kw: number, dst: Float64Array, at: number,
): void {
  const [p, q, r] = lattice.degree;
  const nv = lattice.size[1], nw = lattice.size[2];
  const mu = polys[0].coeffs, mv = polys[1].coeffs, mw = polys[2].coeffs;
  const bu = ku * (p + 1) * (p + 1), bv = kv * (q + 1) * (q + 1), bw = kw * (r + 1) * (r + 1);
  const q1 = q + 1, r1 = r + 1;
  for (let i = 0; i <= p; i++)
    for (let j = 0; j <= q; j++) {
      const line = ((ku + i) * nv + kv + j) * nw + kw;
      for (let ew = 0; ew <= r; ew++)
        for (let c = 0; c < comps; c++) {
          let x = 0;
          for (let k = 0; k <= r; k++) x += mw[bw + k * r1 + ew] * ctrl[(line + k) * comps + c];
          t1[((i * q1 + j) * r1 + ew) * comps + c] = x;
        }
    }
  for (let i = 0; i <= p; i++)
    for (let ev = 0; ev <= q; ev++)
      for (let ew = 0; ew <= r; ew++)
        for (let c = 0; c < comps; c++) {
          let x = 0;
          for (let j = 0; j <= q; j++) x += mv[bv + j * q1 + ev] * t1[((i * q1 + j) * r1 + ew) * comps + c];
          t2[((i * q1 + ev) * r1 + ew) * comps + c] = x;
        }
  for (let eu = 0; eu <= p; eu++)
    for (let ev = 0; ev <= q; ev++)
      for (let ew = 0; ew <= r; ew++)
        for (let c = 0; c < comps; c++) {
          let x = 0;
          for (let i = 0; i <= p; i++) x += mu[bu + i * (p + 1) + eu] * t2[((i * q1 + ev) * r1 + ew) * comps + c];
          dst[at + ((eu * q1 + ev) * r1 + ew) * comps + c] = x;
        }
}

/**
 * The 2D point at (tu, tv) from the cell whose last coefficient is table[k ..] (Horner in t_v inside Horner in t_u,
 * walking the cell's coefficients backwards), to out[o ..]; comps = 3: homogeneous, divided by the weight.
 */
function horner2(p: number, q: number, comps: number, table: Float64Array, k: number, tu: number, tv: number, out: Float64Array, o: number): void {
  const h3 = comps === 3;
  let x = 0, y = 0, h = 0;
  for (let eu = p; eu >= 0; eu--) {
    let vx = table[k], vy = table[k + 1], vh = h3 ? table[k + 2] : 0;
    k -= comps;
    for (let ev = q; ev > 0; ev--) {
      vx = vx * tv + table[k];
      vy = vy * tv + table[k + 1];
      if (h3) vh = vh * tv + table[k + 2];
      k -= comps;
    }
    x = x * tu + vx;
    y = y * tu + vy;
    h = h * tu + vh;
  }
  if (h3) {
    const inv = 1 / h;
    x *= inv;
    y *= inv;
  }
  out[o] = x;
  out[o + 1] = y;
}

/**
 * The 3D point at (tu, tv, tw) from the cell whose last coefficient is table[k ..] (Horner in t_w inside t_v inside
 * t_u, walking backwards), polynomial bases (comps = 3), to out[o ..].
 */
function horner3(p: number, q: number, r: number, table: Float64Array, k: number, tu: number, tv: number, tw: number, out: Float64Array, o: number): void {
  let x = 0, y = 0, z = 0;
  for (let eu = p; eu >= 0; eu--) {
    let vx = 0, vy = 0, vz = 0;
    for (let ev = q; ev >= 0; ev--) {
      let wx = table[k], wy = table[k + 1], wz = table[k + 2];
      k -= 3;
      for (let ew = r; ew > 0; ew--) {
        wx = wx * tw + table[k];
        wy = wy * tw + table[k + 1];
        wz = wz * tw + table[k + 2];
        k -= 3;
      }
      vx = vx * tv + wx;
      vy = vy * tv + wy;
      vz = vz * tv + wz;
    }
    x = x * tu + vx;
    y = y * tu + vy;
    z = z * tu + vz;
  }
  out[o] = x;
  out[o + 1] = y;
  out[o + 2] = z;
}

/** horner3 for NURBS (comps = 4: w·x, w·y, w·z, w), divided by the weight at the end. */
function horner3h(p: number, q: number, r: number, table: Float64Array, k: number, tu: number, tv: number, tw: number, out: Float64Array, o: number): void {
  let x = 0, y = 0, z = 0, h = 0;
  for (let eu = p; eu >= 0; eu--) {
    let vx = 0, vy = 0, vz = 0, vh = 0;
    for (let ev = q; ev >= 0; ev--) {
      let wx = table[k], wy = table[k + 1], wz = table[k + 2], wh = table[k + 3];
      k -= 4;
      for (let ew = r; ew > 0; ew--) {
        wx = wx * tw + table[k];
        wy = wy * tw + table[k + 1];
        wz = wz * tw + table[k + 2];
        wh = wh * tw + table[k + 3];
        k -= 4;
      }
      vx = vx * tv + wx;
      vy = vy * tv + wy;
      vz = vz * tv + wz;
      vh = vh * tv + wh;
    }
    x = x * tu + vx;
    y = y * tu + vy;
    z = z * tu + vz;
    h = h * tu + vh;
  }
  const inv = 1 / h;
  out[o] = x * inv;
  out[o + 1] = y * inv;
  out[o + 2] = z * inv;
}
