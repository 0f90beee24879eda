import { describe, expect, it } from 'vitest';
import { LATTICE_FILE_FORMATS, latticeFileFormat, latticeFileIds, latticeFormatForFile } from '../../../../src/core';

describe('lattice file formats', () => {
  it('lists each format once, with its extensions and dimensions', () => {
    expect(latticeFileIds()).toEqual(['prm', 'su2', 'plot3d', 'vts', 'vtk']);
    for (const f of LATTICE_FILE_FORMATS) {
      expect(f.extensions.length).toBeGreaterThan(0);
      for (const e of f.extensions) expect(e).toMatch(/^\.[a-z0-9]+$/);
      expect(f.dims.length).toBeGreaterThan(0);
    }
    expect(latticeFileFormat('su2').dims).toEqual([2, 3]);
    expect(latticeFileFormat('prm').dims).toEqual([3]);
    expect(latticeFileFormat('plot3d').dims).toEqual([2, 3]);
    expect(latticeFileFormat('vts').read).toBeUndefined();
  });

  it('finds a format by id and by file name', () => {
    expect(latticeFormatForFile('wing/Box.PRM')?.id).toBe('prm');
    expect(latticeFormatForFile('mesh_ffd.su2')?.id).toBe('su2');
    expect(latticeFormatForFile('wing.xyz')?.id).toBe('plot3d');
    // VTK files are written for ParaView, not read: no reader claims them.
    expect(latticeFormatForFile('lattice.vts')).toBeNull();
    expect(latticeFormatForFile('scene.json')).toBeNull();
    expect(() => latticeFileFormat('step')).toThrow('format must be one of prm, su2, plot3d, vts, vtk (got "step")');
  });
});
