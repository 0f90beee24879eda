/**
 * Triangle meshes for the 3D mode and `ffd map --mesh`.
 * Layout: vertex v at positions[3v .. 3v+2]; triangle t has vertex indices indices[3t .. 3t+2], counter-clockwise
 * seen from outside (outward normals by the right-hand rule).
 */
import { FfdError } from '../errors';

export interface Mesh {
  positions: Float64Array;
  indices: Uint32Array;
}

/** Throws unless a mesh file has a triangle: the one rule of every mesh reader (OBJ, binary and ASCII STL). */
export function assertTriangles(triangles: number, source: string): void {
  if (triangles === 0) throw new FfdError(source, '0 triangles', 'must contain at least one triangle');
}

/** Throws unless every index is in range and every coordinate finite. */
export function validateMesh(mesh: Mesh, field = 'mesh'): void {
  const n = mesh.positions.length / 3;
  if (!Number.isInteger(n)) throw new FfdError(`${field}.positions`, mesh.positions.length, 'must hold whole xyz triples');
  if (mesh.indices.length % 3 !== 0) throw new FfdError(`${field}.indices`, mesh.indices.length, 'must hold whole triangles');
  for (let i = 0; i < mesh.positions.length; i++)
    if (!Number.isFinite(mesh.positions[i])) throw new FfdError(`${field}.positions[${i}]`, mesh.positions[i], 'must be finite');
  for (let i = 0; i < mesh.indices.length; i++)
    if (mesh.indices[i] >= n) throw new FfdError(`${field}.indices[${i}]`, mesh.indices[i], `must be a vertex index below ${n}`);
}

/** Axis-aligned bounds: [minX, minY, minZ, maxX, maxY, maxZ]; empty mesh → all zeros. */
export function meshBounds(positions: ArrayLike<number>): Float64Array {
  const b = new Float64Array(6);
  if (positions.length === 0) return b;
  b.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  for (let i = 0; i < positions.length; i += 3)
    for (let c = 0; c < 3; c++) {
      const v = positions[i + c];
      if (v < b[c]) b[c] = v;
      if (v > b[3 + c]) b[3 + c] = v;
    }
  return b;
}

/**
 * The axis-aligned frame around the bounds with a relative margin on every side (the request PyGeM and Blender
 * users make most often: "fit the lattice to my model"). Flat extents get a minimum thickness so the frame is a
 * true parallelepiped. Returns {origin, axes} for createLattice.
 */
export function frameAroundBounds(bounds: ArrayLike<number>, margin = 0.1): { origin: number[]; axes: number[][] } {
  const ext = [bounds[3] - bounds[0], bounds[4] - bounds[1], bounds[5] - bounds[2]];
  const scale = Math.max(...ext, 1e-9);
  const origin: number[] = [];
  const axes: number[][] = [];
  for (let c = 0; c < 3; c++) {
    const e = Math.max(ext[c], 1e-3 * scale);
    const pad = margin * e;
    origin.push(bounds[c] - pad - (e - ext[c]) / 2);
    const axis = [0, 0, 0];
    axis[c] = e + 2 * pad;
    axes.push(axis);
  }
  return { origin, axes };
}

/**
 * Area-weighted vertex normals (unit length; zero for isolated vertices). Writes out (3 per vertex), allocating
 * it when omitted.
 */
export function vertexNormals(mesh: Mesh, out = new Float32Array(mesh.positions.length)): Float32Array {
  out.fill(0);
  const p = mesh.positions;
  const idx = mesh.indices;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) {
      out[v] += nx;
      out[v + 1] += ny;
      out[v + 2] += nz;
    }
  }
  for (let i = 0; i < out.length; i += 3) {
    const l = Math.hypot(out[i], out[i + 1], out[i + 2]);
    if (l > 0) {
      out[i] /= l;
      out[i + 1] /= l;
      out[i + 2] /= l;
    }
  }
  return out;
}

/** Signed volume by the divergence theorem (positive for a closed, outward-oriented mesh). */
export function meshVolume(mesh: Mesh): number {
  const p = mesh.positions;
  const idx = mesh.indices;
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    v +=
      p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) -
      p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
      p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
  }
  return v / 6;
}
