/**
 * The fast evaluator's innermost sums in 3D, degrees 1–5: a line of size[2] control points (x, y, z) summed at every
 * sample of the line's runs (degree 1 along v and w with long runs: the plane in run form, see sum3d1Pair). What
 * they compute, how they walk the runs and the basis layouts they read: the module comment of eval-fast-kernels.ts
 * (SPAN_SUM_3D, spanSumBasis, linearRunForm).
 */

export function sum3d1(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    const b = runs[r];
    const n = runs[r + 1] - b;
    const k = (spans[b] - 1) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const dx1 = src[k + 3] - x0, dy1 = src[k + 4] - y0, dz1 = src[k + 5] - z0;
    // Forward differences: on a span N_1 is affine in the parameter, and the samples are equally spaced, so sample
    // b + j is A + j·B, A the run's first point and B the step between two (N_1's step times P_1 − P_0).
    const t0 = basis[b * 2 + 1];
    const step = n > 1 ? (basis[(b + n - 1) * 2 + 1] - t0) / (n - 1) : 0;
    o = writeRun3(out, o, n, x0 + t0 * dx1, y0 + t0 * dy1, z0 + t0 * dz1, step * dx1, step * dy1, step * dz1);
  }
  return o;
}

/**
 * 3D degree 1 along v and w where the runs are long enough (eval-fast.ts): reads the plane in run form
 * (eval-fast-kernels.ts, linearRunForm: per run of the w-table, its first point A and step B, x, y, z each) and
 * collapses the two lines of a v-span run by run as it writes them, line = w0 · src[i0 ..] + w1 · src[i1 ..]: in
 * the run form each number of a line is read once, so this saves a pass over the line for every line of the grid.
 */
export function sum3d1Pair(
  src: Float64Array,
  i0: number,
  i1: number,
  w0: number,
  w1: number,
  runs: Int32Array,
  out: Float64Array | Float32Array,
  o: number,
): number {
  const last = runs.length - 1;
  for (let r = 0, k0 = i0, k1 = i1; r < last; r++, k0 += 6, k1 += 6) {
    const ax = w0 * src[k0] + w1 * src[k1], ay = w0 * src[k0 + 1] + w1 * src[k1 + 1], az = w0 * src[k0 + 2] + w1 * src[k1 + 2];
    const bx = w0 * src[k0 + 3] + w1 * src[k1 + 3], by = w0 * src[k0 + 4] + w1 * src[k1 + 4], bz = w0 * src[k0 + 5] + w1 * src[k1 + 5];
    o = writeRun3(out, o, runs[r + 1] - runs[r], ax, ay, az, bx, by, bz);
  }
  return o;
}

/**
 * Writes the n points A + j·B of one run from out[o]; returns the next o. Four per pass, each pass starting again
 * from A (no sum carried from pass to pass): s = A + j·B, then s + B, s + 2B, s + 3B, each one addition from s.
 */
function writeRun3(out: Float64Array | Float32Array, o: number, n: number, ax: number, ay: number, az: number, bx: number, by: number, bz: number): number {
  const bx2 = 2 * bx, by2 = 2 * by, bz2 = 2 * bz;
  const bx3 = 3 * bx, by3 = 3 * by, bz3 = 3 * bz;
  let j = 0;
  for (; j + 3 < n; j += 4, o += 12) {
    const sx = ax + j * bx, sy = ay + j * by, sz = az + j * bz;
    out[o] = sx;
    out[o + 1] = sy;
    out[o + 2] = sz;
    out[o + 3] = sx + bx;
    out[o + 4] = sy + by;
    out[o + 5] = sz + bz;
    out[o + 6] = sx + bx2;
    out[o + 7] = sy + by2;
    out[o + 8] = sz + bz2;
    out[o + 9] = sx + bx3;
    out[o + 10] = sy + by3;
    out[o + 11] = sz + bz3;
  }
  for (; j < n; j++, o += 3) {
    out[o] = ax + j * bx;
    out[o + 1] = ay + j * by;
    out[o + 2] = az + j * bz;
  }
  return o;
}

export function sum3d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum3d3(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum3d4(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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

export function sum3d5(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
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
