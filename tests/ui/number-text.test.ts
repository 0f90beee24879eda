import { describe, expect, it } from 'vitest';
import { checkRange, readNumberText, stayingMessage, steppedValue } from '../../src/ui/forms/number-text';

describe('readNumberText', () => {
  it.each([
    ['0.25', 0.25],
    ['  -1.5 ', -1.5],
    ['+3', 3],
    ['.5', 0.5],
    ['7.', 7],
    ['2e-3', 0.002],
    ['1E3', 1000],
    ['-0,25', -0.25], // decimal comma
    ['−0.8', -0.8], // U+2212, the minus the page prints
    ['-0', 0], // no negative zero
  ])('reads %j as %d', (text, value) => {
    const r = readNumberText('Δx', text);
    expect(r).toEqual({ ok: true, value });
    if (r.ok) expect(Object.is(r.value, -0)).toBe(false);
  });

  it.each(['abc', '1.2.3', '1,2,3', '1e', 'e5', '--1', '0x10', '1_000', 'Infinity', 'NaN', '1 2'])('refuses %j, naming field, rule and text', (text) => {
    const r = readNumberText('Δx', text);
    expect(r).toEqual({ ok: false, message: `Δx must be a number such as 0.25, -1.5 or 2e-3 (got "${text}")` });
  });

  it('refuses an empty field and an overflow with their own rules', () => {
    expect(readNumberText('Size u', '   ')).toEqual({ ok: false, message: 'Size u must be a number (got an empty field)' });
    expect(readNumberText('Δx', '1e999')).toEqual({ ok: false, message: 'Δx must be a finite number, within ±1.8e308 (got "1e999")' });
    expect(readNumberText('Δx', '-1e309')).toEqual({ ok: false, message: 'Δx must be a finite number, within ±1.8e308 (got "-1e309")' });
    // The largest double is still a number.
    expect(readNumberText('Δx', '1.7976931348623157e308')).toEqual({ ok: true, value: Number.MAX_VALUE });
  });
});

describe('checkRange', () => {
  it('names the field, the rule and the value', () => {
    expect(checkRange('Density h', 11, { min: 1, max: 10, integer: true })).toBe('Density h must be a whole number from 1 to 10 (got 11)');
    expect(checkRange('Density h', 2.5, { min: 1, max: 10, integer: true })).toBe('Density h must be a whole number from 1 to 10 (got 2.5)');
    expect(checkRange('weight w', 0, { min: 0.01, max: 100 })).toBe('weight w must be a number from 0.01 to 100 (got 0)');
    expect(checkRange('w', -1, { min: 0 })).toBe('w must be a number of at least 0 (got -1)');
    expect(checkRange('w', 6, { max: 5 })).toBe('w must be a number of at most 5 (got 6)');
  });
  it('passes values inside the rule, bounds included', () => {
    expect(checkRange('Density h', 1, { min: 1, max: 10, integer: true })).toBeNull();
    expect(checkRange('Density h', 10, { min: 1, max: 10, integer: true })).toBeNull();
    expect(checkRange('Δx', -1e6, { min: -1e6, max: 1e6 })).toBeNull();
    expect(checkRange('Δx', 0.123, {})).toBeNull();
  });
});

describe('steppedValue', () => {
  it('steps by the step, ×10 with Shift, without binary residue', () => {
    expect(steppedValue('0.1', 0.01, 1, false)).toBe(0.11);
    expect(steppedValue('0.3', 0.01, -1, true)).toBe(0.2);
    expect(steppedValue('-0.01', 0.01, 1, false)).toBe(0);
    expect(Object.is(steppedValue('-0.01', 0.01, 1, false), -0)).toBe(false);
    expect(steppedValue('4', 1, 1, false)).toBe(5);
    expect(steppedValue('2,5', 0.1, 1, false)).toBe(2.6);
  });
  it('stays within the rule and refuses text that is no number', () => {
    expect(steppedValue('12', 1, 1, false, { min: 2, max: 12 })).toBe(12);
    expect(steppedValue('2', 1, -1, true, { min: 2, max: 12 })).toBe(2);
    expect(steppedValue('abc', 1, 1, false)).toBeNull();
    expect(steppedValue('', 1, 1, false)).toBeNull();
  });
});

describe('readNumberText: examples that fit the field', () => {
  it.each([
    [{ integer: true, min: 2, max: 64 }, 'Size u must be a whole number such as 4 (got "abc")'],
    [{ integer: true, min: 1, max: 3 }, 'Size u must be a whole number such as 3 (got "abc")'],
    [{ integer: true, min: 5, max: 9 }, 'Size u must be a whole number such as 5 (got "abc")'],
    [{ min: 0.01, max: 100 }, 'Size u must be a number such as 0.25 or 1.5 (got "abc")'],
    [{ min: 0 }, 'Size u must be a number such as 0.25, 1.5 or 2e-3 (got "abc")'],
    [{ min: -5, max: 5 }, 'Size u must be a number such as 0.25, -1.5 or 2e-3 (got "abc")'],
    [{ min: 10, max: 20 }, 'Size u must be a number such as 10 (got "abc")'],
    [{}, 'Size u must be a number such as 0.25, -1.5 or 2e-3 (got "abc")'],
  ])('rule %j', (rule, message) => {
    expect(readNumberText('Size u', 'abc', rule)).toEqual({ ok: false, message });
  });

  it('an empty integer field asks for a whole number', () => {
    expect(readNumberText('Density h', '', { integer: true, min: 1, max: 10 })).toEqual({ ok: false, message: 'Density h must be a whole number (got an empty field)' });
  });
});

describe('stayingMessage', () => {
  it('says what was refused and what stays', () => {
    expect(stayingMessage('Density h must be a whole number from 1 to 10 (got 11)', '10')).toBe('Density h must be a whole number from 1 to 10 (got 11); it stays 10');
  });
});
