/**
 * What the GPU passes read, built on the CPU in f64 (the core's A2.1/A2.2 basis tables) and rounded to f32 once:
 * the 3-axis form of shaders/structs.wgsl (a 2D lattice gets a trivial leading axis), the packed control points
 * and the normalised knot vectors.
 */
import { axisBasisTable, lastSpan, type Lattice } from '../core';

/** One axis of the 3-axis form: per sample its span and degree + 1 basis values (and d/ds when asked for). */
export interface AxisTable {
  readonly degree: number;
  /** Control points along the axis. */
  readonly size: number;
  /** Samples along the axis. */
  readonly count: number;
  readonly spans: Int32Array;
  readonly values: Float64Array;
  readonly derivs: Float64Array | null;
}

export type Axes3<T> = readonly [T, T, T];

function trivialAxis(withDerivs: boolean): AxisTable {
  return {
    degree: 0,
    size: 1,
    count: 1,
    spans: new Int32Array([0]),
    values: new Float64Array([1]),
    derivs: withDerivs ? new Float64Array([0]) : null,
  };
}

/**
 * Basis tables of a counts grid in the 3-axis form: axes (0, 1, 2) = (trivial, u, v) in 2D, (u, v, w) in 3D.
 * Allocates the tables.
 */
export function gridTables(lattice: Lattice, counts: readonly number[], withDerivs: boolean): Axes3<AxisTable> {
  const axis = (a: number): AxisTable => {
    const t = axisBasisTable(lattice, a, counts[a], withDerivs);
    return { degree: t.degree, size: lattice.size[a], count: counts[a], spans: t.spans, values: t.values, derivs: t.derivs };
  };
  if (lattice.dim === 2) return [trivialAxis(withDerivs), axis(0), axis(1)];
  return [axis(0), axis(1), axis(2)];
}

/** Control points per axis and degrees in the 3-axis form. */
export function axes3(lattice: Lattice): { size: Axes3<number>; degree: Axes3<number> } {
  const s = lattice.size;
  const d = lattice.degree;
  return lattice.dim === 2
    ? { size: [1, s[0], s[1]], degree: [0, d[0], d[1]] }
    : { size: [s[0], s[1], s[2]], degree: [d[0], d[1], d[2]] };
}

/**
 * The point the control coordinates are made relative to (the frame's centre, rounded to f32 so that adding it
 * back on the GPU is exact): f32 precision is then relative to the frame's size, not to its distance from 0.
 */
export function frameCentre(lattice: Lattice): [number, number, number] {
  const { dim, origin, axes } = lattice.frame;
  const c: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < dim; k++) {
    let v = origin[k];
    for (let a = 0; a < dim; a++) v += 0.5 * axes[a * dim + k];
    c[k] = Math.fround(v);
  }
  return c;
}

/**
 * Control data of shaders/grid_common.wgsl: two vec4 per control point, (w·(P − centre), w) and (w·ΔP, 0),
 * computed in f64 and rounded once. Writes into out (8 floats per control point) or allocates it.
 */
export function packControls(lattice: Lattice, centre: readonly number[], out?: Float32Array): Float32Array {
  const dim = lattice.dim;
  const n = lattice.base.length / dim;
  const dst = out ?? new Float32Array(n * 8);
  const b = lattice.base;
  const d = lattice.displacements;
  const w = lattice.weights;
  for (let i = 0; i < n; i++) {
    const wi = w ? w[i] : 1;
    const o = i * 8;
    for (let c = 0; c < 3; c++) {
      dst[o + c] = c < dim ? wi * (b[i * dim + c] - centre[c]) : 0;
      dst[o + 4 + c] = c < dim ? wi * d[i * dim + c] : 0;
    }
    dst[o + 3] = wi;
    dst[o + 7] = 0;
  }
  return dst;
}

interface NormalisedKnots {
  /** All three axes' knots mapped so that the domain [U[p], U[n]] becomes [0, 1]. */
  readonly knots: Float32Array;
  readonly offset: Axes3<number>;
  /** The span that owns s = 1 on each axis. */
  readonly lastSpan: Axes3<number>;
}

/** Knot vectors for the point-mapping pass (3-axis form; the trivial axis has knots [0, 1]). Allocates. */
export function normalisedKnots(lattice: Lattice): NormalisedKnots {
  const per: Float64Array[] = [];
  const last: number[] = [];
  if (lattice.dim === 2) {
    per.push(new Float64Array([0, 1]));
    last.push(0);
  }
  for (let a = 0; a < lattice.dim; a++) {
    const k = lattice.knots[a];
    const p = lattice.degree[a];
    const n = lattice.size[a];
    const lo = k[p];
    const len = k[n] - lo;
    per.push(k.map((t, i) => (i === p ? 0 : i === n ? 1 : (t - lo) / len)));
    last.push(lastSpan(k, p, n));
  }
  const total = per.reduce((s, k) => s + k.length, 0);
  const knots = new Float32Array(total);
  const offset: number[] = [];
  let o = 0;
  for (const k of per) {
    offset.push(o);
    knots.set(k, o);
    o += k.length;
  }
  return { knots, offset: [offset[0], offset[1], offset[2]], lastSpan: [last[0], last[1], last[2]] };
}

/**
 * Inverse of the frame matrix in the 3-axis form: rows r_a with local s_a = r_a · (x − X0); the trivial axis of a
 * 2D frame has the zero row. Allocates.
 */
export function inverseFrameRows(lattice: Lattice): Axes3<[number, number, number]> {
  const { dim, axes: m } = lattice.frame;
  if (dim === 2) {
    // axes S = (m0, m1), T = (m2, m3): x − X0 = s S + t T.
    const det = m[0] * m[3] - m[1] * m[2];
    return [
      [0, 0, 0],
      [m[3] / det, -m[2] / det, 0],
      [-m[1] / det, m[0] / det, 0],
    ];
  }
  // Columns S, T, U; rows of the inverse are (T×U, U×S, S×T) / det (thesis eqs. 2.69–2.71).
  const S = [m[0], m[1], m[2]];
  const T = [m[3], m[4], m[5]];
  const U = [m[6], m[7], m[8]];
  const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const tu = cross(T, U);
  const us = cross(U, S);
  const st = cross(S, T);
  const det = S[0] * tu[0] + S[1] * tu[1] + S[2] * tu[2];
  const row = (v: number[]): [number, number, number] => [v[0] / det, v[1] / det, v[2] / det];
  return [row(tu), row(us), row(st)];
}
