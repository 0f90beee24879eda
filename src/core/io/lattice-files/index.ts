/**
 * The lattice file formats of other FFD tools, as data: the CLI's `ffd import` / `ffd export lattice` and the
 * page's file picker iterate this list, so a new format is one module and one line here
 * (docs/formats.md#lattice-files).
 */
import { FfdError } from '../../errors';
import type { LatticeFileFormat, LatticeFileId } from '../lattice-file';
import { PLOT3D_FORMAT } from './plot3d';
import { PRM_FORMAT } from './prm';
import { SU2_FORMAT } from './su2';
import { VTK_FORMAT, VTS_FORMAT } from './vtk';

export const LATTICE_FILE_FORMATS: readonly LatticeFileFormat[] = [PRM_FORMAT, SU2_FORMAT, PLOT3D_FORMAT, VTS_FORMAT, VTK_FORMAT];

/** The format with this id; throws FfdError listing the ids. */
export function latticeFileFormat(id: string): LatticeFileFormat {
  const f = LATTICE_FILE_FORMATS.find((x) => x.id === id);
  if (!f) throw new FfdError('format', id, `must be one of ${LATTICE_FILE_FORMATS.map((x) => x.id).join(', ')}`);
  return f;
}

/** The readable format a file name's extension names (case-insensitive), or null. */
export function latticeFormatForFile(fileName: string): LatticeFileFormat | null {
  const lower = fileName.toLowerCase();
  return LATTICE_FILE_FORMATS.find((f) => f.read && f.extensions.some((e) => lower.endsWith(e))) ?? null;
}

/** The ids of the formats, in list order (for help texts and menus). */
export function latticeFileIds(): LatticeFileId[] {
  return LATTICE_FILE_FORMATS.map((f) => f.id);
}
