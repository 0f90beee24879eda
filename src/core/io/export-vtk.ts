/**
 * VTK files for ParaView (docs/formats.md#lattice-files): a structured grid (a lattice's control points, a dense
 * grid of the surface) as XML `.vts` or legacy `.vtk` STRUCTURED_GRID, a triangle mesh as XML `.vtu`
 * (UnstructuredGrid), XML `.vtp` (PolyData) or legacy `.vtk` POLYDATA, each with point data. Text only: the XML
 * files use `format="ascii"` data arrays, the legacy files `ASCII` (version 3.0, read by every VTK since 4);
 * every number is the shortest text that reads back as the same double (formatExact), Float64 throughout.
 *
 * Grid order: FFD Lab's grids run with the first axis slowest (lattice.ts), VTK's structured grids with i fastest;
 * VTK's i is FFD Lab's first axis (u), j the second, k the third, so sample (a, b, c) is VTK point
 * a + n0·(b + n1·c). 2D grids and vectors get z = 0 (dimensions n0 n1 1).
 */
import { FfdError } from '../errors';
import { MAX_DOCUMENT_CHARS } from '../limits';
import { CHARS_PER_NUMBER } from './export-cost';
import { formatExact } from './number-format';

/** One array of point data: `components` numbers per point (2D vectors are written with z = 0). */
export interface VtkPointArray {
  readonly name: string;
  /** Numbers per point in `values`: 1 (a scalar) or the grid's dimension (a vector). */
  readonly components: 1 | 2 | 3;
  readonly values: ArrayLike<number>;
}

/** Points and point data of a structured grid, in FFD Lab's grid order (first axis slowest). */
export interface VtkStructuredGrid {
  readonly dim: 2 | 3;
  /** Samples per axis. */
  readonly counts: readonly number[];
  /** counts-product × dim coordinates. */
  readonly points: ArrayLike<number>;
  readonly arrays: readonly VtkPointArray[];
}

/** A triangle mesh (mesh.ts layout) and its point data, one entry per vertex. */
export interface VtkTriangleMesh {
  readonly positions: ArrayLike<number>;
  readonly indices: ArrayLike<number>;
  readonly arrays: readonly VtkPointArray[];
}

export type VtkGridFormat = 'vts' | 'vtk';
export type VtkMeshFormat = 'vtu' | 'vtp' | 'vtk-polydata';

/** The point data names FFD Lab writes. */
export const VTK_DISPLACEMENT = 'displacement';
export const VTK_DISPLACEMENT_MAGNITUDE = 'displacement_magnitude';
export const VTK_DET_J = 'detJ';

/**
 * The point data of a deformation: the displacement vectors (`dim` numbers per point), their lengths and, where
 * given, det J of the map (one per point). Allocates the lengths.
 */
export function deformationArrays(displacements: ArrayLike<number>, dim: 2 | 3, detJ?: ArrayLike<number>): VtkPointArray[] {
  const n = displacements.length / dim;
  const lengths = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let s = 0;
    for (let c = 0; c < dim; c++) s += displacements[i * dim + c] ** 2;
    lengths[i] = Math.sqrt(s);
  }
  const arrays: VtkPointArray[] = [
    { name: VTK_DISPLACEMENT, components: dim, values: displacements },
    { name: VTK_DISPLACEMENT_MAGNITUDE, components: 1, values: lengths },
  ];
  if (detJ !== undefined) arrays.push({ name: VTK_DET_J, components: 1, values: detJ });
  return arrays;
}

/** Names VTK's readers take as one word (the legacy reader splits at white space). */
const NAME = /^[A-Za-z_][A-Za-z0-9_.|-]*$/;
/** Numbers per line of the data. */
const PER_LINE = 9;

/**
 * Checks the arrays, and that the document fits one string (MAX_DOCUMENT_CHARS, at CHARS_PER_NUMBER a number):
 * `extra` counts the numbers besides the points and arrays (cells). Before anything is built.
 */
function checkDocument(arrays: readonly VtkPointArray[], points: number, extra: number, what: string): void {
  let numbers = 3 * points + extra;
  for (const a of arrays) {
    if (!NAME.test(a.name)) throw new FfdError('vtk array name', a.name, 'must be one word of letters, digits, _ . | -, not starting with a digit');
    if (a.values.length !== points * a.components)
      throw new FfdError(`vtk array ${a.name}`, a.values.length, `must hold ${a.components} numbers for each of the ${points} points`);
    numbers += points * (a.components === 1 ? 1 : 3);
  }
  if (numbers * CHARS_PER_NUMBER > MAX_DOCUMENT_CHARS)
    throw new FfdError(
      what,
      `${points} points`,
      `needs about ${numbers * CHARS_PER_NUMBER} characters of VTK text, more than the ${MAX_DOCUMENT_CHARS} of one document FFD Lab builds (MAX_DOCUMENT_CHARS)`,
    );
}

/**
 * The lines of `n` tuples of 3 (vectors, padded with z = 0) or 1 numbers, tuple t read from src at the index
 * order(t), PER_LINE numbers a line.
 */
function numberLines(out: string[], src: ArrayLike<number>, comps: number, n: number, order: (t: number) => number, width: 1 | 3): void {
  let row: string[] = [];
  for (let t = 0; t < n; t++) {
    const s = order(t) * comps;
    for (let c = 0; c < width; c++) row.push(c < comps ? formatExact(src[s + c]) : '0');
    if (row.length >= PER_LINE) {
      out.push(row.join(' '));
      row = [];
    }
  }
  if (row.length > 0) out.push(row.join(' '));
}

/** The FFD Lab index of VTK point t of a grid (see the module doc). */
function gridOrder(counts: readonly number[]): (t: number) => number {
  const [n0, n1] = counts;
  const n2 = counts.length === 3 ? counts[2] : 1;
  return (t) => {
    const a = t % n0, b = Math.floor(t / n0) % n1, c = Math.floor(t / (n0 * n1));
    return (a * n1 + b) * n2 + c;
  };
}

const identity = (t: number) => t;

function xmlEscape(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

function xmlArray(out: string[], name: string | null, type: string, comps: 1 | 3, src: ArrayLike<number>, srcComps: number, n: number, order: (t: number) => number): void {
  out.push(`<DataArray type="${type}"${name === null ? '' : ` Name="${xmlEscape(name)}"`} NumberOfComponents="${comps}" format="ascii">`);
  numberLines(out, src, srcComps, n, order, comps);
  out.push('</DataArray>');
}

function xmlPointData(out: string[], arrays: readonly VtkPointArray[], n: number, order: (t: number) => number): void {
  const vectors = arrays.find((a) => a.components > 1);
  const scalars = arrays.find((a) => a.components === 1);
  out.push(`<PointData${vectors ? ` Vectors="${xmlEscape(vectors.name)}"` : ''}${scalars ? ` Scalars="${xmlEscape(scalars.name)}"` : ''}>`);
  for (const a of arrays) xmlArray(out, a.name, 'Float64', a.components === 1 ? 1 : 3, a.values, a.components, n, order);
  out.push('</PointData>');
}

/**
 * The XML document around a dataset. It carries no comment: the page also ships as one HTML file (build:single)
 * whose inline <script> cannot hold an XML comment's opening, and the minifier folds any way of building it. The
 * title goes into the legacy format's title line only.
 */
function xmlDocument(type: string, body: string[]): string {
  return ['<?xml version="1.0"?>', `<VTKFile type="${type}" version="1.0" byte_order="LittleEndian" header_type="UInt64">`, ...body, '</VTKFile>', ''].join('\n');
}

function legacyHeader(title: string, dataset: string): string[] {
  const line = title.replace(/[\r\n]+/g, ' ').slice(0, 255);
  return ['# vtk DataFile Version 3.0', line === '' ? 'FFD Lab' : line, 'ASCII', `DATASET ${dataset}`];
}

/**
 * Legacy point data: the first vector array as VECTORS, the first scalar one as SCALARS (the active attributes),
 * the others in a FIELD block, which VTK's legacy readers load whole (they load only one SCALARS by default).
 */
function legacyPointData(out: string[], arrays: readonly VtkPointArray[], n: number, order: (t: number) => number): void {
  if (arrays.length === 0) return;
  out.push(`POINT_DATA ${n}`);
  const vectors = arrays.find((a) => a.components > 1);
  const scalars = arrays.find((a) => a.components === 1);
  if (vectors) {
    out.push(`VECTORS ${vectors.name} double`);
    numberLines(out, vectors.values, vectors.components, n, order, 3);
  }
  if (scalars) {
    out.push(`SCALARS ${scalars.name} double 1`, 'LOOKUP_TABLE default');
    numberLines(out, scalars.values, 1, n, order, 1);
  }
  const rest = arrays.filter((a) => a !== vectors && a !== scalars);
  if (rest.length === 0) return;
  out.push(`FIELD FieldData ${rest.length}`);
  for (const a of rest) {
    const width = a.components === 1 ? 1 : 3;
    out.push(`${a.name} ${width} ${n} double`);
    numberLines(out, a.values, a.components, n, order, width);
  }
}

/** A structured grid as XML `.vts` or legacy `.vtk` text; `title` is the legacy title line. Allocates. */
export function exportVtkStructuredGrid(grid: VtkStructuredGrid, format: VtkGridFormat, title = ''): string {
  const { dim, counts } = grid;
  if (counts.length !== dim) throw new FfdError('counts', Array.from(counts), `must have ${dim} entries`);
  const n = counts.reduce((x, y) => x * y, 1);
  if (grid.points.length !== n * dim) throw new FfdError('points', grid.points.length, `must hold ${dim} coordinates for each of the ${n} samples`);
  checkDocument(grid.arrays, n, 0, 'vtk grid');
  const dims = [counts[0], counts[1], dim === 3 ? counts[2] : 1];
  const order = gridOrder(counts);
  const out: string[] = [];
  if (format === 'vtk') {
    out.push(...legacyHeader(title, 'STRUCTURED_GRID'), `DIMENSIONS ${dims.join(' ')}`, `POINTS ${n} double`);
    numberLines(out, grid.points, dim, n, order, 3);
    legacyPointData(out, grid.arrays, n, order);
    return out.join('\n') + '\n';
  }
  if (format !== 'vts') throw new FfdError('format', format, 'must be vts or vtk');
  const extent = dims.map((d) => `0 ${d - 1}`).join(' ');
  out.push(`<StructuredGrid WholeExtent="${extent}">`, `<Piece Extent="${extent}">`);
  xmlPointData(out, grid.arrays, n, order);
  out.push('<Points>');
  xmlArray(out, 'Points', 'Float64', 3, grid.points, dim, n, order);
  out.push('</Points>', '</Piece>', '</StructuredGrid>');
  return xmlDocument('StructuredGrid', out);
}

function connectivity(out: string[], indices: ArrayLike<number>, triangles: number): void {
  xmlArray(out, 'connectivity', 'Int64', 1, indices, 1, indices.length, identity);
  out.push('<DataArray type="Int64" Name="offsets" NumberOfComponents="1" format="ascii">');
  const offsets: string[] = [];
  for (let t = 1; t <= triangles; t++) {
    offsets.push(String(3 * t));
    if (offsets.length === PER_LINE || t === triangles) out.push(offsets.splice(0).join(' '));
  }
  out.push('</DataArray>');
}

/**
 * A triangle mesh as XML `.vtu` (UnstructuredGrid of VTK_TRIANGLE cells), XML `.vtp` (PolyData polys) or legacy
 * `.vtk` POLYDATA; `title` is the legacy title line. Allocates.
 */
export function exportVtkMesh(mesh: VtkTriangleMesh, format: VtkMeshFormat, title = ''): string {
  const n = mesh.positions.length / 3;
  if (!Number.isInteger(n)) throw new FfdError('mesh.positions', mesh.positions.length, 'must hold whole xyz triples');
  if (mesh.indices.length % 3 !== 0) throw new FfdError('mesh.indices', mesh.indices.length, 'must hold whole triangles');
  const triangles = mesh.indices.length / 3;
  checkDocument(mesh.arrays, n, 5 * triangles, 'vtk mesh');
  const out: string[] = [];
  if (format === 'vtk-polydata') {
    out.push(...legacyHeader(title, 'POLYDATA'), `POINTS ${n} double`);
    numberLines(out, mesh.positions, 3, n, identity, 3);
    out.push(`POLYGONS ${triangles} ${4 * triangles}`);
    for (let t = 0; t < triangles; t++) out.push(`3 ${mesh.indices[3 * t]} ${mesh.indices[3 * t + 1]} ${mesh.indices[3 * t + 2]}`);
    legacyPointData(out, mesh.arrays, n, identity);
    return out.join('\n') + '\n';
  }
  if (format !== 'vtu' && format !== 'vtp') throw new FfdError('format', format, 'must be vtu, vtp or vtk-polydata');
  const type = format === 'vtu' ? 'UnstructuredGrid' : 'PolyData';
  out.push(`<${type}>`, format === 'vtu' ? `<Piece NumberOfPoints="${n}" NumberOfCells="${triangles}">` : `<Piece NumberOfPoints="${n}" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="${triangles}">`);
  xmlPointData(out, mesh.arrays, n, identity);
  out.push('<Points>');
  xmlArray(out, 'Points', 'Float64', 3, mesh.positions, 3, n, identity);
  out.push('</Points>', format === 'vtu' ? '<Cells>' : '<Polys>');
  connectivity(out, mesh.indices, triangles);
  if (format === 'vtu') {
    out.push('<DataArray type="UInt8" Name="types" NumberOfComponents="1" format="ascii">');
    for (let t = 0; t < triangles; t += PER_LINE) out.push(new Array<string>(Math.min(PER_LINE, triangles - t)).fill('5').join(' '));
    out.push('</DataArray>', '</Cells>');
  } else out.push('</Polys>');
  out.push('</Piece>', `</${type}>`);
  return xmlDocument(type, out);
}
