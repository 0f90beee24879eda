/**
 * Every export format of FFD Lab, once: what the CLI validates `--format` against and lists in its help, what
 * `ffd export all` names its files by, and what the page's menus (the editor's exports, the file panel, the 3D
 * downloads, the theory figures) iterate. Pure data; the text of a format comes from its kind's writer:
 * - `values` (a ValueGrid: surface samples or control points): exportValues(grid, {format: id, …});
 * - `grid` (the dense grid written whole): exportGridJson(lattice, counts, …) for JSON, exportVtkSurface(lattice,
 *   counts, id, …) for the VTK structured grids (`vts`, `vtk`: points, displacement, |displacement|, det J);
 * - `figure` (FigureData: lattice and surface): exportFigure(fig, {format: id, …}); `data` is the gnuplot data file
 *   that exportGnuplot writes beside a script that does not inline it;
 * - `scene` (a Lattice): serializeScene(lattice, name);
 * - `mesh` (a Mesh): exportMesh(mesh, id, comment);
 * - `vtk-mesh` (a mesh deformed by a 3D lattice, with its point data): exportDeformedMeshVtk(lattice, mesh, deformed,
 *   id) — written by `ffd map --out FILE.vtu|.vtp|.vtk`, never offered where only the deformed mesh is at hand;
 * - `image` (a picture of what the page shows): the page draws it (src/ui/png.ts); the CLI writes none.
 */
import { FfdError } from '../errors';

export type ValueFormat = 'csv' | 'text' | 'table' | 'latex' | 'latex-tabular' | 'latex-booktabs' | 'pmatrix' | 'bmatrix' | 'matlab';
export type FigureFormat = 'gnuplot' | 'tikz' | 'svg';
export type MeshFormat = 'obj' | 'stl' | 'stl-ascii';
export type VtkMeshFormat = 'vtu' | 'vtp' | 'vtk-polydata';
export type ExportFormatId = ValueFormat | FigureFormat | MeshFormat | VtkMeshFormat | 'json' | 'vts' | 'vtk' | 'gnuplot-data' | 'scene' | 'png';
export type ExportKind = 'values' | 'grid' | 'figure' | 'data' | 'scene' | 'mesh' | 'vtk-mesh' | 'image';

/**
 * Options that change a format's output: `output` positions or displacements, `digits` decimals, `decimal` a
 * decimal comma on request, `title` a caption or title, `label` a LaTeX \label, `name` a matrix, variable or scene
 * name, `terminal` the gnuplot terminal the script sets, `comment` the comment line of an OBJ file.
 */
export type FormatOption = 'output' | 'digits' | 'decimal' | 'title' | 'label' | 'name' | 'terminal' | 'comment';

export interface ExportFormat {
  readonly id: ExportFormatId;
  readonly kind: ExportKind;
  /** As shown to users, e.g. in a menu ("Table → LaTeX booktabs"). */
  readonly label: string;
  /** One line for help texts and tooltips. */
  readonly description: string;
  /** File name extension with its dot. */
  readonly extension: string;
  readonly mime: string;
  /** The file is bytes (a Uint8Array or Blob), not text. */
  readonly binary: boolean;
  readonly options: readonly FormatOption[];
}

const TEX = 'application/x-tex';
const XML = 'application/xml';
/** The formats whose files are bytes. */
const BINARY: readonly ExportFormatId[] = ['stl', 'png'];
const LATEX: readonly FormatOption[] = ['output', 'digits', 'decimal', 'title', 'label'];
const MATRIX: readonly FormatOption[] = ['output', 'digits', 'decimal', 'name'];

function format(id: ExportFormatId, kind: ExportKind, label: string, extension: string, mime: string, options: readonly FormatOption[], description: string): ExportFormat {
  return { id, kind, label, description, extension, mime, binary: BINARY.includes(id), options };
}

/** The formats, in the order the CLI lists them. */
export const EXPORT_FORMATS: readonly ExportFormat[] = [
  format('csv', 'values', 'CSV', '.csv', 'text/csv', ['digits'], 'indices, parameters, positions and displacements per point, full precision'),
  format('json', 'grid', 'JSON', '.json', 'application/json', ['output'], 'the grid as JSON: {"format": "ffd-lab-grid", "version": 1, …, "values": [[x, y], …]}'),
  format('text', 'values', 'Text', '.txt', 'text/plain', ['output', 'digits', 'decimal'], 'one point per line, coordinates separated by a tab'),
  format('table', 'values', 'Table', '.txt', 'text/plain', ['output', 'digits', 'decimal'], "the thesis's tables 3.1/3.2: one row per first-axis sample, cells dx;dy"),
  format('latex', 'values', 'LaTeX', '.tex', TEX, LATEX, "the table in the thesis's form (equation* + array)"),
  format('latex-tabular', 'values', 'LaTeX tabular', '.tex', TEX, LATEX, 'the table as a tabular with \\hline rules'),
  format('latex-booktabs', 'values', 'LaTeX booktabs', '.tex', TEX, LATEX, 'the table as a booktabs tabular'),
  format('pmatrix', 'values', 'LaTeX pmatrix', '.tex', TEX, MATRIX, 'one point per matrix row, ( )'),
  format('bmatrix', 'values', 'LaTeX bmatrix', '.tex', TEX, MATRIX, 'one point per matrix row, [ ]'),
  format('matlab', 'values', 'Matlab', '.m', 'text/plain', ['output', 'digits', 'title', 'name'], 'S = [ … ]; one point per row'),
  format('vts', 'grid', 'VTK structured grid (XML)', '.vts', XML, [], 'the grid as a VTK XML structured grid for ParaView (ASCII): points, displacement, |displacement|, det J'),
  format('vtk', 'grid', 'VTK structured grid (legacy)', '.vtk', 'text/plain', [], 'the grid as a legacy VTK STRUCTURED_GRID (ASCII): points, displacement, |displacement|, det J'),
  format('gnuplot', 'figure', 'Gnuplot', '.gp', 'text/plain', ['title', 'terminal'], 'the figure (lattice + surface) as a gnuplot script'),
  format('tikz', 'figure', 'TikZ', '.tex', TEX, ['title', 'digits'], 'the figure as a TikZ picture'),
  format('svg', 'figure', 'SVG', '.svg', 'image/svg+xml', ['title'], 'the figure as an SVG document'),
  format('gnuplot-data', 'data', 'Gnuplot data', '.dat', 'text/plain', [], 'the data blocks a gnuplot script reads from its working directory'),
  format('scene', 'scene', 'Scene (JSON)', '.json', 'application/json', ['name'], 'the scene file (format "ffd-lab-scene", version 1)'),
  format('obj', 'mesh', 'OBJ', '.obj', 'model/obj', ['comment'], 'Wavefront OBJ: vertices and triangles'),
  format('stl', 'mesh', 'STL (binary)', '.stl', 'model/stl', [], 'binary STL'),
  format('stl-ascii', 'mesh', 'STL (ASCII)', '.stl', 'model/stl', [], 'ASCII STL'),
  format('vtu', 'vtk-mesh', 'VTK unstructured grid (XML)', '.vtu', XML, [], 'the deformed mesh as a VTK XML unstructured grid of triangles: displacement, |displacement|, det J'),
  format('vtp', 'vtk-mesh', 'VTK polydata (XML)', '.vtp', XML, [], 'the deformed mesh as VTK XML polydata: displacement, |displacement|, det J'),
  format('vtk-polydata', 'vtk-mesh', 'VTK polydata (legacy)', '.vtk', 'text/plain', [], 'the deformed mesh as legacy VTK POLYDATA: displacement, |displacement|, det J'),
  format('png', 'image', 'PNG', '.png', 'image/png', [], 'a picture of a figure as shown, at 1×, 2× or 4× its size on screen'),
];

/** The format with this id; throws an FfdError listing the ids otherwise. */
export function exportFormat(id: string): ExportFormat {
  const f = EXPORT_FORMATS.find((x) => x.id === id);
  if (!f) throw new FfdError('format', id, `must be one of ${EXPORT_FORMATS.map((x) => x.id).join(', ')}`);
  return f;
}

/** The ids of the formats of the given kinds that take `option` (any option when omitted), in table order. */
export function formatIds(kinds: readonly ExportKind[], option?: FormatOption): ExportFormatId[] {
  return EXPORT_FORMATS.filter((f) => kinds.includes(f.kind) && (option === undefined || f.options.includes(option))).map((f) => f.id);
}

/** File name of a format's export: the stem and the format's extension. */
export function exportFileName(stem: string, id: ExportFormatId): string {
  return stem + exportFormat(id).extension;
}

export const VALUE_FORMATS = formatIds(['values']) as readonly ValueFormat[];
/** The value formats that print a decimal comma on request (the others always write '.'). */
export const DECIMAL_COMMA_FORMATS = formatIds(['values'], 'decimal') as readonly ValueFormat[];
export const FIGURE_FORMATS = formatIds(['figure']) as readonly FigureFormat[];
export const MESH_FORMATS = formatIds(['mesh']) as readonly MeshFormat[];
export const VTK_MESH_FORMATS = formatIds(['vtk-mesh']) as readonly VtkMeshFormat[];
