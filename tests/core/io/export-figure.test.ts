/** Figure exports: Gnuplot data/script structure, TikZ and SVG text (run through the real tools in tests/exports). */
import { describe, expect, it } from 'vitest';
import {
  createLattice,
  exportGnuplot,
  exportSvgFigure,
  exportTikz,
  figureFromLattice,
  gnuplotData,
  gridCounts,
} from '../../../src/core';
import { gridLines, niceTicks } from '../../../src/core/io/export-figure';
import { gnuplotString } from '../../../src/core/io/export-gnuplot';
import { escapeXml } from '../../../src/core/io/export-svg';
import { fig33, move } from '../../exports/scenes';

const fig = () => {
  const lat = fig33();
  return figureFromLattice(lat, gridCounts(lat, 4));
};

describe('figure data', () => {
  it('gridLines: one polyline per row and per column (3D: along every axis)', () => {
    expect(gridLines([2, 3])).toEqual([[0, 1, 2], [3, 4, 5], [0, 3], [1, 4], [2, 5]]);
    expect(gridLines([2, 2, 2]).length).toBe(12);
    expect(gridLines([1, 3])).toEqual([[0, 1, 2]]);
    expect(gridLines([1, 1])).toEqual([]);
  });
  it('niceTicks: steps of 1, 2 or 5 × 10^k', () => {
    expect(niceTicks(-0.1, 3.2)).toEqual([0, 1, 2, 3]);
    expect(niceTicks(0, 11)).toEqual([0, 2, 4, 6, 8, 10]);
    expect(niceTicks(0.1, 0.35)).toEqual([0.1, 0.15, 0.2, 0.25, 0.3, 0.35]);
  });
  it('validates the shapes', () => {
    const f = fig();
    expect(() => exportSvgFigure({ ...f, surface: Array.from(f.surface).slice(0, 10) })).toThrow(/figure.surface must have 338 numbers/);
    expect(() => exportTikz({ ...f, control: [...Array.from(f.control).slice(1), NaN] })).toThrow(/figure.control\[31\] must be finite/);
  });
});

describe('gnuplot', () => {
  it('data: tab-separated blocks, one blank line between scans, two between blocks', () => {
    const f = fig();
    const data = gnuplotData(f);
    const blocks = data.trimEnd().split('\n\n\n');
    expect(blocks.map((b) => b.split('\n')[0])).toEqual([
      '# index 0: undeformed lattice (x y)',
      '# index 1: surface (x y)',
      '# index 2: control polygon (x y)',
      '# index 3: control points (x y)',
      '# index 4: control displacements (x y dx dy)',
    ]);
    const scans = (b: string) => b.split('\n').slice(1).join('\n').split('\n\n');
    expect(scans(blocks[1]).length).toBe(26);
    expect(scans(blocks[1]).every((s) => s.split('\n').length === 13)).toBe(true);
    expect(scans(blocks[0])[0]).toBe('0\t0\n0\t1\n0\t2\n0\t3');
    expect(blocks[4].split('\n')[1]).toBe('1\t1\t0.3\t0.4');
    expect(data).not.toMatch(/\n\n\n\n/);
  });
  it('script: self-contained datablocks, no terminal unless asked, equal scale, grid', () => {
    const { script, data } = exportGnuplot(fig());
    expect(data).toBeUndefined();
    expect(script).not.toMatch(/^set (terminal|output)/m);
    for (const s of ['reset', '$surface << EOD', 'set size ratio -1', 'set grid', 'EOD']) expect(script.split('\n')).toContain(s);
    expect(script).toMatch(/^plot \$undeformed with lines .*title 'undeformed lattice', \\$/m);
    expect(script).toMatch(/\$moves using 1:2:3:4 with vectors nohead/);
    const png = exportGnuplot(fig(), { terminal: 'pngcairo', output: "it's.png" }).script;
    expect(png).toMatch(/^set terminal pngcairo size 800,600 background rgb 'white'\nset output 'it''s.png'$/m);
    expect(png.trimEnd().split('\n').at(-1)).toBe('unset output');
    expect(exportGnuplot(fig(), { terminal: 'wxt', width: 600, height: 400 }).script).toMatch(/^set terminal wxt size 600,400 persist$/m);
  });
  it('file mode reads the data file by index; no displacement block when nothing moved', () => {
    const lat = createLattice({ size: [3, 3], degree: 2 });
    const { script, data } = exportGnuplot(figureFromLattice(lat, [5, 5]), { inline: false, dataFile: 'my data.dat' });
    expect(data?.trimEnd().split('\n\n\n').length).toBe(4);
    expect(script).toMatch(/'my data.dat' index 1 with lines/);
    expect(script).not.toMatch(/vectors|<< EOD/);
  });
  it('3D: splot with equal axes and 6-column vectors', () => {
    const lat = move(createLattice({ size: [3, 3, 3], degree: 2 }), [1, 1, 1], [0.2, 0.1, 0.3]);
    const { script } = exportGnuplot(figureFromLattice(lat, [4, 4, 4]));
    expect(script).toMatch(/^splot /m);
    expect(script).toMatch(/set view equal xyz/);
    expect(script).toMatch(/using 1:2:3:4:5:6 with vectors/);
    expect(script).toMatch(/# index 0: undeformed lattice \(x y z\)/);
  });
  it('user text: a quoted, single-line, noenhanced title', () => {
    expect(gnuplotString("it's\na_b^c")).toBe("'it''s a_b^c'");
    const { script } = exportGnuplot(fig(), { title: "Fig. 3.3 it's\n{x}" });
    expect(script).toMatch(/^set title 'Fig. 3.3 it''s \{x\}' noenhanced$/m);
    expect(script).toMatch(/^# Fig. 3.3 it's \{x\}$/m);
  });
});

describe('TikZ and SVG', () => {
  it('TikZ: scaled picture, one \\draw per grid line, dashed displacements, points, escaped title', () => {
    const t = exportTikz(fig(), { title: 'Obr. 3.3 & 50% $' });
    const lines = t.trimEnd().split('\n');
    expect(lines[1]).toBe('\\begin{tikzpicture}[x=2.667cm, y=2.667cm]');
    expect(lines.filter((l) => l.startsWith('\\draw[ffdsurface')).length).toBe(26);
    expect(lines.filter((l) => l.startsWith('\\draw[ffdcontrol, dashed')).length).toBe(1);
    expect(t).toMatch(/\\filldraw\[fill=white, draw=ffdcontrol, line width=0.6pt\] \(0,0\) circle\[radius=1.6pt\]/);
    expect(t).toMatch(/\{Obr\. 3\.3 \\& 50\\% \\\$\}/);
    expect(lines.at(-1)).toBe('\\end{tikzpicture}');
    const lat = createLattice({ size: [2, 2, 2], degree: 1 });
    expect(() => exportTikz(figureFromLattice(lat, [2, 2, 2]))).toThrow(/2D figures only/);
  });
  it('TikZ refuses coordinates TeX cannot hold', () => {
    const lat = createLattice({ size: [2, 2], degree: 1, frame: { origin: [1e5, 0], axes: [[1, 0], [0, 1]] } });
    expect(() => exportTikz(figureFromLattice(lat, [2, 2]))).toThrow(/must be within 500 cm/);
  });
  it('SVG: a standalone document with inline styles and the page classes', () => {
    const s = exportSvgFigure(fig(), { title: 'a < b & "c"' });
    expect(s.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="800" height="600"')).toBe(true);
    expect(s).toMatch(/<title>a &#60; b &#38; &#34;c&#34;<\/title>/);
    for (const cls of ['undeformed-grid', 'surface-grid', 'control-polygon']) expect(s).toMatch(new RegExp(`<path class="${cls}" fill="none" stroke="#[0-9a-f]{6}"`));
    expect((s.match(/<circle /g) ?? []).length).toBe(16);
    expect((s.match(/<line /g) ?? []).length).toBe(1);
    expect(s).toMatch(/<title>\[1;1\] at \(1\.3, 1\.4\)<\/title>/);
    expect(s.trimEnd().endsWith('</svg>')).toBe(true);
    expect(escapeXml("'")).toBe('&#39;');
  });
});
