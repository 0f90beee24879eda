/** The one strict number reader: decimal notation only, in flags, point and grid CSVs, OBJ and ASCII STL. */
import { describe, expect, it } from 'vitest';
import { decimalProblem, parseDecimal, parseDecimalInteger, parseGridCsv, parseObj, parseStl } from '../../../src/core';

describe('decimal numbers', () => {
  it('reads decimal notation and nothing else', () => {
    const good: [string, number][] = [['0.25', 0.25], ['-1.5', -1.5], ['+2e-3', 0.002], ['.5', 0.5], ['3.', 3], [' 7 ', 7], ['1E3', 1000], ['-0', -0]];
    for (const [t, v] of good) expect(parseDecimal(t)).toBe(v);
    for (const t of ['', ' ', '0x10', '0b11', '0o7', '0X1F', 'Infinity', '-Infinity', 'NaN', '1_000', '1,5', '1e', 'e3', '--1', '1e999', '0x', '1.2.3'])
      expect(parseDecimal(t), t).toBeNaN();
    expect(parseDecimalInteger('12')).toBe(12);
    for (const t of ['0x3', '3.0', '', '1e2']) expect(parseDecimalInteger(t), t).toBeNaN();
  });
  it('says why a text is not a number', () => {
    expect(decimalProblem('0x10')).toBe('must be a decimal number: hex, binary and octal literals are not read');
    expect(decimalProblem('')).toBe('must be a number (got an empty text)');
    expect(decimalProblem('Infinity')).toBe('must be a decimal number such as 0.25, -1.5 or 2e-3');
    expect(decimalProblem('1e400')).toBe('must be a finite number (it overflows a double, ±1.8e308)');
    expect(decimalProblem('-2.5e-3')).toBeNull();
  });
  it('OBJ vertices and faces, ASCII STL vertices and grid CSV cells refuse hex, binary and Infinity', () => {
    expect(() => parseObj('v 0x10 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n')).toThrow(/^OBJ line 1 must give finite vertex coordinates in decimal notation \(got "0x10"\)/);
    expect(() => parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0x3\n')).toThrow(/^OBJ line 4 must reference vertices by non-zero integers \(got "0x3"\)/);
    expect(() => parseObj('v Infinity 0 0\n')).toThrow(/finite vertex coordinates/);
    const stl = (v: string) => new TextEncoder().encode(`solid s\nfacet normal 0 0 1\nouter loop\nvertex ${v} 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n`);
    expect(() => parseStl(stl('0b11'))).toThrow(/^STL line 4 must give finite vertex coordinates in decimal notation \(got "0b11"\)/);
    expect(parseStl(stl('0.5')).positions[0]).toBe(0.5);
    expect(() => parseGridCsv('a,b,x,y,dx,dy\n0,0,0x10,0,0,0\n')).toThrow(/^csv line 2 must have a finite number in column x \(got "0x10"\)/);
  });
});
