/**
 * The `deboor` evaluator: per point, de Boor's algorithm on every row of the lattice, then once on the resulting
 * column (thesis §2.1.2 "surface point", UnitDeBoor §3.4.3; in 3D every line along w, then along v, then u).
 * This is the thesis's general algorithm, kept as the reference and the slow side of the timing comparison: it
 * deliberately runs on all rows, as the thesis did, not only on the p+1 rows a span needs.
 */
import { deBoorPoint } from '../curve/deboor';
import { axisParameters, storePoint } from './grid';
import type { Lattice } from './lattice';

/** Writes counts-product points (dim each) into out, reading `ctrl` with `comps` per control point. */
export function evaluateGridDeBoor(
  lattice: Lattice,
  ctrl: Float64Array,
  comps: number,
  counts: readonly number[],
  out: Float64Array | Float32Array,
  a0: number,
  a1: number,
): void {
  const dim = lattice.dim;
  const [nu, nv] = lattice.size;
  const [p, q] = lattice.degree;
  const [ku, kv] = lattice.knots;
  const pu = axisParameters(lattice, 0, counts[0]);
  const pv = axisParameters(lattice, 1, counts[1]);
  const col = new Float64Array(nu * comps);
  const pt = new Float64Array(comps);
  if (dim === 2) {
    let o = 0;
    for (let a = a0; a < a1; a++) {
      const u = pu[a];
      for (let b = 0; b < counts[1]; b++) {
        const v = pv[b];
        for (let i = 0; i < nu; i++) deBoorPoint(kv, q, nv, v, ctrl, i * nv * comps, comps, comps, col, i * comps);
        deBoorPoint(ku, p, nu, u, col, 0, comps, comps, pt, 0);
        storePoint(pt, 0, comps, dim, out, o);
        o += dim;
      }
    }
    return;
  }
  const nw = lattice.size[2];
  const r = lattice.degree[2];
  const kw = lattice.knots[2];
  const pw = axisParameters(lattice, 2, counts[2]);
  const plane = new Float64Array(nu * nv * comps);
  let o = 0;
  for (let a = a0; a < a1; a++) {
    const u = pu[a];
    for (let b = 0; b < counts[1]; b++) {
      const v = pv[b];
      for (let c = 0; c < counts[2]; c++) {
        const w = pw[c];
        for (let i = 0; i < nu; i++)
          for (let j = 0; j < nv; j++)
            deBoorPoint(kw, r, nw, w, ctrl, (i * nv + j) * nw * comps, comps, comps, plane, (i * nv + j) * comps);
        for (let i = 0; i < nu; i++) deBoorPoint(kv, q, nv, v, plane, i * nv * comps, comps, comps, col, i * comps);
        deBoorPoint(ku, p, nu, u, col, 0, comps, comps, pt, 0);
        storePoint(pt, 0, comps, dim, out, o);
        o += dim;
      }
    }
  }
}
