/** The export formats as data (src/core/io/formats.ts): one entry per format, the lists the exporters use, the bundle's file names. */
import { describe, expect, it } from 'vitest';
import {
  bundleFileNames,
  createLattice,
  cylinder,
  DECIMAL_COMMA_FORMATS,
  exportBundle,
  exportFileName,
  exportFormat,
  exportMesh,
  EXPORT_FORMATS,
  FIGURE_FORMATS,
  formatIds,
  MESH_FORMATS,
  parseObj,
  parseStl,
  VALUE_FORMATS,
} from '../../../src/core';

describe('EXPORT_FORMATS', () => {
  it('each id once; labels and descriptions non-empty; extensions and MIME types well formed', () => {
    const ids = EXPORT_FORMATS.map((f) => f.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const f of EXPORT_FORMATS) {
      expect(f.label.trim(), f.id).not.toBe('');
      expect(f.description.trim(), f.id).not.toBe('');
      expect(f.extension, f.id).toMatch(/^\.[a-z0-9]+$/);
      expect(f.mime, f.id).toMatch(/^(text|application|image|model)\/[a-z0-9.+-]+$/);
      expect(new Set(f.options).size, f.id).toBe(f.options.length);
    }
  });
  it('the kinds hold the lists the exporters validate against, in table order', () => {
    expect(VALUE_FORMATS).toEqual(['csv', 'text', 'table', 'latex', 'latex-tabular', 'latex-booktabs', 'pmatrix', 'bmatrix', 'matlab']);
    expect(DECIMAL_COMMA_FORMATS).toEqual(['text', 'table', 'latex', 'latex-tabular', 'latex-booktabs', 'pmatrix', 'bmatrix']);
    expect(FIGURE_FORMATS).toEqual(['gnuplot', 'tikz', 'svg']);
    expect(MESH_FORMATS).toEqual(['obj', 'stl', 'stl-ascii']);
    expect(formatIds(['values'], 'label')).toEqual(['latex', 'latex-tabular', 'latex-booktabs']);
    expect(EXPORT_FORMATS.filter((f) => f.binary).map((f) => f.id)).toEqual(['stl', 'png']);
    expect(formatIds(['image'])).toEqual(['png']);
  });
  it('the formats the page offers today are all listed: the file panel, the 3D downloads, the scene', () => {
    for (const id of ['latex', 'csv', 'matlab', 'gnuplot', 'tikz', 'svg', 'scene', 'obj', 'stl', 'stl-ascii']) expect(() => exportFormat(id)).not.toThrow();
    expect(exportFormat('scene').mime).toBe('application/json');
    expect(exportFormat('svg').mime).toBe('image/svg+xml');
    expect(exportFormat('png').mime).toBe('image/png');
    expect(exportFileName('ffd-basis', 'png')).toBe('ffd-basis.png');
  });
  it('exportFormat refuses an unknown id naming every id', () => {
    expect(() => exportFormat('xml')).toThrow(`format must be one of ${EXPORT_FORMATS.map((f) => f.id).join(', ')} (got "xml")`);
  });
  it('export all names its files by the table, and writes exactly those', () => {
    expect(bundleFileNames(2)).toEqual([
      'surface.csv', 'surface.txt', 'surface.m', 'table.tex', 'table-tabular.tex', 'table-booktabs.tex',
      'control.csv', 'control.m', 'control.tex', 'figure.gp', 'figure.dat', 'figure.tex', 'figure.svg',
    ]);
    expect(bundleFileNames(3)).toEqual(bundleFileNames(2).filter((n) => n !== 'figure.tex' && n !== 'figure.svg'));
    expect(exportBundle(createLattice({ size: [3, 3] }), [3, 3]).map((f) => f.name)).toEqual(bundleFileNames(2));
    expect(exportFileName('figure', 'gnuplot-data')).toBe('figure.dat');
  });
  it('exportMesh writes each mesh format, and the files read back', () => {
    const mesh = cylinder(0.25, 2, 6, 4);
    for (const id of MESH_FORMATS) {
      const data = exportMesh(mesh, id, 'a comment');
      expect(data instanceof Uint8Array, id).toBe(exportFormat(id).binary);
      const back = id === 'obj' ? parseObj(data as string) : parseStl(typeof data === 'string' ? new TextEncoder().encode(data) : data);
      expect(back.indices.length, id).toBe(mesh.indices.length);
    }
    expect(exportMesh(mesh, 'obj', 'a comment')).toMatch(/^# a comment\n/);
  });
});
