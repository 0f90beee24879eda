/**
 * Linear constraints of direct manipulation beyond point targets (as PyGeM's constrained FFD), extra rows of
 * the same system (docs/mathematics.md#smooth-direct-manipulation). Each is a row c over the N·dim control
 * displacements with cᵀΔP = 0:
 *   barycentre  the mean of the deformed images of embedded points stays put: (1/M) Σ_m b(u_m) ΔP_·,a = 0 for
 *               each axis a (dim rows; exact, the map is linear in ΔP);
 *   area (2D)   of the closed polygon through embedded points, linearised: Σ_k ∇_(X_k)A · ΔX_k = 0 with
 *               ∇_(X_k)A = ½ (y_(k+1) − y_(k−1), x_(k−1) − x_(k+1));
 *   volume (3D) of a closed triangle mesh, linearised: Σ_t ⅙ (X_b × X_c · ΔX_a + X_c × X_a · ΔX_b + X_a × X_b · ΔX_c).
 * Points are undeformed world points embedded in the frame (as `ffd map` takes them); points outside the frame
 * are not deformed and add nothing. After the step, `measureChange` reports the exact area or volume change.
 */
import { FfdError } from '../errors';
import { worldToLocal } from '../lattice/frame';
import { controlCount, type Lattice } from '../lattice/lattice';
import { mapPoints } from '../lattice/map';
import { meshVolume, validateMesh, type Mesh } from '../mesh/mesh';
import { basisSupport } from './basis-row';

export interface LinearRow {
  /** What the row keeps, for reports: 'barycentre x', 'area', 'volume'. */
  label: string;
  /** Coefficients over the N·dim control displacements (flat, point-major). */
  coef: Float64Array;
}

export interface MeasureChange {
  kind: 'area' | 'volume';
  before: number;
  after: number;
  /** after − before, exact (not linearised), and relative to |before|. */
  change: number;
  relative: number;
}

function checkPoints(lattice: Lattice, points: ArrayLike<number>, field: string, least: number): number {
  const dim = lattice.dim;
  if (!points || typeof points !== 'object' || points.length % dim !== 0 || points.length < least * dim)
    throw new FfdError(field, points && typeof points === 'object' ? `${points.length} numbers` : points, `must hold at least ${least} points of ${dim} coordinates`);
  for (let i = 0; i < points.length; i++)
    if (typeof points[i] !== 'number' || !Number.isFinite(points[i])) throw new FfdError(`${field}[${i}]`, points[i], 'must be a finite number');
  return points.length / dim;
}

/**
 * Adds Σ_a g[p·dim + a] · b_i(u_p) to coef[i·dim + a] for every embedded point p inside the frame: the row of
 * Σ_p g_p · ΔX_p. Allocates a little scratch.
 */
function addEmbedded(lattice: Lattice, points: ArrayLike<number>, g: Float64Array, coef: Float64Array): void {
  const dim = lattice.dim;
  const m = points.length / dim;
  let stride = 1;
  for (let a = 0; a < dim; a++) stride *= lattice.degree[a] + 1;
  const idx = new Int32Array(stride), val = new Float64Array(stride), local = new Float64Array(3);
  for (let p = 0; p < m; p++) {
    worldToLocal(lattice.frame, points, p * dim, local, 0);
    let inside = true;
    for (let a = 0; a < dim; a++) {
      if (!(local[a] >= -1e-12 && local[a] <= 1 + 1e-12)) inside = false;
      local[a] = Math.min(1, Math.max(0, local[a]));
    }
    if (!inside) continue;
    const len = basisSupport(lattice, local, 0, idx, val);
    for (let e = 0; e < len; e++) for (let a = 0; a < dim; a++) coef[idx[e] * dim + a] += val[e] * g[p * dim + a];
  }
}

/** The dim rows that hold the barycentre of the embedded points' images fixed. Allocates. */
export function barycentreRows(lattice: Lattice, points: ArrayLike<number>): LinearRow[] {
  const dim = lattice.dim;
  const m = checkPoints(lattice, points, 'fixBarycentre', 1);
  const rows: LinearRow[] = [];
  for (let a = 0; a < dim; a++) {
    const g = new Float64Array(m * dim);
    for (let p = 0; p < m; p++) g[p * dim + a] = 1 / m;
    const coef = new Float64Array(controlCount(lattice) * dim);
    addEmbedded(lattice, points, g, coef);
    rows.push({ label: `barycentre ${'xyz'[a]}`, coef });
  }
  return rows;
}

/** Signed area of the closed polygon x (flat 2D points), the shoelace formula. Allocates nothing. */
export function polygonArea(x: ArrayLike<number>): number {
  const k = x.length / 2;
  let s = 0;
  for (let p = 0; p < k; p++) {
    const q = (p + 1) % k;
    s += x[2 * p] * x[2 * q + 1] - x[2 * q] * x[2 * p + 1];
  }
  return s / 2;
}

/** The row of the linearised area of the closed polygon through embedded points (2D lattices). Allocates. */
export function areaRow(lattice: Lattice, polygon: ArrayLike<number>): LinearRow {
  if (lattice.dim !== 2) throw new FfdError('preserveArea', `a ${lattice.dim}D lattice`, 'needs a 2D lattice (use preserveVolume in 3D)');
  const k = checkPoints(lattice, polygon, 'preserveArea', 3);
  const x = mapPoints(lattice, polygon).points;
  const g = new Float64Array(2 * k);
  for (let p = 0; p < k; p++) {
    const next = ((p + 1) % k) * 2, prev = ((p + k - 1) % k) * 2;
    g[2 * p] = (x[next + 1] - x[prev + 1]) / 2;
    g[2 * p + 1] = (x[prev] - x[next]) / 2;
  }
  const coef = new Float64Array(controlCount(lattice) * 2);
  addEmbedded(lattice, polygon, g, coef);
  return { label: 'area', coef };
}

/** The row of the linearised volume of a closed triangle mesh embedded in a 3D lattice. Allocates. */
export function volumeRow(lattice: Lattice, mesh: Mesh): LinearRow {
  if (lattice.dim !== 3) throw new FfdError('preserveVolume', `a ${lattice.dim}D lattice`, 'needs a 3D lattice (use preserveArea in 2D)');
  validateMesh(mesh, 'preserveVolume');
  if (mesh.indices.length === 0) throw new FfdError('preserveVolume', '0 triangles', 'must contain at least one triangle');
  const x = mapPoints(lattice, mesh.positions).points;
  const g = new Float64Array(x.length);
  const idx = mesh.indices;
  for (let t = 0; t < idx.length; t += 3)
    for (let r = 0; r < 3; r++) {
      const a = idx[t + r] * 3, b = idx[t + ((r + 1) % 3)] * 3, c = idx[t + ((r + 2) % 3)] * 3;
      g[a] += (x[b + 1] * x[c + 2] - x[b + 2] * x[c + 1]) / 6;
      g[a + 1] += (x[b + 2] * x[c] - x[b] * x[c + 2]) / 6;
      g[a + 2] += (x[b] * x[c + 1] - x[b + 1] * x[c]) / 6;
    }
  const coef = new Float64Array(controlCount(lattice) * 3);
  addEmbedded(lattice, mesh.positions, g, coef);
  return { label: 'volume', coef };
}

/** The exact area (polygon) or volume (mesh) of the embedded shape before and after new displacements. Allocates. */
export function measureChange(lattice: Lattice, displacements: Float64Array, shape: { polygon: ArrayLike<number> } | { mesh: Mesh }): MeasureChange {
  const after: Lattice = { ...lattice, displacements };
  let kind: 'area' | 'volume', b: number, a: number;
  if ('polygon' in shape) {
    kind = 'area';
    b = polygonArea(mapPoints(lattice, shape.polygon).points);
    a = polygonArea(mapPoints(after, shape.polygon).points);
  } else {
    kind = 'volume';
    b = meshVolume({ positions: mapPoints(lattice, shape.mesh.positions).points, indices: shape.mesh.indices });
    a = meshVolume({ positions: mapPoints(after, shape.mesh.positions).points, indices: shape.mesh.indices });
  }
  return { kind, before: b, after: a, change: a - b, relative: b === 0 ? 0 : (a - b) / Math.abs(b) };
}
