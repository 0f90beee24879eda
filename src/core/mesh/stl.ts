/**
 * STL, ASCII and binary. Binary: 80-byte header, uint32 triangle count, then per triangle 12 float32 (normal,
 * three vertices) and a uint16 attribute (little endian). STL stores unshared vertices: parsing welds identical
 * coordinates back into one indexed mesh.
 */
import { FfdError } from '../errors';
import { parseDecimal } from '../io/decimal';
import { formatExact } from '../io/number-format';
import { MAX_MESH_FILE_CHARS, MAX_MESH_TRIANGLES } from '../limits';
import { assertTriangles, type Mesh } from './mesh';
import { weld } from './primitives';

/** True when the bytes are a binary STL (size matches the triangle count); ASCII STL starts with "solid". */
export function isBinaryStl(bytes: Uint8Array): boolean {
  if (bytes.length < 84) return false;
  const n = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
  return bytes.length === 84 + 50 * n;
}

/**
 * Reads binary or ASCII STL (told apart by size: binary is exactly 84 + 50·n bytes); ASCII numbers in decimal
 * notation only, a UTF-8 byte order mark skipped. A binary header that starts with "solid" on a file of the wrong
 * size is named as a truncated (or padded) binary STL. A file without a triangle is refused like an OBJ without one.
 * Throws FfdError. Allocates the (welded) mesh.
 */
export function parseStl(bytes: Uint8Array, source = 'STL'): Mesh {
  if (isBinaryStl(bytes)) return parseBinaryStl(bytes, source);
  if (bytes.length >= 3 && bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) bytes = bytes.subarray(3);
  const head = asciiText(bytes.subarray(0, Math.min(bytes.length, 512))).trimStart();
  if (!head.startsWith('solid'))
    throw new FfdError(source, `${bytes.length} bytes`, 'is neither binary STL (84 + 50·n bytes) nor ASCII STL (starting with "solid")');
  if (bytes.length > MAX_MESH_FILE_CHARS) throw new FfdError(source, `${bytes.length} bytes`, `must be at most ${MAX_MESH_FILE_CHARS} bytes`);
  try {
    return parseAsciiStl(asciiText(bytes), source);
  } catch (e) {
    const binary = bytes.findIndex((b) => b < 0x20 && b !== 0x09 && b !== 0x0a && b !== 0x0d && b !== 0x0c);
    if (!(e instanceof FfdError) || binary < 0) throw e;
    if (bytes.length < 84)
      throw new FfdError(source, `${bytes.length} bytes`, `is not ASCII STL (a binary byte at offset ${binary}) and too short for a binary STL (84 bytes at least)`);
    const n = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
    throw new FfdError(
      source,
      `${bytes.length} bytes`,
      `is a truncated or padded binary STL (its header starts with "solid"): the ${n} triangles it announces need 84 + 50·${n} = ${84 + 50 * n} bytes`,
    );
  }
}

/** ASCII STL is 7-bit text: decode bytes one to one (no TextDecoder in the pure core). */
function asciiText(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 8192) s += String.fromCharCode(...bytes.subarray(i, i + 8192));
  return s;
}

function parseBinaryStl(bytes: Uint8Array, source: string): Mesh {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const n = view.getUint32(80, true);
  assertTriangles(n, source);
  if (n > MAX_MESH_TRIANGLES) throw new FfdError(source, `${n} triangles`, `must have at most ${MAX_MESH_TRIANGLES} triangles`);
  const positions = new Float64Array(n * 9);
  const indices = new Uint32Array(n * 3);
  for (let t = 0; t < n; t++) {
    const o = 84 + 50 * t + 12;
    for (let k = 0; k < 9; k++) {
      const v = view.getFloat32(o + 4 * k, true);
      if (!Number.isFinite(v)) throw new FfdError(`${source} triangle ${t}`, v, 'must have finite vertex coordinates');
      positions[t * 9 + k] = v;
    }
    indices[3 * t] = 3 * t;
    indices[3 * t + 1] = 3 * t + 1;
    indices[3 * t + 2] = 3 * t + 2;
  }
  return weld({ positions, indices });
}

function parseAsciiStl(text: string, source: string): Mesh {
  const pos: number[] = [];
  const lines = text.split(/\r?\n/);
  let inLoop = 0;
  for (let n = 0; n < lines.length; n++) {
    const parts = lines[n].trim().split(/\s+/);
    const kw = parts[0];
    if (kw === 'vertex') {
      if (parts.length !== 4) throw new FfdError(`${source} line ${n + 1}`, lines[n].trim(), 'must be "vertex x y z"');
      for (let c = 1; c <= 3; c++) {
        const v = parseDecimal(parts[c]);
        if (!Number.isFinite(v)) throw new FfdError(`${source} line ${n + 1}`, parts[c], 'must give finite vertex coordinates in decimal notation');
        pos.push(v);
      }
      inLoop++;
    } else if (kw === 'outer') inLoop = 0;
    else if (kw === 'endloop') {
      if (inLoop !== 3) throw new FfdError(`${source} line ${n + 1}`, `${inLoop} vertices`, 'a facet loop must have exactly 3 vertices');
      if (pos.length / 9 > MAX_MESH_TRIANGLES) throw new FfdError(source, `more than ${MAX_MESH_TRIANGLES} triangles`, 'is too large for FFD Lab');
    } else if (kw !== '' && kw !== 'solid' && kw !== 'facet' && kw !== 'endfacet' && kw !== 'endsolid')
      throw new FfdError(`${source} line ${n + 1}`, kw, 'is not an ASCII STL keyword');
  }
  if (pos.length % 9 !== 0)
    throw new FfdError(`${source} line ${lines.length}`, `${(pos.length / 3) % 3} vertices`, 'ends inside a facet (a facet loop must have exactly 3 vertices)');
  assertTriangles(pos.length / 9, source);
  const indices = Uint32Array.from({ length: pos.length / 3 }, (_, i) => i);
  return weld({ positions: Float64Array.from(pos), indices });
}

function facetNormal(p: Float64Array, a: number, b: number, c: number, out: number[]): void {
  const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
  const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const l = Math.hypot(nx, ny, nz) || 1;
  out[0] = nx / l;
  out[1] = ny / l;
  out[2] = nz / l;
}

/** Binary STL bytes (float32 coordinates, facet normals recomputed). */
export function serializeBinaryStl(mesh: Mesh, header = 'FFD Lab'): Uint8Array {
  const n = mesh.indices.length / 3;
  const bytes = new Uint8Array(84 + 50 * n);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < Math.min(80, header.length); i++) bytes[i] = header.charCodeAt(i) & 0x7f;
  view.setUint32(80, n, true);
  const nrm = [0, 0, 0];
  const p = mesh.positions;
  for (let t = 0; t < n; t++) {
    const a = mesh.indices[3 * t] * 3, b = mesh.indices[3 * t + 1] * 3, c = mesh.indices[3 * t + 2] * 3;
    facetNormal(p, a, b, c, nrm);
    const o = 84 + 50 * t;
    for (let k = 0; k < 3; k++) view.setFloat32(o + 4 * k, nrm[k], true);
    [a, b, c].forEach((v, k) => {
      for (let q = 0; q < 3; q++) view.setFloat32(o + 12 + 12 * k + 4 * q, p[v + q], true);
    });
  }
  return bytes;
}

/** ASCII STL text (full precision). */
export function serializeAsciiStl(mesh: Mesh, name = 'ffd_lab'): string {
  const safe = name.replace(/\s+/g, '_');
  const lines = [`solid ${safe}`];
  const nrm = [0, 0, 0];
  const p = mesh.positions;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const a = mesh.indices[t] * 3, b = mesh.indices[t + 1] * 3, c = mesh.indices[t + 2] * 3;
    facetNormal(p, a, b, c, nrm);
    lines.push(`  facet normal ${nrm.map(formatExact).join(' ')}`, '    outer loop');
    for (const v of [a, b, c]) lines.push(`      vertex ${formatExact(p[v])} ${formatExact(p[v + 1])} ${formatExact(p[v + 2])}`);
    lines.push('    endloop', '  endfacet');
  }
  lines.push(`endsolid ${safe}`);
  return lines.join('\n') + '\n';
}
