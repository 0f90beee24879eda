/**
 * The page's export files (src/ui/editor/export/page-exports.ts) and the table the page shows (panels/table-panel.ts):
 * f64 numbers equal to the core evaluators even when the frame came from the GPU, the thesis's table cells, and
 * file names made safe.
 */
import { describe, expect, it } from 'vitest';
import { evaluateGrid, exportFormat, exportValues, parseGridCsv, surfaceValues, VALUE_FORMATS } from '../../src/core';
import { computeFrame, viewCounts } from '../../src/ui/editor/compute/frame-model';
import { figureFile, fileStem, tableFile } from '../../src/ui/editor/export/page-exports';
import { shownCells, shownTable } from '../../src/ui/editor/panels/table-panel';
import { presetById } from '../../src/ui/state/presets';
import { Store } from '../../src/ui/state/store';

function open(id: string): Store {
  const { lattice, name, view } = presetById(id)!.build();
  return new Store(lattice, name, view);
}
const frameOf = (s: Store) => computeFrame(s, viewCounts(s.lattice, s.view.density), false);

describe('fileStem', () => {
  it('keeps ASCII word characters, dots and dashes, lower case, at most 60', () => {
    expect(fileStem('Fig. 3.4 — plus [2;2] by (0.1, −0.2)')).toBe('fig.-3.4-plus-2-2-by-0.1-0.2');
    expect(fileStem('Bézier Křivka')).toBe('bezier-krivka');
    expect(fileStem(undefined)).toBe('ffd-lab-scene');
    expect(fileStem('???')).toBe('ffd-lab-scene');
    expect(fileStem('x'.repeat(100))).toHaveLength(60);
  });
});

describe('the displacement table', () => {
  it('shows the thesis table 3.1 (de Boor side) and 3.2 (Bernstein side), and the decimal comma', () => {
    const s = open('table-3-1');
    const f = frameOf(s);
    const left = shownCells(s, f);
    expect(left).toHaveLength(7);
    expect(left[1]).toEqual(['0;0', '0.11;0.07', '0.14;0.09', '0.12;0.08', '0.07;0.05', '0.02;0.01', '0;0']);
    s.setView((v) => (v.compare.table = 'right'));
    expect(shownTable(s, f)!.label).toBe(f.sides[1].label);
    s.setView((v) => (v.decimal = ','));
    expect(shownCells(s, f)[2][2]).toBe('0,18;0,12');
  });

  it('is empty without a surface, or when it is too large to show', () => {
    const s = open('fig-3-8');
    expect(shownCells(s, null)).toEqual([]);
    expect(shownTable(s, null)).toBeNull();
    const big = computeFrame(s, viewCounts(s.lattice, 8), false); // 73×89 > 41 per axis
    expect(shownTable(s, big)).not.toBeNull();
    expect(shownCells(s, big)).toEqual([]);
  });
});

describe('tableFile', () => {
  it('CSV: the ffd eval layout with the exact f64 grid of the side the table shows', () => {
    const s = open('table-3-1');
    const f = frameOf(s);
    const file = tableFile('csv', f, 0, s.name, '.')!;
    expect(file.filename).toBe('table-3.1-3.2-1-1-by-0.9-0.6-density-2-displacements.csv');
    expect(file.mime).toBe('text/csv');
    const back = parseGridCsv(file.text);
    expect(back.counts).toEqual([7, 7]);
    expect(Array.from(back.positions)).toEqual(Array.from(evaluateGrid(s.lattice, [7, 7], { method: 'deboor' })));
    expect(Array.from(back.displacements)).toEqual(Array.from(evaluateGrid(s.lattice, [7, 7], { method: 'deboor', output: 'displacement' })));
  });

  it('a grid drawn from the GPU (f32) is evaluated again on the CPU (f64) for the file', () => {
    const s = open('fig-3-8');
    const counts = [5, 6];
    const f32 = () => new Float32Array(60).fill(7); // what a GPU grid could hold: not the f64 numbers
    const f = computeFrame(s, counts, false, { surface: f32(), ghost: f32(), displacement: f32(), evalMs: 1, label: 'WebGPU (f32)', detail: '' });
    const file = tableFile('csv', f, 0, s.name, '.')!;
    expect(file.message).toMatch(/separable, CPU f64/);
    const back = parseGridCsv(file.text);
    expect(Array.from(back.positions)).toEqual(Array.from(evaluateGrid(s.lattice, counts, { method: 'fast' })));
  });

  it('LaTeX: the thesis form with the caption and the chosen decimal separator; Matlab: Posuny', () => {
    const s = open('table-3-1');
    const f = frameOf(s);
    const tex = tableFile('latex', f, 0, s.name, ',')!;
    expect(tex.filename.endsWith('-displacements.tex')).toBe(true);
    expect(tex.text).toContain('0{,}11;0{,}07');
    expect(tex.text).toContain('7x7 surface points');
    const m = tableFile('matlab', f, 0, s.name, '.')!;
    const rows = m.text.split('\n').filter((l) => !l.startsWith('%') && l.trim() !== '');
    expect(rows[0]).toBe('Posuny = [0 0');
    expect(rows).toHaveLength(49); // one row per sample, the closing bracket on the last
    expect(rows[8]).toBe(`${evaluateGrid(s.lattice, [7, 7], { method: 'deboor', output: 'displacement' })[16]} ${evaluateGrid(s.lattice, [7, 7], { method: 'deboor', output: 'displacement' })[17]}`);
  });

  it('every value format of the core table: its extension and type, the bytes of the CLI writer for the same grid', () => {
    const s = open('table-3-1');
    const f = frameOf(s);
    for (const id of VALUE_FORMATS) {
      const file = tableFile(id, f, 0, s.name, '.')!;
      const fmt = exportFormat(id);
      expect(file.filename.endsWith(`-displacements${fmt.extension}`), id).toBe(true);
      expect(file.mime, id).toBe(fmt.mime);
      expect(file.message, id).toContain(fmt.label);
      // What `ffd eval --method deboor --output displacements --format <id>` writes for this scene (titles aside).
      const cli = exportValues(surfaceValues(s.lattice, [7, 7], 'deboor'), { format: id, output: 'displacements', name: fmt.options.includes('name') ? 'Posuny' : undefined });
      const body = (t: string) => t.split('\n').filter((l) => !l.startsWith('%') && !l.includes('caption') && !l.startsWith('\\begin{table}') && !l.startsWith('\\end{table}') && !l.startsWith('\\centering'));
      expect(body(file.text), id).toEqual(body(cli));
    }
    const comma = tableFile('table', f, 0, s.name, ',')!;
    expect(comma.text.split('\n')[1]).toContain('0,11;0,07');
  });

  it('is null when there is nothing to export', () => {
    const s = open('fig-3-3');
    expect(tableFile('csv', null, 0, s.name, '.')).toBeNull();
    expect(figureFile('svg', null, s.name)).toBeNull();
  });
});

describe('figureFile', () => {
  it('writes the primary pane as Gnuplot, TikZ and SVG named after the scene', () => {
    const s = open('fig-3-3');
    const f = frameOf(s);
    const gp = figureFile('gnuplot', f, s.name)!;
    const tikz = figureFile('tikz', f, s.name)!;
    const svg = figureFile('svg', f, s.name)!;
    expect([gp.filename, tikz.filename, svg.filename]).toEqual(['fig.-3.3-1-1-by-0.3-0.4-figure.gp', 'fig.-3.3-1-1-by-0.3-0.4-figure.tex', 'fig.-3.3-1-1-by-0.3-0.4-figure.svg']);
    expect(svg.mime).toBe('image/svg+xml');
    expect(svg.text).toContain('<svg');
    expect(tikz.text).toContain('\\begin{tikzpicture}');
    expect(gp.text).toContain('plot');
  });
});
