/**
 * The cells of a lattice: products of non-empty knot spans, first axis slowest. Per axis its spans, their boxes in
 * normalised parameters, their scales and Bézier extractions (kept per knot values, axisCells); which cells a step
 * moves (movedCells) and the box of marked cells (markedCellsBox). Used by the det J patches (jacobian-patch.ts), the
 * certificate (certify.ts) and the fold-free step (manip/no-fold.ts).
 */
import { sameKnots } from '../basis/knots';
import type { Lattice } from '../lattice/lattice';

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

/**
 * One axis's cells: its non-empty spans, their boxes in normalised parameters, their scales (domain length over
 * span length) and Bézier extractions. Depends on the axis's knots, degree and size only; read-only once made.
 */
export interface AxisCells {
  readonly spans: number[];
  readonly extraction: Float64Array[];
  readonly scale: number[];
  readonly boxLo: number[];
  readonly boxHi: number[];
}

/**
 * The axes' cells of the last few lattices, keyed by the knots' values, the degree and the size: a drag's solver
 * certifies several steps of one lattice, and each certificate would otherwise extract every span of every axis
 * again (O(size) per axis, the larger part of a step's fixed cost on a 64×64 lattice).
 */
const KEPT_AXES = 8;
const keptAxes: { knots: Float64Array; p: number; n: number; cells: AxisCells }[] = [];

/** Axis a's cells, kept (see keptAxes). */
export function axisCells(lattice: Lattice, a: number): AxisCells {
  const k = lattice.knots[a], p = lattice.degree[a], n = lattice.size[a];
  for (let i = 0; i < keptAxes.length; i++) {
    const e = keptAxes[i];
    if (e.p === p && e.n === n && sameKnots(e.knots, k)) {
      if (i > 0) keptAxes.unshift(keptAxes.splice(i, 1)[0]);
      return e.cells;
    }
  }
  const spans = nonEmptySpans(k, p, n);
  const boxes = spans.map((span) => cellBox(lattice, a, span));
  const cells: AxisCells = {
    spans,
    extraction: spans.map((span) => spanExtraction(k, p, span)),
    scale: spans.map((span) => (k[n] - k[p]) / (k[span + 1] - k[span])),
    boxLo: boxes.map((box) => box[0]),
    boxHi: boxes.map((box) => box[1]),
  };
  keptAxes.unshift({ knots: Float64Array.from(k), p, n, cells });
  if (keptAxes.length > KEPT_AXES) keptAxes.pop();
  return cells;
}

/** Each axis's non-empty knot spans, in order: the cells of certifyJacobian and jacobianDeterminantPatch. */
function cellSpans(lattice: Lattice): number[][] {
  return lattice.knots.map((_, a) => axisCells(lattice, a).spans);
}

/**
 * The cells (flat, first axis slowest, as certifyJacobian walks them) whose map depends on a control point that
 * `delta` (a displacement change, N·dim) moves: cell (c_0, …) with span k_a on axis a depends on the control points
 * k_a − p_a … k_a per axis. The others have the same det J whatever the multiple of delta added. Allocates the mask.
 */
export function movedCells(lattice: Lattice, delta: ArrayLike<number>): Uint8Array {
  const dim = lattice.dim;
  const spans = cellSpans(lattice);
  const counts = spans.map((s) => s.length);
  const mask = new Uint8Array(counts.reduce((x, y) => x * y, 1));
  const size = lattice.size;
  const lo = [0, 0, 0], hi = [0, 0, 0];
  for (let i = 0; i < delta.length / dim; i++) {
    let moved = false;
    for (let c = 0; c < dim; c++) if (delta[i * dim + c] !== 0) moved = true;
    if (!moved) continue;
    // Control point i's index per axis (first axis slowest), then the cells whose span k has k − p ≤ index ≤ k.
    let rest = i;
    for (let a = dim - 1; a >= 0; a--) {
      const idx = rest % size[a];
      rest = Math.floor(rest / size[a]);
      const p = lattice.degree[a];
      const s = spans[a];
      let first = 0;
      while (first < s.length && s[first] < idx) first++;
      let last = first;
      while (last < s.length && s[last] - p <= idx) last++;
      lo[a] = first;
      hi[a] = last;
    }
    for (let c0 = lo[0]; c0 < hi[0]; c0++)
      for (let c1 = lo[1]; c1 < hi[1]; c1++)
        if (dim === 2) mask[c0 * counts[1] + c1] = 1;
        else for (let c2 = lo[2]; c2 < hi[2]; c2++) mask[(c0 * counts[1] + c1) * counts[2] + c2] = 1;
  }
  return mask;
}

/**
 * The box of normalised parameters the marked cells span (per axis from the first to the last marked cell's span)
 * and how many cells it holds per axis; null when no cell is marked. `mask` as movedCells makes it.
 */
export function markedCellsBox(lattice: Lattice, mask: Uint8Array): { lo: number[]; hi: number[]; cells: number[] } | null {
  const dim = lattice.dim;
  const spans = cellSpans(lattice);
  const counts = spans.map((s) => s.length);
  const first = counts.map((c) => c), last = counts.map(() => -1);
  for (let ci = 0; ci < mask.length; ci++) {
    if (!mask[ci]) continue;
    for (let a = dim - 1, rest = ci; a >= 0; a--) {
      const c = rest % counts[a];
      rest = Math.floor(rest / counts[a]);
      if (c < first[a]) first[a] = c;
      if (c > last[a]) last[a] = c;
    }
  }
  if (last[0] < 0) return null;
  const lo: number[] = [], hi: number[] = [], cells: number[] = [];
  for (let a = 0; a < dim; a++) {
    lo.push(cellBox(lattice, a, spans[a][first[a]])[0]);
    hi.push(cellBox(lattice, a, spans[a][last[a]])[1]);
    cells.push(last[a] - first[a] + 1);
  }
  return { lo, hi, cells };
}

/** Number of non-empty knot spans per axis (the cells of jacobianDeterminantPatch). */
export function cellCounts(lattice: Lattice): number[] {
  return cellSpans(lattice).map((s) => s.length);
}

/** Span `span` of axis `axis` in normalised parameters: [lo, hi] within [0, 1]. */
export function cellBox(lattice: Lattice, axis: number, span: number): [number, number] {
  const k = lattice.knots[axis], p = lattice.degree[axis], n = lattice.size[axis];
  const lo = k[p], len = k[n] - k[p];
  return [(k[span] - lo) / len, span + 1 === n ? 1 : (k[span + 1] - lo) / len];
}
