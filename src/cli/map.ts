/**
 * `ffd map`: undeformed points from a CSV file → deformed points, or a whole OBJ/STL mesh through a 3D lattice
 * (points outside the frame stay put), written as OBJ/STL, or with `--out FILE.vtu|.vtp|.vtk` as VTK with the
 * displacement, its length and det J per vertex.
 */
import { extname } from 'node:path';
import {
  deformMesh,
  exportDeformedMeshVtk,
  exportFormat,
  exportMesh,
  formatExact,
  frameAroundBounds,
  mapPoints,
  meshBounds,
  MESH_FORMATS,
  VTK_MESH_FORMATS,
  decimalProblem,
  MAX_MAP_POINTS,
  MAX_MESH_FILE_CHARS,
  MAX_POINTS_FILE_BYTES,
  parseDecimal,
  parseObj,
  parseStl,
  sceneFromObject,
  sceneToObject,
  stripBom,
  type Lattice,
  type Mesh,
  type MeshFormat,
} from '../core';
import { choice, CliError, flag, type FlagSpec, type ParsedArgs } from './args';
import { stdoutWriter } from './output';
import { writeOutputFile } from './files';
import { readInputBytes, readInputText, type InputLimit } from './input';

const MESH_LIMIT: InputLimit = { bytes: MAX_MESH_FILE_CHARS, name: 'MAX_MESH_FILE_CHARS' };

export const MAP_FLAGS: Record<string, FlagSpec> = {
  points: { value: true },
  mesh: { value: true },
  out: { value: true },
  'mesh-format': { value: true },
  fit: { value: true },
  force: { value: false },
};

/**
 * Parses "x,y[,z]" lines of decimal numbers (the core's strict reader): blank lines and '#' comments are skipped,
 * a first line of names (no cell starts like a number) is a header, a byte order mark is skipped.
 */
export function parsePointsCsv(text: string, dim: number, source: string): Float64Array {
  const lines = stripBom(text).split(/\r?\n/);
  const values: number[] = [];
  let seenData = false;
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n].trim();
    if (line === '' || line.startsWith('#')) continue;
    const cells = line.split(',').map((c) => c.trim());
    if (!seenData && cells.every((c) => /^[^\d+\-.]/.test(c))) {
      seenData = true;
      continue;
    }
    seenData = true;
    if (cells.length !== dim)
      throw new CliError(`${source} line ${n + 1}: expected ${dim} comma-separated coordinates (${dim === 2 ? 'x,y' : 'x,y,z'}), got ${cells.length}: "${line.slice(0, 60)}"`);
    for (let k = 0; k < cells.length; k++) {
      const why = decimalProblem(cells[k]);
      if (why !== null) throw new CliError(`${source} line ${n + 1}: "${cells[k]}" is not a finite number (it ${why}; column ${k + 1})`);
      values.push(parseDecimal(cells[k]));
    }
    if (values.length / dim > MAX_MAP_POINTS) throw new CliError(`${source}: more than ${MAX_MAP_POINTS} points`);
  }
  return Float64Array.from(values);
}

export function runMap(lattice: Lattice, args: ParsedArgs): void {
  const points = flag(args, 'points');
  const mesh = flag(args, 'mesh');
  if ((points === undefined) === (mesh === undefined))
    throw new CliError('ffd map needs either --points FILE.csv (lines "x,y" or "x,y,z"; "-" reads standard input) or --mesh FILE.obj|FILE.stl');
  if (mesh !== undefined) return runMapMesh(lattice, args, mesh);
  for (const f of ['out', 'mesh-format', 'fit', 'force'])
    if (flag(args, f) !== undefined) throw new CliError(`--${f} applies to --mesh only`);
  const pts = parsePointsCsv(readInputText(points!, 'points file', { bytes: MAX_POINTS_FILE_BYTES, name: 'MAX_POINTS_FILE_BYTES' }), lattice.dim, points === '-' ? 'standard input' : points!);
  const mapped = mapPoints(lattice, pts).points;
  const dim = lattice.dim;
  const w = stdoutWriter();
  w.line(dim === 2 ? 'x,y,X,Y' : 'x,y,z,X,Y,Z');
  for (let i = 0; i < pts.length / dim; i++) {
    const cells: string[] = [];
    for (let c = 0; c < dim; c++) cells.push(formatExact(pts[i * dim + c]));
    for (let c = 0; c < dim; c++) cells.push(formatExact(mapped[i * dim + c]));
    w.line(cells.join(','));
  }
  w.flush();
}

/** Reads an OBJ or STL mesh file (by its extension); `flagName` names the flag in the error. */
export function readMesh(path: string, flagName = '--mesh'): Mesh {
  const ext = extname(path).toLowerCase();
  if (ext === '.obj') return parseObj(readInputText(path, 'mesh file', MESH_LIMIT), path);
  if (ext === '.stl') return parseStl(readInputBytes(path, 'mesh file', MESH_LIMIT), path);
  throw new CliError(`${flagName} must name an .obj or .stl file (got "${path}")`);
}

function runMapMesh(lattice: Lattice, args: ParsedArgs, path: string): void {
  if (lattice.dim !== 3) throw new CliError('--mesh needs a 3D lattice (--size NxMxK, or a scene with "dim": 3)');
  const mesh = readMesh(path);
  const fitText = flag(args, 'fit');
  if (fitText !== undefined) {
    const margin = parseDecimal(fitText);
    if (!(margin >= 0 && margin <= 10)) throw new CliError(`--fit must be a margin from 0 to 10 (a fraction of the model's size; got "${fitText}")`);
    if (lattice.explicitPoints) throw new CliError('--fit cannot move a lattice with explicit "points"; give the scene a frame instead');
    const doc = sceneToObject(lattice);
    doc.frame = frameAroundBounds(meshBounds(mesh.positions), margin);
    lattice = sceneFromObject(doc).lattice;
  }
  const result = deformMesh(lattice, mesh);
  const { mesh: deformed, outside } = result;
  const out = flag(args, 'out');
  if (out === undefined && args.flags.has('force')) throw new CliError('--force applies with --out only');
  const ext = out === undefined ? '' : extname(out).toLowerCase();
  const vtk = VTK_MESH_FORMATS.find((f) => exportFormat(f).extension === ext);
  const byExt = MESH_FORMATS.find((f) => exportFormat(f).extension === ext);
  if (vtk !== undefined && flag(args, 'mesh-format') !== undefined)
    throw new CliError(`--mesh-format applies to OBJ and STL files; --out ${out} writes VTK (${vtk}) by its extension`);
  if (out !== undefined && byExt === undefined && vtk === undefined && flag(args, 'mesh-format') === undefined)
    throw new CliError(`--out must end in .obj, .stl, .vtu, .vtp or .vtk, or give --mesh-format (got "${out}")`);
  const format = vtk ?? choice(args, 'mesh-format', MESH_FORMATS, byExt ?? 'obj');
  if (out === undefined && exportFormat(format).binary) throw new CliError('binary STL is not written to standard output: give --out FILE.stl, or --mesh-format stl-ascii');
  const comment = `deformed by FFD Lab from ${path}`;
  const data = vtk !== undefined ? exportDeformedMeshVtk(lattice, mesh, result, vtk, comment) : exportMesh(deformed, format as MeshFormat, comment);
  if (out === undefined) process.stdout.write(data);
  else writeOutputFile(out, data, args.flags.has('force'));
  process.stderr.write(
    `ffd map: ${deformed.positions.length / 3} vertices, ${deformed.indices.length / 3} triangles${outside ? `, ${outside} outside the frame (unchanged)` : ''}${out ? ` → ${out}` : ''}\n`,
  );
}
