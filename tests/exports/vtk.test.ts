/**
 * The VTK files (lattice .vts/.vtk, surface grid .vts/.vtk, deformed mesh .vtu/.vtp/.vtk) read back by the real
 * VTK (Debian's python3-vtk9 under /usr/bin/python3, tests/exports/read-vtk.py): VTK's points and point data are
 * FFD Lab's numbers exactly (the files hold shortest round-trip doubles), in VTK's order (i fastest = FFD Lab's
 * first axis), 2D with z = 0.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import {
  createLattice,
  cylinder,
  deformedControlPoints,
  deformMesh,
  evaluateGrid,
  exportDeformedMeshVtk,
  exportMesh,
  exportVtkMesh,
  exportVtkStructuredGrid,
  exportVtkSurface,
  jacobianAtPoints,
  jacobianGrid,
  VTK_FORMAT,
  VTS_FORMAT,
  type Lattice,
} from '../../src/core';
import { ffd } from '../util/ffd';
import { mulberry32, randomLattice } from '../util/random-lattice';
import { describeWithTool, readVtkFiles, VTK_PYTHON, VTK_VERSION_ARGS, type Tool, type VtkContents } from './tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-vtk-'));

/** The rows of a flat array of `comps` numbers per point in VTK's order, padded to 3 with zeros (vectors). */
function vtkRows(values: ArrayLike<number>, comps: number, counts: readonly number[], width: 1 | 3): number[][] {
  const [n0, n1] = counts;
  const n2 = counts.length === 3 ? counts[2] : 1;
  const rows: number[][] = [];
  for (let c = 0; c < n2; c++)
    for (let b = 0; b < n1; b++)
      for (let a = 0; a < n0; a++) {
        const s = ((a * n1 + b) * n2 + c) * comps;
        rows.push(Array.from({ length: width }, (_, k) => (k < comps ? values[s + k] : 0)));
      }
  return rows;
}

function lengths(values: ArrayLike<number>, dim: number): number[] {
  const out: number[] = [];
  for (let i = 0; i < values.length; i += dim) out.push(Math.sqrt(Array.from({ length: dim }, (_, c) => values[i + c] ** 2).reduce((x, y) => x + y, 0)));
  return out;
}

/** Writes the files into the temporary folder and reads them all with VTK. */
function readAll(tool: Tool, files: readonly (readonly [string, string])[]): VtkContents[] {
  const paths = files.map(([name, text]) => {
    writeFileSync(join(tmp, name), text);
    return join(tmp, name);
  });
  return readVtkFiles(tool, paths);
}

/** A random lattice with displacements (every basis, 2D and 3D). */
function lattices(): Lattice[] {
  return [1, 2, 3, 4, 5, 6].map((seed) => randomLattice(seed * 7907, { dim: seed % 2 === 0 ? 3 : 2, maxSize: 5 }));
}

describeWithTool('VTK reads FFD Lab\'s VTK files', VTK_PYTHON, VTK_VERSION_ARGS, (tool) => {
  it('the lattice as .vts and legacy .vtk: control points (undeformed and deformed), displacement, |displacement|', () => {
    const cases = lattices().flatMap((lat, n) => [VTS_FORMAT, VTK_FORMAT].flatMap((format) => [false, true].map((deformed) => ({ lat, n, format, deformed }))));
    const files = readAll(tool, cases.map(({ lat, n, format, deformed }) => [`lattice${n}-${deformed}${format.extensions[0]}`, format.write(lat, { deformed })] as const));
    for (const [c, { lat, n, format, deformed }] of cases.entries()) {
      const got = files[c];
      const where = `${format.id} lattice ${n} deformed=${deformed}`;
      expect(got.type, where).toBe('vtkStructuredGrid');
      expect(got.dimensions, where).toEqual([lat.size[0], lat.size[1], lat.dim === 3 ? lat.size[2] : 1]);
      expect(got.points, where).toEqual(vtkRows(deformed ? deformedControlPoints(lat) : lat.base, lat.dim, lat.size, 3));
      expect(got.arrays.displacement, where).toEqual(vtkRows(lat.displacements, lat.dim, lat.size, 3));
      expect(got.arrays.displacement_magnitude, where).toEqual(vtkRows(lengths(lat.displacements, lat.dim), 1, lat.size, 1));
      expect(got.vectors, where).toBe('displacement');
    }
  });

  it('the surface grid (ffd eval --format vts|vtk): points, displacement, |displacement| and det J', () => {
    const lats = lattices();
    const countsOf = (lat: Lattice) => lat.size.map((s, a) => s + 2 + a);
    const files = readAll(tool, lats.flatMap((lat, n) => (['vts', 'vtk'] as const).map((format) => [`surface${n}.${format}`, exportVtkSurface(lat, countsOf(lat), format)] as const)));
    for (const [n, lat] of lats.entries()) {
      const counts = countsOf(lat);
      const positions = evaluateGrid(lat, counts);
      const displacements = evaluateGrid(lat, counts, { output: 'displacement' });
      const detJ = jacobianGrid(lat, counts, { respectTo: 'world' });
      for (const [f, got] of files.slice(2 * n, 2 * n + 2).entries()) {
        expect(got.type, `surface ${n} format ${f}`).toBe('vtkStructuredGrid');
        expect(got.dimensions).toEqual([counts[0], counts[1], lat.dim === 3 ? counts[2] : 1]);
        expect(got.points).toEqual(vtkRows(positions, lat.dim, counts, 3));
        expect(got.arrays.displacement).toEqual(vtkRows(displacements, lat.dim, counts, 3));
        expect(got.arrays.displacement_magnitude).toEqual(vtkRows(lengths(displacements, lat.dim), 1, counts, 1));
        expect(got.arrays.detJ).toEqual(vtkRows(detJ, 1, counts, 1));
      }
    }
  });

  it('a mesh deformed by a 3D lattice as .vtu, .vtp and legacy .vtk: triangles, displacement, det J per vertex', () => {
    const mesh = cylinder(0.25, 2, 8, 4);
    const rand = mulberry32(31);
    // Part of the cylinder sticks out of the frame (z from −1 to 1, the frame from −0.8 to 0.8): those vertices stay, det J 1.
    const lat = createLattice({
      size: [3, 3, 4],
      frame: { origin: [-0.4, -0.4, -0.8], axes: [[0.8, 0, 0], [0, 0.8, 0], [0, 0, 1.6]] },
      displacements: Array.from({ length: 36 * 3 }, () => (rand() - 0.5) * 0.2),
    });
    const deformed = deformMesh(lat, mesh);
    expect(deformed.outside).toBeGreaterThan(0);
    const detJ = jacobianAtPoints(lat, mesh.positions, deformed.inside);
    const p = deformed.mesh.positions;
    const disp = Array.from(p, (v, i) => v - mesh.positions[i]);
    const rows = (v: ArrayLike<number>, w: number) => Array.from({ length: v.length / w }, (_, i) => Array.from({ length: w }, (_, c) => v[i * w + c]));
    const formats = ['vtu', 'vtp', 'vtk-polydata'] as const;
    const files = readAll(tool, formats.map((format) => [`mesh.${format === 'vtk-polydata' ? 'vtk' : format}`, exportDeformedMeshVtk(lat, mesh, deformed, format)] as const));
    for (const [f, format] of formats.entries()) {
      const got = files[f];
      expect(got.type).toBe(format === 'vtu' ? 'vtkUnstructuredGrid' : 'vtkPolyData');
      expect(got.points).toEqual(rows(p, 3));
      expect(got.cells).toEqual(rows(mesh.indices, 3));
      expect(new Set(got.cellTypes)).toEqual(new Set([5]));
      expect(got.arrays.displacement).toEqual(rows(disp, 3));
      expect(got.arrays.displacement_magnitude).toEqual(rows(lengths(disp, 3), 1));
      expect(got.arrays.detJ).toEqual(rows(detJ, 1));
    }
    expect(detJ.some((d, i) => !deformed.inside[i] && d === 1)).toBe(true);
    expect(detJ.some((d) => d !== 1)).toBe(true);
  });

  it('numbers that are easy to get wrong in text come back as the same doubles', () => {
    const awkward = [0.1 + 0.2, 1 / 3, -2 / 3, 1e21, 123456789012345680000, -1e-7, 2 ** 53 + 2, 0.075, 1e-300, -1.7976931348623157e308, 0];
    // −0 is written as 0 (formatExact), so the third coordinate is 0 − v.
    const points = awkward.flatMap((v, i) => [v, i, 0 - v]);
    const grid = (format: 'vts' | 'vtk') => exportVtkStructuredGrid({ dim: 3, counts: [awkward.length, 1, 1], points, arrays: [{ name: 'a', components: 1, values: awkward }] }, format);
    const tri = exportVtkMesh({ positions: points.slice(0, 9), indices: [0, 1, 2], arrays: [] }, 'vtp');
    const [vts, vtk, vtp] = readAll(tool, [['awkward.vts', grid('vts')], ['awkward.vtk', grid('vtk')], ['awkward.vtp', tri]]);
    for (const got of [vts, vtk]) {
      expect(got.points).toEqual(awkward.map((v, i) => [v, i, 0 - v]));
      expect(got.arrays.a).toEqual(awkward.map((v) => [v]));
    }
    expect(vtp.points).toEqual(awkward.slice(0, 3).map((v, i) => [v, i, 0 - v]));
  });

  it('the CLI: ffd eval --format vts and ffd map --mesh … --out FILE.vtu|.vtp|.vtk', () => {
    const eval2d = ffd(['eval', '--size', '4x3', '--move', '1,1=0.3,0.2', '--grid', '5x4', '--format', 'vts']);
    expect(eval2d.err).toBe('');
    const lat = createLattice({ size: [4, 3], displacements: Array.from({ length: 24 }, (_, i) => (i === (1 * 3 + 1) * 2 ? 0.3 : i === (1 * 3 + 1) * 2 + 1 ? 0.2 : 0)) });
    expect(readAll(tool, [['cli.vts', eval2d.out]])[0].points).toEqual(vtkRows(evaluateGrid(lat, [5, 4]), 2, [5, 4], 3));
    const src = join(tmp, 'cyl.obj');
    writeFileSync(src, exportMesh(cylinder(0.25, 2, 6, 3), 'obj'));
    const outs = ['vtu', 'vtp', 'vtk'].map((ext) => join(tmp, `cli-mesh.${ext}`));
    for (const out of outs) {
      const r = ffd(['map', '--mesh', src, '--size', '3x3x3', '--fit', '0.1', '--move', '1,1,1=0.1,0,0.05', '--out', out, '--force']);
      expect(r.code, r.err).toBe(0);
      expect(r.err).toMatch(new RegExp(`ffd map: \\d+ vertices, \\d+ triangles → ${out.replace(/[.]/g, '\\.')}\\n`));
    }
    for (const got of readVtkFiles(tool, outs)) {
      expect(got.cells!.length).toBe(cylinder(0.25, 2, 6, 3).indices.length / 3);
      expect(Math.max(...got.arrays.displacement_magnitude.map((r) => r[0]))).toBeGreaterThan(0);
      expect(got.arrays.detJ.every((r) => r[0] > 0)).toBe(true);
    }
    expect(readFileSync(join(tmp, 'cli-mesh.vtk'), 'utf8').split('\n').slice(0, 4)).toEqual(['# vtk DataFile Version 3.0', `deformed by FFD Lab from ${src}`, 'ASCII', 'DATASET POLYDATA']);
  });
});

it('a VTK document that cannot fit one string is refused before it is built, naming MAX_DOCUMENT_CHARS', () => {
  const n = 1_500_000;
  const positions = new Float64Array(3 * n);
  expect(() => exportVtkMesh({ positions, indices: new Uint32Array(3 * n), arrays: [{ name: 'a', components: 3, values: positions }] }, 'vtu')).toThrow(
    'vtk mesh needs about 412500000 characters of VTK text, more than the 268435456 of one document FFD Lab builds (MAX_DOCUMENT_CHARS) (got "1500000 points")',
  );
  expect(() => exportVtkStructuredGrid({ dim: 2, counts: [2, 2], points: [0, 0, 1, 0, 0, 1, 1, 1], arrays: [{ name: 'two words', components: 1, values: [1, 2, 3, 4] }] }, 'vts')).toThrow(
    'vtk array name must be one word of letters, digits, _ . | -, not starting with a digit (got "two words")',
  );
});
