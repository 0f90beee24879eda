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
import { t } from '../i18n';
import { translateRule } from '../i18n/errors';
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
      throw new CliError(t('cli.map.cells', { source, line: n + 1, dim, names: dim === 2 ? 'x,y' : 'x,y,z', got: cells.length, text: line.slice(0, 60) }));
    for (let k = 0; k < cells.length; k++) {
      const why = decimalProblem(cells[k]);
      if (why !== null) throw new CliError(t('cli.map.notNumber', { source, line: n + 1, value: cells[k], why: translateRule(why), column: k + 1 }));
      values.push(parseDecimal(cells[k]));
    }
    if (values.length / dim > MAX_MAP_POINTS) throw new CliError(t('cli.map.tooMany', { source, max: MAX_MAP_POINTS }));
  }
  return Float64Array.from(values);
}

export function runMap(lattice: Lattice, args: ParsedArgs): void {
  const points = flag(args, 'points');
  const mesh = flag(args, 'mesh');
  if ((points === undefined) === (mesh === undefined))
    throw new CliError(t('cli.map.needsInput'));
  if (mesh !== undefined) return runMapMesh(lattice, args, mesh);
  for (const f of ['out', 'mesh-format', 'fit', 'force'])
    if (flag(args, f) !== undefined) throw new CliError(t('cli.export.appliesTo', { flag: `--${f}`, to: '--mesh' }));
  const pts = parsePointsCsv(readInputText(points!, t('cli.input.points'), { bytes: MAX_POINTS_FILE_BYTES, name: 'MAX_POINTS_FILE_BYTES' }), lattice.dim, points === '-' ? t('cli.input.stdin') : points!);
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
  if (ext === '.obj') return parseObj(readInputText(path, t('cli.input.mesh'), MESH_LIMIT), path);
  if (ext === '.stl') return parseStl(readInputBytes(path, t('cli.input.mesh'), MESH_LIMIT), path);
  throw new CliError(t('cli.map.meshExtension', { flag: flagName, value: path }));
}

function runMapMesh(lattice: Lattice, args: ParsedArgs, path: string): void {
  if (lattice.dim !== 3) throw new CliError(t('cli.map.mesh3d'));
  const mesh = readMesh(path);
  const fitText = flag(args, 'fit');
  if (fitText !== undefined) {
    const margin = parseDecimal(fitText);
    if (!(margin >= 0 && margin <= 10)) throw new CliError(t('cli.map.fit', { value: fitText }));
    if (lattice.explicitPoints) throw new CliError(t('cli.map.fitPoints'));
    const doc = sceneToObject(lattice);
    doc.frame = frameAroundBounds(meshBounds(mesh.positions), margin);
    lattice = sceneFromObject(doc).lattice;
  }
  const result = deformMesh(lattice, mesh);
  const { mesh: deformed, outside } = result;
  const out = flag(args, 'out');
  if (out === undefined && args.flags.has('force')) throw new CliError(t('cli.forceWithOut'));
  const ext = out === undefined ? '' : extname(out).toLowerCase();
  const vtk = VTK_MESH_FORMATS.find((f) => exportFormat(f).extension === ext);
  const byExt = MESH_FORMATS.find((f) => exportFormat(f).extension === ext);
  if (vtk !== undefined && flag(args, 'mesh-format') !== undefined)
    throw new CliError(t('cli.map.meshFormatVtk', { out: out!, format: vtk }));
  if (out !== undefined && byExt === undefined && vtk === undefined && flag(args, 'mesh-format') === undefined)
    throw new CliError(t('cli.map.outExtension', { value: out }));
  const format = vtk ?? choice(args, 'mesh-format', MESH_FORMATS, byExt ?? 'obj');
  if (out === undefined && exportFormat(format).binary) throw new CliError(t('cli.map.binaryStdout'));
  const comment = `deformed by FFD Lab from ${path}`;
  const data = vtk !== undefined ? exportDeformedMeshVtk(lattice, mesh, result, vtk, comment) : exportMesh(deformed, format as MeshFormat, comment);
  if (out === undefined) process.stdout.write(data);
  else writeOutputFile(out, data, args.flags.has('force'));
  const counts = { vertices: t('cli.map.vertices', { count: deformed.positions.length / 3 }), triangles: t('cli.map.triangles', { count: deformed.indices.length / 3 }) };
  const report = outside ? t('cli.map.reportOutside', { ...counts, outside: t('cli.map.outside', { count: outside }) }) : t('cli.map.report', counts);
  process.stderr.write(`${report}${out ? ` → ${out}` : ''}\n`);
}
