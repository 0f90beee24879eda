/**
 * The `fast` evaluator: separable tensor-product evaluation for any basis and degree. Spans and basis values are
 * computed once per grid row and column (once per plane in 3D); for each u-sample the p+1 relevant control rows
 * are collapsed into one row of size[1] points, so each output point costs (q+1)·comps multiply-adds — written out
 * per degree 1–5 for the polynomial bases (eval-fast-kernels.ts, q·comps there by the partition of unity), a
 * generic loop otherwise.
 * No allocation inside the loops; writes into the caller's Float64Array or Float32Array.
 */
import { axisBasisTable, type AxisBasisTable } from './basis-table';
import { linearRunForm, SPAN_SUM_2D, SPAN_SUM_3D, spanSumBasis } from './eval-fast-kernels';
import { sum3d1Pair } from './eval-fast-sums-3d';
import { storePoint } from './grid';
import type { Lattice } from './lattice';

/**
 * 3D degree 1 along v and w takes the run form (fast3Linear) where the w-runs have at least this many samples on
 * average: its plane (6 numbers per run) is up to twice fast3's, which the runs must pay for. Speed-up over fast3
 * by samples per run (both builds in one process, interleaved, medians of 15): with the run form forced, 1.0–1.1
 * samples 0.34–0.77 (48³ lattice at 48³ samples 0.34, 64³ at 64³ 0.61, 12³ at 12³ 0.77), 1.8–2.1 samples
 * 0.95–1.02, 2.2 (12³ at 24³) 1.06; at 2.5 and above 1.05–1.20 (48³ at 128³ 1.05, 64³ at 192³ 1.11, 12³ at 32³
 * 1.20), 12 samples (12³ at 128³) 1.40, 43 (4³ at 128³) 1.28.
 */
const RUN_FORM_SAMPLES = 2.5;

export function evaluateGridFast(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const dim = lattice.dim;
  const tu = axisBasisTable(lattice, 0, counts[0]);
  const tv = axisBasisTable(lattice, 1, counts[1]);
  if (dim === 2) {
    if (comps === 2) fast2(lattice, ctrl, counts, tu.spans, tu.values, tv.spans, tv.values, tv.runs, out, a0, a1);
    else fast2h(lattice, ctrl, comps, counts, tu.spans, tu.values, tv.spans, tv.values, out, a0, a1);
    return;
  }
  const tw = axisBasisTable(lattice, 2, counts[2]);
  const linear = comps === 3 && lattice.degree[1] === 1 && lattice.degree[2] === 1;
  if (linear && counts[2] >= RUN_FORM_SAMPLES * (tw.runs.length - 1)) {
    fast3Linear(lattice, ctrl, counts, tu, tv, tw, out, a0, a1);
    return;
  }
  fast3(lattice, ctrl, comps, counts, tu.spans, tu.values, tv.spans, tv.values, tw.spans, tw.values, tw.runs, out, a0, a1);
}

/**
 * Collapses the p+1 control slabs of `ctrl` (each `len` numbers, slab i at i·len) into `dst`: dst[t] = Σ_r w_r ·
 * slab_r[t], summed in r's order. Degrees 1–5 in one pass over dst (the generic loop passes p+1 times and reads
 * dst back each time; in 3D a line is collapsed for every line of the grid, so its passes show).
 */
function collapse(
  ctrl: Float64Array,
  first: number,
  len: number,
  weights: Float64Array,
  wOffset: number,
  p: number,
  dst: Float64Array,
): void {
  const s0 = first * len;
  const w0 = weights[wOffset];
  if (p === 1) {
    const w1 = weights[wOffset + 1];
    for (let t = 0, s1 = s0 + len; t < len; t++) dst[t] = w0 * ctrl[s0 + t] + w1 * ctrl[s1 + t];
    return;
  }
  if (p === 2) {
    const w1 = weights[wOffset + 1], w2 = weights[wOffset + 2];
    for (let t = 0, s1 = s0 + len, s2 = s1 + len; t < len; t++) dst[t] = w0 * ctrl[s0 + t] + w1 * ctrl[s1 + t] + w2 * ctrl[s2 + t];
    return;
  }
  if (p === 3) {
    const w1 = weights[wOffset + 1], w2 = weights[wOffset + 2], w3 = weights[wOffset + 3];
    for (let t = 0, s1 = s0 + len, s2 = s1 + len, s3 = s2 + len; t < len; t++)
      dst[t] = w0 * ctrl[s0 + t] + w1 * ctrl[s1 + t] + w2 * ctrl[s2 + t] + w3 * ctrl[s3 + t];
    return;
  }
  if (p === 4) {
    const w1 = weights[wOffset + 1], w2 = weights[wOffset + 2], w3 = weights[wOffset + 3], w4 = weights[wOffset + 4];
    for (let t = 0, s1 = s0 + len, s2 = s1 + len, s3 = s2 + len, s4 = s3 + len; t < len; t++)
      dst[t] = w0 * ctrl[s0 + t] + w1 * ctrl[s1 + t] + w2 * ctrl[s2 + t] + w3 * ctrl[s3 + t] + w4 * ctrl[s4 + t];
    return;
  }
  if (p === 5) {
    const w1 = weights[wOffset + 1], w2 = weights[wOffset + 2], w3 = weights[wOffset + 3], w4 = weights[wOffset + 4];
    const w5 = weights[wOffset + 5];
    for (let t = 0, s1 = s0 + len, s2 = s1 + len, s3 = s2 + len, s4 = s3 + len, s5 = s4 + len; t < len; t++)
      dst[t] = w0 * ctrl[s0 + t] + w1 * ctrl[s1 + t] + w2 * ctrl[s2 + t] + w3 * ctrl[s3 + t] + w4 * ctrl[s4 + t] + w5 * ctrl[s5 + t];
    return;
  }
  for (let t = 0; t < len; t++) dst[t] = w0 * ctrl[s0 + t];
  for (let r = 1; r <= p; r++) {
    const w = weights[wOffset + r];
    const src = (first + r) * len;
    for (let t = 0; t < len; t++) dst[t] += w * ctrl[src + t];
  }
}

function fast2(
  lattice: Lattice,
  ctrl: Float64Array,
  counts: readonly number[],
  su: Int32Array,
  nu: Float64Array,
  sv: Int32Array,
  nv: Float64Array,
  runsV: Int32Array,
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const [p, q] = lattice.degree;
  const len = lattice.size[1] * 2;
  const row = new Float64Array(len);
  const cv = counts[1];
  const q1 = q + 1;
  const sum = SPAN_SUM_2D[q];
  const sumBasis = sum ? spanSumBasis(2, q, nv) : nv;
  let o = 0;
  for (let a = a0; a < a1; a++) {
    collapse(ctrl, su[a] - p, len, nu, a * (p + 1), p, row);
    if (sum) {
      o = sum(row, sv, sumBasis, runsV, out, o);
      continue;
    }
    for (let b = 0; b < cv; b++) {
      let k = (sv[b] - q) * 2;
      const wo = b * q1;
      let x = 0;
      let y = 0;
      for (let s = 0; s < q1; s++) {
        const w = nv[wo + s];
        x += w * row[k];
        y += w * row[k + 1];
        k += 2;
      }
      out[o] = x;
      out[o + 1] = y;
      o += 2;
    }
  }
}

function fast2h(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  su: Int32Array,
  nu: Float64Array,
  sv: Int32Array,
  nv: Float64Array,
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const [p, q] = lattice.degree;
  const dim = lattice.dim;
  const len = lattice.size[1] * comps;
  const row = new Float64Array(len);
  const acc = new Float64Array(comps);
  let o = 0;
  for (let a = a0; a < a1; a++) {
    collapse(ctrl, su[a] - p, len, nu, a * (p + 1), p, row);
    for (let b = 0; b < counts[1]; b++) {
      sumSpan(row, (sv[b] - q) * comps, comps, nv, b * (q + 1), q, acc);
      storePoint(acc, 0, comps, dim, out, o);
      o += dim;
    }
  }
}

/** acc = Σ_s weights[wOffset+s] · src[start + s·comps ..]. */
function sumSpan(
  src: Float64Array,
  start: number,
  comps: number,
  weights: Float64Array,
  wOffset: number,
  q: number,
  acc: Float64Array,
): void {
  for (let c = 0; c < comps; c++) acc[c] = 0;
  let k = start;
  for (let s = 0; s <= q; s++) {
    const w = weights[wOffset + s];
    for (let c = 0; c < comps; c++) acc[c] += w * src[k + c];
    k += comps;
  }
}

function fast3(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  su: Int32Array,
  nu: Float64Array,
  sv: Int32Array,
  nv: Float64Array,
  sw: Int32Array,
  nw: Float64Array,
  runsW: Int32Array,
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const [p, q, r] = lattice.degree;
  const dim = lattice.dim;
  const sizeV = lattice.size[1];
  const sizeW = lattice.size[2];
  const lineLen = sizeW * comps;
  const plane = new Float64Array(sizeV * lineLen);
  const line = new Float64Array(lineLen);
  const acc = new Float64Array(comps);
  const sum = comps === 3 ? SPAN_SUM_3D[r] : undefined;
  const sumBasis = sum ? spanSumBasis(3, r, nw) : nw;
  let o = 0;
  for (let a = a0; a < a1; a++) {
    collapse(ctrl, su[a] - p, sizeV * lineLen, nu, a * (p + 1), p, plane);
    for (let b = 0; b < counts[1]; b++) {
      collapse(plane, sv[b] - q, lineLen, nv, b * (q + 1), q, line);
      if (sum) {
        o = sum(line, sw, sumBasis, runsW, out, o);
        continue;
      }
      for (let c = 0; c < counts[2]; c++) {
        sumSpan(line, (sw[c] - r) * comps, comps, nw, c * (r + 1), r, acc);
        storePoint(acc, 0, comps, dim, out, o);
        o += dim;
      }
    }
  }
}

/**
 * fast3 for polynomial bases of degree 1 along v and w (see RUN_FORM_SAMPLES): the control lines are put in run
 * form once (linearRunForm: per run of the last axis, its first point and step), collapsed along u into a plane as
 * fast3 does the points, and a plane's two lines of each v-span are collapsed run by run as they are summed
 * (sum3d1Pair).
 */
function fast3Linear(
  lattice: Lattice,
  ctrl: Float64Array,
  counts: readonly number[],
  tu: AxisBasisTable,
  tv: AxisBasisTable,
  tw: AxisBasisTable,
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const p = lattice.degree[0];
  const [, sizeV, sizeW] = lattice.size;
  const { spans: su, values: nu } = tu;
  const { spans: sv, values: nv } = tv;
  const runsW = tw.runs;
  const lineLen = (runsW.length - 1) * 6;
  // Only the control slabs rows a0..a1 read (spans grow with a): a slab of a streamed grid forms its own few.
  const first = su[a0] - p;
  const slabs = su[a1 - 1] + 1 - first;
  const form = new Float64Array(slabs * sizeV * lineLen);
  linearRunForm(ctrl.subarray(first * sizeV * sizeW * 3), slabs * sizeV, sizeW, tw.spans, tw.values, runsW, form);
  const plane = new Float64Array(sizeV * lineLen);
  let o = 0;
  for (let a = a0; a < a1; a++) {
    collapse(form, su[a] - p - first, sizeV * lineLen, nu, a * (p + 1), p, plane);
    for (let b = 0; b < counts[1]; b++) {
      const i0 = (sv[b] - 1) * lineLen;
      o = sum3d1Pair(plane, i0, i0 + lineLen, nv[b * 2], nv[b * 2 + 1], runsW, out, o);
    }
  }
}
