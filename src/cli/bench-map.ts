/**
 * `ffd bench --map`: point mapping (mapPoints: `ffd map`, mesh deformation, the 3D tab's CPU path) against a
 * plain per-vertex loop written here, in one run: for each point its local frame coordinates (worldToLocal), per
 * axis the span (findSpan) and the basis values (basisFuns, The NURBS Book A2.1/A2.2), then the
 * (p+1)(q+1)(r+1)-tap sum into locals (rational for NURBS). Lattices: 6×6×6 cubic B-spline, 4×4×4 Bernstein,
 * 5×5×5 cubic NURBS with varied weights; 1 M points spread over the frame by a fixed pseudo-random sequence.
 * Rounds interleave the two ways; medians, the ratio, and the largest difference between their results.
 */
import { basisFuns, createLattice, deformedControlPoints, findSpan, mapPoints, median, worldToLocal, type Lattice } from '../core';
import { t } from '../i18n';

export interface MapBenchRow {
  lattice: string;
  points: number;
  plainMs: number;
  mapPointsMs: number;
  /** Plain loop time / mapPoints time (> 1: mapPoints is faster). */
  speedup: number;
  mVerticesPerS: number;
  maxDifference: number;
}

function benchLattice(basis: 'bspline' | 'bernstein' | 'nurbs', n: number): Lattice {
  const count = n * n * n;
  return createLattice({
    size: [n, n, n],
    basis,
    displacements: Array.from({ length: 3 * count }, (_, i) => 0.3 * Math.sin(1.7 * i)),
    weights: basis === 'nurbs' ? Array.from({ length: count }, (_, i) => 1 + 0.4 * Math.cos(i)) : undefined,
  });
}

/** m points inside the lattice's frame (a Lehmer sequence, the same every run). */
function benchPoints(lattice: Lattice, m: number): Float64Array {
  const p = new Float64Array(3 * m);
  const local = new Float64Array(3);
  const world = new Float64Array(3);
  let s = 1;
  const next = () => (s = (s * 16807) % 2147483647) / 2147483647;
  const { origin, axes } = lattice.frame;
  for (let i = 0; i < m; i++) {
    for (let a = 0; a < 3; a++) local[a] = next();
    for (let c = 0; c < 3; c++) world[c] = origin[c] + local[0] * axes[c] + local[1] * axes[3 + c] + local[2] * axes[6 + c];
    p.set(world, 3 * i);
  }
  return p;
}

const bu = new Float64Array(16), bv = new Float64Array(16), bw = new Float64Array(16);

/** The plain per-vertex loop (see the module comment). */
function plainLoop(lattice: Lattice, points: Float64Array, out: Float64Array): void {
  // Control points, homogeneous (w·P, w) for NURBS.
  const deformed = deformedControlPoints(lattice);
  const weights = lattice.weights;
  const comps = weights ? 4 : 3;
  const ctrl = new Float64Array((deformed.length / 3) * comps);
  for (let i = 0; i < deformed.length / 3; i++) {
    const wi = weights ? weights[i] : 1;
    for (let c = 0; c < 3; c++) ctrl[i * comps + c] = deformed[i * 3 + c] * wi;
    if (weights) ctrl[i * comps + 3] = wi;
  }
  const [p, q, r] = lattice.degree;
  const [nu, nv, nw] = lattice.size;
  const [ku, kv, kw] = lattice.knots;
  const param = (knots: Float64Array, deg: number, n: number, s: number) => knots[deg] + Math.min(1, Math.max(0, s)) * (knots[n] - knots[deg]);
  const local = new Float64Array(3);
  const m = points.length / 3;
  for (let i = 0; i < m; i++) {
    worldToLocal(lattice.frame, points, i * 3, local, 0);
    const u = param(ku, p, nu, local[0]), v = param(kv, q, nv, local[1]), w = param(kw, r, nw, local[2]);
    const su = findSpan(ku, p, nu, u), sv = findSpan(kv, q, nv, v), sw = findSpan(kw, r, nw, w);
    basisFuns(su, u, p, ku, bu, 0);
    basisFuns(sv, v, q, kv, bv, 0);
    basisFuns(sw, w, r, kw, bw, 0);
    let x = 0, y = 0, z = 0, h = 0;
    for (let a = 0; a <= p; a++)
      for (let b = 0; b <= q; b++) {
        const wab = bu[a] * bv[b];
        const line = ((su - p + a) * nv + sv - q + b) * nw + sw - r;
        for (let c = 0; c <= r; c++) {
          const wt = wab * bw[c];
          const k = (line + c) * comps;
          x += wt * ctrl[k];
          y += wt * ctrl[k + 1];
          z += wt * ctrl[k + 2];
          if (comps === 4) h += wt * ctrl[k + 3];
        }
      }
    if (comps === 4) {
      x /= h;
      y /= h;
      z /= h;
    }
    out[i * 3] = x;
    out[i * 3 + 1] = y;
    out[i * 3 + 2] = z;
  }
}

export function runMapBench(m: number, runs: number, now: () => number = () => performance.now()): MapBenchRow[] {
  const cases: [string, Lattice][] = [
    ['6×6×6 cubic B-spline', benchLattice('bspline', 6)],
    ['4×4×4 Bernstein', benchLattice('bernstein', 4)],
    ['5×5×5 cubic NURBS', benchLattice('nurbs', 5)],
  ];
  return cases.map(([name, lattice]) => {
    const points = benchPoints(lattice, m);
    const a = new Float64Array(3 * m), b = new Float64Array(3 * m);
    plainLoop(lattice, points, a);
    mapPoints(lattice, points, b);
    let diff = 0;
    for (let i = 0; i < a.length; i++) diff = Math.max(diff, Math.abs(a[i] - b[i]));
    const plain: number[] = [], ours: number[] = [];
    for (let r = 0; r < runs; r++) {
      let t = now();
      plainLoop(lattice, points, a);
      plain.push(now() - t);
      t = now();
      mapPoints(lattice, points, b);
      ours.push(now() - t);
    }
    const pm = median(plain), om = median(ours);
    return { lattice: name, points: m, plainMs: pm, mapPointsMs: om, speedup: pm / om, mVerticesPerS: m / om / 1000, maxDifference: diff };
  });
}

export function formatMapBench(rows: readonly MapBenchRow[], runs: number): string {
  const lines = [
    t('cli.bench.mapTitle', { points: rows[0].points, runs, node: process.version }),
    t('cli.bench.mapHeader'),
  ];
  for (const r of rows)
    lines.push(
      [r.lattice.padEnd(22), r.plainMs.toFixed(0).padStart(14), r.mapPointsMs.toFixed(0).padStart(14), r.speedup.toFixed(2).padStart(9), r.mVerticesPerS.toFixed(2).padStart(14), r.maxDifference.toExponential(1).padStart(18)].join(' '),
    );
  return lines.join('\n') + '\n';
}
