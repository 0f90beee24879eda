/**
 * The `bernstein` evaluator (thesis FFD1, UnitBernstein §3.4.2): on a Bézier lattice, Bernstein values are
 * precomputed once per grid row and column and each point sums all (l+1)(m+1)[(n+1)] control points
 * X = Σ_i Σ_j B_i^l(s) B_j^m(t) P_ij (Sederberg–Parry, thesis eq. 2.73). NURBS weights give the rational Bézier form.
 */
import { bernsteinAll } from '../basis/bernstein';
import { FfdError } from '../errors';
import { sampleAt, storePoint } from './grid';
import { AXIS_NAMES, isBezierLattice, type Lattice } from './lattice';

/** Throws an FfdError saying why, unless every axis is a single Bézier segment. */
export function assertBezierLattice(lattice: Lattice): void {
  if (isBezierLattice(lattice)) return;
  for (let a = 0; a < lattice.dim; a++) {
    const n = lattice.size[a];
    const p = lattice.degree[a];
    if (n !== p + 1)
      throw new FfdError(
        'method',
        'bernstein',
        `needs a Bézier lattice (size = degree + 1 on every axis, clamped knots); axis ${AXIS_NAMES[a]} has size ${n} and degree ${p} — use deboor or fast`,
      );
  }
  throw new FfdError('method', 'bernstein', `needs clamped knots (a Bézier lattice); these knots are ${lattice.knotKind} — use deboor or fast`);
}

function table(n: number, count: number): Float64Array {
  const t = new Float64Array(count * (n + 1));
  for (let a = 0; a < count; a++) bernsteinAll(n, sampleAt(a, count), t, a * (n + 1));
  return t;
}

export function evaluateGridBernstein(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  assertBezierLattice(lattice);
  const dim = lattice.dim;
  const l = lattice.size[0] - 1;
  const m = lattice.size[1] - 1;
  const bu = table(l, counts[0]);
  const bv = table(m, counts[1]);
  const n = dim === 3 ? lattice.size[2] - 1 : 0;
  const bw = dim === 3 ? table(n, counts[2]) : new Float64Array([1]);
  const cw = dim === 3 ? counts[2] : 1;
  const acc = new Float64Array(comps);
  let o = 0;
  for (let a = a0; a < a1; a++)
    for (let b = 0; b < counts[1]; b++)
      for (let c = 0; c < cw; c++) {
        for (let k = 0; k < comps; k++) acc[k] = 0;
        let idx = 0;
        for (let i = 0; i <= l; i++) {
          const wi = bu[a * (l + 1) + i];
          for (let j = 0; j <= m; j++) {
            const wij = wi * bv[b * (m + 1) + j];
            for (let k = 0; k <= n; k++) {
              const w = wij * bw[c * (n + 1) + k];
              for (let e = 0; e < comps; e++) acc[e] += w * ctrl[idx + e];
              idx += comps;
            }
          }
        }
        storePoint(acc, 0, comps, dim, out, o);
        o += dim;
      }
}
