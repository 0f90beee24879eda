/**
 * A lattice for ParaView (docs/formats.md#lattice-files): its control points as a VTK structured grid, XML `.vts`
 * or legacy `.vtk` (export-vtk.ts: VTK's i is FFD Lab's u, j v, k w; 2D lattices as z = 0 grids), with the control
 * displacements ΔP and their lengths as point data. The points are the undeformed control points, or the deformed
 * ones with `deformed`; either way ΔP is there, so ParaView's "Warp By Vector" on `displacement` turns the
 * undeformed lattice into the deformed one. Write-only: the file holds no basis, degree or knots.
 */
import { deformedControlPoints, type Lattice } from '../../lattice/lattice';
import { deformationArrays, exportVtkStructuredGrid, type VtkGridFormat } from '../export-vtk';
import type { LatticeFileFormat, LatticeWriteOptions } from '../lattice-file';

/** The lattice as `.vts` or legacy `.vtk` text; the title is `name` or says which points these are. Allocates. */
export function writeLatticeVtk(lattice: Lattice, format: VtkGridFormat, options: LatticeWriteOptions = {}): string {
  const points = options.deformed ? deformedControlPoints(lattice) : lattice.base;
  const title = options.name ?? `FFD Lab lattice ${lattice.size.join('x')}: ${options.deformed ? 'deformed' : 'undeformed'} control points`;
  return exportVtkStructuredGrid({ dim: lattice.dim, counts: lattice.size, points, arrays: deformationArrays(lattice.displacements, lattice.dim) }, format, title);
}

export const VTS_FORMAT: LatticeFileFormat = {
  id: 'vts',
  label: 'VTK XML structured grid, for ParaView (.vts)',
  extensions: ['.vts'],
  dims: [2, 3],
  write: (lattice, options) => writeLatticeVtk(lattice, 'vts', options),
};

export const VTK_FORMAT: LatticeFileFormat = {
  id: 'vtk',
  label: 'VTK legacy structured grid, for ParaView (.vtk)',
  extensions: ['.vtk'],
  dims: [2, 3],
  write: (lattice, options) => writeLatticeVtk(lattice, 'vtk', options),
};
