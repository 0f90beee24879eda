import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createLattice, deformedControlPoints, FfdError, mapPoints, readSu2, SU2_FORMAT, writeSu2 } from '../../../../src/core';

const FIXTURES = 'tests/fixtures/lattice-files/';
const fixture = (name: string) => readFileSync(FIXTURES + name, 'utf8');
const message = (f: () => unknown) => {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(FfdError);
    return (e as Error).message;
  }
  throw new Error('no error');
};

describe('SU2 FFD boxes', () => {
  it('reads both boxes of a mesh: BEZIER as Bernstein, BSPLINE_UNIFORM on clamped (open uniform) knots', () => {
    const blocks = SU2_FORMAT.read!(fixture('two-boxes.su2'), 'two-boxes.su2');
    expect(blocks.map((b) => b.name)).toEqual(['WING', 'TAIL']);
    const [wing, tail] = blocks.map((b) => b.lattice);
    expect([wing.dim, wing.size, wing.basis, wing.degree]).toEqual([3, [3, 2, 2], 'bernstein', [2, 1, 1]]);
    expect(wing.explicitPoints).toBe(true);
    // SU2's i j k are FFD Lab's axes in order, k fastest: line "1 1 1 1 1.25 1.5" is flat index (1·2 + 1)·2 + 1 = 7.
    expect(Array.from(wing.base.subarray(21, 24))).toEqual([1, 1.25, 1.5]);
    expect(Array.from(wing.frame.origin)).toEqual([0, 0, 0]);
    expect(Array.from(wing.frame.axes)).toEqual([2, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect([tail.size, tail.basis, tail.degree, tail.knotKind]).toEqual([[4, 3, 2], 'bspline', [2, 1, 1], 'clamped']);
    expect(Array.from(tail.knots[0])).toEqual([0, 0, 0, 0.5, 1, 1, 1]);
  });

  it('gives a box without control points SU2s regular lattice: the corners blended at (i/I, j/J, k/K)', () => {
    const [, { lattice: tail }] = readSu2(fixture('two-boxes.su2'), 'two-boxes.su2');
    // corners x −1..2, y −1..0.5, z −1..0: point (1, 2, 1) at (−1 + 3/3, −1 + 1.5·2/2, −1 + 1).
    const p = ((1 * 3 + 2) * 2 + 1) * 3;
    [0, 0.5, 0].forEach((v, c) => expect(tail.base[p + c]).toBeCloseTo(v, 15));
  });

  it('reads a 2D box (4 corners, two layers of control points) as a 2D lattice', () => {
    const [{ name, lattice }] = readSu2(fixture('airfoil-2d.su2'), 'airfoil-2d.su2');
    expect(name).toBe('MAIN_BOX');
    expect([lattice.dim, lattice.size, lattice.basis]).toEqual([2, [3, 2], 'bernstein']);
    expect(Array.from(lattice.base)).toEqual([-0.5, -0.25, -0.5, 0.25, 0.5, -0.25, 0.5, 0.4, 1.5, -0.25, 1.5, 0.25]);
    expect(Array.from(lattice.frame.axes)).toEqual([2, 0, 0, 0.5]);
  });

  it('round trips FFD Lab → SU2 → FFD Lab exactly (numbers in shortest round-trip form), 2D and 3D, both blendings', () => {
    const lattices = [
      createLattice({ dim: 3, size: [4, 3, 3], degree: [2, 2, 1], frame: { origin: [0.1, 0.2, 0.3], axes: [[1.5, 0.1, 0], [0, 1, 0.2], [0.1, 0, 0.7]] } }),
      createLattice({ dim: 3, size: [3, 2, 2], basis: 'bernstein' }),
      createLattice({ dim: 2, size: [5, 3], degree: [3, 2], frame: { origin: [-1, 0], axes: [[3, 0.5], [0, 1]] } }),
    ];
    for (const lattice of lattices) {
      for (let i = 0; i < lattice.displacements.length; i++) lattice.displacements[i] = Math.sin(i * 1.7) * 0.1;
      const [{ lattice: back, name }] = readSu2(writeSu2(lattice, { deformed: true, name: 'my box' }), 'back.su2');
      expect(name).toBe('mybox');
      expect([back.dim, back.size, back.degree, back.knots.map((k) => Array.from(k))]).toEqual([lattice.dim, lattice.size, lattice.degree, lattice.knots.map((k) => Array.from(k))]);
      expect(Array.from(back.base)).toEqual(Array.from(deformedControlPoints(lattice)));
      const [{ lattice: undeformed }] = readSu2(writeSu2(lattice), 'u.su2');
      expect(Array.from(undeformed.base)).toEqual(Array.from(lattice.base));
      // The frame comes back from the corner points (corner − corner 0): equal to rounding.
      Array.from(lattice.frame.axes).forEach((v, i) => expect(undeformed.frame.axes[i]).toBeCloseTo(v, 14));
      const pts = lattice.dim === 3 ? [0.5, 0.5, 0.4, 1, 0.7, 0.6] : [0.2, 0.5, 1.1, 0.9];
      const a = mapPoints(lattice, pts).points;
      const b = mapPoints(back, pts).points;
      Array.from(a).forEach((v, i) => expect(b[i]).toBeCloseTo(v, 12));
    }
  });

  it('writes SU2s layout: keywords in order, tab-separated, corners in VTK hexahedron order, 2D at z = ∓0.5', () => {
    const text = writeSu2(createLattice({ dim: 2, size: [2, 2], basis: 'bernstein', frame: { origin: [0, 0], axes: [[2, 0], [0, 1]] } }));
    expect(text).toBe(
      'FFD_NBOX= 1\nFFD_NLEVEL= 1\nFFD_TAG= BOX\nFFD_LEVEL= 0\nFFD_DEGREE_I= 1\nFFD_DEGREE_J= 1\nFFD_BLENDING= BEZIER\nFFD_PARENTS= 0\nFFD_CHILDREN= 0\n' +
        'FFD_CORNER_POINTS= 4\n0\t0\n2\t0\n2\t1\n0\t1\nFFD_CONTROL_POINTS= 8\n' +
        '0\t0\t0\t0\t0\t-0.5\n0\t0\t1\t0\t0\t0.5\n0\t1\t0\t0\t1\t-0.5\n0\t1\t1\t0\t1\t0.5\n1\t0\t0\t2\t0\t-0.5\n1\t0\t1\t2\t0\t0.5\n1\t1\t0\t2\t1\t-0.5\n1\t1\t1\t2\t1\t0.5\n' +
        'FFD_SURFACE_POINTS= 0\n',
    );
    const bs = writeSu2(createLattice({ dim: 3, size: [5, 3, 2] }));
    expect(bs).toContain('FFD_DEGREE_K= 1\nFFD_BLENDING= BSPLINE_UNIFORM\nBSPLINE_ORDER_I= 4\nBSPLINE_ORDER_J= 3\nBSPLINE_ORDER_K= 2\n');
  });

  it('writes into a mesh: only the named box changes, every other byte (surface points too) is kept', () => {
    const mesh = fixture('two-boxes.su2');
    const [wing, tail] = readSu2(mesh, 'two-boxes.su2');
    expect(writeSu2(wing.lattice, { name: 'WING', into: mesh })).toBe(mesh);
    const tailOut = writeSu2(tail.lattice, { name: 'TAIL', into: mesh });
    expect(tailOut.slice(0, mesh.indexOf('FFD_TAG= TAIL'))).toBe(mesh.slice(0, mesh.indexOf('FFD_TAG= TAIL')));
    expect(tailOut).toContain('FFD_CONTROL_POINTS= 24\n');
    wing.lattice.displacements[7 * 3 + 2] = -0.5;
    const out = writeSu2(wing.lattice, { name: 'WING', into: mesh, deformed: true });
    const start = mesh.indexOf('FFD_TAG= WING');
    const end = mesh.indexOf('FFD_TAG= TAIL');
    expect(out.slice(0, start)).toBe(mesh.slice(0, start));
    expect(out.slice(out.indexOf('FFD_TAG= TAIL'))).toBe(mesh.slice(end));
    expect(out).toContain('1\t1\t1\t1\t1.25\t1\n');
    const surface = mesh.slice(mesh.indexOf('FFD_SURFACE_POINTS= 3'), end);
    expect(out).toContain(surface);
    expect(readSu2(out, 'out.su2')[0].lattice.base[23]).toBe(1);
  });

  it('adds a box of a new tag, or a whole section to a mesh without one, and keeps CRLF lines', () => {
    const mesh = fixture('two-boxes.su2');
    const lattice = createLattice({ dim: 3, size: [2, 2, 2], basis: 'bernstein' });
    const added = writeSu2(lattice, { name: 'NOSE', into: mesh });
    expect(readSu2(added, 'a.su2').map((b) => b.name)).toEqual(['WING', 'TAIL', 'NOSE']);
    expect(added.startsWith(mesh.slice(0, mesh.indexOf('FFD_NBOX=')) + 'FFD_NBOX= 3\nFFD_NLEVEL= 1\n')).toBe(true);
    const bare = mesh.slice(0, mesh.indexOf('FFD_NBOX=')).replace(/\n/g, '\r\n');
    const withBox = writeSu2(lattice, { into: bare });
    expect(withBox.startsWith(bare + 'FFD_NBOX= 1\r\nFFD_NLEVEL= 1\r\nFFD_TAG= BOX\r\n')).toBe(true);
    expect(readSu2(withBox, 'w.su2')[0].name).toBe('BOX');
    expect(message(() => writeSu2(lattice, { into: mesh }))).toMatch(/name must name the box to replace: the file has 2 \(WING, TAIL\)/);
    expect(message(() => writeSu2(createLattice({ dim: 2, size: [2, 2] }), { into: mesh }))).toMatch(/lattice.dim must match the mesh written into \(NDIME= 3\)/);
  });

  it('refuses what SU2 cannot hold: NURBS, uniform or explicit knots', () => {
    expect(message(() => writeSu2(createLattice({ dim: 2, size: [3, 3], basis: 'nurbs' })))).toMatch(/must be Bernstein or a B-spline on clamped knots/);
    expect(message(() => writeSu2(createLattice({ dim: 2, size: [4, 3], knots: 'uniform' })))).toMatch(/must be Bernstein or a B-spline on clamped knots/);
  });

  it('refuses bad files with the file, the line and the rule', () => {
    const read = (text: string) => message(() => readSu2(text, 'box.su2'));
    expect(read(fixture('missing-corner.su2'))).toBe(
      'box.su2 line 19 ("FFD_CONTROL_POINTS= 0") must be corner 8 of 8 of box "BOX" (x y z): a line of 3 numbers (got "FFD_CONTROL_POINTS= 0")',
    );
    const good = fixture('two-boxes.su2');
    expect(read('NDIME= 3\n')).toMatch(/^box.su2 must hold at least one SU2 FFD box \(got "no FFD_NBOX= line"\)/);
    expect(read(good.replace('FFD_CORNER_POINTS= 8\n0\t0\t0', 'FFD_CORNER_POINTS= 7\n0\t0\t0'))).toMatch(/line 26 .*FFD_CORNER_POINTS must be 8 for a 3D box \(got 7\)/);
    expect(read(good.replace('FFD_BLENDING= BEZIER', 'FFD_BLENDING= NURBS'))).toMatch(/FFD_BLENDING must be BEZIER or BSPLINE_UNIFORM \(got "NURBS"\)/);
    expect(read(good.replace('FFD_CONTROL_POINTS= 12', 'FFD_CONTROL_POINTS= 11'))).toMatch(/FFD_CONTROL_POINTS must be 0 or 3 × 2 × 2 = 12/);
    expect(read(good.replace('2\t1\t1\t2\t1\t1', '2\t1\t2\t2\t1\t1'))).toMatch(/index k must be a whole number from 0 to 1 \(got 2\)/);
    expect(read(good.replace('2\t1\t1\t2\t1\t1', '2\t1\t0\t2\t1\t1'))).toMatch(/control point must be listed once \(got \[2,1,0\]\)/);
    expect(read(good.replace('FFD_DEGREE_K= 1\nFFD_BLENDING= BEZIER', 'FFD_BLENDING= BEZIER'))).toMatch(/must describe a 3D box like the mesh \(NDIME= 3\): FFD_DEGREE_K= is missing/);
    expect(read(good.replace('FFD_LEVEL= 0\nFFD_DEGREE_I= 2', 'FFD_DEGREE_I= 2'))).toMatch(/line 19 .*must be "FFD_LEVEL= …" here/);
    expect(read(good.slice(0, good.indexOf('FFD_TAG= TAIL')))).toMatch(/must go on with "FFD_TAG=" \(box 2 of 2\)/);
    expect(read(good.replace('BSPLINE_ORDER_I= 3', 'BSPLINE_ORDER_I= 9'))).toMatch(/box.su2 line 54 .*size\[u\] must be an integer of at least degree \+ 1 = 9/);
    expect(read(fixture('airfoil-2d.su2').replace('1\t1\t1\t0.5\t0.4\t0.5', '1\t1\t1\t0.5\t0.3\t0.5'))).toMatch(/layer k = 1 repeats layer k = 0's x and y \(control point 1 1 differs\)/);
  });
});
