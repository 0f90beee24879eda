/**
 * Wavefront OBJ: `v x y z` and `f a b c …` (also `a/t/n`, `a//n`, negative relative indices; polygons are
 * triangulated as fans). Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p) are accepted and ignored.
 */
import { FfdError } from '../errors';
import { parseDecimal, parseDecimalInteger } from '../io/decimal';
import { formatExact } from '../io/number-format';
import { stripBom } from '../io/text-input';
import { MAX_MESH_FILE_CHARS, MAX_MESH_TRIANGLES, MAX_MESH_VERTICES } from '../limits';
import { assertTriangles, type Mesh } from './mesh';

const IGNORED = new Set(['vt', 'vn', 'vp', 'g', 'o', 's', 'usemtl', 'mtllib', 'l', 'p', 'cstype', 'deg', 'curv', 'surf', 'parm', 'end']);

/**
 * Reads OBJ text (numbers in decimal notation only, a byte order mark skipped). Throws FfdError naming the line; a
 * file without a triangle is refused like an STL without one. Allocates the mesh.
 */
export function parseObj(text: string, source = 'OBJ'): Mesh {
  text = stripBom(text);
  if (text.length > MAX_MESH_FILE_CHARS) throw new FfdError(source, `${text.length} characters`, `must be at most ${MAX_MESH_FILE_CHARS} characters`);
  const pos: number[] = [];
  const idx: number[] = [];
  const face: number[] = [];
  let start = 0;
  let lineNo = 0;
  while (start <= text.length) {
    let end = text.indexOf('\n', start);
    if (end < 0) end = text.length;
    lineNo++;
    let line = text.slice(start, end);
    start = end + 1;
    const hash = line.indexOf('#');
    if (hash >= 0) line = line.slice(0, hash);
    line = line.trim();
    if (line === '') continue;
    const parts = line.split(/\s+/);
    const kw = parts[0];
    if (kw === 'v') {
      if (parts.length < 4) throw new FfdError(`${source} line ${lineNo}`, line, 'must give a vertex as "v x y z"');
      for (let c = 1; c <= 3; c++) {
        const v = parseDecimal(parts[c]);
        if (!Number.isFinite(v)) throw new FfdError(`${source} line ${lineNo}`, parts[c], 'must give finite vertex coordinates in decimal notation');
        pos.push(v);
      }
      if (pos.length / 3 > MAX_MESH_VERTICES) throw new FfdError(source, `more than ${MAX_MESH_VERTICES} vertices`, 'is too large for FFD Lab');
    } else if (kw === 'f') {
      if (parts.length < 4) throw new FfdError(`${source} line ${lineNo}`, line, 'must give a face with at least 3 vertices');
      face.length = 0;
      const nv = pos.length / 3;
      for (let k = 1; k < parts.length; k++) {
        const ref = parts[k].split('/')[0];
        const i = parseDecimalInteger(ref);
        if (!Number.isInteger(i) || i === 0) throw new FfdError(`${source} line ${lineNo}`, parts[k], 'must reference vertices by non-zero integers');
        const v = i > 0 ? i - 1 : nv + i;
        if (v < 0 || v >= nv) throw new FfdError(`${source} line ${lineNo}`, parts[k], `must reference one of the ${nv} vertices defined so far`);
        face.push(v);
      }
      for (let k = 1; k + 1 < face.length; k++) idx.push(face[0], face[k], face[k + 1]);
      if (idx.length / 3 > MAX_MESH_TRIANGLES) throw new FfdError(source, `more than ${MAX_MESH_TRIANGLES} triangles`, 'is too large for FFD Lab');
    } else if (!IGNORED.has(kw)) {
      throw new FfdError(`${source} line ${lineNo}`, kw, 'is not an OBJ statement FFD Lab reads (v, f; vt, vn, g, o, s, usemtl, mtllib are ignored)');
    }
  }
  if (pos.length === 0) throw new FfdError(source, 'no vertices', 'must contain at least one "v x y z" line');
  assertTriangles(idx.length / 3, source);
  return { positions: Float64Array.from(pos), indices: Uint32Array.from(idx) };
}

/** OBJ text with full-precision vertices (shortest round-trip form) and 1-based triangle faces. */
export function serializeObj(mesh: Mesh, comment = 'written by FFD Lab'): string {
  const lines = [`# ${comment.replace(/[\r\n]+/g, ' ')}`, `# ${mesh.positions.length / 3} vertices, ${mesh.indices.length / 3} triangles`];
  const p = mesh.positions;
  for (let i = 0; i < p.length; i += 3) lines.push(`v ${formatExact(p[i])} ${formatExact(p[i + 1])} ${formatExact(p[i + 2])}`);
  const f = mesh.indices;
  for (let i = 0; i < f.length; i += 3) lines.push(`f ${f[i] + 1} ${f[i + 1] + 1} ${f[i + 2] + 1}`);
  return lines.join('\n') + '\n';
}
