/**
 * Every exported LaTeX fragment compiles with the real pdflatex inside a minimal document that loads only the
 * packages the fragment says it needs (-interaction=nonstopmode -halt-on-error), with no warning, no missing
 * glyph and — for the tables, matrices and figures that fit the page — no overfull box. The document sets
 * \parindent to 0 (a fragment is not a paragraph of text); a fragment with a \label is compiled twice, as LaTeX
 * asks on the first run ("Label(s) may have changed").
 */
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import {
  createLattice,
  evaluateGrid,
  exportDisplacementTableLatex,
  exportMatrixLatex,
  exportTikz,
  figureFromLattice,
  gridCounts,
  type LatexTableStyle,
} from '../../src/core';
import { ffd } from '../util/ffd';
import { fig33, fig38, move, thesisDisplacements } from './scenes';
import { describeWithTool, latexCompiler } from './tools';


// Real programs and CLI child processes: seconds, not milliseconds, on a busy machine.
vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-latex-'));
/** Every character escapeLatex must handle, Czech accents and a would-be command. */
const NASTY = 'Posunutí bodů: 50% & $x_1$ #2 {a} ~b^c \\end{document} <x> |y|';
const PACKAGES: Record<LatexTableStyle, string[]> = { thesis: ['amsmath'], tabular: [], booktabs: ['booktabs'] };

describeWithTool('pdflatex compiles the exported LaTeX', 'pdflatex', ['--version'], (tool) => {
  const compile = latexCompiler(tool, tmp);

  for (const style of ['thesis', 'tabular', 'booktabs'] as LatexTableStyle[])
    for (const decimal of ['.', ','] as const)
      it(`thesis table 3.1 as ${style}, decimal '${decimal}' (needs: ${PACKAGES[style].join(', ') || 'nothing'})`, () => {
        const { counts, values } = thesisDisplacements('deboor');
        compile(exportDisplacementTableLatex(values, counts, 2, { style, decimal }), PACKAGES[style]);
      });

  it('caption and label with every special character, Czech accents (tabular, booktabs, thesis equation)', () => {
    const { counts, values } = thesisDisplacements('bernstein');
    const frag = (['thesis', 'tabular', 'booktabs'] as LatexTableStyle[])
      .map((style) => exportDisplacementTableLatex(values, counts, 2, { style, caption: NASTY, label: `tab:thesis-${style}`, comment: NASTY }))
      .join('\n');
    compile(frag, ['booktabs']);
  });

  it('3D tables in all three forms; 3 decimals with a comma', () => {
    const lat = move(createLattice({ size: [3, 3, 3], degree: 2 }), [1, 1, 1], [0.3, -0.2, 0.45]);
    const counts = [3, 2, 4];
    const values = evaluateGrid(lat, counts, { output: 'displacement' });
    const frag = (['thesis', 'tabular', 'booktabs'] as LatexTableStyle[])
      .map((style) => exportDisplacementTableLatex(values, counts, 3, { style, digits: 3, decimal: ',' }))
      .join('\n');
    compile(frag, ['amsmath', 'booktabs']);
  });

  it('a wide table (density 4: 13 columns) compiles; it is wider than the text, as LaTeX reports', () => {
    const { counts, values } = thesisDisplacements('fast', 4);
    const log = compile(exportDisplacementTableLatex(values, counts, 2, { style: 'booktabs' }), ['booktabs'], { overfull: false });
    console.log(`[exports] 13-column table: ${/Overfull \\hbox/.test(log) ? 'overfull (expected: wider than an article text block)' : 'fits'}`);
  });

  it('control points as pmatrix and bmatrix, rows and columns (16 > MaxMatrixCols), full precision, a text name', () => {
    const lat = fig33();
    const pts = Array.from(lat.base).map((v, i) => v + lat.displacements[i]);
    const frag = [
      exportMatrixLatex(pts, 2, { env: 'pmatrix', name: NASTY.slice(0, 20) }),
      exportMatrixLatex(pts, 2, { env: 'bmatrix', layout: 'columns', decimal: ',', digits: 1, name: 'P' }),
      exportMatrixLatex([1.5e-7, -2.25e21, 1 / 3, -0], 2, { digits: null, name: 'Q1' }),
    ].join('\n');
    compile(frag, ['amsmath']);
  });

  it('TikZ figures: fig. 3.3 with an escaped title, fig. 3.8', () => {
    const f33 = figureFromLattice(fig33(), gridCounts(fig33(), 4));
    const f38 = figureFromLattice(fig38(), gridCounts(fig38(), 4));
    compile([exportTikz(f33, { title: NASTY }), '', exportTikz(f38, { width: 10, height: 10 })].join('\n'), ['tikz']);
  });

  it('the .tex files of ffd export all --out DIR, \\input into one document', () => {
    const dir = join(tmp, 'all');
    const r = ffd(['export', 'all', '--out', dir, '--move', '1,1=0.9,0.6', '--decimal', 'comma', '--title', NASTY, '--label', 'tab:3.1']);
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    const tex = ['table.tex', 'table-tabular.tex', 'table-booktabs.tex', 'control.tex', 'figure.tex'];
    for (const f of tex) expect(r.out.split('\n')).toContain(join(dir, f));
    compile(tex.map((f) => `\\input{${join(dir, f)}}`).join('\n'), ['amsmath', 'booktabs', 'tikz']);
  });

  it('ffd --lang cs: the .tex files of export all (decimal comma by default) and the TikZ figure (comma tick labels) compile', () => {
    const dir = join(tmp, 'all-cs');
    const r = ffd(['--lang', 'cs', 'export', 'all', '--out', dir, '--move', '1,1=0.9,0.6', '--title', 'Tabulka 3.1: posunutí bodů plochy']);
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    const tex = ['table.tex', 'table-tabular.tex', 'table-booktabs.tex', 'control.tex', 'figure.tex'];
    compile(tex.map((f) => `\\input{${join(dir, f)}}`).join('\n'), ['amsmath', 'booktabs', 'tikz']);
    const tikz = ffd(['--lang', 'cs', 'eval', '--size', '3x3', '--move', '1,1=0.3,0.4', '--density', '4', '--format', 'tikz']);
    expect(tikz.out).toMatch(/\{0,5\};$/m);
    compile(tikz.out, ['tikz']);
  });
  it('ffd eval --format latex|latex-tabular|latex-booktabs|pmatrix|bmatrix and ffd export control', () => {
    const frags = [
      ['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'latex', '--decimal', 'comma'],
      ['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'latex-tabular', '--title', NASTY],
      ['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'latex-booktabs', '--label', 'tab:x'],
      ['eval', '--density', '1', '--format', 'pmatrix'],
      ['export', 'control', '--move', '1,1=0.9,0.6', '--format', 'bmatrix', '--output', 'displacements', '--name', 'ΔP & co'],
    ].map((args) => {
      const r = ffd(args);
      expect(r.err, args.join(' ')).toBe('');
      return r.out;
    });
    compile(frags.join('\n'), ['amsmath', 'booktabs']);
  });
});
