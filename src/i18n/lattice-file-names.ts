/**
 * The lattice file formats' names in the language in effect (docs/architecture.md#languages): the one home of the
 * names the 3D tab, the editor's Files panel and the CLI show. The registry (src/core/io/lattice-files) labels each
 * format in English, and the English messages read exactly as those labels.
 */
import type { LatticeFileId } from '../core/io/lattice-file';
import { t, type MessageKey } from './index';

const NAME: Record<LatticeFileId, MessageKey> = {
  prm: 'latticeFile.prm',
  su2: 'latticeFile.su2',
  plot3d: 'latticeFile.plot3d',
  vts: 'latticeFile.vts',
  vtk: 'latticeFile.vtk',
};

/** A lattice file format's name in the language in effect. */
export function latticeFileName(id: LatticeFileId): string {
  return t(NAME[id]);
}
