/** Knot text (src/ui/forms/knot-text.ts): short exact prefill, read back to the same doubles. */
import { describe, expect, it } from 'vitest';
import { createLattice } from '../../src/core';
import { formatKnot, readKnot } from '../../src/ui/forms/knot-text';

describe('formatKnot', () => {
  it.each([
    [-2 / 3, '-2/3'],
    [1 / 3, '1/3'],
    [0.25, '0.25'],
    [1 / 32, '1/32'],
    [-0.125, '-0.125'],
    [0, '0'],
    [-0, '0'],
    [3, '3'],
    [-1, '-1'],
    [5 / 61, '5/61'],
    [0.1, '0.1'],
    [Math.PI, '3.141592653589793'],
    [1e-7, '1e-7'],
  ])('%d prints as %s', (x, text) => {
    expect(formatKnot(x)).toBe(text);
  });

  it('prints every uniform and clamped knot of the editor lattices so that it reads back as the same double', () => {
    for (const size of [6, 7, 12, 33, 64])
      for (const degree of [1, 2, 3, 5])
        for (const knots of ['uniform', 'clamped'] as const) {
          const l = createLattice({ size: [size, 4], degree: [degree, 3], knots });
          for (const k of l.knots[0]) {
            const text = formatKnot(k);
            expect(readKnot('knot', text), `${size}/${degree}/${knots}: ${text}`).toBe(k);
            expect(text.length, text).toBeLessThanOrEqual(8);
          }
        }
  });
});

describe('readKnot', () => {
  it('reads decimals and fractions of whole numbers', () => {
    expect(readKnot('knots[u][4]', '-2/3')).toBe(-2 / 3);
    expect(readKnot('knots[u][4]', '−1/4')).toBe(-0.25);
    expect(readKnot('knots[u][4]', '2e-3')).toBe(0.002);
    expect(Object.is(readKnot('knots[u][4]', '-0'), 0)).toBe(true);
  });

  it.each(['1/0', '1/2/3', 'a', '1.5/2', 'Infinity'])('refuses %j naming the field, the value and the rule', (text) => {
    expect(() => readKnot('knots[u][4]', text)).toThrow(`knots[u][4] must be a finite number or a fraction such as -2/3 (got "${text}")`);
  });
});
