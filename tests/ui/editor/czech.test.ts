/**
 * The editor's texts in Czech (docs/architecture.md#languages): the numeric fields' refusals name the field, the rule
 * and the value in Czech with the decimal comma, counts pick Czech's plural forms, the table's decimal separator
 * defaults to the comma (as the thesis prints table 3.1), and the Matlab table's title stays English (a machine
 * format) while the LaTeX one follows the page. English is the default and is restored after each test.
 */
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { controlIndex, createLattice } from '../../../src/core';
import { setLanguage } from '../../../src/i18n';
import { resizeNote } from '../../../src/ui/editor/edit/resize';
import { dragPercent } from '../../../src/ui/editor/panels/fold-guard-text';
import { checkRange, readNumberText, stayingMessage } from '../../../src/ui/forms/number-text';
import { defaultView } from '../../../src/ui/state/view';

describe('the editor in Czech', () => {
  beforeEach(() => setLanguage('cs'));
  afterEach(() => setLanguage('en'));

  it('refuses typed text naming the field, the rule and the value, with examples in the decimal comma', () => {
    expect(readNumberText('bod x', 'abc', { min: -1e6, max: 1e6 })).toEqual({ ok: false, message: 'bod x musí být číslo, například 0,25; -1,5 nebo 2e-3 (zadáno „abc“)' });
    expect(readNumberText('Velikost u', '', { integer: true })).toEqual({ ok: false, message: 'Velikost u musí být celé číslo (pole je prázdné)' });
    expect(checkRange('Hustota h', 0.5, { min: 1, max: 10, integer: true })).toBe('Hustota h musí být celé číslo od 1 do 10 (zadáno 0,5)');
    expect(stayingMessage('Hustota h musí být celé číslo od 1 do 10 (zadáno 12)', '4')).toBe('Hustota h musí být celé číslo od 1 do 10 (zadáno 12); zůstává 4');
  });

  it('reads back what a Czech field shows: the decimal comma and the thin space between thousands', () => {
    expect(readNumberText('x', '0,25')).toEqual({ ok: true, value: 0.25 });
    expect(readNumberText('x', '16\u202f384,5')).toEqual({ ok: true, value: 16384.5 });
  });

  it("counts with Czech's plural forms", () => {
    const l = createLattice({ size: [4, 4] });
    for (const [i, j] of [[3, 0], [3, 1], [0, 0]]) l.displacements[2 * controlIndex(l, i, j)] = 0.1;
    expect(resizeNote(l, [3, 4])).toBe('Velikost 3×4: zachováno 1 posunutí, vypuštěna 2 (body [3;0], [3;1]); Zpět je vrátí');
    expect(dragPercent(0.623)).toBe('62,3 %');
  });

  it('defaults the decimal separator to the comma in Czech, the point in English', () => {
    expect(defaultView().decimal).toBe(',');
    setLanguage('en');
    expect(defaultView().decimal).toBe('.');
  });
});
