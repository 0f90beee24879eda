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
    // Forward differences (eval-fast-kernels.ts): sample b + j of the run is A + j·B.
    const n = end - b;
    const t0 = basis[b * 2 + 1];
    const step = n > 1 ? (basis[(end - 1) * 2 + 1] - t0) / (n - 1) : 0;
    const ax = x0 + t0 * dx1, ay = y0 + t0 * dy1;
    const bx = step * dx1, by = step * dy1;
    const bx2 = 2 * bx, by2 = 2 * by;
    const bx3 = 3 * bx, by3 = 3 * by;
    const bx4 = 4 * bx, by4 = 4 * by;
    let j = 0;
    // A pass of eight starts again from A: s = A + j·B and u = s + 4B, each point at most three additions away.
    for (; j + 7 < n; j += 8, o += 16) {
      const sx = ax + j * bx, sy = ay + j * by;
      const ux = sx + bx4, uy = sy + by4;
      out[o] = sx;
      out[o + 1] = sy;
      out[o + 2] = sx + bx;
      out[o + 3] = sy + by;
      out[o + 4] = sx + bx2;
      out[o + 5] = sy + by2;
      out[o + 6] = sx + bx3;
      out[o + 7] = sy + by3;
      out[o + 8] = ux;
      out[o + 9] = uy;
      out[o + 10] = ux + bx;
      out[o + 11] = uy + by;
      out[o + 12] = ux + bx2;
      out[o + 13] = uy + by2;
      out[o + 14] = ux + bx3;
      out[o + 15] = uy + by3;
    }
    for (; j < n; j++, o += 2) {
      out[o] = ax + j * bx;
      out[o + 1] = ay + j * by;
    }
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
