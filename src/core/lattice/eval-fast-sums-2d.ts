/**
 * The fast evaluator's innermost sums in 2D, degrees 1–5: a row of size[1] control points (x, y) summed at every
 * sample of the row's runs. What they compute, how they walk the runs and the basis layouts they read: the module
 * comment of eval-fast-kernels.ts (SPAN_SUM_2D, spanSumBasis).
 */

export function sum2d1(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum2d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum2d3(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum2d4(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum2d5(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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
