/**
 * Fold-free direct manipulation (docs/mathematics.md#fold-free-direct-manipulation): the largest fraction s ∈ [0, 1]
 * of a solved ΔP whose result P₀ + s·ΔP a proof shows injective. Everything is linear, so the constraints are met
 * at fraction s (the points move by s·ΔQ).
 *
 * The proofs are the existing ones: the displacement bound (check/bound.ts: Theorem 17's 0.48 in 2D, Choi & Lee's
 * 1/K₃ in 3D, uniform cubic B-splines only) when it holds for the whole step, else the certified Bernstein-form
 * det J test (check/certify.ts). The search:
 *   1. the whole step by the bound;
 *   2. the start P₀'s certificate (a drag's solver keeps it for all its steps, `context`; a single request
 *      certifies the whole step over every cell first, which settles a fold-free step in one certificate). Once P₀
 *      is certified, every further certificate examines only the cells whose control points ΔP moves
 *      (movedCells): on the others det J is the start's, proven positive, so the work of a drag step follows the
 *      size of the change, not of the lattice. P₀ not certified: the whole step must be certified over every
 *      cell, else s = 0 (nothing is applied; the report says so);
 *   3. a predictor from above: at every sample x of a grid, det J(x; s) is a polynomial of degree dim in s (J is
 *      affine in s for fixed weights, NURBS too), known exactly from dim + 1 sampled grids (check/jacobian-grid.ts);
 *      its first root s_x in (0, 1] is where that sample folds, and no certificate can hold at or beyond
 *      s_up = min_x s_x;
 *   4. certificates from below: try s_up·(1 − REL_GAP), then bisect [proven, not proven] until the gap is at most
 *      REL_GAP of the upper end, so the step is within REL_GAP (0.5 %) of the largest proven one.
 * An undecided certificate (subdivision limit) counts as not proven: the last proven step is kept and the report
 * says the stop was undecided.
 */
import { displacementBound } from '../check/bound';
import { certifyJacobian, type CertifiedReport } from '../check/certify';
import { evaluateJacobian, jacobianAt, mapOrientation } from '../check/jacobian';
import { jacobianGrid } from '../check/jacobian-grid';
import { cellCounts, markedCellsBox, movedCells } from '../check/lattice-cells';
import { latticeSpacing, maxDisplacement } from '../check/spacing';
import { evaluationControl, updateEvaluationControl } from '../lattice/grid';
import type { Lattice } from '../lattice/lattice';
import type { ManipResult } from './direct';

/** Options of the certified test used by noFold (certifyJacobian's defaults otherwise). */
export interface NoFoldOptions {
  maxSubdivisions?: number;
  maxPatches?: number;
}

/** Which proof holds for the applied step. */
export type NoFoldTest = 'displacement-bound' | 'certified-det-j';

export interface NoFoldReport {
  /** s: the applied fraction of the solved ΔP (the constrained points move by s·ΔQ). */
  fraction: number;
  /** full: s = 1; stopped: 0 ≤ s < 1 at the last proven step; start-not-proven: P₀ itself is not certified, s = 0. */
  status: 'full' | 'stopped' | 'start-not-proven';
  /** The proof of the applied step (start-not-proven: the test that failed on P₀). */
  test: NoFoldTest;
  /** What the proof says, or why nothing was applied, in words. */
  claim: string;
  /** The certificate of the applied step (of P₀ for start-not-proven); null when the displacement bound proved it. */
  certified: CertifiedReport | null;
  /**
   * The smallest step known NOT to be proven and why: a failed certificate (folded, or undecided at the subdivision
   * limit) or a root of det J(x; s) at a point (folded); null when full.
   */
  stop: { fraction: number; verdict: 'folded' | 'undecided'; claim: string } | null;
  /** True when the search stopped at an undecided certificate (a larger step may be fold-free, but is not proven). */
  undecided: boolean;
  /** The predictor: the first s ∈ (0, 1] where a sampled det J reaches 0, or null (no sample folds). */
  sampledFold: number | null;
  /** Certified tests run (the cost of the search). */
  certifications: number;
}

/** Relative width of the final bracket: the step is within this fraction of the largest proven one. */
const REL_GAP = 0.005;
/** Steps just below the upper bound hi (each failed one lowers hi to its fold location's root) before bisecting. */
const MAX_REFINEMENTS = 6;
/** Bisection steps at most (2⁻⁴⁰ of the step: the search ends there even when the start nearly folds). */
const MAX_BISECTIONS = 40;

/**
 * solveDirectManipulation's `noFold` step: the result scaled to the largest proven fraction of its ΔP
 * (foldFreeFraction; `context` as there), with `achieved`, the residuals, `exact`, the largest displacement (and the limit report's
 * `max`) of the scaled step and the report in `fold`. Modifies and returns `result`. Allocates.
 */
export function restrictToFoldFree(lattice: Lattice, result: ManipResult, options: NoFoldOptions, context?: NoFoldContext): ManipResult {
  const fold = foldFreeFraction(lattice, result.delta, options, context);
  const s = fold.fraction;
  result.fold = fold;
  if (s === 1) return result;
  const { delta, displacements, achieved, requested, residuals } = result;
  const d0 = lattice.displacements;
  for (let i = 0; i < delta.length; i++) {
    delta[i] *= s;
    displacements[i] = d0[i] + delta[i];
  }
  const dim = lattice.dim;
  let res2 = 0;
  for (let c = 0; c < residuals.length; c++) {
    let r2 = 0;
    for (let a = 0; a < dim; a++) {
      achieved[c * dim + a] *= s;
      const r = achieved[c * dim + a] - requested[c * dim + a];
      r2 += r * r;
    }
    residuals[c] = Math.sqrt(r2);
    res2 += r2;
  }
  result.residual = Math.sqrt(res2);
  result.exact = false;
  result.maxDisplacement = maxDisplacement(lattice, latticeSpacing(lattice), displacements);
  if (result.limit) result.limit.max = result.maxDisplacement.value;
  return result;
}

/** What the steps of one drag share: the start's certificate, made by the first step that needs it. */
export interface NoFoldContext {
  start?: CertifiedReport;
}

/**
 * The largest proven fraction of `delta` added to lattice.displacements (see the module doc). `context`: kept
 * between calls on the same lattice and start (a drag's solver). Does not modify the lattice or delta. Allocates
 * (certificates, grids).
 */
export function foldFreeFraction(lattice: Lattice, delta: Float64Array, options: NoFoldOptions = {}, context?: NoFoldContext): NoFoldReport {
  const { maxSubdivisions, maxPatches } = options;
  const d0 = lattice.displacements;
  const buf = Float64Array.from(d0);
  const at: Lattice = { ...lattice, displacements: buf };
  // The numbers delta changes (a drag moves a few control points): placing the lattice at s rewrites only those.
  const changed: number[] = [];
  for (let i = 0; i < delta.length; i++) if (delta[i] !== 0) changed.push(i);
  const place = (s: number): Lattice => {
    for (const i of changed) buf[i] = d0[i] + s * delta[i];
    return at;
  };
  const sigma = mapOrientation(lattice);
  let certifications = 0;
  let cells: Uint8Array | undefined;
  const certify = (s: number): CertifiedReport => {
    certifications++;
    const r = certifyJacobian(place(s), { maxSubdivisions, maxPatches, orientation: sigma, cells });
    if (!cells || r.verdict !== 'proven-injective-locally') return r;
    return { ...r, claim: `${r.claim} (the ${r.cells} cells whose control points move examined; the others are the start's, certified)` };
  };
  const base = { sampledFold: null };
  const finish = (r: Omit<NoFoldReport, 'certifications'>): NoFoldReport => ({ ...r, certifications });

  const bound = displacementBound(place(1));
  if (bound.holds) {
    const b = bound.bound!;
    return finish({
      ...base, fraction: 1, status: 'full', test: 'displacement-bound', certified: null, stop: null, undecided: false,
      claim: `max |ΔP|∞ = ${bound.maxDisplacement.value.toPrecision(4)} ${bound.inclusive ? '≤' : '<'} ${b.toPrecision(4)} spacing: ${bound.reason} (${bound.source})`,
    });
  }
  const proven = (r: CertifiedReport) => r.verdict === 'proven-injective-locally';
  const full = (r: CertifiedReport) =>
    finish({ ...base, fraction: 1, status: 'full', test: 'certified-det-j', certified: r, stop: null, undecided: false, claim: r.claim });
  let whole: CertifiedReport | null = null;
  if (!context) {
    // One request: the whole step first, which settles a fold-free step with one certificate.
    whole = certify(1);
    if (proven(whole)) return full(whole);
  }
  const start = context?.start ?? certify(0);
  if (context) context.start = start;
  if (proven(start)) cells = movedCells(lattice, delta);
  if (!whole) {
    whole = certify(1);
    if (proven(whole)) return full(whole);
  }
  if (start.verdict !== 'proven-injective-locally')
    return finish({
      ...base, fraction: 0, status: 'start-not-proven', test: 'certified-det-j', certified: start,
      stop: { fraction: 0, verdict: start.verdict, claim: start.claim }, undecided: start.verdict === 'undecided',
      claim: `the lattice before the step is not certified fold-free (${start.claim}); nothing applied`,
    });

  const pct = (x: number) => `${(100 * x).toPrecision(4)} %`;
  const where = (x: ArrayLike<number>) => Array.from(x, (v) => +v.toPrecision(6)).join(', ');
  // Bracket: lo proven (loReport), hi not provable; stop: the smallest step known not to be proven, and why.
  let lo = 0, loReport = start;
  let hi = 1;
  let stop: NonNullable<NoFoldReport['stop']> = { fraction: 1, verdict: whole.verdict === 'undecided' ? 'undecided' : 'folded', claim: whole.claim };
  const block = (s: number, verdict: 'folded' | 'undecided', claim: string): void => {
    hi = Math.min(hi, s);
    if (s < stop.fraction) stop = { fraction: s, verdict, claim };
  };
  const sampled = sampledFoldFraction(lattice, sigma, place, cells, changed);
  if (sampled) block(sampled.fraction, 'folded', `det J = 0 at the sample at parameters (${where(sampled.at)})`);
  const tryStep = (s: number): boolean => {
    const r = certify(s);
    if (r.verdict === 'proven-injective-locally') {
      lo = s;
      loReport = r;
      return true;
    }
    block(s, r.verdict === 'undecided' ? 'undecided' : 'folded', r.claim);
    // The certificate's fold location: det J there is a polynomial in s whose first root bounds hi exactly.
    if (r.verdict === 'folded' && r.location) {
      const root = pointFoldFraction(place, r.location, sigma, s);
      if (root < s) block(root, 'folded', `det J = 0 at parameters (${where(r.location)}), where the certificate at ${pct(s)} found the fold`);
    }
    return false;
  };
  for (let i = 0; i < MAX_REFINEMENTS && hi - lo > REL_GAP * hi; i++) if (tryStep(hi * (1 - REL_GAP))) break;
  for (let i = 0; i < MAX_BISECTIONS && hi - lo > REL_GAP * hi; i++) tryStep((lo + hi) / 2);
  const undecided = stop.verdict === 'undecided';
  return finish({
    sampledFold: sampled ? sampled.fraction : null,
    fraction: lo,
    status: 'stopped',
    test: 'certified-det-j',
    certified: loReport,
    stop,
    undecided,
    claim: undecided
      ? `stopped at ${pct(lo)} of the step, the last one certified fold-free: at ${pct(stop.fraction)} the certified test is undecided (${stop.claim})`
      : `stopped at ${pct(lo)} of the step, certified fold-free; at ${pct(stop.fraction)} it is not (${stop.claim})`,
  });
}

/**
 * The predictor (module doc, step 3): the smallest first root in (0, 1] of σ·det J(x; s) over a grid of samples x
 * and that sample's parameters, or null. `place(s)` returns the lattice at fraction s. With `cells` (the start is
 * certified), only the box of the cells whose control points move is sampled, at 4 samples per cell: elsewhere
 * det J is the start's at every s and has no root. `changed`: the numbers of the displacements the step changes.
 * Allocates the grids.
 */
function sampledFoldFraction(
  lattice: Lattice, sigma: 1 | -1, place: (s: number) => Lattice, cells: Uint8Array | undefined, changed: readonly number[],
): { fraction: number; at: number[] } | null {
  const dim = lattice.dim;
  const cap = dim === 2 ? 129 : 33;
  const box = cells ? markedCellsBox(lattice, cells) : { lo: new Array<number>(dim).fill(0), hi: new Array<number>(dim).fill(1), cells: cellCounts(lattice) };
  if (!box) return null;
  const counts = box.cells.map((c) => Math.min(cap, Math.max(17, 4 * c + 1)));
  const total = counts.reduce((a, b) => a * b, 1);
  const param = (a: number, i: number) => box.lo[a] + ((box.hi[a] - box.lo[a]) * i) / (counts[a] - 1);
  const grids: Float64Array[] = [];
  // With cells: one control array, whose moved control points are written again for each s.
  const moved = cells ? [...new Set(changed.map((i) => Math.floor(i / dim)))] : [];
  let control: { ctrl: Float64Array; comps: number } | null = null;
  for (let j = 0; j <= dim; j++) {
    const l = place(j / dim);
    if (!cells) {
      grids.push(jacobianGrid(l, counts) as Float64Array);
      continue;
    }
    if (control) updateEvaluationControl(l, 'deformed', control.ctrl, moved);
    else control = evaluationControl(l, 'deformed');
    // The box's samples, first axis slowest, det J from the per-point Jacobian.
    const { ctrl, comps } = control;
    const g = new Float64Array(total);
    const uvw = new Float64Array(3), point = new Float64Array(3), jac = new Float64Array(9);
    for (let i = 0; i < total; i++) {
      for (let a = dim - 1, rest = i; a >= 0; a--) {
        uvw[a] = param(a, rest % counts[a]);
        rest = Math.floor(rest / counts[a]);
      }
      g[i] = evaluateJacobian(l, ctrl, comps, uvw, 0, point, 0, jac, 0);
    }
    grids.push(g);
  }
  const v = new Float64Array(4);
  const p = new Float64Array(4);
  let best = Infinity, bestAt = -1;
  for (let i = 0; i < total; i++) {
    for (let j = 0; j <= dim; j++) v[j] = sigma * grids[j][i];
    if (!(v[0] > 0)) continue;
    monomial(v, dim, p);
    const r = firstRoot(p, Math.min(best, 1));
    if (r < best) {
      best = r;
      bestAt = i;
    }
  }
  if (bestAt < 0) return null;
  // Sample i of the grid (first axis slowest) at its parameters.
  const at: number[] = new Array(dim);
  for (let a = dim - 1, rest = bestAt; a >= 0; a--) {
    at[a] = param(a, rest % counts[a]);
    rest = Math.floor(rest / counts[a]);
  }
  return { fraction: best, at };
}

/**
 * The first root in (0, end] of σ·det J(x; s) at parameters x (from dim + 1 evaluations), or `end` when there is
 * none (or det J ≤ 0 there already at s = 0). Allocates (jacobianAt).
 */
function pointFoldFraction(place: (s: number) => Lattice, x: readonly number[], sigma: 1 | -1, end: number): number {
  const dim = x.length;
  const v = new Float64Array(4);
  const p = new Float64Array(4);
  for (let j = 0; j <= dim; j++) v[j] = sigma * jacobianAt(place(j / dim), x).det;
  if (!(v[0] > 0)) return end;
  monomial(v, dim, p);
  return Math.min(end, firstRoot(p, end));
}

/**
 * Monomial coefficients p[0] + p[1] s + p[2] s² + p[3] s³ of the polynomial of degree dim with values v[j] at
 * s = j/dim (Newton forward differences). Allocates nothing.
 */
function monomial(v: Float64Array, dim: number, p: Float64Array): void {
  p[0] = v[0];
  if (dim === 2) {
    p[2] = 2 * (v[2] - 2 * v[1] + v[0]);
    p[1] = v[2] - v[0] - p[2];
    p[3] = 0;
    return;
  }
  // v(s) = v0 + d1·t + d2·t(t−1)/2 + d3·t(t−1)(t−2)/6 with t = 3s.
  const d1 = v[1] - v[0], d2 = v[2] - 2 * v[1] + v[0], d3 = v[3] - 3 * v[2] + 3 * v[1] - v[0];
  p[3] = 4.5 * d3;
  p[2] = 4.5 * (d2 - d3);
  p[1] = 3 * d1 - 1.5 * d2 + d3;
}

function poly(p: Float64Array, s: number): number {
  return p[0] + s * (p[1] + s * (p[2] + s * p[3]));
}

/**
 * The first s in (0, end] with p(s) ≤ 0 for a cubic p with p(0) > 0, or Infinity: [0, end] is cut at the roots of
 * p′ (the quadratic formula) into monotone pieces; the first piece whose right end is ≤ 0 holds the root, found by
 * bisection. Allocates nothing.
 */
function firstRoot(p: Float64Array, end: number): number {
  const a = 3 * p[3], b = 2 * p[2], c = p[1];
  let c1 = end, c2 = end;
  if (a !== 0) {
    const disc = b * b - 4 * a * c;
    if (disc > 0) {
      const q = -0.5 * (b + Math.sign(b || 1) * Math.sqrt(disc));
      const r1 = q / a, r2 = q !== 0 ? c / q : r1;
      c1 = Math.min(r1, r2);
      c2 = Math.max(r1, r2);
    }
  } else if (b !== 0) c1 = c2 = -c / b;
  let left = 0;
  for (const cut of [c1, c2, end]) {
    if (!(cut > left)) continue;
    const right = Math.min(cut, end);
    if (poly(p, right) <= 0) {
      let lo = left, hi = right;
      for (let k = 0; k < 60; k++) {
        const m = 0.5 * (lo + hi);
        if (poly(p, m) > 0) lo = m;
        else hi = m;
      }
      return hi;
    }
    left = right;
    if (left >= end) break;
  }
  return Infinity;
}
