/**
 * `ffd eval --format vts|vtk`: the deformed surface (2D) or volume (3D) sampled on a dense grid, as a VTK
 * structured grid with point data: the displacement, its length and det J of the map from the undeformed world
 * point (jacobianGrid, `world`: 1 for the identity, ≤ 0 at a fold). Grid order and 2D as z = 0: export-vtk.ts.
 */
import { jacobianGrid } from '../check/jacobian-grid';
import type { Method } from '../lattice/evaluate';
import type { Lattice } from '../lattice/lattice';
import { deformationArrays, exportVtkStructuredGrid, type VtkGridFormat } from './export-vtk';
import { surfaceValues } from './export-values';

/** The surface of `lattice` on a `counts` grid (evaluated with `method`) as `.vts` or legacy `.vtk` text. Allocates. */
export function exportVtkSurface(lattice: Lattice, counts: readonly number[], format: VtkGridFormat, method: Method = 'fast', title = 'FFD Lab: deformed surface grid'): string {
  const grid = surfaceValues(lattice, counts, method);
  const detJ = jacobianGrid(lattice, counts, { respectTo: 'world' });
  return exportVtkStructuredGrid(
    { dim: lattice.dim, counts, points: grid.positions, arrays: deformationArrays(grid.displacements, lattice.dim, detJ) },
    format,
    title,
  );
}
