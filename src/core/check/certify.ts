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
import { splitHalf } from './bernstein-patch';
import { frameOrientation, mapOrientation } from './jacobian';
import { cellContext, cellDeterminant, determinantAt } from './jacobian-patch';

/** Relative rounding allowance τ: a coefficient counts as positive only above τ·m. */
const CERTIFY_TOLERANCE = 1e-11;
/**
 * Below this magnitude m a coefficient may have lost its relative precision to underflow (subnormal doubles round
 * absolutely, to 2⁻¹⁰⁷⁴), so τ·m no longer bounds its rounding: such a box is undecided, as is one with a
 * non-finite coefficient. The cell expansions are normalised first (jacobian-patch.ts), so only extreme lattices
 * get here.
 */
const MIN_TRUSTED_MAGNITUDE = 2 ** -969;

export type CertifiedVerdict = 'proven-injective-locally' | 'folded' | 'undecided';

export interface CertifyOptions {
  /** Levels of subdivision per cell (each halves every axis); default 8. */
  maxSubdivisions?: number;
  /** Total boxes examined before giving up as undecided; default 200 000. */
  maxPatches?: number;
  /** Orientation σ (default: mapOrientation — the frame's, or its opposite for a mirrored lattice). */
  orientation?: 1 | -1;
  /**
   * Only the cells marked 1 (flat, first axis slowest: lattice-cells.ts's movedCells) are examined; the caller
   * vouches for the others (noFold: cells whose control points do not move from a certified start). The verdict
   * and the claims then speak of the whole domain on that ground; `cells` counts the cells marked.
   */
  cells?: Uint8Array;
}

export interface CertifiedReport {
  verdict: CertifiedVerdict;
  /** folded: normalised parameters where σ·det J ≤ 0; undecided: the centre of the first undecided box. */
  location?: number[];
  /** folded: det J there (with respect to the normalised parameters; NURBS too), the limit from inside `box`. */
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
  const sigma = options.orientation ?? mapOrientation(lattice);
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
  let undecidedRange = false;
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
  const only = options.cells;
  if (only && only.length !== total) throw new FfdError('cells', only.length, `must have ${total} numbers`);
  let marked = 0;
  if (only) for (let ci = 0; ci < total; ci++) if (only[ci]) marked++;
  const report = (verdict: CertifiedVerdict, extra: Partial<CertifiedReport>, claim: string, global = false): CertifiedReport => ({
    verdict,
    ...extra,
    subdivisions: deepest,
    maxSubdivisions: maxSub,
    patches,
    cells: only ? marked : total,
    degree,
    rational,
    orientation: sigma,
    globallyInjective: global,
    claim,
  });
  for (let ci = 0; ci < total; ci++) {
    if (only && !only[ci]) continue;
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
      let trusted = true;
      for (let i = o; i < o + n && trusted; i++) {
        const m = stackM[i];
        trusted = Number.isFinite(stackC[i]) && Number.isFinite(m) && !(m > 0 && m < MIN_TRUSTED_MAGNITUDE);
      }
      if (!trusted) {
        if (!undecided) {
          undecided = [];
          for (let a = 0; a < dim; a++) undecided.push(cellLo[a] + cellLen[a] * (stackLo[top * 3 + a] + boxLen / 2));
          undecidedBox = subBox(top);
          undecidedRange = true;
        }
        continue;
      }
      // Corners: values of det J.
      for (let c = 0; c < children; c++) {
        const i = o + cornerIdx[c];
        if (!(sigma * stackC[i] > CERTIFY_TOLERANCE * stackM[i])) {
          const loc: number[] = [];
          const local = [0, 0, 0];
          for (let a = 0; a < dim; a++) {
            local[a] = stackLo[top * 3 + a] + ((c >> a) & 1 ? boxLen : 0);
            loc.push(cellLo[a] + cellLen[a] * local[a]);
          }
          const at = loc.map((x) => +x.toPrecision(6)).join(', ');
          const claim =
            sigma * stackC[i] < -CERTIFY_TOLERANCE * stackM[i]
              ? sigma === frameOrientation(lattice)
                ? `σ·det J < 0 at parameters (${at}): the map reverses the frame's orientation there (folded; where it keeps the orientation elsewhere it is not injective)`
                : `σ·det J < 0 at parameters (${at}): the map, mirrored against the frame (σ = ${sigma}), reverses its orientation there (folded, not injective)`
              : `det J = 0 (within rounding) at parameters (${at}): the map degenerates there (not a local diffeomorphism)`;
          return report('folded', { location: loc, value: determinantAt(ctx, stackC[i], local[0], local[1], local[2]), box: subBox(top) }, claim);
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
      undecidedRange
        ? `undecided near parameters (${undecided.map((x) => +x.toPrecision(6)).join(', ')}): the Bernstein coefficients of det J leave the range where doubles keep their precision`
        : patches >= maxPatches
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
