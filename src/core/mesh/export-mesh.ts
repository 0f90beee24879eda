/** A mesh in one of the mesh export formats (formats.ts): OBJ text, binary STL bytes or ASCII STL text. */
import { FfdError } from '../errors';
import { MESH_FORMATS, type MeshFormat } from '../io/formats';
import type { Mesh } from './mesh';
import { serializeObj } from './obj';
import { serializeAsciiStl, serializeBinaryStl } from './stl';

/** `comment` is the OBJ's first comment line (default "written by FFD Lab"); STL files keep their fixed header. Allocates. */
export function exportMesh(mesh: Mesh, format: MeshFormat, comment?: string): string | Uint8Array {
  switch (format) {
    case 'obj':
      return serializeObj(mesh, comment);
    case 'stl':
      return serializeBinaryStl(mesh);
    case 'stl-ascii':
      return serializeAsciiStl(mesh);
    default:
      throw new FfdError('format', format, `must be one of ${MESH_FORMATS.join(', ')}`);
  }
}
