/** The strict JSON reader: JSON.parse's values, plus refused repeated keys, bounded nesting and a skipped BOM. */
import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { FfdError, MAX_JSON_DEPTH, parseJson, parseScene } from '../../../src/core';

const SCENE = '{"format": "ffd-lab-scene", "version": 1, "dim": 2, "size": [4, 4]';

describe('parseJson', () => {
  test.prop([fc.jsonValue({ maxDepth: 6 })], { seed: 1301, numRuns: 300 })('reads what JSON.stringify writes as JSON.parse does', (v) => {
    for (const text of [JSON.stringify(v), JSON.stringify(v, null, 2)]) expect(parseJson(text)).toStrictEqual(JSON.parse(text));
  });
  it('reads numbers, strings and escapes exactly as JSON.parse', () => {
    const text = '[0, -0, 1e308, 1e400, 5e-324, 0.1, 123456789012345678901, "a\\u00e9\\n\\t\\"\\\\\\/", "\\ud83d\\ude00", true, false, null]';
    expect(parseJson(text)).toStrictEqual(JSON.parse(text));
    expect(Object.is((parseJson('-0') as number), -0)).toBe(true);
  });
  it('refuses a key given twice, naming it and where (JSON.parse keeps the last silently)', () => {
    expect(() => parseScene(`${SCENE}, "size": [5, 5]}`)).toThrow(/^scene\.size is given twice \(a JSON object names each key once; line 1, column \d+\) \(got "size"\)/);
    expect(() => parseScene(`${SCENE},\n "frame": {"origin": [0, 0],\n   "origin": [1, 1], "axes": [[1, 0], [0, 1]]}}`)).toThrow(
      /^scene\.frame\.origin is given twice \(a JSON object names each key once; line 3, column 4\)/,
    );
    expect(() => parseJson('[{"a": 1}, {"b": 1, "b": 2}]', 'doc')).toThrow(/^doc\[1\]\.b is given twice/);
  });
  it('skips a UTF-8 byte order mark before the text (the scene reader too)', () => {
    expect(parseJson('\uFEFF{"a": [1]}')).toEqual({ a: [1] });
    expect(parseScene(`\uFEFF${SCENE}}`).lattice.size).toEqual([4, 4]);
    expect(() => parseJson('{"a": 1}\uFEFF')).toThrow(FfdError);
  });
  it('keeps "__proto__" an own key, as JSON.parse does, and changes no prototype', () => {
    const v = parseJson('{"__proto__": {"polluted": 1}}') as Record<string, unknown>;
    expect(Object.keys(v)).toEqual(['__proto__']);
    expect(Object.getPrototypeOf(v)).toBe(Object.prototype);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(() => parseScene(`${SCENE}, "__proto__": {}}`)).toThrow(/^scene\.__proto__ is a forbidden key/);
  });
  it(`bounds nesting at ${MAX_JSON_DEPTH} levels: a deep document is an FfdError, never a stack overflow`, () => {
    expect(parseJson('['.repeat(MAX_JSON_DEPTH) + ']'.repeat(MAX_JSON_DEPTH))).toBeDefined();
    for (const deep of ['['.repeat(MAX_JSON_DEPTH + 1) + ']'.repeat(MAX_JSON_DEPTH + 1), '['.repeat(1_000_000), '{"a":'.repeat(100_000)])
      expect(() => parseJson(deep)).toThrow(new RegExp(`nested deeper than ${MAX_JSON_DEPTH} levels`));
  });
  it('names what is wrong, with the line and column', () => {
    const cases: [string, RegExp][] = [
      ['', /^json must be valid JSON \(unexpected end, a value expected at line 1, column 1\) \(got "the end of the text"\)/],
      ['{\n  "a": 1,\n}', /a key in double quotes expected at line 3, column 1/],
      ['[1, 2', /"," or "\]" expected at line 1, column 6/],
      ['[01]', /"," or "\]" expected at line 1, column 3/],
      ['[1.]', /a digit expected after "\." at line 1, column 4/],
      ['[0x10]', /"," or "\]" expected at line 1, column 3/],
      ['[Infinity]', /a value expected at line 1, column 2/],
      ['["a\tb"]', /a control character in a string at line 1, column 4/],
      ['["\\x"]', /an unknown escape in a string/],
      ['{"a" 1}', /":" expected after the key/],
      ['1 2', /unexpected text after the JSON value at line 1, column 3/],
      ["{'a': 1}", /a key in double quotes expected/],
    ];
    for (const [text, message] of cases) {
      expect(() => JSON.parse(text)).toThrow();
      expect(() => parseJson(text)).toThrow(message);
    }
  });
});
