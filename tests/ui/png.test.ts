/** The pure parts of the PNG export (src/ui/png.ts): which of the page's faces an SVG needs embedded. */
import { describe, expect, it } from 'vitest';
import { coversSome, svgFamilies, unicodeRanges } from '../../src/ui/png';

describe('font embedding for PNG pictures', () => {
  it('reads unicode-range descriptors: single code points, ranges, wildcards; empty means every code point', () => {
    expect(unicodeRanges('U+0000-00FF,U+0131, U+02BB-02BC')).toEqual([[0, 0xff], [0x131, 0x131], [0x2bb, 0x2bc]]);
    expect(unicodeRanges('U+4??')).toEqual([[0x400, 0x4ff]]);
    expect(unicodeRanges('')).toEqual([]);
  });
  it('a face is needed when some character of the SVG falls in its range', () => {
    const latin = unicodeRanges('U+0000-00FF');
    const latinExt = unicodeRanges('U+0100-02BA');
    expect(coversSome(latin, '<text>P2</text>')).toBe(true);
    expect(coversSome(latinExt, '<text>P2</text>')).toBe(false);
    expect(coversSome(latinExt, '<text>Řež</text>')).toBe(true);
    expect(coversSome([], 'anything')).toBe(true);
  });
  it('finds the families an SVG names, in style properties and attributes, quoted or not', () => {
    const svg = '<svg><text style="fill:#000;font-family:&quot;Atkinson Hyperlegible Next Variable&quot;, &quot;DejaVu Sans&quot;, sans-serif;font-size:12px">a</text><text font-family="Noto Sans Math">b</text></svg>';
    expect([...svgFamilies(svg)]).toEqual(['Atkinson Hyperlegible Next Variable', 'DejaVu Sans', 'sans-serif', 'Noto Sans Math']);
  });
});
