/**
 * A certified sign test of the Jacobian determinant for Bernstein, B-spline and NURBS lattices.
 *
 * On each cell (a product of non-empty knot spans) the map is polynomial (rational for NURBS), so
 *   polynomial: det J = det[∂F/∂u_a] is a tensor-product polynomial of degree (2p−1, 2q−1) in 2D,
 *               (3p−1, 3q−1, 3r−1) in 3D;
 *   NURBS:      with homogeneous F = (Σ N w P, Σ N w) = (A, W) and x = A/W,
 *               D = det[∂F/∂u_0; …; ∂F/∂u_(dim−1); F] = W^(dim+1) · det J  (subtract (W_a/W)·last row from row a),
 *               a polynomial of degree (3p−1, 3q−1) in 2D, (4p−1, 4q−1, 4r−1) in 3D; W > 0, so sign D = sign det J.
 * Each cell's control net is found by Bézier extraction (the Bernstein coefficients of the B-spline basis on a
 * span are the blossom values N_i(a^(p−j), b^j) — Ramshaw's blossoming principle — computed by de Boor's
 * recurrence with one argument per level), derivatives by the hodograph, products by the Bernstein product
 * formula. Then (σ = orientation):
 *   every coefficient σ·c > τ·m            ⇒ σ·det J > 0 on the cell (proven: Bernstein convex hull);
 *   a corner coefficient σ·c ≤ τ·m        ⇒ σ·det J ≤ 0 at that corner (a corner coefficient is a value): folded;
 *   otherwise subdivide (de Casteljau at ½ on every axis) up to `maxSubdivisions` levels ⇒ undecided.
 * τ·m bounds the floating-point rounding of c (m = the same expansion with absolute values, τ = CERTIFY_TOLERANCE):
 * the proof is exact up to that f64 rounding bound, not an interval-arithmetic proof.
 *
 * What "proven" means: σ·det J > 0 on the closed domain, so the map is a local diffeomorphism there (locally
 * injective). Global injectivity also needs the boundary mapped injectively; `globallyInjective` is true only when
 * in addition the boundary is the undeformed one (every control point that shapes the domain boundary keeps its
 * placed, undeformed position; polynomial basis or NURBS with equal weights; control points placed in the frame).
 * Then the undeformed map G is injective (per axis strictly increasing, the frame affine) and F = G on ∂D, so the
 * Brouwer degree deg(F, D, y) = deg(G, D, y) ∈ {0, 1} for y ∉ G(∂D) (the straight homotopy fixes the boundary);
 * with det J_F > 0 the degree counts preimages, so F is one-to-one (the planar case is Meisters & Olech, Duke
 * Math. J. 30 (1963) 63–80: locally one-to-one and one-to-one on the boundary ⇒ one-to-one).
 */
import { FfdError } from '../errors';
import { controlCount, type Lattice } from '../lattice/lattice';
import { boundaryControlMask } from '../manip/pins';
import {
  accumulatePatch,
  createPatch,
  derivativePatch,
  mulPatch,
  PatchWorkspace,
  splitHalf,
  type Patch,
} from './bernstein-patch';
import { frameOrientation } from './jacobian';

/** Relative rounding allowance τ: a coefficient counts as positive only above τ·m. */
const CERTIFY_TOLERANCE = 1e-11;

export type CertifiedVerdict = 'proven-injective-locally' | 'folded' | 'undecided';

export interface CertifyOptions {
  /** Levels of subdivision per cell (each halves every axis); default 8. */
  maxSubdivisions?: number;
  /** Total boxes examined before giving up as undecided; default 200 000. */
  maxPatches?: number;
  /** Orientation σ (default: sign of the frame determinant). */
  orientation?: 1 | -1;
}

export interface CertifiedReport {
  verdict: CertifiedVerdict;
  /** folded: normalised parameters where σ·det J ≤ 0; undecided: the centre of the first undecided box. */
  location?: number[];
  /** folded: det J there (NURBS: W^(dim+1)·det J, same sign), the limit from inside `box`. */
  value?: number;
  /**
   * folded / undecided: the (sub-)box of normalised parameters where it was found. On a knot line of a lattice
   * with reduced continuity det J can jump; `value` belongs to this box.
   */
  box?: { lo: number[]; hi: number[] };
  /** Deepest subdivision level used. */
  subdivisions: number;
  maxSubdivisions: number;
  /** Boxes examined (cells plus sub-boxes). */
  patches: number;
  cells: number;
  /** Degrees of the determinant polynomial per axis. */
  degree: number[];
  rational: boolean;
  orientation: 1 | -1;
  /** True when, beyond local injectivity, global injectivity is proven (see the module doc). */
  globallyInjective: boolean;
  /** What was proven, or why not more, in words. */
  claim: string;
}

/** The non-empty spans k (U[k] < U[k+1]) of an axis, in order. */
function nonEmptySpans(knots: Float64Array, p: number, n: number): number[] {
  const out: number[] = [];
  for (let k = p; k < n; k++) if (knots[k] < knots[k + 1]) out.push(k);
  return out;
}

/**
 * Bézier extraction of one span: C[r*(p+1) + j] = j-th Bernstein coefficient of N_(k−p+r) on [U[k], U[k+1]],
 * the blossom N(a, …, a, b, …, b) (p − j a's), by de Boor's recurrence with argument x_l at level l:
 * d_i ← (1 − α) d_(i−1) + α d_i, α = (x_l − U[i]) / (U[i+p+1−l] − U[i]), i = k down to k−p+l (NURBS Book eq. 5.18).
 * Allocates the matrix.
 */
function spanExtraction(knots: Float64Array, p: number, k: number): Float64Array {
  const C = new Float64Array((p + 1) * (p + 1));
  const a = knots[k], b = knots[k + 1];
  const d = new Float64Array(p + 1);
  for (let r = 0; r <= p; r++)
    for (let j = 0; j <= p; j++) {
      d.fill(0);
      d[r] = 1;
      for (let l = 1; l <= p; l++) {
        const x = l <= p - j ? a : b;
        for (let i = k; i >= k - p + l; i--) {
          const ti = knots[i];
          const alpha = (x - ti) / (knots[i + p + 1 - l] - ti);
          d[i - (k - p)] = (1 - alpha) * d[i - 1 - (k - p)] + alpha * d[i - (k - p)];
        }
      }
      C[r * (p + 1) + j] = d[p];
    }
  return C;
}

/** Per-lattice data of the cell expansions. */
interface CellContext {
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
  nets: Patch[];
  /** Rows of the determinant: rows[a][e] = ∂F_e/∂u_a; NURBS: rows[dim] = nets. */
  rows: Patch[][];
  tmp1: Float64Array;
  tmp2: Float64Array;
}

function cellContext(lattice: Lattice): CellContext {
  const dim = lattice.dim;
  const comps = lattice.weights ? dim + 1 : dim;
  const spans: number[][] = [], extraction: Float64Array[][] = [], scale: number[][] = [];
  const boxLo: number[][] = [], boxHi: number[][] = [];
  for (let a = 0; a < dim; a++) {
    const k = lattice.knots[a], p = lattice.degree[a], n = lattice.size[a];
    const s = nonEmptySpans(k, p, n);
    spans.push(s);
    extraction.push(s.map((span) => spanExtraction(k, p, span)));
    scale.push(s.map((span) => (k[n] - k[p]) / (k[span + 1] - k[span])));
    boxLo.push(s.map((span) => cellBox(lattice, a, span)[0]));
    boxHi.push(s.map((span) => cellBox(lattice, a, span)[1]));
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
    ws: new PatchWorkspace(), nets, rows, tmp1: new Float64Array(len), tmp2: new Float64Array(len),
  };
}

/**
 * The Bernstein form of det J (NURBS: of W^(dim+1)·det J) on cell `cell` (indices into the non-empty spans of
 * each axis), with respect to the cell's local parameters in [0, 1]; its values equal det J with respect to the
 * NORMALISED lattice parameters. The returned patch belongs to the context's workspace (overwritten by the next
 * call). Allocates nothing after the first cell.
 */
function cellDeterminant(ctx: CellContext, cell: readonly number[]): Patch {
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
  for (let e = 0; e < comps; e++) {
    const net = nets[e];
    // Gather (homogeneous) control values: tmp1[(i0*n1 + i1)*n2 + i2].
    for (let i0 = 0; i0 <= p; i0++)
      for (let i1 = 0; i1 <= q; i1++)
        for (let i2 = 0; i2 <= r; i2++) {
          const idx = dim === 2 ? (k0 - p + i0) * size[1] + k1 - q + i1 : ((k0 - p + i0) * size[1] + k1 - q + i1) * size[2] + k2 - r + i2;
          const wi = w ? w[idx] : 1;
          const v = e < dim ? base[idx * dim + e] + disp[idx * dim + e] - (base[first * dim + e] + disp[first * dim + e]) : 1;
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
              const wi = w ? w[idx] : 1;
              let mag = 1;
              if (e < dim) mag = Math.abs(base[idx * dim + e] + disp[idx * dim + e]) + Math.abs(base[first * dim + e] + disp[first * dim + e]);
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
  patch.c.set(src.c);
  patch.m.set(src.m);
  const lo: number[] = [], hi: number[] = [];
  for (let a = 0; a < lattice.dim; a++) {
    const [l, h] = cellBox(lattice, a, ctx.spans[a][cell[a]]);
    lo.push(l);
    hi.push(h);
  }
  return { patch, lo, hi };
}

/** Number of non-empty knot spans per axis (the cells of jacobianDeterminantPatch). */
export function cellCounts(lattice: Lattice): number[] {
  return lattice.knots.map((k, a) => nonEmptySpans(k, lattice.degree[a], lattice.size[a]).length);
}

function cellBox(lattice: Lattice, axis: number, span: number): [number, number] {
  const k = lattice.knots[axis], p = lattice.degree[axis], n = lattice.size[axis];
  const lo = k[p], len = k[n] - k[p];
  return [(k[span] - lo) / len, span + 1 === n ? 1 : (k[span + 1] - lo) / len];
}

/**
 * Certified sign test of det J over the whole domain (see the module doc). Cost: per cell one expansion
 * (O(((2p)(2q))²) in 2D) plus the subdivisions near zeros of det J. Allocates the workspace once; the
 * subdivision loop allocates nothing.
 */
export function certifyJacobian(lattice: Lattice, options: CertifyOptions = {}): CertifiedReport {
  const maxSub = options.maxSubdivisions ?? 8;
  const maxPatches = options.maxPatches ?? 200_000;
  if (!Number.isInteger(maxSub) || maxSub < 0 || maxSub > 30)
    throw new FfdError('maxSubdivisions', maxSub, 'must be an integer from 0 to 30');
  if (!Number.isInteger(maxPatches) || maxPatches < 1) throw new FfdError('maxPatches', maxPatches, 'must be a positive integer');
  const sigma = options.orientation ?? frameOrientation(lattice);
  if (sigma !== 1 && sigma !== -1) throw new FfdError('orientation', sigma, 'must be 1 or -1');
  const ctx = cellContext(lattice);
  const dim = lattice.dim;
  const counts = ctx.spans.map((s) => s.length);
  const cell = [0, 0, 0];
  const probe = cellDeterminant(ctx, cell);
  const deg: [number, number, number] = [probe.d[0], probe.d[1], probe.d[2]];
  const n = probe.n;
  const children = 1 << dim;
  const capacity = 1 + maxSub * (children - 1) + children;
  const stackC = new Float64Array(capacity * n);
  const stackM = new Float64Array(capacity * n);
  const stackLo = new Float64Array(capacity * 3);
  const stackDepth = new Int32Array(capacity);
  const stageC = [new Float64Array(children * n), new Float64Array(children * n)];
  const stageM = [new Float64Array(children * n), new Float64Array(children * n)];
  const line = new Float64Array(Math.max(deg[0], deg[1], deg[2]) + 1);
  const rational = lattice.weights !== null;
  const degree = deg.slice(0, dim);
  let patches = 0, deepest = 0;
  let undecided: number[] | null = null;
  let undecidedBox: { lo: number[]; hi: number[] } | undefined;
  const subBox = (slot: number): { lo: number[]; hi: number[] } => {
    const len = 2 ** -stackDepth[slot];
    const lo: number[] = [], hi: number[] = [];
    for (let a = 0; a < dim; a++) {
      lo.push(cellLo[a] + cellLen[a] * stackLo[slot * 3 + a]);
      hi.push(cellLo[a] + cellLen[a] * (stackLo[slot * 3 + a] + len));
    }
    return { lo, hi };
  };
  const cellLo = [0, 0, 0], cellLen = [1, 1, 1];
  const cornerIdx = new Int32Array(8);
  for (let c = 0; c < children; c++) {
    const j0 = c & 1 ? deg[0] : 0, j1 = c & 2 ? deg[1] : 0, j2 = c & 4 ? deg[2] : 0;
    cornerIdx[c] = (j0 * (deg[1] + 1) + j1) * (deg[2] + 1) + j2;
  }
  const total = counts.reduce((x, y) => x * y, 1);
  const report = (verdict: CertifiedVerdict, extra: Partial<CertifiedReport>, claim: string, global = false): CertifiedReport => ({
    verdict,
    ...extra,
    subdivisions: deepest,
    maxSubdivisions: maxSub,
    patches,
    cells: total,
    degree,
    rational,
    orientation: sigma,
    globallyInjective: global,
    claim,
  });
  for (let ci = 0; ci < total; ci++) {
    let rest = ci;
    for (let a = dim - 1; a >= 0; a--) {
      cell[a] = rest % counts[a];
      rest = Math.floor(rest / counts[a]);
    }
    const det = cellDeterminant(ctx, cell);
    for (let a = 0; a < dim; a++) {
      cellLo[a] = ctx.boxLo[a][cell[a]];
      cellLen[a] = ctx.boxHi[a][cell[a]] - cellLo[a];
    }
    for (let i = 0; i < n; i++) {
      stackC[i] = det.c[i];
      stackM[i] = det.m[i];
    }
    stackLo[0] = stackLo[1] = stackLo[2] = 0;
    stackDepth[0] = 0;
    let top = 1;
    while (top > 0) {
      top--;
      const o = top * n;
      const depth = stackDepth[top];
      patches++;
      if (depth > deepest) deepest = depth;
      const boxLen = 2 ** -depth;
      // Corners: values of det J.
      for (let c = 0; c < children; c++) {
        const i = o + cornerIdx[c];
        if (!(sigma * stackC[i] > CERTIFY_TOLERANCE * stackM[i])) {
          const loc: number[] = [];
          for (let a = 0; a < dim; a++)
            loc.push(cellLo[a] + cellLen[a] * (stackLo[top * 3 + a] + ((c >> a) & 1 ? boxLen : 0)));
          const at = loc.map((x) => +x.toPrecision(6)).join(', ');
          const claim =
            sigma * stackC[i] < -CERTIFY_TOLERANCE * stackM[i]
              ? `σ·det J < 0 at parameters (${at}): the map reverses the frame's orientation there (folded; where it keeps the orientation elsewhere it is not injective)`
              : `det J = 0 (within rounding) at parameters (${at}): the map degenerates there (not a local diffeomorphism)`;
          return report('folded', { location: loc, value: stackC[i], box: subBox(top) }, claim);
        }
      }
      let positive = true;
      for (let i = o; i < o + n; i++)
        if (!(sigma * stackC[i] > CERTIFY_TOLERANCE * stackM[i])) {
          positive = false;
          break;
        }
      if (positive) continue;
      if (depth >= maxSub || patches >= maxPatches) {
        if (!undecided) {
          undecided = [];
          for (let a = 0; a < dim; a++) undecided.push(cellLo[a] + cellLen[a] * (stackLo[top * 3 + a] + boxLen / 2));
          undecidedBox = subBox(top);
        }
        if (patches >= maxPatches) break;
        continue;
      }
      // Subdivide every axis at ½: stage 0 ← parent, then split along axis a into 2^(a+1) boxes.
      const s0C = stageC[0], s0M = stageM[0];
      for (let i = 0; i < n; i++) {
        s0C[i] = stackC[o + i];
        s0M[i] = stackM[o + i];
      }
      let cur = 0;
      for (let a = 0; a < dim; a++) {
        const count = 1 << a;
        const nxt = 1 - cur;
        for (let b = 0; b < count; b++) {
          // Box b (bits of axes < a) → boxes b (low half on a) and b | 1<<a (high half).
          splitHalf(deg, a, stageC[cur], b * n, stageC[nxt], b * n, stageC[nxt], (b | (1 << a)) * n, line);
          splitHalf(deg, a, stageM[cur], b * n, stageM[nxt], b * n, stageM[nxt], (b | (1 << a)) * n, line);
        }
        cur = nxt;
      }
      const plo0 = stackLo[top * 3], plo1 = stackLo[top * 3 + 1], plo2 = stackLo[top * 3 + 2];
      const half = boxLen / 2;
      for (let b = 0; b < children; b++) {
        const s = top + b;
        const srcC = stageC[cur], srcM = stageM[cur];
        for (let i = 0; i < n; i++) {
          stackC[s * n + i] = srcC[b * n + i];
          stackM[s * n + i] = srcM[b * n + i];
        }
        stackLo[s * 3] = plo0 + (b & 1 ? half : 0);
        stackLo[s * 3 + 1] = plo1 + (b & 2 ? half : 0);
        stackLo[s * 3 + 2] = plo2 + (b & 4 ? half : 0);
        stackDepth[s] = depth + 1;
      }
      top += children;
    }
    if (patches >= maxPatches) break;
  }
  if (undecided)
    return report(
      'undecided',
      { location: undecided, box: undecidedBox },
      patches >= maxPatches
        ? `undecided: the budget of ${maxPatches} boxes ran out (first inconclusive box centred at (${undecided.map((x) => +x.toPrecision(6)).join(', ')}))`
        : `undecided after ${maxSub} subdivisions near parameters (${undecided.map((x) => +x.toPrecision(6)).join(', ')}): det J may touch 0 there`,
    );
  const global = globalClaim(lattice);
  return report(
    'proven-injective-locally',
    {},
    global === null
      ? 'det J > 0 on the whole closed domain: the map is a local diffeomorphism, and its boundary is the undeformed one, so it is globally injective'
      : `det J > 0 on the whole closed domain: the map is a local diffeomorphism (locally injective); global injectivity not proven: ${global}`,
    global === null,
  );
}

/** null when the boundary of the deformed domain is provably the undeformed one, else the reason. */
function globalClaim(lattice: Lattice): string | null {
  if (lattice.explicitPoints) return 'the control points were given explicitly, so the undeformed map is not known to be injective';
  if (lattice.weights) {
    const w = lattice.weights;
    for (let i = 1; i < controlCount(lattice); i++) if (w[i] !== w[0]) return 'NURBS weights that are not all equal may move the boundary';
  }
  const mask = boundaryControlMask(lattice);
  const d = lattice.displacements;
  const dim = lattice.dim;
  for (let i = 0; i < mask.length; i++)
    if (mask[i]) for (let c = 0; c < dim; c++) if (d[i * dim + c] !== 0) return 'control points that shape the domain boundary are displaced';
  return null;
}
