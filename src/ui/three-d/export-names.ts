/**
 * The names of the 3D tab's exports in the language (docs/architecture.md#languages): the core's format labels and
 * descriptions (core/io/formats.ts, core/io/lattice-files) are English words, the CLI's; the page says them from
 * the catalogue, in English exactly as the core writes them. DOM-free.
 */
import type { LatticeFileId, MeshFormat } from '../../core';
import { t, type MessageKey } from '../../i18n';

/** The 3D exports' button texts and titles: the deformed mesh's formats, and the lattice as a scene. */
const EXPORT_TEXT: Record<MeshFormat | 'scene', { label: MessageKey; description: MessageKey }> = {
  obj: { label: 'three.export.obj', description: 'three.export.obj.title' },
  stl: { label: 'three.export.stl', description: 'three.export.stl.title' },
  'stl-ascii': { label: 'three.export.stlAscii', description: 'three.export.stlAscii.title' },
  scene: { label: 'three.export.scene', description: 'three.export.scene.title' },
};

/** The lattice file formats' names. */
const LATTICE_FILE_NAME: Record<LatticeFileId, MessageKey> = {
  prm: 'three.latticeFile.prm',
  su2: 'three.latticeFile.su2',
  plot3d: 'three.latticeFile.plot3d',
  vts: 'three.latticeFile.vts',
  vtk: 'three.latticeFile.vtk',
};

/** A 3D export's button text and title in the language. */
export function exportText(id: MeshFormat | 'scene'): { label: string; description: string } {
  const k = EXPORT_TEXT[id];
  return { label: t(k.label), description: t(k.description) };
}

/** A lattice file format's name in the language. */
export function latticeFileName(id: LatticeFileId): string {
  return t(LATTICE_FILE_NAME[id]);
}
