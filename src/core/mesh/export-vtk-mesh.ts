/**
 * `ffd map --mesh FILE --out FILE.vtu|.vtp|.vtk`: a mesh deformed by a 3D lattice as VTK, with point data per
 * vertex: the displacement (deformed − undeformed), its length and det J of the map at the undeformed vertex
 * (jacobianAtPoints: 1 outside the frame, where the map leaves the vertex in place).
 */
import { jacobianAtPoints } from '../check/jacobian-points';
import { deformationArrays, exportVtkMesh } from '../io/export-vtk';
import type { VtkMeshFormat } from '../io/formats';
import type { Lattice } from '../lattice/lattice';
import type { DeformedMesh } from './deform';
import type { Mesh } from './mesh';

/** `deformed` is deformMesh(lattice, mesh). Allocates the arrays and the text. */
export function exportDeformedMeshVtk(lattice: Lattice, mesh: Mesh, deformed: DeformedMesh, format: VtkMeshFormat, title = 'FFD Lab: deformed mesh'): string {
  const before = mesh.positions;
  const after = deformed.mesh.positions;
  const displacement = new Float64Array(after.length);
  for (let i = 0; i < after.length; i++) displacement[i] = after[i] - before[i];
  const detJ = jacobianAtPoints(lattice, before, deformed.inside);
  return exportVtkMesh({ positions: after, indices: deformed.mesh.indices, arrays: deformationArrays(displacement, 3, detJ) }, format, title);
}
