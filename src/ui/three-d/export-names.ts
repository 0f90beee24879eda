/**
 * The names of the 3D tab's exports in the language (docs/architecture.md#languages): the core's format labels and
 * descriptions (core/io/formats.ts) are English words, the CLI's; the page says them from the catalogue, in English
 * exactly as the core writes them (the lattice file formats' names: src/i18n/lattice-file-names.ts). DOM-free.
 */
import type { MeshFormat } from '../../core';
import { t, type MessageKey } from '../../i18n';

/** The 3D exports' button texts and titles: the deformed mesh's formats, and the lattice as a scene. */
const EXPORT_TEXT: Record<MeshFormat | 'scene', { label: MessageKey; description: MessageKey }> = {
  obj: { label: 'three.export.obj', description: 'three.export.obj.title' },
  stl: { label: 'three.export.stl', description: 'three.export.stl.title' },
  'stl-ascii': { label: 'three.export.stlAscii', description: 'three.export.stlAscii.title' },
  scene: { label: 'three.export.scene', description: 'three.export.scene.title' },
};

/** A 3D export's button text and title in the language. */
export function exportText(id: MeshFormat | 'scene'): { label: string; description: string } {
  const k = EXPORT_TEXT[id];
  return { label: t(k.label), description: t(k.description) };
}
