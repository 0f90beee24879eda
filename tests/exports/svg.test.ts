/** The SVG figure is a document a real SVG renderer (librsvg's rsvg-convert) reads and draws at its size. */
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import { exportSvgFigure, figureFromLattice, gridCounts } from '../../src/core';
import { ffd } from '../util/ffd';
import { fig33, fig38 } from './scenes';
import { describeWithTool, renderSvg } from './tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-svg-'));

describeWithTool('rsvg-convert renders the SVG figure', 'rsvg-convert', ['--version'], (tool) => {
  const render = (svg: string, name: string) => renderSvg(tool, tmp, svg, name);
  it('fig. 3.3 with a title full of markup characters, fig. 3.8 at another size', () => {
    const f33 = figureFromLattice(fig33(), gridCounts(fig33(), 4));
    expect(render(exportSvgFigure(f33, { title: `a < b & "c" 'd' </svg> ]]> \u0007` }), 'fig33')).toEqual([800, 600]);
    const f38 = figureFromLattice(fig38(), gridCounts(fig38(), 4));
    expect(render(exportSvgFigure(f38, { width: 640, height: 720, background: 'none' }), 'fig38')).toEqual([640, 720]);
  });
  it('Czech words and the decimal comma change the tooltips and tick labels only; librsvg draws it', () => {
    const fig = figureFromLattice(fig33(), gridCounts(fig33(), 4));
    const en = exportSvgFigure(fig);
    const cs = exportSvgFigure(fig, { labels: { pointAt: '{index} v bodě [{x}; {y}]' }, decimal: ',' });
    expect(cs).toContain('<title>[1;1] v bodě [1,3; 1,4]</title>');
    expect(en).toContain('<title>[1;1] at (1.3, 1.4)</title>');
    const geometry = (svg: string) => svg.replace(/<title>[^<]*<\/title>|>[^<]*<\/text>/g, '');
    expect(geometry(cs)).toBe(geometry(en));
    expect(render(cs, 'fig33-cs')).toEqual([800, 600]);
  });
  it('ffd --lang cs eval --format svg: Czech tooltips with decimal commas, drawn by librsvg', () => {
    const r = ffd(['--lang', 'cs', 'eval', '--move', '1,1=0.3,0.4', '--density', '4', '--format', 'svg', '--title', 'Obr. 3.3: plocha']);
    expect(r.err).toBe('');
    expect(r.out).toContain('<title>[1;1] v bodě [1,3; 1,4]</title>');
    expect(render(r.out, 'cli-cs')).toEqual([800, 600]);
  });
  it('ffd eval --format svg', () => {
    const r = ffd(['eval', '--move', '1,1=0.3,0.4', '--density', '4', '--format', 'svg', '--title', 'Obr. 3.3']);
    expect(r.err).toBe('');
    expect(render(r.out, 'cli')).toEqual([800, 600]);
  });
});
