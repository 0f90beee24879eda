/** Numbers, points, plural forms and language picking (src/i18n): the notation each language prints. */
import { describe, expect, it } from 'vitest';
import { formatNumber, formatPoint, localiseNumberText, pickLanguage, render, THIN_SPACE, languageOfTag } from '../../src/i18n';

describe('numbers in each language', () => {
  it('English prints the shortest round-trip form unchanged', () => {
    for (const x of [0.25, -1.5, 1e-7, 16384, 0.1 + 0.2, 1234567.5]) expect(formatNumber(x, 'en')).toBe(String(x));
  });
  it('Czech writes the decimal comma', () => {
    expect(formatNumber(0.25, 'cs')).toBe('0,25');
    expect(formatNumber(-1.5, 'cs')).toBe('-1,5');
    expect(formatNumber(0.11, 'cs', 2)).toBe('0,11');
  });
  it('Czech groups thousands from five digits with a narrow no-break space, never inside an exponent', () => {
    expect(formatNumber(4096, 'cs')).toBe('4096');
    expect(formatNumber(16384, 'cs')).toBe(`16${THIN_SPACE}384`);
    expect(formatNumber(1234567.25, 'cs')).toBe(`1${THIN_SPACE}234${THIN_SPACE}567,25`);
    expect(formatNumber(1.5e-7, 'cs')).toBe('1,5e-7');
    expect(localiseNumberText('2.5e+21', 'cs')).toBe('2,5e+21');
    expect(localiseNumberText('1e12345', 'cs')).toBe('1e12345');
  });
  it("points: (x, y) in English, the thesis's [x; y] in Czech", () => {
    expect(formatPoint(['1', '0.5'], 'en')).toBe('(1, 0.5)');
    expect(formatPoint(['1', '1'], 'cs')).toBe('[1; 1]');
    expect(formatPoint(['0.11', '0.07'], 'cs')).toBe('[0,11; 0,07]');
  });
});

describe('plural forms', () => {
  const points = { one: '{count} point', other: '{count} points' };
  const body = { one: '{count} řídicí bod', few: '{count} řídicí body', many: '{count} řídicího bodu', other: '{count} řídicích bodů' };
  it('English: one and other', () => {
    expect(render('en', points, { count: 1 })).toBe('1 point');
    expect(render('en', points, { count: 0 })).toBe('0 points');
    expect(render('en', points, { count: 16 })).toBe('16 points');
  });
  it('Czech: one (1), few (2–4), many (fractions), other (0, 5…)', () => {
    expect(render('cs', body, { count: 1 })).toBe('1 řídicí bod');
    expect(render('cs', body, { count: 3 })).toBe('3 řídicí body');
    expect(render('cs', body, { count: 1.5 })).toBe('1,5 řídicího bodu');
    expect(render('cs', body, { count: 16 })).toBe('16 řídicích bodů');
    expect(render('cs', body, { count: 0 })).toBe('0 řídicích bodů');
  });
  it('a placeholder without its parameter stays visible (never silently empty)', () => {
    expect(render('en', 'at {where}', {})).toBe('at {where}');
  });
});

describe('picking a language', () => {
  it('the first preference FFD Lab speaks, in order; English when none', () => {
    expect(pickLanguage(['de-DE', 'cs-CZ', 'en-US'])).toBe('cs');
    expect(pickLanguage(['en-GB', 'cs'])).toBe('en');
    expect(pickLanguage(['de', 'fr'])).toBe('en');
    expect(pickLanguage([])).toBe('en');
  });
  it('reads BCP 47 tags and POSIX locales', () => {
    expect(languageOfTag('cs_CZ.UTF-8')).toBe('cs');
    expect(languageOfTag('CS-cz')).toBe('cs');
    expect(languageOfTag('C')).toBeNull();
    expect(languageOfTag('POSIX')).toBeNull();
    expect(languageOfTag('en_US.UTF-8@euro')).toBe('en');
  });
});
