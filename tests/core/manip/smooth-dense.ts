/**
 * An independent dense reference for the smooth direct-manipulation tests: the energy built from explicit
 * difference matrices, the equality rows of every option written out in the full N·dim unknowns, and the KKT
 * conditions checked through an orthonormal basis of the row space (Gram–Schmidt applied twice, numpy-equivalent).
 */
import { basisRow, controlCount, controlMultiIndex, type Lattice } from '../../../src/core';

export type Vec = Float64Array;

/** W = Σ DᵀD (+ λI) from explicit difference rows; 'norm' is I. */
export function denseEnergy(l: Lattice, kind: 'norm' | 'membrane' | 'bending', lambda: number): Float64Array {
  const n = controlCount(l);
  const dim = l.dim;
  const idx = (m: number[]) => m.reduce((s, v, a) => s * l.size[a] + v, 0);
  const D: Map<number, number>[] = [];
  for (let i = 0; i < n; i++) {
    const m = controlMultiIndex(l, i);
    for (let a = 0; a < dim; a++) {
      const step = (mm: number[], ax: number, d: number) => mm.map((v, b) => (b === ax ? v + d : v));
      if (kind === 'membrane' && m[a] + 1 < l.size[a]) D.push(new Map([[i, -1], [idx(step(m, a, 1)), 1]]));
      if (kind === 'bending') {
        if (m[a] + 2 < l.size[a]) D.push(new Map([[i, 1], [idx(step(m, a, 1)), -2], [idx(step(m, a, 2)), 1]]));
        for (let b = a + 1; b < dim; b++)
          if (m[a] + 1 < l.size[a] && m[b] + 1 < l.size[b]) {
            const s2 = Math.SQRT2;
            D.push(new Map([[i, s2], [idx(step(m, a, 1)), -s2], [idx(step(m, b, 1)), -s2], [idx(step(step(m, a, 1), b, 1)), s2]]));
          }
      }
    }
  }
  const W = new Float64Array(n * n);
  for (let i = 0; i < n; i++) W[i * n + i] = kind === 'norm' ? 1 : lambda;
  for (const row of D) for (const [p, u] of row) for (const [q, v] of row) W[p * n + q] += u * v;
  return W;
}

/** E(x) = Σ_a x_·aᵀ W x_·a for x of N·dim. */
export function energyOf(W: Float64Array, x: Vec, dim: number): number {
  const n = x.length / dim;
  let e = 0;
  for (let a = 0; a < dim; a++) for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) e += x[i * dim + a] * W[i * n + j] * x[j * dim + a];
  return e;
}

/** (W ⊗ I) x. */
export function applyEnergy(W: Float64Array, x: Vec, dim: number): Vec {
  const n = x.length / dim;
  const y = new Float64Array(x.length);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) for (let a = 0; a < dim; a++) y[i * dim + a] += W[i * n + j] * x[j * dim + a];
  return y;
}

export class Rows {
  readonly rows: Vec[] = [];
  readonly rhs: number[] = [];
  constructor(readonly size: number) {}
  add(entries: [number, number][], target = 0): void {
    const r = new Float64Array(this.size);
    for (const [e, v] of entries) r[e] += v;
    this.rows.push(r);
    this.rhs.push(target);
  }
  /** The point rows b(u_c) ⊗ e_a with targets ΔQ. */
  addPoint(l: Lattice, at: number[], by: number[]): void {
    const b = basisRow(l, at);
    for (let a = 0; a < l.dim; a++) this.add(Array.from(b, (v, i) => [i * l.dim + a, v] as [number, number]), by[a]);
  }
}

/** Orthonormal row basis Q (and Q-transformed rhs), dropping dependent rows (modified Gram–Schmidt). */
export function orthonormalRows(R: Rows): { Q: Vec[]; c: number[] } {
  const Q: Vec[] = [], c: number[] = [];
  R.rows.forEach((row0, k) => {
    const row = row0.slice();
    let t = R.rhs[k];
    const len0 = Math.hypot(...row);
    for (let pass = 0; pass < 2; pass++)
      for (let q = 0; q < Q.length; q++) {
        let d = 0;
        for (let e = 0; e < row.length; e++) d += Q[q][e] * row[e];
        for (let e = 0; e < row.length; e++) row[e] -= d * Q[q][e];
        t -= d * c[q];
      }
    const len = Math.hypot(...row);
    if (len > 1e-8 * len0) {
      Q.push(row.map((v) => v / len));
      c.push(t / len);
    }
  });
  return { Q, c };
}

/** v minus its projection on the row space of Q. */
export function projectOut(Q: Vec[], v: Vec): Vec {
  const r = v.slice();
  for (const q of Q) {
    let d = 0;
    for (let e = 0; e < r.length; e++) d += q[e] * r[e];
    for (let e = 0; e < r.length; e++) r[e] -= d * q[e];
  }
  return r;
}

/**
 * The constrained minimiser of E over {A x = b} by the KKT system in the null-space form: x = x₀ + Z y with x₀
 * the minimum-norm feasible point and Z ⟂ rows; solved densely by Gaussian elimination on ZᵀWZ y = −ZᵀW x₀.
 */
export function denseMinimiser(W: Float64Array, R: Rows, dim: number): Vec {
  const { Q, c } = orthonormalRows(R);
  const n = R.size;
  const x0 = new Float64Array(n);
  Q.forEach((q, k) => q.forEach((v, e) => (x0[e] += c[k] * v)));
  const Z: Vec[] = [];
  for (let e = 0; e < n && Z.length < n - Q.length; e++) {
    const u = new Float64Array(n);
    u[e] = 1;
    let z: Vec = u;
    for (let pass = 0; pass < 2; pass++) {
      z = projectOut(Q, z);
      for (const w of Z) {
        let d = 0;
        for (let f = 0; f < n; f++) d += w[f] * z[f];
        z = z.map((v, f) => v - d * w[f]);
      }
    }
    const len = Math.hypot(...z);
    if (len > 1e-6) Z.push(z.map((v) => v / len));
  }
  const m = Z.length;
  const WZ = Z.map((z) => applyEnergy(W, z, dim));
  const Wx0 = applyEnergy(W, x0, dim);
  const M = Array.from({ length: m }, (_, p) => [...Array.from({ length: m }, (_, q) => dotv(Z[p], WZ[q])), -dotv(Z[p], Wx0)]);
  for (let col = 0; col < m; col++) {
    let piv = col;
    for (let r = col + 1; r < m; r++) if (Math.abs(M[r][col]) > Math.abs(M[piv][col])) piv = r;
    [M[col], M[piv]] = [M[piv], M[col]];
    for (let r = 0; r < m; r++) {
      if (r === col) continue;
      const f = M[r][col] / M[col][col];
      for (let q = col; q <= m; q++) M[r][q] -= f * M[col][q];
    }
  }
  const x = x0.slice();
  for (let p = 0; p < m; p++) {
    const y = M[p][m] / M[p][p];
    for (let e = 0; e < n; e++) x[e] += y * Z[p][e];
  }
  return x;
}

export function dotv(a: Vec, b: Vec): number {
  let s = 0;
  for (let e = 0; e < a.length; e++) s += a[e] * b[e];
  return s;
}
