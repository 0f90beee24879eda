/**
 * The innermost sums of the `fast` evaluator (eval-fast.ts), written out per degree 1–5 in eval-fast-sums-2d.ts and
 * eval-fast-sums-3d.ts (this module keeps their tables and basis layouts): after the outer axes are collapsed into
 * one row of control points (2D: size[1] points of x, y; 3D: a line of size[2] points of x, y, z), each output point
 * is Σ_s N_s · row[span − q + s]. Samples are sorted, so they come in runs that share a span (the basis table's
 * `runs`): a run's q + 1 row points are loaded once into locals and stay in registers while its
 * samples are summed, two samples per pass (the loop's own work, a compare and the index updates, is then shared by
 * two points; the rest one at a time). 2D degree 1 takes eight samples per pass, and 3D degree 1 and both degrees
 * 2 four: their taps are so few that the loop's own work showed (`ffd bench --degrees`, measured side by side).
 * Where a sample's basis values and its point have the same stride (3D degree 2, and with a shorter layout of the
 * basis values made by spanSumBasis, 2D degree 2), one index walks both: fewer index updates per pass. Degree 1
 * uses forward differences instead: on a span N_1 is affine in the parameter and the samples are equally spaced, so
 * a run's points are A + j·B; a pass of eight points (2D) costs one multiply-add and seven adds per coordinate, a
 * pass of four (3D) one and three, no basis value loaded (docs/mathematics.md). In 3D with degree 1 along v as
 * well and long runs, A and B are formed from the control lines before the collapses (linearRunForm) and a plane's
 * two lines are collapsed run by run inside the sum (sum3d1Pair): a run costs no basis value and no division, and
 * no line is collapsed beforehand.
 *
 * The basis values of a span sum to 1 on the domain (partition of unity, docs/mathematics.md), so each sum is
 * written P_0 + Σ_{s≥1} N_s · (P_s − P_0): the differences are formed once per run, and a point costs q multiply-adds
 * per coordinate instead of q + 1 (the first basis value is not even loaded). This is the same number up to
 * rounding, not the same bits as the generic loop (degree 6 and up): tests/core/lattice/eval-fast-kernels.test.ts
 * holds every degree to 1e-13 of an independent Cox–de Boor sum. Polynomial bases only (comps = dim): a NURBS
 * point's weights do not sum to 1 before the division, so NURBS keep the generic loop (comps = dim + 1).
 *
 * A kernel writes the points of every run (comps numbers each) from out[o] and returns the next o. Allocates
 * nothing.
 */
import { sum2d1, sum2d2, sum2d3, sum2d4, sum2d5 } from './eval-fast-sums-2d';
import { sum3d1, sum3d2, sum3d3, sum3d4, sum3d5 } from './eval-fast-sums-3d';

export type SpanSum = (
  src: Float64Array,
  spans: Int32Array,
  basis: Float64Array,
  runs: Int32Array,
  out: Float64Array | Float32Array,
  o: number,
) => number;

export const SPAN_SUM_2D: readonly (SpanSum | undefined)[] = [undefined, sum2d1, sum2d2, sum2d3, sum2d4, sum2d5];
export const SPAN_SUM_3D: readonly (SpanSum | undefined)[] = [undefined, sum3d1, sum3d2, sum3d3, sum3d4, sum3d5];

/**
 * The basis values in the layout the kernel of `dim` and `degree` reads: the basis table's values (p + 1 per sample,
 * `values`), except where a shorter layout gives a sample's basis values a point's stride, so that one index walks
 * the basis and the points: 2D degree 2 reads (N_1, N_2) per sample (stride 2). Other degrees get `values` itself.
 * A layout is made once per basis table (the tables are kept and read only: basis-table.ts), not once per grid or
 * slab.
 */
export function spanSumBasis(dim: number, degree: number, values: Float64Array): Float64Array {
  if (dim !== 2 || degree !== 2) return values;
  let tail = tails.get(values);
  if (!tail) {
    const n = values.length / 3;
    tail = new Float64Array(n * 2);
    for (let c = 0; c < n; c++) {
      tail[c * 2] = values[c * 3 + 1];
      tail[c * 2 + 1] = values[c * 3 + 2];
    }
    tails.set(values, tail);
  }
  return tail;
}

/** 2D degree 2's (N_1, N_2) layouts, per basis table's values (gone with the table). */
const tails = new WeakMap<Float64Array, Float64Array>();

/**
 * Puts control lines in the run form that 3D degree 1 along v and w sums (sum3d1Pair): `lines` lines
 * of `size` control points (x, y, z; line l from ctrl[l · size · 3]) become, for each run of the last axis's basis
 * table (spans, values, runs), the run's first point A = P_0 + N_1(w_0) (P_1 − P_0) and its step
 * B = δ (P_1 − P_0), δ the step of N_1 between two samples of the run (from its first and last basis values):
 * 6 numbers per run, line l from dst[l · runs · 6]. A and B are linear in the control points, so the collapses
 * along u and v act on the run form as they would on the points, and a line's samples cost no basis value and no
 * division (docs/mathematics.md). The run form has 6 numbers per run where the line had 3 per control point, so it
 * pays only where runs are long (eval-fast.ts, RUN_FORM_SAMPLES).
 */
export function linearRunForm(
  ctrl: Float64Array,
  lines: number,
  size: number,
  spans: Int32Array,
  values: Float64Array,
  runs: Int32Array,
  dst: Float64Array,
): void {
  const count = runs.length - 1;
  for (let r = 0; r < count; r++) {
    const b = runs[r];
    const n = runs[r + 1] - b;
    const t0 = values[b * 2 + 1];
    const step = n > 1 ? (values[(b + n - 1) * 2 + 1] - t0) / (n - 1) : 0;
    for (let l = 0, k = (spans[b] - 1) * 3, d = r * 6; l < lines; l++, k += size * 3, d += count * 6)
      for (let c = 0; c < 3; c++) {
        const p0 = ctrl[k + c];
        const dp = ctrl[k + 3 + c] - p0;
        dst[d + c] = p0 + t0 * dp;
        dst[d + 3 + c] = step * dp;
      }
  }
}
