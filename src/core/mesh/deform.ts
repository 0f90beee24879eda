/** Deforming a mesh with a 3D lattice: every vertex through mapPoints (outside the frame unchanged). */
import { FfdError } from '../errors';
import type { Lattice } from '../lattice/lattice';
import { mapPoints } from '../lattice/map';
import type { Mesh } from './mesh';

export interface DeformedMesh {
  mesh: Mesh;
  /** Vertices outside the frame (left in place). */
  outside: number;
  /** Per vertex: 1 where it was inside the frame and deformed, 0 where it was left in place. */
  inside: Uint8Array;
}

/** Returns a new mesh (same triangles) with deformed vertices. Allocates the positions. */
export function deformMesh(lattice: Lattice, mesh: Mesh): DeformedMesh {
  if (lattice.dim !== 3) throw new FfdError('lattice.dim', lattice.dim, 'must be 3 to deform a mesh');
  const { points, inside } = mapPoints(lattice, mesh.positions);
  let outside = 0;
  for (let i = 0; i < inside.length; i++) if (!inside[i]) outside++;
  return { mesh: { positions: points, indices: mesh.indices }, outside, inside };
}
