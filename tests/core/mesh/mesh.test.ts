import { describe, expect, it } from 'vitest';
import {
  createLattice,
  cylinder,
  deformMesh,
  FfdError,
  frameAroundBounds,
  meshBounds,
  meshVolume,
  parseObj,
  parseStl,
  serializeAsciiStl,
  serializeBinaryStl,
  serializeObj,
  subdividedBox,
  torus,
  uvSphere,
  validateMesh,
  vertexNormals,
  type Mesh,
} from '../../../src/core';
import { isBinaryStl } from '../../../src/core/mesh/stl';

/** Every undirected edge is shared by exactly two triangles, in opposite directions (closed, consistently oriented). */
function expectClosedOriented(mesh: Mesh) {
  const edges = new Map<string, number>();
  const idx = mesh.indices;
  for (let t = 0; t < idx.length; t += 3)
    for (let k = 0; k < 3; k++) {
      const a = idx[t + k], b = idx[t + ((k + 1) % 3)];
      const key = `${a},${b}`;
      expect(edges.has(key), `directed edge ${key} used twice`).toBe(false);
      edges.set(key, 1);
    }
  for (const key of edges.keys()) {
    const [a, b] = key.split(',');
    expect(edges.has(`${b},${a}`), `edge ${key} has no twin`).toBe(true);
  }
}

describe('built-in models', () => {
  it('sphere: closed, outward, volume close to 4/3·π·r³, vertices on the sphere', () => {
    const m = uvSphere(2, 48, 24);
    validateMesh(m);
    expectClosedOriented(m);
    const v = meshVolume(m);
    expect(v).toBeGreaterThan(0);
    expect(Math.abs(v / ((4 / 3) * Math.PI * 8) - 1)).toBeLessThan(0.01);
    for (let i = 0; i < m.positions.length; i += 3) expect(Math.hypot(m.positions[i], m.positions[i + 1], m.positions[i + 2])).toBeCloseTo(2, 12);
    // Euler characteristic 2 for a sphere: V − E + F.
    expect(m.positions.length / 3 - (m.indices.length / 3) * 1.5 + m.indices.length / 3).toBe(2);
  });
  it('torus: closed, outward, volume close to 2π²Rr², genus 1 (V − E + F = 0)', () => {
    const m = torus(1, 0.3, 64, 32);
    expectClosedOriented(m);
    expect(Math.abs(meshVolume(m) / (2 * Math.PI ** 2 * 0.09) - 1)).toBeLessThan(0.01);
    expect(m.positions.length / 3 - (m.indices.length / 3) * 1.5 + m.indices.length / 3).toBe(0);
  });
  it('cylinder bar and box: closed, outward, exact box volume', () => {
    const c = cylinder(0.25, 2, 32, 10);
    expectClosedOriented(c);
    expect(Math.abs(meshVolume(c) / (Math.PI * 0.0625 * 2) - 1)).toBeLessThan(0.01);
    const b = subdividedBox([2, 3, 4], 5);
    expectClosedOriented(b);
    expect(meshVolume(b)).toBeCloseTo(24, 12);
    expect(Array.from(meshBounds(b.positions))).toEqual([-1, -1.5, -2, 1, 1.5, 2]);
    expect(b.positions.length / 3).toBe(6 * 25 + 2); // 6n² + 2 vertices on a subdivided cube surface
  });
  it('vertex normals point outwards on the sphere', () => {
    const m = uvSphere(1, 24, 12);
    const n = vertexNormals(m);
    for (let i = 0; i < n.length; i += 3) {
      const d = n[i] * m.positions[i] + n[i + 1] * m.positions[i + 1] + n[i + 2] * m.positions[i + 2];
      expect(d).toBeGreaterThan(0.98);
    }
  });
  it('rejects bad sizes', () => {
    expect(() => uvSphere(1, 2)).toThrow(/segments must be an integer from 3 to 512 \(got 2\)/);
    expect(() => torus(1, 2)).toThrow(/minor must be between 0 and the major radius 1 \(got 2\)/);
  });
});

describe('OBJ', () => {
  it('round-trips exactly', () => {
    const m = torus(1, 0.4, 12, 8);
    const back = parseObj(serializeObj(m));
    expect(Array.from(back.positions)).toEqual(Array.from(m.positions));
    expect(Array.from(back.indices)).toEqual(Array.from(m.indices));
  });
  it('reads slashes, negative indices, polygons and ignores vt/vn/g/usemtl', () => {
    const text = ['# square', 'o quad', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'vt 0 0', 'vn 0 0 1', 'usemtl a', 'f 1/1/1 2/1/1 3//1 -1'].join('\n');
    const m = parseObj(text);
    expect(Array.from(m.indices)).toEqual([0, 1, 2, 0, 2, 3]);
  });
  it('names the line of a bad statement', () => {
    expect(() => parseObj('v 0 0 0\nv 1 0\n')).toThrow(/OBJ line 2 must give a vertex as "v x y z"/);
    expect(() => parseObj('v 0 0 0\nf 1 2 3\n')).toThrow(/OBJ line 2 must reference one of the 1 vertices defined so far \(got "2"\)/);
    expect(() => parseObj('v 0 0 nan\n')).toThrow(/OBJ line 1 must give finite vertex coordinates/);
    expect(() => parseObj('hello\n')).toThrow(FfdError);
    expect(() => parseObj('# nothing\n')).toThrow(/must contain at least one "v x y z" line/);
  });
});

describe('STL', () => {
  it('binary round trip (float32 precision) and detection', () => {
    const m = subdividedBox([1, 2, 3], 2);
    const bytes = serializeBinaryStl(m);
    expect(bytes.length).toBe(84 + 50 * (m.indices.length / 3));
    expect(isBinaryStl(bytes)).toBe(true);
    const back = parseStl(bytes);
    expect(back.positions.length).toBe(m.positions.length);
    expect(meshVolume(back)).toBeCloseTo(6, 5);
    expectClosedOriented(back);
  });
  it('ASCII round trip is exact and welds shared vertices', () => {
    const m = uvSphere(1, 8, 4);
    const text = serializeAsciiStl(m, 'ball');
    expect(text.startsWith('solid ball\n')).toBe(true);
    const back = parseStl(Uint8Array.from(text, (c) => c.charCodeAt(0)));
    expect(back.positions.length).toBe(m.positions.length);
    expect(meshVolume(back)).toBeCloseTo(meshVolume(m), 12);
  });
  it('binary STL whose header starts with "solid" is still read as binary', () => {
    const bytes = serializeBinaryStl(subdividedBox([1, 1, 1], 1), 'solid but binary');
    expect(parseStl(bytes).indices.length).toBe(36);
  });
  it('rejects garbage with a clear message', () => {
    expect(() => parseStl(new Uint8Array(10))).toThrow(/is neither binary STL \(84 \+ 50·n bytes\) nor ASCII STL/);
    const bad = 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid';
    expect(() => parseStl(Uint8Array.from(bad, (c) => c.charCodeAt(0)))).toThrow(/STL line 6 .*a facet loop must have exactly 3 vertices/);
  });
});

describe('deforming a mesh', () => {
  it('an undeformed lattice fitted to the model leaves every vertex in place', () => {
    const m = torus(1, 0.3, 24, 12);
    const frame = frameAroundBounds(meshBounds(m.positions), 0.1);
    for (const basis of ['bernstein', 'bspline'] as const) {
      const lat = createLattice({ size: [4, 5, 3], basis: basis === 'bernstein' ? 'bernstein' : 'bspline', placement: 'greville', frame });
      const { mesh, outside } = deformMesh(lat, m);
      expect(outside).toBe(0);
      for (let i = 0; i < m.positions.length; i++) expect(mesh.positions[i]).toBeCloseTo(m.positions[i], 12);
    }
  });
  it('the frame has the margin on every side', () => {
    const f = frameAroundBounds([0, 0, 0, 2, 4, 6], 0.25);
    expect(f.origin).toEqual([-0.5, -1, -1.5]);
    expect(f.axes).toEqual([[3, 0, 0], [0, 6, 0], [0, 0, 9]]);
  });
  it('moving the top control layer lifts the top of the bar, not the bottom', () => {
    const bar = cylinder(0.25, 2, 16, 8);
    const lat = createLattice({ size: [3, 3, 4], basis: 'bernstein', frame: frameAroundBounds(meshBounds(bar.positions), 0.05) });
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) lat.displacements[((i * 3 + j) * 4 + 3) * 3 + 2] = 0.5;
    const b = meshBounds(deformMesh(lat, bar).mesh.positions);
    // Top at w = 2.1/2.2 and bottom at w = 0.1/2.2 of the frame; the top layer weighs B_3^3(w) = w³.
    expect(b[5]).toBeCloseTo(1 + 0.5 * (2.1 / 2.2) ** 3, 12);
    expect(b[2]).toBeCloseTo(-1 + 0.5 * (0.1 / 2.2) ** 3, 12);
  });
  it('needs a 3D lattice', () => {
    expect(() => deformMesh(createLattice({ size: [4, 4] }), uvSphere())).toThrow(/lattice.dim must be 3 to deform a mesh \(got 2\)/);
  });
});
