/** Odd mesh files: one rule for a file without a triangle, a truncated binary STL named as such, a BOM skipped. */
import { describe, expect, it } from 'vitest';
import { FfdError, parseObj, parseStl, serializeBinaryStl, subdividedBox } from '../../../src/core';

const binaryStl = (triangles: number, header = 'solid made by a CAD program') => {
  const bytes = serializeBinaryStl(subdividedBox([1, 1, 1], 1), header);
  const out = new Uint8Array(84 + 50 * triangles);
  out.set(bytes.subarray(0, out.length));
  new DataView(out.buffer).setUint32(80, triangles, true);
  return out;
};

describe('mesh files', () => {
  it('a file without a triangle is refused in the same words, whatever the format', () => {
    const empty = [
      () => parseStl(binaryStl(0), 'a.stl'),
      () => parseStl(new TextEncoder().encode('solid empty\nendsolid empty\n'), 'a.stl'),
      () => parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\n', 'a.obj'),
    ];
    for (const read of empty) expect(read).toThrow(/^a\.(stl|obj) must contain at least one triangle \(got "0 triangles"\)$/);
    expect(() => parseObj('# nothing\n')).toThrow(/must contain at least one "v x y z" line/);
  });
  it('a truncated binary STL whose header starts with "solid" says so, with the size it needs', () => {
    const whole = binaryStl(12);
    expect(parseStl(whole).indices.length).toBe(36);
    const cut = whole.subarray(0, whole.length - 7);
    expect(() => parseStl(cut, 'box.stl')).toThrow(
      /^box\.stl is a truncated or padded binary STL \(its header starts with "solid"\): the 12 triangles it announces need 84 \+ 50·12 = 684 bytes \(got "677 bytes"\)$/,
    );
    const padded = new Uint8Array(whole.length + 3);
    padded.set(whole);
    expect(() => parseStl(padded, 'box.stl')).toThrow(/truncated or padded binary STL/);
    expect(() => parseStl(new Uint8Array([0x73, 0x6f, 0x6c, 0x69, 0x64, 0, 1, 2]), 's.stl')).toThrow(/is not ASCII STL \(a binary byte at offset 5\)/);
  });
  it('a UTF-8 byte order mark before an OBJ or an ASCII STL is skipped', () => {
    const obj = parseObj('\uFEFFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    expect(obj.indices.length).toBe(3);
    const text = 'solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n';
    const bom = new Uint8Array([0xef, 0xbb, 0xbf, ...new TextEncoder().encode(text)]);
    expect(parseStl(bom).indices.length).toBe(3);
    expect(() => parseStl(bom.subarray(3, 20))).toThrow(FfdError);
  });
});
