/**
 * The innermost sums of the `fast` evaluator (eval-fast.ts), written out per degree 1–5: after the outer axes are
 * collapsed into one row of control points (2D: size[1] points of x, y; 3D: a line of size[2] points of x, y, z),
 * each output point is Σ_s N_s · row[span − q + s]. Samples are sorted, so they come in runs that share a span (the
 * basis table's `runs`): a run's q + 1 row points are loaded once into locals and stay in registers while its
 * samples are summed, two samples per pass (the loop's own work, a compare and the index updates, is then shared by
 * two points; the rest one at a time). 2D degree 1 takes eight samples per pass, and 2D degree 2 and 3D degrees 1
 * and 2 four: their taps are so few that the loop's own work showed (`ffd bench --degrees`, measured side by side).
 * Where a sample's basis values and its point have the same stride (2D degree 1, 3D degree 2, and with a shorter
 * layout of the basis values made by spanSumBasis, 2D degree 2 and 3D degree 1), one index walks both: fewer index
 * updates per pass.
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

export type SpanSum = (
  src: Float64Array,
  spans: Int32Array,
  basis: Float64Array,
  runs: Int32Array,
  out: Float64Array | Float32Array,
  o: number,
) => number;

function sum2d1(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    const b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 1) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const dx1 = src[k + 2] - x0, dy1 = src[k + 3] - y0;
    // Here a sample's two basis values and its point have the same stride: one index walks both.
    const shift = o - b * 2;
    const stop = end * 2;
    let wo = b * 2;
    // t_j: N_1 of the pass's sample j (N_0 is not needed: P_0 + N_1 (P_1 − P_0)).
    for (; wo + 14 < stop; wo += 16) {
      const t0 = basis[wo + 1];
      out[shift + wo] = x0 + t0 * dx1;
      out[shift + wo + 1] = y0 + t0 * dy1;
      const t1 = basis[wo + 3];
      out[shift + wo + 2] = x0 + t1 * dx1;
      out[shift + wo + 3] = y0 + t1 * dy1;
      const t2 = basis[wo + 5];
      out[shift + wo + 4] = x0 + t2 * dx1;
      out[shift + wo + 5] = y0 + t2 * dy1;
      const t3 = basis[wo + 7];
      out[shift + wo + 6] = x0 + t3 * dx1;
      out[shift + wo + 7] = y0 + t3 * dy1;
      const t4 = basis[wo + 9];
      out[shift + wo + 8] = x0 + t4 * dx1;
      out[shift + wo + 9] = y0 + t4 * dy1;
      const t5 = basis[wo + 11];
      out[shift + wo + 10] = x0 + t5 * dx1;
      out[shift + wo + 11] = y0 + t5 * dy1;
      const t6 = basis[wo + 13];
      out[shift + wo + 12] = x0 + t6 * dx1;
      out[shift + wo + 13] = y0 + t6 * dy1;
      const t7 = basis[wo + 15];
      out[shift + wo + 14] = x0 + t7 * dx1;
      out[shift + wo + 15] = y0 + t7 * dy1;
    }
    for (; wo < stop; wo += 2) {
      const t = basis[wo + 1];
      out[shift + wo] = x0 + t * dx1;
      out[shift + wo + 1] = y0 + t * dy1;
    }
    o = shift + stop;
  }
  return o;
}

function sum2d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    const b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 2) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const dx1 = src[k + 2] - x0, dy1 = src[k + 3] - y0;
    const dx2 = src[k + 4] - x0, dy2 = src[k + 5] - y0;
    // The basis here is (N_1, N_2) per sample (spanSumBasis), a point's stride: one index walks both.
    const shift = o - b * 2;
    const stop = end * 2;
    let i = b * 2;
    // wj_s: N_s of the pass's sample j.
    for (; i + 6 < stop; i += 8) {
      const w0_1 = basis[i], w0_2 = basis[i + 1];
      out[shift + i] = x0 + w0_1 * dx1 + w0_2 * dx2;
      out[shift + i + 1] = y0 + w0_1 * dy1 + w0_2 * dy2;
      const w1_1 = basis[i + 2], w1_2 = basis[i + 3];
      out[shift + i + 2] = x0 + w1_1 * dx1 + w1_2 * dx2;
      out[shift + i + 3] = y0 + w1_1 * dy1 + w1_2 * dy2;
      const w2_1 = basis[i + 4], w2_2 = basis[i + 5];
      out[shift + i + 4] = x0 + w2_1 * dx1 + w2_2 * dx2;
      out[shift + i + 5] = y0 + w2_1 * dy1 + w2_2 * dy2;
      const w3_1 = basis[i + 6], w3_2 = basis[i + 7];
      out[shift + i + 6] = x0 + w3_1 * dx1 + w3_2 * dx2;
      out[shift + i + 7] = y0 + w3_1 * dy1 + w3_2 * dy2;
    }
    for (; i < stop; i += 2) {
      const w1 = basis[i], w2 = basis[i + 1];
      out[shift + i] = x0 + w1 * dx1 + w2 * dx2;
      out[shift + i + 1] = y0 + w1 * dy1 + w2 * dy2;
    }
    o = shift + stop;
  }
  return o;
}

function sum2d3(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 3) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const dx1 = src[k + 2] - x0, dy1 = src[k + 3] - y0;
    const dx2 = src[k + 4] - x0, dy2 = src[k + 5] - y0;
    const dx3 = src[k + 6] - x0, dy3 = src[k + 7] - y0;
    let wo = b * 4;
    for (; b + 1 < end; b += 2, wo += 8) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3;
      const v1 = basis[wo + 5], v2 = basis[wo + 6], v3 = basis[wo + 7];
      out[o + 2] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3;
      out[o + 3] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3;
      o += 4;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3;
      o += 2;
    }
  }
  return o;
}

function sum2d4(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 4) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const dx1 = src[k + 2] - x0, dy1 = src[k + 3] - y0;
    const dx2 = src[k + 4] - x0, dy2 = src[k + 5] - y0;
    const dx3 = src[k + 6] - x0, dy3 = src[k + 7] - y0;
    const dx4 = src[k + 8] - x0, dy4 = src[k + 9] - y0;
    let wo = b * 5;
    for (; b + 1 < end; b += 2, wo += 10) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4;
      const v1 = basis[wo + 6], v2 = basis[wo + 7], v3 = basis[wo + 8], v4 = basis[wo + 9];
      out[o + 2] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3 + v4 * dx4;
      out[o + 3] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3 + v4 * dy4;
      o += 4;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4;
      o += 2;
    }
  }
  return o;
}

function sum2d5(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 5) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const dx1 = src[k + 2] - x0, dy1 = src[k + 3] - y0;
    const dx2 = src[k + 4] - x0, dy2 = src[k + 5] - y0;
    const dx3 = src[k + 6] - x0, dy3 = src[k + 7] - y0;
    const dx4 = src[k + 8] - x0, dy4 = src[k + 9] - y0;
    const dx5 = src[k + 10] - x0, dy5 = src[k + 11] - y0;
    let wo = b * 6;
    for (; b + 1 < end; b += 2, wo += 12) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4 + w5 * dx5;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4 + w5 * dy5;
      const v1 = basis[wo + 7], v2 = basis[wo + 8], v3 = basis[wo + 9], v4 = basis[wo + 10], v5 = basis[wo + 11];
      out[o + 2] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3 + v4 * dx4 + v5 * dx5;
      out[o + 3] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3 + v4 * dy4 + v5 * dy5;
      o += 4;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4 + w5 * dx5;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4 + w5 * dy5;
      o += 2;
    }
  }
  return o;
}

function sum3d1(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    const b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 1) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    // The basis here is N_1 at stride 3 (spanSumBasis), a sample's point's stride: one index walks both.
    const shift = o - b * 3;
    const stop = end * 3;
    let i = b * 3;
    // t_j: N_1 of the pass's sample j (P_0 + N_1 (P_1 − P_0)).
    for (; i + 9 < stop; i += 12) {
      const t0 = basis[i];
      out[shift + i] = x0 + t0 * dx1;
      out[shift + i + 1] = y0 + t0 * dy1;
      out[shift + i + 2] = z0 + t0 * dz1;
      const t1 = basis[i + 3];
      out[shift + i + 3] = x0 + t1 * dx1;
      out[shift + i + 4] = y0 + t1 * dy1;
      out[shift + i + 5] = z0 + t1 * dz1;
      const t2 = basis[i + 6];
      out[shift + i + 6] = x0 + t2 * dx1;
      out[shift + i + 7] = y0 + t2 * dy1;
      out[shift + i + 8] = z0 + t2 * dz1;
      const t3 = basis[i + 9];
      out[shift + i + 9] = x0 + t3 * dx1;
      out[shift + i + 10] = y0 + t3 * dy1;
      out[shift + i + 11] = z0 + t3 * dz1;
    }
    for (; i < stop; i += 3) {
      const t = basis[i];
      out[shift + i] = x0 + t * dx1;
      out[shift + i + 1] = y0 + t * dy1;
      out[shift + i + 2] = z0 + t * dz1;
    }
    o = shift + stop;
  }
  return o;
}

function sum3d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    const b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 2) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    const dx2 = src[k + 6] - x0, dy2 = src[k + 7] - y0, dz2 = src[k + 8] - z0;
    // A sample's three basis values and its point have the same stride: one index walks both.
    const shift = o - b * 3;
    const stop = end * 3;
    let i = b * 3;
    // wj_s: N_s of the pass's sample j.
    for (; i + 9 < stop; i += 12) {
      const w0_1 = basis[i + 1], w0_2 = basis[i + 2];
      out[shift + i] = x0 + w0_1 * dx1 + w0_2 * dx2;
      out[shift + i + 1] = y0 + w0_1 * dy1 + w0_2 * dy2;
      out[shift + i + 2] = z0 + w0_1 * dz1 + w0_2 * dz2;
      const w1_1 = basis[i + 4], w1_2 = basis[i + 5];
      out[shift + i + 3] = x0 + w1_1 * dx1 + w1_2 * dx2;
      out[shift + i + 4] = y0 + w1_1 * dy1 + w1_2 * dy2;
      out[shift + i + 5] = z0 + w1_1 * dz1 + w1_2 * dz2;
      const w2_1 = basis[i + 7], w2_2 = basis[i + 8];
      out[shift + i + 6] = x0 + w2_1 * dx1 + w2_2 * dx2;
      out[shift + i + 7] = y0 + w2_1 * dy1 + w2_2 * dy2;
      out[shift + i + 8] = z0 + w2_1 * dz1 + w2_2 * dz2;
      const w3_1 = basis[i + 10], w3_2 = basis[i + 11];
      out[shift + i + 9] = x0 + w3_1 * dx1 + w3_2 * dx2;
      out[shift + i + 10] = y0 + w3_1 * dy1 + w3_2 * dy2;
      out[shift + i + 11] = z0 + w3_1 * dz1 + w3_2 * dz2;
    }
    for (; i < stop; i += 3) {
      const w1 = basis[i + 1], w2 = basis[i + 2];
      out[shift + i] = x0 + w1 * dx1 + w2 * dx2;
      out[shift + i + 1] = y0 + w1 * dy1 + w2 * dy2;
      out[shift + i + 2] = z0 + w1 * dz1 + w2 * dz2;
    }
    o = shift + stop;
  }
  return o;
}

function sum3d3(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 3) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    const dx2 = src[k + 6] - x0, dy2 = src[k + 7] - y0, dz2 = src[k + 8] - z0;
    const dx3 = src[k + 9] - x0, dy3 = src[k + 10] - y0, dz3 = src[k + 11] - z0;
    let wo = b * 4;
    for (; b + 1 < end; b += 2, wo += 8) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3;
      const v1 = basis[wo + 5], v2 = basis[wo + 6], v3 = basis[wo + 7];
      out[o + 3] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3;
      out[o + 4] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3;
      out[o + 5] = z0 + v1 * dz1 + v2 * dz2 + v3 * dz3;
      o += 6;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3;
      o += 3;
    }
  }
  return o;
}

function sum3d4(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 4) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    const dx2 = src[k + 6] - x0, dy2 = src[k + 7] - y0, dz2 = src[k + 8] - z0;
    const dx3 = src[k + 9] - x0, dy3 = src[k + 10] - y0, dz3 = src[k + 11] - z0;
    const dx4 = src[k + 12] - x0, dy4 = src[k + 13] - y0, dz4 = src[k + 14] - z0;
    let wo = b * 5;
    for (; b + 1 < end; b += 2, wo += 10) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3 + w4 * dz4;
      const v1 = basis[wo + 6], v2 = basis[wo + 7], v3 = basis[wo + 8], v4 = basis[wo + 9];
      out[o + 3] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3 + v4 * dx4;
      out[o + 4] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3 + v4 * dy4;
      out[o + 5] = z0 + v1 * dz1 + v2 * dz2 + v3 * dz3 + v4 * dz4;
      o += 6;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3 + w4 * dz4;
      o += 3;
    }
  }
  return o;
}

function sum3d5(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 5) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    const dx2 = src[k + 6] - x0, dy2 = src[k + 7] - y0, dz2 = src[k + 8] - z0;
    const dx3 = src[k + 9] - x0, dy3 = src[k + 10] - y0, dz3 = src[k + 11] - z0;
    const dx4 = src[k + 12] - x0, dy4 = src[k + 13] - y0, dz4 = src[k + 14] - z0;
    const dx5 = src[k + 15] - x0, dy5 = src[k + 16] - y0, dz5 = src[k + 17] - z0;
    let wo = b * 6;
    for (; b + 1 < end; b += 2, wo += 12) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4 + w5 * dx5;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4 + w5 * dy5;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3 + w4 * dz4 + w5 * dz5;
      const v1 = basis[wo + 7], v2 = basis[wo + 8], v3 = basis[wo + 9], v4 = basis[wo + 10], v5 = basis[wo + 11];
      out[o + 3] = x0 + v1 * dx1 + v2 * dx2 + v3 * dx3 + v4 * dx4 + v5 * dx5;
      out[o + 4] = y0 + v1 * dy1 + v2 * dy2 + v3 * dy3 + v4 * dy4 + v5 * dy5;
      out[o + 5] = z0 + v1 * dz1 + v2 * dz2 + v3 * dz3 + v4 * dz4 + v5 * dz5;
      o += 6;
    }
    if (b < end) {
      const w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = x0 + w1 * dx1 + w2 * dx2 + w3 * dx3 + w4 * dx4 + w5 * dx5;
      out[o + 1] = y0 + w1 * dy1 + w2 * dy2 + w3 * dy3 + w4 * dy4 + w5 * dy5;
      out[o + 2] = z0 + w1 * dz1 + w2 * dz2 + w3 * dz3 + w4 * dz4 + w5 * dz5;
      o += 3;
    }
  }
  return o;
}

export const SPAN_SUM_2D: readonly (SpanSum | undefined)[] = [undefined, sum2d1, sum2d2, sum2d3, sum2d4, sum2d5];
export const SPAN_SUM_3D: readonly (SpanSum | undefined)[] = [undefined, sum3d1, sum3d2, sum3d3, sum3d4, sum3d5];

/**
 * The basis values in the layout the kernel of `dim` and `degree` reads: the basis table's values (p + 1 per sample,
 * `values`), except where a shorter layout gives a sample's basis values a point's stride, so that one index walks
 * the basis and the points: 2D degree 2 reads (N_1, N_2) per sample (stride 2), 3D degree 1 N_1 alone at stride 3
 * (values[3c] = N_1 of sample c). Other degrees get `values` itself.
 */
export function spanSumBasis(dim: number, degree: number, values: Float64Array): Float64Array {
  if (dim === 2 && degree === 2) {
    const n = values.length / 3;
    const tail = new Float64Array(n * 2);
    for (let c = 0; c < n; c++) {
      tail[c * 2] = values[c * 3 + 1];
      tail[c * 2 + 1] = values[c * 3 + 2];
    }
    return tail;
  }
  if (dim === 3 && degree === 1) {
    const n = values.length / 2;
    const strided = new Float64Array(n * 3);
    for (let c = 0; c < n; c++) strided[c * 3] = values[c * 2 + 1];
    return strided;
  }
  return values;
}
