/**
 * The Theory figures in Czech: legends, axis titles and labels from the Czech catalogue, numbers with the decimal
 * comma, and the TikZ export of such a figure (diacritics, "0,5") compiles with pdflatex.
 */
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, expect, it, vi } from 'vitest';
import { setLanguage } from '../../../src/i18n';
import { BASIS_FIGURE, basisState, drawBasis } from '../../../src/ui/teaching/basis';
import { drawOneToOne, oneToOneFigure, oneToOneLattice } from '../../../src/ui/teaching/onetoone';
import { Sketch } from '../../../src/ui/teaching/sketch';
import { describeWithTool, latexCompiler } from '../../exports/tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-theory-cs-'));

beforeAll(() => setLanguage('cs'));
afterAll(() => setLanguage('en'));

function basisSketch(): Sketch {
  const s = basisState(new URLSearchParams(''));
  const sketch = new Sketch(BASIS_FIGURE);
  drawBasis(sketch, s.knots, s.k);
  sketch.finish();
  return sketch;
}

function texts(sketch: Sketch): string[] {
  return sketch.nodes.filter((n) => n.tag === 'text').map((n) => n.text ?? '');
}

it('the basis figure speaks Czech: its name, the legend and the ticks with the decimal comma', () => {
  const sketch = basisSketch();
  expect(sketch.label).toBe('B-spline bázové funkce');
  expect(texts(sketch)).toContain('definiční obor');
  expect(texts(sketch)).toContain('0,5');
  expect(texts(sketch)).not.toContain('0.5');
  expect(texts(sketch)).not.toContain('domain');
});

it('the one-to-one figure prints the 0.48 h bound with the decimal comma', () => {
  const { lat, H } = oneToOneLattice(new URLSearchParams(''));
  const sketch = new Sketch(oneToOneFigure(lat, H));
  drawOneToOne(sketch, lat, H);
  sketch.finish();
  expect(texts(sketch)).toContain('čtverec 0,48 h');
  expect(sketch.label).toBe('Deformovaná mřížka s mapou det J');
});

describeWithTool('pdflatex compiles a Czech Theory figure exported as TikZ', 'pdflatex', ['--version'], (tool) => {
  it('the basis figure in Czech (diacritics, decimal commas)', () => {
    const tikz = basisSketch().toTikz();
    expect(tikz).toContain('definiční obor');
    latexCompiler(tool, tmp)(tikz, ['tikz']);
  });
});
