/** The CLI's VTK outputs: `ffd eval --format vts|vtk` on standard output, `ffd map --out FILE.vtu|.vtp|.vtk`, their errors. */
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createLattice, cylinder, exportMesh, exportVtkSurface } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-cli-vtk-'));

describe('ffd eval --format vts|vtk', () => {
  it('writes the library\'s text: the grid with displacement, |displacement| and det J', () => {
    const lat = createLattice({ size: [3, 3, 3] });
    for (const format of ['vts', 'vtk'] as const) {
      const r = ffd(['eval', '--size', '3x3x3', '--grid', '4', '--format', format]);
      expect(r.code, r.err).toBe(0);
      expect(r.out).toBe(exportVtkSurface(lat, [4, 4, 4], format));
    }
  });
  it('refuses the flags that do not apply', () => {
    const r = ffd(['eval', '--size', '3x3', '--format', 'vts', '--output', 'displacements']);
    expect(r.code).toBe(2);
    expect(r.err).toBe('ffd: --output does not apply to --format vts\n');
    expect(ffd(['eval', '--size', '3x3', '--format', 'vtk', '--digits', '3']).err).toBe('ffd: --digits does not apply to --format vtk\n');
  });
});

describe('ffd map --mesh … --out FILE.vtu|.vtp|.vtk', () => {
  const src = join(tmp, 'c.obj');
  writeFileSync(src, exportMesh(cylinder(0.25, 2, 6, 3), 'obj'));
  it('picks the VTK format by the extension', () => {
    for (const [ext, first] of [['vtu', '<?xml'], ['vtp', '<?xml'], ['vtk', '# vtk DataFile Version 3.0']]) {
      const out = join(tmp, `m.${ext}`);
      const r = ffd(['map', '--mesh', src, '--size', '3x3x3', '--fit', '0.1', '--out', out]);
      expect(r.code, r.err).toBe(0);
      expect(readFileSync(out, 'utf8').startsWith(first)).toBe(true);
    }
    expect(readFileSync(join(tmp, 'm.vtu'), 'utf8')).toMatch(/<VTKFile type="UnstructuredGrid"/);
    expect(readFileSync(join(tmp, 'm.vtp'), 'utf8')).toMatch(/<VTKFile type="PolyData"/);
  });
  it('refuses --mesh-format with a VTK file and unknown extensions, writing nothing', () => {
    const out = join(tmp, 'n.vtu');
    const r = ffd(['map', '--mesh', src, '--size', '3x3x3', '--out', out, '--mesh-format', 'obj']);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`ffd: --mesh-format applies to OBJ and STL files; --out ${out} writes VTK (vtu) by its extension\n`);
    expect(existsSync(out)).toBe(false);
    const bad = ffd(['map', '--mesh', src, '--size', '3x3x3', '--out', join(tmp, 'n.ply')]);
    expect(bad.err).toBe(`ffd: --out must end in .obj, .stl, .vtu, .vtp or .vtk, or give --mesh-format (got "${join(tmp, 'n.ply')}")\n`);
  });
});
