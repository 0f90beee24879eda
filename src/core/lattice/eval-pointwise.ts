/**
 * The `pointwise` evaluator: for each point on its own, find the spans (A2.1) and the basis values (A2.2) and sum
 * the (p+1)(q+1)[(r+1)] control points of the tensor product (NURBS Book A3.5 / A4.3). It serves arbitrary points
 * (point mapping, direct manipulation) and is the "per-point basis" side of the benchmark.
 */
import { basisFuns, findSpan } from '../basis/bspline';
import { MAX_DEGREE } from '../limits';
import { axisParameters, storePoint } from './grid';
import type { Lattice } from './lattice';

const bu = new Float64Array(MAX_DEGREE + 1);
const bv = new Float64Array(MAX_DEGREE + 1);
const bw = new Float64Array(MAX_DEGREE + 1);
const acc = new Float64Array(4);

/**
 * Evaluates the lattice at knot-domain parameters (u, v[, w]) = params[pOffset ..] and writes dim numbers to
 * out[o ..]. Allocates nothing.
 */
export function evaluateAtKnotParameters(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  params: ArrayLike<number>,
  pOffset: number,
  out: Float64Array | Float32Array,
  o: number,
): void {
  const dim = lattice.dim;
  const size = lattice.size;
  const deg = lattice.degree;
  const kn = lattice.knots;
  const p = deg[0];
  const q = deg[1];
  const ku = findSpan(kn[0], p, size[0], params[pOffset]);
  const kv = findSpan(kn[1], q, size[1], params[pOffset + 1]);
  basisFuns(ku, params[pOffset], p, kn[0], bu, 0);
  basisFuns(kv, params[pOffset + 1], q, kn[1], bv, 0);
  for (let c = 0; c < comps; c++) acc[c] = 0;
  if (dim === 2) {
    for (let r = 0; r <= p; r++) {
      const rowBase = (ku - p + r) * size[1];
      for (let s = 0; s <= q; s++) {
        const w = bu[r] * bv[s];
        const idx = (rowBase + kv - q + s) * comps;
        for (let c = 0; c < comps; c++) acc[c] += w * ctrl[idx + c];
      }
    }
  } else {
    const rr = deg[2];
    const kw = findSpan(kn[2], rr, size[2], params[pOffset + 2]);
    basisFuns(kw, params[pOffset + 2], rr, kn[2], bw, 0);
    for (let r = 0; r <= p; r++)
      for (let s = 0; s <= q; s++) {
        const w1 = bu[r] * bv[s];
        const lineBase = ((ku - p + r) * size[1] + kv - q + s) * size[2];
        for (let t = 0; t <= rr; t++) {
          const w = w1 * bw[t];
          const idx = (lineBase + kw - rr + t) * comps;
          for (let c = 0; c < comps; c++) acc[c] += w * ctrl[idx + c];
        }
      }
  }
  storePoint(acc, 0, comps, dim, out, o);
}

export function evaluateGridPointwise(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const dim = lattice.dim;
  const pu = axisParameters(lattice, 0, counts[0]);
  const pv = axisParameters(lattice, 1, counts[1]);
  const pw = dim === 3 ? axisParameters(lattice, 2, counts[2]) : null;
  const nw = dim === 3 ? counts[2] : 1;
  const params = new Float64Array(3);
  let o = 0;
  for (let a = a0; a < a1; a++)
    for (let b = 0; b < counts[1]; b++)
      for (let c = 0; c < nw; c++) {
        params[0] = pu[a];
        params[1] = pv[b];
        if (pw) params[2] = pw[c];
        evaluateAtKnotParameters(lattice, ctrl, comps, params, 0, out, o);
        o += dim;
      }
}
