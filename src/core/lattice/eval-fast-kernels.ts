/**
 * The innermost sums of the `fast` evaluator (eval-fast.ts), written out per degree 1–5: after the outer axes are
 * collapsed into one row of control points (2D: size[1] points of x, y; 3D: a line of size[2] points of x, y, z),
 * each output point is Σ_s N_s · row[span − q + s]. Samples are sorted, so they come in runs that share a span (the
 * basis table's `runs`): a run's q + 1 row points are loaded once into locals and stay in registers while its
 * samples are summed, two samples per pass (the loop's own work, a compare and the index updates, is then shared by
 * two points; the odd sample last). A generic loop over s costs more than its taps at low and high degrees (a loop
 * counter, an index and a load per tap); written out, every degree runs at about the cost of its taps plus what a
 * point costs anyway (its stores; `ffd bench --degrees` measures both). The sums are in the generic loop's order
 * (s = 0 first), so the results are the same bits.
 *
 * A kernel writes the points of every run (comps numbers each) from out[o] and returns the next o. Polynomial bases
 * only (comps = dim); NURBS (comps = dim + 1) keep the generic loop with the division per point. Allocates nothing.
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
    const x1 = src[k + 2], y1 = src[k + 3];
    // Here a sample's two basis values and its point have the same stride: one index walks both.
    const shift = o - b * 2;
    const stop = end * 2;
    let wo = b * 2;
    for (; wo + 2 < stop; wo += 4) {
      const w0 = basis[wo], w1 = basis[wo + 1];
      out[shift + wo] = w0 * x0 + w1 * x1;
      out[shift + wo + 1] = w0 * y0 + w1 * y1;
      const v0 = basis[wo + 2], v1 = basis[wo + 3];
      out[shift + wo + 2] = v0 * x0 + v1 * x1;
      out[shift + wo + 3] = v0 * y0 + v1 * y1;
    }
    if (wo < stop) {
      const w0 = basis[wo], w1 = basis[wo + 1];
      out[shift + wo] = w0 * x0 + w1 * x1;
      out[shift + wo + 1] = w0 * y0 + w1 * y1;
    }
    o = shift + stop;
  }
  return o;
}

function sum2d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 2) * 2;
    const x0 = src[k], y0 = src[k + 1];
    const x1 = src[k + 2], y1 = src[k + 3];
    const x2 = src[k + 4], y2 = src[k + 5];
    let wo = b * 3;
    for (; b + 1 < end; b += 2, wo += 6) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2;
      const v0 = basis[wo + 3], v1 = basis[wo + 4], v2 = basis[wo + 5];
      out[o + 2] = v0 * x0 + v1 * x1 + v2 * x2;
      out[o + 3] = v0 * y0 + v1 * y1 + v2 * y2;
      o += 4;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2;
      o += 2;
    }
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
    const x1 = src[k + 2], y1 = src[k + 3];
    const x2 = src[k + 4], y2 = src[k + 5];
    const x3 = src[k + 6], y3 = src[k + 7];
    let wo = b * 4;
    for (; b + 1 < end; b += 2, wo += 8) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3;
      const v0 = basis[wo + 4], v1 = basis[wo + 5], v2 = basis[wo + 6], v3 = basis[wo + 7];
      out[o + 2] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3;
      out[o + 3] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3;
      o += 4;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3;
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
    const x1 = src[k + 2], y1 = src[k + 3];
    const x2 = src[k + 4], y2 = src[k + 5];
    const x3 = src[k + 6], y3 = src[k + 7];
    const x4 = src[k + 8], y4 = src[k + 9];
    let wo = b * 5;
    for (; b + 1 < end; b += 2, wo += 10) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4;
      const v0 = basis[wo + 5], v1 = basis[wo + 6], v2 = basis[wo + 7], v3 = basis[wo + 8], v4 = basis[wo + 9];
      out[o + 2] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3 + v4 * x4;
      out[o + 3] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3 + v4 * y4;
      o += 4;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4;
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
    const x1 = src[k + 2], y1 = src[k + 3];
    const x2 = src[k + 4], y2 = src[k + 5];
    const x3 = src[k + 6], y3 = src[k + 7];
    const x4 = src[k + 8], y4 = src[k + 9];
    const x5 = src[k + 10], y5 = src[k + 11];
    let wo = b * 6;
    for (; b + 1 < end; b += 2, wo += 12) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4 + w5 * x5;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4 + w5 * y5;
      const v0 = basis[wo + 6], v1 = basis[wo + 7], v2 = basis[wo + 8], v3 = basis[wo + 9], v4 = basis[wo + 10], v5 = basis[wo + 11];
      out[o + 2] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3 + v4 * x4 + v5 * x5;
      out[o + 3] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3 + v4 * y4 + v5 * y5;
      o += 4;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4 + w5 * x5;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4 + w5 * y5;
      o += 2;
    }
  }
  return o;
}

function sum3d1(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 1) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const x1 = src[k + 3], y1 = src[k + 4], z1 = src[k + 5];
    let wo = b * 2;
    for (; b + 1 < end; b += 2, wo += 4) {
      const w0 = basis[wo], w1 = basis[wo + 1];
      out[o] = w0 * x0 + w1 * x1;
      out[o + 1] = w0 * y0 + w1 * y1;
      out[o + 2] = w0 * z0 + w1 * z1;
      const v0 = basis[wo + 2], v1 = basis[wo + 3];
      out[o + 3] = v0 * x0 + v1 * x1;
      out[o + 4] = v0 * y0 + v1 * y1;
      out[o + 5] = v0 * z0 + v1 * z1;
      o += 6;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1];
      out[o] = w0 * x0 + w1 * x1;
      out[o + 1] = w0 * y0 + w1 * y1;
      out[o + 2] = w0 * z0 + w1 * z1;
      o += 3;
    }
  }
  return o;
}

function sum3d2(src: Float64Array, spans: Int32Array, basis: Float64Array, runs: Int32Array, out: Float64Array | Float32Array, o: number): number {
  const last = runs.length - 1;
  for (let r = 0; r < last; r++) {
    let b = runs[r];
    const end = runs[r + 1];
    const k = (spans[b] - 2) * 3;
    const x0 = src[k], y0 = src[k + 1], z0 = src[k + 2];
    const x1 = src[k + 3], y1 = src[k + 4], z1 = src[k + 5];
    const x2 = src[k + 6], y2 = src[k + 7], z2 = src[k + 8];
    let wo = b * 3;
    for (; b + 1 < end; b += 2, wo += 6) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2;
      const v0 = basis[wo + 3], v1 = basis[wo + 4], v2 = basis[wo + 5];
      out[o + 3] = v0 * x0 + v1 * x1 + v2 * x2;
      out[o + 4] = v0 * y0 + v1 * y1 + v2 * y2;
      out[o + 5] = v0 * z0 + v1 * z1 + v2 * z2;
      o += 6;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2;
      o += 3;
    }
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
    const x1 = src[k + 3], y1 = src[k + 4], z1 = src[k + 5];
    const x2 = src[k + 6], y2 = src[k + 7], z2 = src[k + 8];
    const x3 = src[k + 9], y3 = src[k + 10], z3 = src[k + 11];
    let wo = b * 4;
    for (; b + 1 < end; b += 2, wo += 8) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3;
      const v0 = basis[wo + 4], v1 = basis[wo + 5], v2 = basis[wo + 6], v3 = basis[wo + 7];
      out[o + 3] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3;
      out[o + 4] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3;
      out[o + 5] = v0 * z0 + v1 * z1 + v2 * z2 + v3 * z3;
      o += 6;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3;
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
    const x1 = src[k + 3], y1 = src[k + 4], z1 = src[k + 5];
    const x2 = src[k + 6], y2 = src[k + 7], z2 = src[k + 8];
    const x3 = src[k + 9], y3 = src[k + 10], z3 = src[k + 11];
    const x4 = src[k + 12], y4 = src[k + 13], z4 = src[k + 14];
    let wo = b * 5;
    for (; b + 1 < end; b += 2, wo += 10) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3 + w4 * z4;
      const v0 = basis[wo + 5], v1 = basis[wo + 6], v2 = basis[wo + 7], v3 = basis[wo + 8], v4 = basis[wo + 9];
      out[o + 3] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3 + v4 * x4;
      out[o + 4] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3 + v4 * y4;
      out[o + 5] = v0 * z0 + v1 * z1 + v2 * z2 + v3 * z3 + v4 * z4;
      o += 6;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3 + w4 * z4;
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
    const x1 = src[k + 3], y1 = src[k + 4], z1 = src[k + 5];
    const x2 = src[k + 6], y2 = src[k + 7], z2 = src[k + 8];
    const x3 = src[k + 9], y3 = src[k + 10], z3 = src[k + 11];
    const x4 = src[k + 12], y4 = src[k + 13], z4 = src[k + 14];
    const x5 = src[k + 15], y5 = src[k + 16], z5 = src[k + 17];
    let wo = b * 6;
    for (; b + 1 < end; b += 2, wo += 12) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4 + w5 * x5;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4 + w5 * y5;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3 + w4 * z4 + w5 * z5;
      const v0 = basis[wo + 6], v1 = basis[wo + 7], v2 = basis[wo + 8], v3 = basis[wo + 9], v4 = basis[wo + 10], v5 = basis[wo + 11];
      out[o + 3] = v0 * x0 + v1 * x1 + v2 * x2 + v3 * x3 + v4 * x4 + v5 * x5;
      out[o + 4] = v0 * y0 + v1 * y1 + v2 * y2 + v3 * y3 + v4 * y4 + v5 * y5;
      out[o + 5] = v0 * z0 + v1 * z1 + v2 * z2 + v3 * z3 + v4 * z4 + v5 * z5;
      o += 6;
    }
    if (b < end) {
      const w0 = basis[wo], w1 = basis[wo + 1], w2 = basis[wo + 2], w3 = basis[wo + 3], w4 = basis[wo + 4], w5 = basis[wo + 5];
      out[o] = w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4 + w5 * x5;
      out[o + 1] = w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4 + w5 * y5;
      out[o + 2] = w0 * z0 + w1 * z1 + w2 * z2 + w3 * z3 + w4 * z4 + w5 * z5;
      o += 3;
    }
  }
  return o;
}

/** The written-out sums by degree (index = degree 1–5; undefined: the generic loop), 2D (x, y) and 3D (x, y, z). */
export const SPAN_SUM_2D: readonly (SpanSum | undefined)[] = [undefined, sum2d1, sum2d2, sum2d3, sum2d4, sum2d5];
export const SPAN_SUM_3D: readonly (SpanSum | undefined)[] = [undefined, sum3d1, sum3d2, sum3d3, sum3d4, sum3d5];
