/** LaTeX exports: the thesis's table form, tabular/booktabs, matrices, numbers, escaping (compiled for real in tests/exports). */
import { describe, expect, it } from 'vitest';
import {
  controlIndex,
  createLattice,
  escapeLatex,
  evaluateGrid,
  exportDisplacementTableLatex,
  exportMatrixLatex,
  latexLabel,
  latexNumber,
  latexTabularLines,
} from '../../../src/core';
import { thesisDisplacements } from '../../exports/scenes';

/** Thesis table 3.1 with the tie cells (3,4) and (4,3) printed 0.08 (docs/thesis.md#the-tie-cell), as "dx;dy" rows. */
const TABLE_3_1 = [
  '0;0 0;0 0;0 0;0 0;0 0;0 0;0',
  '0;0 0.11;0.07 0.14;0.09 0.12;0.08 0.07;0.05 0.02;0.01 0;0',
  '0;0 0.14;0.09 0.18;0.12 0.15;0.1 0.09;0.06 0.03;0.02 0;0',
  '0;0 0.12;0.08 0.15;0.1 0.13;0.08 0.08;0.05 0.02;0.02 0;0',
  '0;0 0.07;0.05 0.09;0.06 0.08;0.05 0.04;0.03 0.01;0.01 0;0',
  '0;0 0.02;0.01 0.03;0.02 0.02;0.02 0.01;0.01 0;0 0;0',
  '0;0 0;0 0;0 0;0 0;0 0;0 0;0',
];

describe('escapeLatex', () => {
  it('escapes & % $ # _ { } ~ ^ \\ and < > |', () => {
    expect(escapeLatex('a&b%c$d#e_f{g}h~i^j\\k<l>m|n')).toBe(
      'a\\&b\\%c\\$d\\#e\\_f\\{g\\}h\\textasciitilde{}i\\textasciicircum{}j\\textbackslash{}k\\textless{}l\\textgreater{}m\\textbar{}n',
    );
  });
  it('turns line breaks and control characters into spaces, keeps other Unicode', () => {
    expect(escapeLatex('Posuny\n\nbodů\tplochy\r')).toBe('Posuny bodů plochy');
    expect(escapeLatex('\\end{document}')).toBe('\\textbackslash{}end\\{document\\}');
  });
  it('Greek letters and common math signs become \\ensuremath', () => {
    expect(escapeLatex('ΔP ≤ 0.48 × h, α')).toBe('\\ensuremath{\\Delta}P \\ensuremath{\\le} 0.48 \\ensuremath{\\times} h, \\ensuremath{\\alpha}');
    expect(escapeLatex('ΑΒ\u03a2ω')).toBe('AB\u03a2\\ensuremath{\\omega}');
  });
});

describe('escapeLatex: super- and subscript digits', () => {
  it('become math (pdflatex knows only ¹ ² ³ of them), other text unchanged', () => {
    expect(escapeLatex('C⁰ C⁻¹ C⁴ x₁₂ s¹')).toBe('C\\ensuremath{^{0}} C\\ensuremath{^{-}}¹ C\\ensuremath{^{4}} x\\ensuremath{_{1}}\\ensuremath{_{2}} s¹');
  });
});

describe('latexLabel', () => {
  it('sets runs of _x and ^x scripts in math mode, the rest as escaped text', () => {
    expect(latexLabel('P_i^r')).toBe('P$_{i}^{r}$');
    expect(latexLabel('P5^3')).toBe('P5$^{3}$');
    expect(latexLabel('10^-2 ms')).toBe('10$^{-2}$ ms');
    expect(latexLabel('C^{k-s}, N_{i,p}')).toBe('C$^{k-s}$, N$_{i,p}$');
    expect(latexLabel('Bernstein B_i^3(t), t ∈ [0,1]: 50% & more')).toBe('Bernstein B$_{i}^{3}$(t), t \\ensuremath{\\in} [0,1]: 50\\% \\& more');
  });
  it('a lone ^ or _ and plain text are escapeLatex', () => {
    expect(latexLabel('a ^ b _')).toBe(escapeLatex('a ^ b _'));
    expect(latexLabel('(P0+4P1+P2)/6')).toBe('(P0+4P1+P2)/6');
    expect(latexLabel('two\nlines')).toBe('two lines');
  });
});

describe('latexTabularLines', () => {
  it('booktabs rules, a header, a mid rule between groups, no float without caption or label', () => {
    expect(latexTabularLines({ columns: 'rr', rules: 'booktabs', header: ['a', 'b'], rows: [['1', '2'], null, ['3', '4']] })).toEqual([
      '\\begin{tabular}{rr}', '\\toprule', 'a & b \\\\', '\\midrule', '1 & 2 \\\\', '\\midrule', '3 & 4 \\\\', '\\bottomrule', '\\end{tabular}',
    ]);
  });
  it('\\hline rules; caption (escaped) and label make a table float; the label is validated', () => {
    expect(latexTabularLines({ columns: 'c', rules: 'hline', rows: [['x']], caption: '50%', label: 'tab:x' })).toEqual([
      '\\begin{table}[htbp]', '\\centering', '\\caption{50\\%}', '\\label{tab:x}', '\\begin{tabular}{c}', '\\hline', 'x \\\\', '\\hline', '\\end{tabular}', '\\end{table}',
    ]);
    expect(() => latexTabularLines({ columns: 'c', rules: 'hline', rows: [], label: 'a b' })).toThrow(/label must be a LaTeX label key/);
  });
});

describe('latexNumber', () => {
  it('writes a decimal comma as {,} (no math-mode space) and rounds ties half away from zero', () => {
    expect(latexNumber(0.125, { digits: 2, decimal: ',' })).toBe('0{,}13');
    expect(latexNumber(-0.125, { digits: 2 })).toBe('-0.13');
    expect(latexNumber(0.1, { digits: 3, trim: true })).toBe('0.1');
    expect(latexNumber(-1e-9, { digits: 2, trim: true })).toBe('0');
  });
  it('full precision: exponents become \\cdot 10^{e}', () => {
    expect(latexNumber(1.5e-7)).toBe('1.5\\cdot 10^{-7}');
    expect(latexNumber(1.5e-7, { decimal: ',' })).toBe('1{,}5\\cdot 10^{-7}');
    expect(latexNumber(1e21)).toBe('1\\cdot 10^{21}');
    expect(latexNumber(0.1 + 0.2)).toBe('0.30000000000000004');
  });
});

describe('exportDisplacementTableLatex', () => {
  it('thesis form: equation*, array{ccccccc}, cells dx;dy, rows ended by \\\\ — table 3.1 for every method', () => {
    const outs = (['deboor', 'bernstein', 'fast', 'pointwise'] as const).map((m) => {
      const { counts, values } = thesisDisplacements(m);
      return exportDisplacementTableLatex(values, counts, 2);
    });
    for (const t of outs) expect(t).toBe(outs[0]);
    const lines = outs[0].trimEnd().split('\n');
    expect(lines[0]).toBe('\\begin{equation*}');
    expect(lines[1]).toBe('\\begin{array}{ccccccc}');
    expect(lines.slice(2, 9)).toEqual(TABLE_3_1.map((r, k) => r.split(' ').join(' & ') + (k < 6 ? ' \\\\' : '')));
    expect(lines.slice(9)).toEqual(['\\end{array}', '\\end{equation*}']);
  });
  it('decimal comma as {,}, a chosen precision, a numbered equation with a label', () => {
    const { counts, values } = thesisDisplacements();
    const t = exportDisplacementTableLatex(values, counts, 2, { decimal: ',', digits: 3, label: 'eq:tab31', comment: 'table 3.1' });
    const lines = t.trimEnd().split('\n');
    expect(lines.slice(0, 4)).toEqual(['% table 3.1', '\\begin{equation}', '\\label{eq:tab31}', '\\begin{array}{ccccccc}']);
    expect(lines[5].split(' & ')[1]).toBe('0{,}109;0{,}072');
    expect(lines[7].split(' & ')[4]).toBe('0{,}075;0{,}05'); // the exact tie is 0.075 at 3 decimals
    expect(t).not.toMatch(/\d,\d/);
    expect(lines.at(-1)).toBe('\\end{equation}');
  });
  it('tabular and booktabs forms: index headers, rules, caption escaped, math-mode cells', () => {
    const { counts, values } = thesisDisplacements();
    const tab = exportDisplacementTableLatex(values, counts, 2, { style: 'tabular' }).trimEnd().split('\n');
    expect(tab[0]).toBe('\\begin{tabular}{r|ccccccc}');
    expect(tab[1]).toBe('\\hline');
    expect(tab[2]).toBe('$a \\backslash b$ & 0 & 1 & 2 & 3 & 4 & 5 & 6 \\\\');
    expect(tab[5]).toBe('1 & $0;0$ & $0.11;0.07$ & $0.14;0.09$ & $0.12;0.08$ & $0.07;0.05$ & $0.02;0.01$ & $0;0$ \\\\');
    expect(tab.slice(-2)).toEqual(['\\hline', '\\end{tabular}']);
    const bt = exportDisplacementTableLatex(values, counts, 2, { style: 'booktabs', caption: 'Posuny 50% & $x_1$', label: 'tab:3.1' });
    const b = bt.trimEnd().split('\n');
    expect(b.slice(0, 7)).toEqual([
      '\\begin{table}[htbp]',
      '\\centering',
      '\\caption{Posuny 50\\% \\& \\$x\\_1\\$}',
      '\\label{tab:3.1}',
      '\\begin{tabular}{@{}rccccccc@{}}',
      '\\toprule',
      '$a \\backslash b$ & 0 & 1 & 2 & 3 & 4 & 5 & 6 \\\\',
    ]);
    expect(b[7]).toBe('\\midrule');
    expect(b.slice(-3)).toEqual(['\\bottomrule', '\\end{tabular}', '\\end{table}']);
    const plain = exportDisplacementTableLatex(values, counts, 2, { style: 'booktabs', headers: false });
    expect(plain.split('\n')[0]).toBe('\\begin{tabular}{@{}ccccccc@{}}');
  });
  it('3D: one row per (a, b), the a-blocks separated by a rule', () => {
    const lat = createLattice({ size: [2, 2, 2], degree: 1 });
    lat.displacements[controlIndex(lat, 1, 1, 1) * 3 + 2] = 1;
    const counts = [2, 3, 2];
    const values = evaluateGrid(lat, counts, { output: 'displacement' });
    const t = exportDisplacementTableLatex(values, counts, 3).trimEnd().split('\n');
    expect(t[1]).toBe('\\begin{array}{cc}');
    expect(t.slice(2, 8)).toEqual([
      '0;0;0 & 0;0;0 \\\\',
      '0;0;0 & 0;0;0 \\\\',
      '0;0;0 & 0;0;0 \\\\ \\hline',
      '0;0;0 & 0;0;0 \\\\',
      '0;0;0 & 0;0;0.5 \\\\',
      '0;0;0 & 0;0;1',
    ]);
    const bt = exportDisplacementTableLatex(values, counts, 3, { style: 'booktabs' }).trimEnd().split('\n');
    expect(bt[2]).toBe('$a,b \\backslash c$ & 0 & 1 \\\\');
    expect(bt.filter((l) => l === '\\midrule').length).toBe(2);
    expect(bt).toContain('1,2 & $0;0;0$ & $0;0;1$ \\\\');
  });
  it('validates at the boundary', () => {
    const { counts, values } = thesisDisplacements();
    expect(() => exportDisplacementTableLatex(values, counts, 2, { label: 'a b' })).toThrow(/label must be a LaTeX label key/);
    expect(() => exportDisplacementTableLatex(values, counts, 2, { digits: 18 })).toThrow(/digits must be an integer from 0 to 17/);
    expect(() => exportDisplacementTableLatex(values, [7, 6], 2)).toThrow(/values must have 84 numbers/);
    expect(() => exportDisplacementTableLatex(values, counts, 2, { style: 'fancy' as never })).toThrow(/style must be one of thesis, tabular, booktabs/);
    expect(() => exportDisplacementTableLatex(values, counts, 2, { decimal: ';' as never })).toThrow(/decimal must be/);
  });
});

describe('exportMatrixLatex', () => {
  const pts = [0, 0, 1.25, -0.5, 2, 1 / 3];
  it('pmatrix, one point per row, 4 decimals by default, a math name', () => {
    expect(exportMatrixLatex(pts, 2, { name: 'P' })).toBe(
      ['\\begin{equation*}', 'P = \\begin{pmatrix}', '0 & 0 \\\\', '1.25 & -0.5 \\\\', '2 & 0.3333', '\\end{pmatrix}', '\\end{equation*}', ''].join('\n'),
    );
  });
  it('bmatrix, columns layout, decimal comma, a text name escaped', () => {
    const t = exportMatrixLatex(pts, 2, { env: 'bmatrix', layout: 'columns', decimal: ',', digits: 2, name: 'P_0 & co' });
    expect(t.split('\n').slice(1, 4)).toEqual(['\\text{P\\_0 \\& co} = \\begin{bmatrix}', '0 & 1{,}25 & 2 \\\\', '0 & -0{,}5 & 0{,}33']);
  });
  it('more than 10 columns raises amsmath MaxMatrixCols first', () => {
    const many = Array.from({ length: 32 }, (_, i) => i);
    const t = exportMatrixLatex(many, 2, { layout: 'columns' });
    expect(t.split('\n')[0]).toBe('\\setcounter{MaxMatrixCols}{16}');
    expect(exportMatrixLatex(many, 2)).not.toMatch(/MaxMatrixCols/);
  });
  it('validates', () => {
    expect(() => exportMatrixLatex([1, 2, 3], 2)).toThrow(/values must be a non-zero multiple of cols/);
    expect(() => exportMatrixLatex(pts, 2, { env: 'vmatrix' as never })).toThrow(/env must be one of pmatrix, bmatrix/);
  });
});
