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
const local = new Float64Array(3);
const spans = new Int32Array(3);
const ts = new Float64Array(3);

/** Points per cell from which building the table pays (a cubic 3D cell costs about as much as 8 points). */
export const POINTS_PER_CELL_TO_GROUP = 4;
/** Numbers of the coefficient table at most (2²¹ = 16 MiB); larger lattices map point by point. */
export const MAX_CELL_TABLE = 1 << 21;

/** Frame coordinates of the point at x[o ..], the operations of worldToLocal (so the same bits) with its cross products precomputed. */
function toLocal(frame: Frame, x: ArrayLike<number>, o: number, cross: Float64Array): void {
  const org = frame.origin;
  if (frame.dim === 2) {
    const a = frame.axes;
    const dx = x[o] - org[0];
    const dy = x[o + 1] - org[1];
    const det = a[0] * a[3] - a[1] * a[2];
    local[0] = (dx * a[3] - dy * a[2]) / det;
    local[1] = (a[0] * dy - a[1] * dx) / det;
    return;
  }
  const dx = x[o] - org[0];
  const dy = x[o + 1] - org[1];
  const dz = x[o + 2] - org[2];
  for (let a = 0; a < 3; a++) local[a] = (cross[a * 4] * dx + cross[a * 4 + 1] * dy + cross[a * 4 + 2] * dz) / cross[a * 4 + 3];
}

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
  const cross = frameCross(lattice.frame);
  const uniform = [0, 1, 2].map((a) => a < dim && hasUniformDomain(lattice.knots[a], deg[a], size[a]));
  let count = 0;
  for (let i = 0; i < m; i++) {
    toLocal(lattice.frame, points, i * dim, cross);
    let ok = true;
    for (let a = 0; a < dim; a++) {
      const s = local[a];
      if (!(s >= -tolerance && s <= 1 + tolerance)) ok = false;
    }
    if (!ok) continue;
    for (let a = 0; a < dim; a++) {
      const sa = Math.min(1, Math.max(0, local[a]));
      if (uniform[a]) {
        const g = sa * cellsPer[a];
        const k = g >= cellsPer[a] ? cellsPer[a] - 1 : Math.floor(g);
        spans[a] = k;
        ts[a] = g - k;
      } else {
        const knots = lattice.knots[a];
        const u = knotParameter(lattice, a, sa);
        const k = findSpan(knots, deg[a], size[a], u);
        spans[a] = k - deg[a];
        ts[a] = (u - knots[k]) / (knots[k + 1] - knots[k]);
      }
    }
    const at = ((spans[0] * cellsPer[1] + spans[1]) * cellsPer[2] + (dim === 3 ? spans[2] : 0)) * perCell;
    if (dim === 2) horner2(deg[0], deg[1], comps, table, at, result, i * 2);
    else if (comps === 3) horner3(deg[0], deg[1], deg[2], table, at, result, i * 3);
    else horner3h(deg[0], deg[1], deg[2], table, at, result, i * 3);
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

/** The 2D point at t = ts from the cell at table[at ..] (Horner in t_v inside Horner in t_u), to out[o ..]. */
function horner2(p: number, q: number, comps: number, table: Float64Array, at: number, out: Float64Array, o: number): void {
  const tu = ts[0], tv = ts[1];
  const h3 = comps === 3;
  let x = 0, y = 0, h = 0;
  for (let eu = p; eu >= 0; eu--) {
    let k = at + (eu * (q + 1) + q) * comps;
    let vx = table[k], vy = table[k + 1], vh = h3 ? table[k + 2] : 0;
    for (let ev = q - 1; ev >= 0; ev--) {
      k -= comps;
      vx = vx * tv + table[k];
      vy = vy * tv + table[k + 1];
      if (h3) vh = vh * tv + table[k + 2];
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
 * The 3D point at t = ts from the cell at table[at ..] (Horner in t_w inside t_v inside t_u), polynomial bases
 * (comps = 3): x, y, z in locals; the innermost Horner written out for cubic w.
 */
function horner3(p: number, q: number, r: number, table: Float64Array, at: number, out: Float64Array, o: number): void {
  const tu = ts[0], tv = ts[1], tw = ts[2];
  let x = 0, y = 0, z = 0;
  for (let eu = p; eu >= 0; eu--) {
    let vx = 0, vy = 0, vz = 0;
    for (let ev = q; ev >= 0; ev--) {
      let k = at + ((eu * (q + 1) + ev) * (r + 1) + r) * 3;
      let wx: number, wy: number, wz: number;
      if (r === 3) {
        wx = ((table[k] * tw + table[k - 3]) * tw + table[k - 6]) * tw + table[k - 9];
        wy = ((table[k + 1] * tw + table[k - 2]) * tw + table[k - 5]) * tw + table[k - 8];
        wz = ((table[k + 2] * tw + table[k - 1]) * tw + table[k - 4]) * tw + table[k - 7];
      } else {
        wx = table[k];
        wy = table[k + 1];
        wz = table[k + 2];
        for (let ew = r - 1; ew >= 0; ew--) {
          k -= 3;
          wx = wx * tw + table[k];
          wy = wy * tw + table[k + 1];
          wz = wz * tw + table[k + 2];
        }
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
function horner3h(p: number, q: number, r: number, table: Float64Array, at: number, out: Float64Array, o: number): void {
  const tu = ts[0], tv = ts[1], tw = ts[2];
  let x = 0, y = 0, z = 0, h = 0;
  for (let eu = p; eu >= 0; eu--) {
    let vx = 0, vy = 0, vz = 0, vh = 0;
    for (let ev = q; ev >= 0; ev--) {
      let k = at + ((eu * (q + 1) + ev) * (r + 1) + r) * 4;
      let wx = table[k], wy = table[k + 1], wz = table[k + 2], wh = table[k + 3];
      for (let ew = r - 1; ew >= 0; ew--) {
        k -= 4;
        wx = wx * tw + table[k];
        wy = wy * tw + table[k + 1];
        wz = wz * tw + table[k + 2];
        wh = wh * tw + table[k + 3];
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
