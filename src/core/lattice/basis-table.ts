/**
 * Basis values precomputed once per grid row/column: for each of the n samples on an axis, its knot span and the
 * p+1 non-zero basis values (A2.1 + A2.2). Layout: values[a * (p + 1) + r] is N_(span[a] − p + r)(u_a). Samples
 * are sorted, so equal spans come in runs: runs[i] is the first sample of the i-th run and runs[last] = n (the
 * `fast` kernels load a span's control points once per run).
 *
 * A table depends only on the axis's knots, degree and sample count, not on the control points, so the last few
 * are kept: a drag re-evaluates the same grid on the same knots every frame, and a streamed grid asks for the same
 * tables once per slab. A returned table is shared: callers read it and never write it.
 */
import { basisFuns, basisFunsDeriv, findSpan, findSpanUniform } from '../basis/bspline';
import { hasUniformDomain, sameKnots } from '../basis/knots';
import { axisParameters } from './grid';
import type { Lattice } from './lattice';

export interface AxisBasisTable {
  readonly degree: number;
  readonly spans: Int32Array;
  readonly values: Float64Array;
  /** Runs of samples on one span: starts, then n (length = runs + 1). */
  readonly runs: Int32Array;
  /** First derivatives with respect to the normalised parameter (only when asked for). */
  readonly derivs: Float64Array | null;
}

/** Tables kept (each at most MAX_DENSITY-sized axes; a 4096-sample cubic axis is 160 KB). */
const KEPT = 8;
interface Kept {
  readonly knots: Float64Array;
  readonly n: number;
  readonly withDerivs: boolean;
  readonly table: AxisBasisTable;
}
const kept: Kept[] = [];

/**
 * The table for n samples on one axis (see the module comment: possibly shared, read only); `withDerivs` adds
 * d/ds (normalised parameter).
 */
export function axisBasisTable(lattice: Lattice, axis: number, n: number, withDerivs = false): AxisBasisTable {
  const p = lattice.degree[axis];
  const knots = lattice.knots[axis];
  for (let i = 0; i < kept.length; i++) {
    const k = kept[i];
    if (k.n === n && k.withDerivs === withDerivs && k.table.degree === p && sameKnots(k.knots, knots)) {
      if (i > 0) kept.unshift(kept.splice(i, 1)[0]);
      return k.table;
    }
  }
  const table = buildTable(lattice, axis, n, withDerivs);
  kept.unshift({ knots: Float64Array.from(knots), n, withDerivs, table });
  if (kept.length > KEPT) kept.pop();
  return table;
}

function buildTable(lattice: Lattice, axis: number, n: number, withDerivs: boolean): AxisBasisTable {
  const p = lattice.degree[axis];
  const size = lattice.size[axis];
  const knots = lattice.knots[axis];
  const params = axisParameters(lattice, axis, n);
  const spans = new Int32Array(n);
  const values = new Float64Array(n * (p + 1));
  const derivs = withDerivs ? new Float64Array(n * (p + 1)) : null;
  const uniform = hasUniformDomain(knots, p, size);
  const scale = knots[size] - knots[p];
  let runCount = 0;
  for (let a = 0; a < n; a++) {
    const u = params[a];
    const k = uniform ? findSpanUniform(knots, p, size, u) : findSpan(knots, p, size, u);
    spans[a] = k;
    if (a === 0 || k !== spans[a - 1]) runCount++;
    if (derivs) {
      basisFunsDeriv(k, u, p, knots, values, derivs, a * (p + 1));
      for (let r = 0; r <= p; r++) derivs[a * (p + 1) + r] *= scale;
    } else basisFuns(k, u, p, knots, values, a * (p + 1));
  }
  const runs = new Int32Array(runCount + 1);
  for (let a = 0, r = 0; a < n; a++) if (a === 0 || spans[a] !== spans[a - 1]) runs[r++] = a;
  runs[runCount] = n;
  return { degree: p, spans, values, runs, derivs };
}
