/**
 * det J of a lattice on one cell (a product of non-empty knot spans) in Bernstein form: Bézier extraction of each
 * span (blossoming, NURBS Book eq. 5.18), the hodograph for the derivatives, the Bernstein product formula for the
 * determinant (NURBS: of the homogeneous rows, W^(dim+1)·det J). The input of certifyJacobian (certify.ts, where
 * the module doc states the degrees and the sign rules).
 */
import { FfdError } from '../errors';
import type { Lattice } from '../lattice/lattice';
import { inversePowerOfTwo } from '../lattice/weights';
import { accumulatePatch, createPatch, derivativePatch, evaluatePatch, mulPatch, PatchWorkspace, type Patch } from './bernstein-patch';
import { axisCells, cellBox } from './lattice-cells';

/** Per-lattice data of the cell expansions. */
export interface CellContext {
  lattice: Lattice;
  dim: number;
  comps: number;
  spans: number[][];
  extraction: Float64Array[][];
  /** d(local span parameter)/d(normalised parameter) per axis and span. */
  scale: number[][];
  /** Normalised parameter box of each span: [boxLo, boxHi] per axis and span. */
  boxLo: number[][];
  boxHi: number[][];
  ws: PatchWorkspace;
  /**
   * The exact power-of-two factors of the last cellDeterminant: the cell's weights were multiplied by
   * `weightScale` (largest in [1, 2)) and coordinate e (relative to the cell's first control point) by
   * `coordScale[e]` (largest |·| in [1, 2)); det J (or W^(dim+1)·det J) comes out multiplied by their product
   * (unscaleDeterminant undoes it). The sign, and the rounding test τ·m, do not change.
   */
  weightScale: number;
  coordScale: Float64Array;
  nets: Patch[];
  /** Rows of the determinant: rows[a][e] = ∂F_e/∂u_a; NURBS: rows[dim] = nets. */
  rows: Patch[][];
  tmp1: Float64Array;
  tmp2: Float64Array;
}

/** The per-lattice data of the cell expansions (workspace included; the axes' cells kept, axisCells). Allocates. */
export function cellContext(lattice: Lattice): CellContext {
  const dim = lattice.dim;
  const comps = lattice.weights ? dim + 1 : dim;
  const spans: number[][] = [], extraction: Float64Array[][] = [], scale: number[][] = [];
  const boxLo: number[][] = [], boxHi: number[][] = [];
  for (let a = 0; a < dim; a++) {
    const c = axisCells(lattice, a);
    spans.push(c.spans);
    extraction.push(c.extraction);
    scale.push(c.scale);
    boxLo.push(c.boxLo);
    boxHi.push(c.boxHi);
  }
  const p = lattice.degree[0], q = lattice.degree[1], r = dim === 3 ? lattice.degree[2] : 0;
  const nets: Patch[] = [];
  for (let e = 0; e < comps; e++) nets.push(createPatch(p, q, r));
  const len = (p + 1) * (q + 1) * (r + 1);
  const rows: Patch[][] = [];
  for (let a = 0; a < dim; a++) {
    const row: Patch[] = [];
    for (let e = 0; e < comps; e++) row.push(createPatch(a === 0 ? p - 1 : p, a === 1 ? q - 1 : q, a === 2 ? r - 1 : r));
    rows.push(row);
  }
  if (comps > dim) rows.push(nets);
  return {
    lattice, dim, comps, spans, extraction, scale, boxLo, boxHi,
    ws: new PatchWorkspace(), weightScale: 1, coordScale: new Float64Array(3).fill(1), nets, rows,
    tmp1: new Float64Array(len), tmp2: new Float64Array(len),
  };
}

/**
 * The Bernstein form of det J (NURBS: of W^(dim+1)·det J) on cell `cell` (indices into the non-empty spans of
 * each axis), with respect to the cell's local parameters in [0, 1]; its values equal det J with respect to the
 * NORMALISED lattice parameters. The returned patch belongs to the context's workspace (overwritten by the next
 * call). Allocates nothing after the first cell.
 */
export function cellDeterminant(ctx: CellContext, cell: readonly number[]): Patch {
  const { lattice, dim, comps, nets, ws, tmp1, tmp2 } = ctx;
  const size = lattice.size;
  const p = lattice.degree[0], q = lattice.degree[1], r = dim === 3 ? lattice.degree[2] : 0;
  const k0 = ctx.spans[0][cell[0]], k1 = ctx.spans[1][cell[1]], k2 = dim === 3 ? ctx.spans[2][cell[2]] : 0;
  const C0 = ctx.extraction[0][cell[0]], C1 = ctx.extraction[1][cell[1]], C2 = dim === 3 ? ctx.extraction[2][cell[2]] : null;
  const base = lattice.base, disp = lattice.displacements, w = lattice.weights;
  // Translate by the cell's first control point: det J is translation invariant (NURBS: (A − x₀W, W) is a
  // unimodular change of homogeneous coordinates), and smaller numbers round less.
  const first = dim === 2 ? (k0 - p) * size[1] + k1 - q : ((k0 - p) * size[1] + k1 - q) * size[2] + k2 - r;
  const n1 = q + 1, n2 = r + 1;
  // Scale-invariance (weights: docs/mathematics.md#nurbs-weights; coordinates: det J is multilinear in them):
  // exact powers of two bring the cell's largest weight and largest relative coordinate to [1, 2).
  const cs = ctx.coordScale;
  cs.fill(0);
  let wmax = 0;
  for (let i0 = 0; i0 <= p; i0++)
    for (let i1 = 0; i1 <= q; i1++)
      for (let i2 = 0; i2 <= r; i2++) {
        const idx = dim === 2 ? (k0 - p + i0) * size[1] + k1 - q + i1 : ((k0 - p + i0) * size[1] + k1 - q + i1) * size[2] + k2 - r + i2;
        if (w && w[idx] > wmax) wmax = w[idx];
        for (let e = 0; e < dim; e++) {
          const v = Math.abs(base[idx * dim + e] + disp[idx * dim + e] - (base[first * dim + e] + disp[first * dim + e]));
          if (v > cs[e]) cs[e] = v;
        }
      }
  for (let e = 0; e < dim; e++) cs[e] = inversePowerOfTwo(cs[e]);
  const wscale = w ? inversePowerOfTwo(wmax) : 1;
  ctx.weightScale = wscale;
  for (let e = 0; e < comps; e++) {
    const ce = e < dim ? cs[e] : 1;
    const net = nets[e];
    // Gather (homogeneous) control values: tmp1[(i0*n1 + i1)*n2 + i2].
    for (let i0 = 0; i0 <= p; i0++)
      for (let i1 = 0; i1 <= q; i1++)
        for (let i2 = 0; i2 <= r; i2++) {
          const idx = dim === 2 ? (k0 - p + i0) * size[1] + k1 - q + i1 : ((k0 - p + i0) * size[1] + k1 - q + i1) * size[2] + k2 - r + i2;
          const wi = w ? w[idx] * wscale : 1;
          const v = e < dim ? (base[idx * dim + e] + disp[idx * dim + e] - (base[first * dim + e] + disp[first * dim + e])) * ce : 1;
          tmp1[(i0 * n1 + i1) * n2 + i2] = wi * v;
        }
    // Extraction per axis: net_j = Σ_r C[r][j] · value_r (three passes; C ≥ 0 so |·| passes give m).
    for (let pass = 0; pass < 2; pass++) {
      const src = tmp1;
      const dst = pass === 0 ? net.c : net.m;
      if (pass === 1)
        for (let i0 = 0; i0 <= p; i0++)
          for (let i1 = 0; i1 <= q; i1++)
            for (let i2 = 0; i2 <= r; i2++) {
              const idx = dim === 2 ? (k0 - p + i0) * size[1] + k1 - q + i1 : ((k0 - p + i0) * size[1] + k1 - q + i1) * size[2] + k2 - r + i2;
              const wi = w ? w[idx] * wscale : 1;
              let mag = 1;
              if (e < dim) mag = (Math.abs(base[idx * dim + e] + disp[idx * dim + e]) + Math.abs(base[first * dim + e] + disp[first * dim + e])) * ce;
              src[(i0 * n1 + i1) * n2 + i2] = wi * mag;
            }
      // axis 0: tmp2 = C0ᵀ along i0
      for (let j0 = 0; j0 <= p; j0++)
        for (let i1 = 0; i1 < n1; i1++)
          for (let i2 = 0; i2 < n2; i2++) {
            let s = 0;
            for (let i0 = 0; i0 <= p; i0++) s += C0[i0 * (p + 1) + j0] * src[(i0 * n1 + i1) * n2 + i2];
            tmp2[(j0 * n1 + i1) * n2 + i2] = s;
          }
      for (let j0 = 0; j0 <= p; j0++)
        for (let j1 = 0; j1 <= q; j1++)
          for (let i2 = 0; i2 < n2; i2++) {
            let s = 0;
            for (let i1 = 0; i1 <= q; i1++) s += C1[i1 * (q + 1) + j1] * tmp2[(j0 * n1 + i1) * n2 + i2];
            (C2 ? src : dst)[(j0 * n1 + j1) * n2 + i2] = s;
          }
      if (C2)
        for (let j0 = 0; j0 <= p; j0++)
          for (let j1 = 0; j1 <= q; j1++)
            for (let j2 = 0; j2 <= r; j2++) {
              let s = 0;
              for (let i2 = 0; i2 <= r; i2++) s += C2[i2 * (r + 1) + j2] * src[(j0 * n1 + j1) * n2 + i2];
              dst[(j0 * n1 + j1) * n2 + j2] = s;
            }
    }
  }
  // Rows of the determinant: ∂F/∂u_a (degree reduced on axis a), then F itself for NURBS (ctx.rows[dim] = nets).
  const rows = ctx.rows;
  for (let a = 0; a < dim; a++) {
    const f = ctx.scale[a][cell[a]];
    for (let e = 0; e < comps; e++) derivativePatch(rows[a][e], nets[e], a, f);
  }
  return determinant(ws, rows, comps);
}

/**
 * A value of the last cellDeterminant in the lattice's own units: divided by the scale factors one at a time
 * (each division exact unless the true value over- or underflows). NURBS: W^(dim+1)·det J. Allocates nothing.
 */
export function unscaleDeterminant(ctx: CellContext, value: number): number {
  let v = value;
  for (let e = 0; e < ctx.dim; e++) v /= ctx.coordScale[e];
  if (ctx.comps > ctx.dim) for (let e = 0; e < ctx.comps; e++) v /= ctx.weightScale;
  return v;
}

/**
 * det J (with respect to the normalised parameters; NURBS too: the value divided by W^(dim+1) there) of a
 * coefficient `value` of the last cellDeterminant that is the value at the cell-local point (s, t, r), e.g. a
 * corner: scale-free, so it is representable whenever det J is. Allocates (evaluatePatch) for NURBS only.
 */
export function determinantAt(ctx: CellContext, value: number, s: number, t: number, r: number): number {
  let v = value;
  if (ctx.comps > ctx.dim) v /= evaluatePatch(ctx.nets[ctx.dim], s, t, r) ** ctx.comps;
  for (let e = 0; e < ctx.dim; e++) v /= ctx.coordScale[e];
  return v;
}

/** The workspace patch `key` with degrees a.d + b.d (the degrees of a product a·b). */
function productSlot(ws: PatchWorkspace, key: number, a: Patch, b: Patch): Patch {
  return ws.get(key, a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2]);
}

/** out = A[c0]·B[c1] − A[c1]·B[c0]. */
function minor2(ws: PatchWorkspace, key: number, A: Patch[], B: Patch[], c0: number, c1: number): Patch {
  const out = productSlot(ws, key, A[c0], B[c1]);
  const t = productSlot(ws, key + 1, A[c0], B[c1]);
  mulPatch(t, A[c0], B[c1]);
  accumulatePatch(out, t, 1, true);
  mulPatch(t, A[c1], B[c0]);
  accumulatePatch(out, t, -1, false);
  return out;
}

/** det of rows (A, B, C) restricted to columns cols[0..2], by expansion along A. */
function minor3(ws: PatchWorkspace, key: number, A: Patch[], B: Patch[], C: Patch[], cols: readonly number[]): Patch {
  let out: Patch | null = null;
  for (let j = 0; j < 3; j++) {
    const o1 = cols[(j + 1) % 3], o2 = cols[(j + 2) % 3];
    // Cyclic order (j, j+1, j+2) gives the sign +1 for every j.
    const m = minor2(ws, key + 10 + 2 * j, B, C, o1, o2);
    const t = productSlot(ws, key + 2, A[cols[j]], m);
    mulPatch(t, A[cols[j]], m);
    if (!out) out = productSlot(ws, key, A[cols[j]], m);
    accumulatePatch(out, t, 1, j === 0);
  }
  return out!;
}

/** COLS[j]: the columns 0..3 without j. */
const COLS: readonly (readonly number[])[] = [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]];

function determinant(ws: PatchWorkspace, rows: Patch[][], n: number): Patch {
  if (n === 2) return minor2(ws, 1000, rows[0], rows[1], 0, 1);
  if (n === 3) return minor3(ws, 2000, rows[0], rows[1], rows[2], COLS[3]);
  // 4×4 (NURBS 3D): expansion along the last row F: Σ_j (−1)^(3+j) F_j · det(rows 0..2 without column j).
  const F = rows[3];
  let out: Patch | null = null;
  for (let j = 0; j < 4; j++) {
    const m = minor3(ws, 3000 + 100 * j, rows[0], rows[1], rows[2], COLS[j]);
    const t = productSlot(ws, 4000, F[j], m);
    mulPatch(t, F[j], m);
    if (!out) out = productSlot(ws, 4001, F[j], m);
    accumulatePatch(out, t, (3 + j) % 2 === 0 ? 1 : -1, j === 0);
  }
  return out!;
}

/**
 * The Bernstein form of det J on one cell, for tests and teaching: `cell` indexes the non-empty knot spans of each
 * axis. Returns a fresh patch (values = det J w.r.t. the normalised parameters; NURBS: W^(dim+1)·det J) and the
 * cell's normalised parameter box. Allocates.
 */
export function jacobianDeterminantPatch(lattice: Lattice, cell: readonly number[]): { patch: Patch; lo: number[]; hi: number[] } {
  const ctx = cellContext(lattice);
  if (cell.length !== lattice.dim) throw new FfdError('cell', Array.from(cell), `must have ${lattice.dim} entries`);
  for (let a = 0; a < lattice.dim; a++)
    if (!Number.isInteger(cell[a]) || cell[a] < 0 || cell[a] >= ctx.spans[a].length)
      throw new FfdError(`cell[${a}]`, cell[a], `must be an integer from 0 to ${ctx.spans[a].length - 1} (the non-empty knot spans)`);
  const src = cellDeterminant(ctx, cell);
  const patch = createPatch(src.d[0], src.d[1], src.d[2]);
  for (let i = 0; i < src.c.length; i++) {
    patch.c[i] = unscaleDeterminant(ctx, src.c[i]);
    patch.m[i] = unscaleDeterminant(ctx, src.m[i]);
  }
  const lo: number[] = [], hi: number[] = [];
  for (let a = 0; a < lattice.dim; a++) {
    const [l, h] = cellBox(lattice, a, ctx.spans[a][cell[a]]);
    lo.push(l);
    hi.push(h);
  }
  return { patch, lo, hi };
}
