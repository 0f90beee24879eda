/** CSV, Matlab and plain-text exports: formats, quoting, formula neutralisation, exact re-import. */
import { fc, test } from '@fast-check/vitest';
import { describe, expect, it } from 'vitest';
import {
  csvCell,
  evaluateGrid,
  exportCsv,
  exportGridCsv,
  exportMatlab,
  gridCounts,
  parseCsv,
  parseGridCsv,
  deformedControlPoints,
} from '../../../src/core';
import { exportGridTable, exportText } from '../../../src/core/io/export-text';
import { validateMatlabName } from '../../../src/core/io/export-matlab';
import { randomLattice } from '../../util/random-lattice';
import { thesisDisplacements } from '../../exports/scenes';

describe('CSV', () => {
  it('quotes text cells per RFC 4180 and neutralises formula starts; numbers stay numbers', () => {
    expect(csvCell('plain')).toBe('plain');
    expect(csvCell('a,b')).toBe('"a,b"');
    expect(csvCell('say "hi"')).toBe('"say ""hi"""');
    expect(csvCell('two\nlines')).toBe('"two\nlines"');
    for (const s of ['=1+1', '+1', '-1', '@SUM(A1)', '\tx', '\rx', '=HYPERLINK("http://x","y")'])
      expect(csvCell(s)).toBe(`"'${s.replace(/"/g, '""')}"`);
    expect(csvCell(-0.5)).toBe('-0.5');
    expect(csvCell(-0)).toBe('0');
    expect(csvCell(0.1 + 0.2)).toBe('0.30000000000000004');
    expect(() => csvCell(NaN)).toThrow(/csv cell must be a finite number/);
  });
  it('exportCsv: header row first, lines ended by \\n', () => {
    expect(exportCsv(['name', 'x'], [['=cmd', 1.5], ['a "b"', -2]])).toBe('name,x\n"\'=cmd",1.5\n"a ""b""",-2\n');
  });
  test.prop([fc.array(fc.array(fc.oneof(fc.string(), fc.double({ noNaN: true, noDefaultInfinity: true })), { minLength: 1, maxLength: 5 }), { minLength: 1, maxLength: 8 })], {
    seed: 6,
    numRuns: 200,
  })('parseCsv(exportCsv) returns every cell (text with the formula guard, numbers exactly)', (rows) => {
    const header = rows[0].map((_, k) => `c${k}`);
    const back = parseCsv(exportCsv(header, rows));
    expect(back[0]).toEqual(header);
    expect(back.length).toBe(rows.length + 1);
    rows.forEach((r, n) =>
      r.forEach((cell, k) => {
        const got = back[n + 1][k];
        if (typeof cell === 'number') expect(Number(got)).toBe(Object.is(cell, -0) ? 0 : cell);
        else expect(got).toBe(/^[=+\-@\t\r]/.test(cell) ? `'${cell}` : cell);
      }),
    );
  });
  it('parseCsv reads CRLF, empty cells and quoted line breaks; rejects broken quoting with the line', () => {
    expect(parseCsv('a,b\r\n1,\r\n"x\r\ny",""\r\n')).toEqual([['a', 'b'], ['1', ''], ['x\r\ny', '']]);
    expect(parseCsv('a,b')).toEqual([['a', 'b']]);
    expect(parseCsv('a,\n')).toEqual([['a', '']]);
    expect(() => parseCsv('a\n"open')).toThrow(/line 2 .*closing quote|closing quote.*line 2/);
    expect(() => parseCsv('a\nb"c')).toThrow(/quote inside an unquoted cell/);
    expect(() => parseCsv('"a"b')).toThrow(/must end a quoted cell/);
  });
  it('the grid CSV of ffd eval: header, indices, parameters, positions, displacements', () => {
    const { lat, counts, values } = thesisDisplacements();
    const pos = evaluateGrid(lat, counts);
    const lines = exportGridCsv(pos, values, counts).trimEnd().split('\n');
    expect(lines[0]).toBe('a,b,u,v,x,y,dx,dy');
    expect(lines.length).toBe(50);
    expect(lines[1 + 7 + 1]).toBe(`1,1,${1 / 6},${1 / 6},${pos[16]},${pos[17]},${values[16]},${values[17]}`);
    const ctl = exportGridCsv(deformedControlPoints(lat), lat.displacements, lat.size, { indexNames: ['i', 'j'], parameters: false });
    expect(ctl.split('\n').slice(0, 2)).toEqual(['i,j,x,y,dx,dy', '0,0,0,0,0,0']);
    expect(ctl.split('\n')[6]).toBe('1,1,1.9,1.6,0.9,0.6');
  });
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 }), fc.boolean()], { seed: 61, numRuns: 40 })(
    'parseGridCsv(exportGridCsv) gives back exactly the same doubles (2D and 3D, surface and control)',
    (seed, control) => {
      const lat = randomLattice(seed, { maxSize: 5 });
      const counts = control ? Array.from(lat.size) : gridCounts(lat, 1 + (seed % 2));
      const pos = control ? deformedControlPoints(lat) : evaluateGrid(lat, counts);
      const disp = control ? lat.displacements : evaluateGrid(lat, counts, { output: 'displacement' });
      const text = exportGridCsv(pos, disp, counts, control ? { indexNames: ['i', 'j', 'k'], parameters: false } : {});
      const back = parseGridCsv(text);
      expect(back.dim).toBe(lat.dim);
      expect(back.counts).toEqual(counts);
      expect(Array.from(back.positions)).toEqual(Array.from(pos));
      expect(Array.from(back.displacements)).toEqual(Array.from(disp));
    },
  );
  it('parseGridCsv names what is wrong', () => {
    expect(() => parseGridCsv('a,b,x,q\n')).toThrow(/csv header .*must end with x,y,dx,dy/);
    expect(() => parseGridCsv('a,b,x,y,dx,dy\n0,0,1,2,3\n')).toThrow(/csv line 2 .*must have 6 cells/);
    expect(() => parseGridCsv('a,b,x,y,dx,dy\n0,1,1,2,3,4\n0,0,1,2,3,4\n')).toThrow(/in order/);
    expect(() => parseGridCsv('a,b,x,y,dx,dy\n0,0,1,2,3,zz\n')).toThrow(/finite number in column dy/);
  });
});

describe('Matlab/Octave .m', () => {
  it('the thesis form: "Name = [a b" rows on new lines, spaces between cells, "];" at the end', () => {
    expect(exportMatlab('P', [0, 0, 1.5, -2, 1 / 3, 1e-7], 2, { comment: 'control points\nsecond line' })).toBe(
      `% control points\n% second line\nP = [0 0\n1.5 -2\n${1 / 3} 1e-7];\n`,
    );
    expect(exportMatlab('E', [], 2)).toBe('E = zeros(0, 2);\n');
    expect(exportMatlab('R', [0.125, 1], 2, { digits: 2 })).toBe('R = [0.13 1.00];\n');
  });
  it('refuses names that are not Matlab variables', () => {
    for (const bad of ['1P', 'P Q', 'end', 'for', '_x', 'a'.repeat(64), 'P;system("x")']) expect(() => validateMatlabName(bad)).toThrow(/name must/);
    for (const good of ['P', 'dP', 'S_0', 'a'.repeat(63)]) expect(() => validateMatlabName(good)).not.toThrow();
  });
});

describe('plain text', () => {
  it('one point per line, tab-separated, full precision or rounded with a decimal comma', () => {
    expect(exportText([0, 1 / 3, -2, 0.5], 2)).toBe(`0\t${1 / 3}\n-2\t0.5\n`);
    expect(exportText([0, 1 / 3, -2, 0.5], 2, { digits: 2, decimal: ',' })).toBe('0,00\t0,33\n-2,00\t0,50\n');
  });
  it('the thesis table (what ffd eval --format table prints)', () => {
    const { counts, values } = thesisDisplacements('bernstein');
    const rows = exportGridTable(values, counts, 2).trimEnd().split('\n');
    expect(rows[3].split('\t')[4]).toBe('0.08;0.05');
    expect(rows[4].split('\t')[3]).toBe('0.08;0.05');
    expect(exportGridTable(values, counts, 2, { decimal: ',' }).split('\n')[1].split('\t')[1]).toBe('0,11;0,07');
  });
});
