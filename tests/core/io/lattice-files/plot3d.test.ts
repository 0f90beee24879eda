/**
 * PLOT3D `.xyz` as pyGeo reads FFD lattices (src/core/io/lattice-files/plot3d.ts): hand-made files written from
 * the format's description (multi-block 3D, 2D, a 2D grid written as 3D with nk = 1, bad files), and round trips
 * FFD Lab → PLOT3D → FFD Lab. The writer prints shortest round-trip doubles, so a round trip gives back the very
 * same numbers: the tests compare with toEqual, no tolerance.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { clampedUniformKnots, createLattice, deformedControlPoints, evaluateGrid, mapPoints, type Lattice } from '../../../../src/core';
import { PLOT3D_FORMAT, readPlot3d, writePlot3d } from '../../../../src/core/io/lattice-files/plot3d';
import { mulberry32 } from '../../../util/random-lattice';

const FIXTURES = join(__dirname, '../../../fixtures/lattice-files');
const fixture = (name: string) => readPlot3d(readFileSync(join(FIXTURES, name), 'utf8'), name);
const point = (lat: Lattice, idx: number) => Array.from(lat.base.subarray(idx * lat.dim, (idx + 1) * lat.dim));

describe('PLOT3D reader on hand-made files', () => {
  it('a multi-block 3D file: every block, named, i fastest, as a clamped B-spline of order min(4, n)', () => {
    const blocks = fixture('wing-two-blocks.xyz');
    expect(blocks.map((b) => b.name)).toEqual(['block 1', 'block 2']);
    const [a, b] = blocks.map((x) => x.lattice);
    expect(a.size).toEqual([3, 2, 2]);
    expect(a.degree).toEqual([2, 1, 1]);
    expect(b.size).toEqual([4, 2, 2]);
    expect(b.degree).toEqual([3, 1, 1]);
    expect(b.basis).toBe('bspline');
    expect(b.knotKind).toBe('clamped');
    expect(b.knots[0]).toEqual(clampedUniformKnots(4, 3));
    expect(b.explicitPoints).toBe(true);
    // PLOT3D point (i, j, k) is FFD Lab control point (i, j, k): index ((i·nj + j)·nk + k).
    expect(point(a, (2 * 2 + 1) * 2 + 0)).toEqual([1, 0.2, 0]);
    expect(point(a, (1 * 2 + 0) * 2 + 1)).toEqual([0.5, 0, 2]);
    expect(point(b, (3 * 2 + 1) * 2 + 1)).toEqual([1.1, 0.2, 6]);
    expect(point(b, (1 * 2 + 0) * 2 + 1)).toEqual([0.7, 0, 6]);
    expect(Array.from(b.displacements).every((d) => d === 0)).toBe(true);
    // The frame is the parallelepiped of the corner points.
    expect(Array.from(b.frame.origin)).toEqual([0, 0, 2]);
    expect(Array.from(b.frame.axes)).toEqual([0.9, 0, 0, 0, 0.2, 0, 0.5, 0, 4]);
  });

  it('a 2D file (ni nj, then x and y)', () => {
    const [{ name, lattice }] = fixture('sheared-2d.xyz');
    expect(name).toBe('block 1');
    expect(lattice.dim).toBe(2);
    expect(lattice.size).toEqual([4, 3]);
    expect(lattice.degree).toEqual([3, 2]);
    for (let i = 0; i < 4; i++) for (let j = 0; j < 3; j++) expect(point(lattice, i * 3 + j)).toEqual([i + 0.25 * j, 0.5 * j]);
  });

  it('a 3D file with nk = 1 and one z is a 2D lattice', () => {
    const [{ lattice }] = fixture('flat-nk1.xyz');
    expect(lattice.dim).toBe(2);
    expect(lattice.size).toEqual([3, 2]);
    expect(Array.from(lattice.base)).toEqual([0, 0, 0, 1, 1, 0, 1, 1, 2, 0, 2, 1]);
  });

  it('bad files: one error naming the file, the line and the rule', () => {
    const bad: [string, string][] = [
      ['bad-short-block.xyz', 'bad-short-block.xyz line 8 block 2 (4×2×2 = 16 points) must have 16 x, y, z values each; the file ends after 14 of its z values (got "the end of the file")'],
      ['bad-extra-number.xyz', 'bad-extra-number.xyz line 6 is a number after the last block: the dimensions account for 40 numbers, the file has 41 (got "7")'],
      ['bad-number.xyz', 'bad-number.xyz line 4 block 1 (3×2×2 = 12 points): its y value 5 must be a decimal number such as 0.25, -1.5 or 2e-3 (got "0,2")'],
      ['bad-too-large.xyz', "bad-too-large.xyz line 2 block 1's i dimension must be a whole number from 2 to 4096 (FFD Lab lattices have 2 points per axis at least) (got \"5000\")"],
      ['bad-too-many-points.xyz', 'bad-too-many-points.xyz line 2 block 1 must have at most 1000000 points (it has 2000000) (got "1000x1000x2")'],
      ['bad-flat-z.xyz', 'bad-flat-z.xyz line 5 block 1 (3×2×1 = 6 points) has nk = 1, so it is read as a 2D lattice and every z must be the same (the first is 0) (got "0.5")'],
    ];
    for (const [file, message] of bad) expect(() => fixture(file), file).toThrow(message);
  });

  it('refuses empty files and block counts the file has no dimensions for', () => {
    expect(() => readPlot3d('', 'e.xyz')).toThrow('e.xyz line 1 must start with the number of blocks');
    expect(() => readPlot3d('\n\n3\n2 2 2\n', 'c.xyz')).toThrow('c.xyz line 3 must be the number of blocks, a whole number from 1 that the file has dimensions for (3 more numbers follow) (got "3")');
    expect(() => readPlot3d('x\n', 'x.xyz')).toThrow('x.xyz line 1 must be the number of blocks');
  });

  it('reads the numbers whatever the white space between them, as pyGeo does', () => {
    const a = readPlot3d(readFileSync(join(FIXTURES, 'wing-two-blocks.xyz'), 'utf8').replace(/\n/g, ' \t '), 'one-line.xyz');
    expect(a.map((b) => Array.from(b.lattice.base))).toEqual(fixture('wing-two-blocks.xyz').map((b) => Array.from(b.lattice.base)));
  });
});

/** A pyGeo-shaped lattice (clamped B-spline, degree min(3, n − 1)) with random points and displacements. */
function randomPlot3dLattice(seed: number, dim: 2 | 3): Lattice {
  const rand = mulberry32(seed);
  const size = Array.from({ length: dim }, () => 2 + Math.floor(rand() * (dim === 2 ? 6 : 4)));
  const base = createLattice({ dim, size, frame: { origin: Array.from({ length: dim }, () => rand() - 0.5), axes: Array.from({ length: dim }, (_, a) => Array.from({ length: dim }, (_, c) => (a === c ? 1 + rand() : 0.2 * (rand() - 0.5)))) } });
  const n = base.base.length;
  return createLattice({
    dim,
    size,
    frame: { origin: base.frame.origin, axes: Array.from({ length: dim }, (_, a) => base.frame.axes.subarray(a * dim, (a + 1) * dim)) },
    displacements: Array.from({ length: n }, () => (rand() - 0.5) * 0.3 + (rand() < 0.1 ? 1 / 3 : 0)),
  });
}

describe('PLOT3D round trips FFD Lab → .xyz → FFD Lab', () => {
  for (const dim of [2, 3] as const)
    for (const seed of [1, 2, 3, 4, 5]) {
      it(`${dim}D seed ${seed}: the same lattice, and deformed, the same deformed points`, () => {
        const lat = randomPlot3dLattice(seed * 104729, dim);
        const [undeformed] = readPlot3d(writePlot3d(lat), 'u.xyz');
        expect(undeformed.lattice.size).toEqual(lat.size);
        expect(undeformed.lattice.degree).toEqual(lat.degree);
        expect(undeformed.lattice.knots).toEqual(lat.knots);
        expect(undeformed.lattice.base).toEqual(lat.base);
        // A placed lattice's corner points are its frame's corners: the frame comes back too.
        expect(undeformed.lattice.frame.origin).toEqual(lat.frame.origin);
        for (let i = 0; i < lat.frame.axes.length; i++) expect(undeformed.lattice.frame.axes[i]).toBeCloseTo(lat.frame.axes[i], 14);

        const [deformed] = readPlot3d(PLOT3D_FORMAT.write(lat, { deformed: true }), 'd.xyz');
        expect(deformed.lattice.base).toEqual(deformedControlPoints(lat));
        const counts = lat.size.map((s) => 2 * s + 1);
        expect(evaluateGrid(deformed.lattice, counts)).toEqual(evaluateGrid(lat, counts));
        const inside = evaluateGrid(lat, counts, { output: 'undeformed' });
        const mine = mapPoints(lat, inside).points;
        const back = mapPoints({ ...deformed.lattice, frame: lat.frame }, inside).points;
        expect(back).toEqual(mine);
      });
    }

  it('writes pyGeo\'s layout: the block count, the dimensions, then all x, all y (all z), i fastest', () => {
    const lat = createLattice({ size: [3, 2], points: [[0, 0], [0, 1], [1, 0], [1, 1], [2, 0], [2.5, 1 / 3]] });
    expect(writePlot3d(lat)).toBe('1\n3 2\n0 1 2 0 1 2.5\n0 0 0 1 1 0.3333333333333333\n');
    const lat3 = createLattice({ size: [2, 2, 2] });
    expect(writePlot3d(lat3).split('\n').slice(0, 4)).toEqual(['1', '2 2 2', '0 1 0 1 0 1', '0 1']);
  });

  it('refuses NURBS lattices (the file has no weights)', () => {
    expect(() => writePlot3d(createLattice({ size: [3, 3], basis: 'nurbs' }))).toThrow('lattice.basis must be bernstein or bspline for PLOT3D: the file holds points only, no NURBS weights (got "nurbs")');
  });

  it('the format object', () => {
    expect(PLOT3D_FORMAT.id).toBe('plot3d');
    expect(PLOT3D_FORMAT.dims).toEqual([2, 3]);
    expect(PLOT3D_FORMAT.extensions[0]).toBe('.xyz');
    expect(PLOT3D_FORMAT.read).toBe(readPlot3d);
  });
});

describe('PLOT3D blocks FFD Lab cannot map through', () => {
  it('a block whose corner points span no frame names the line of its dimensions', () => {
    const text = '1\n2 2\n0 1 0 1\n0 0 0 0\n';
    expect(() => readPlot3d(text, 'flat.xyz')).toThrow('flat.xyz line 2 block 1: its corner points must span a frame: frame.axes must be linearly independent (the parallelepiped has no volume)');
  });
});
