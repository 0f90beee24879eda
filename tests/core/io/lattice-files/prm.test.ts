import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createLattice, deformedControlPoints, FfdError, mapPoints, PRM_FORMAT, readPrm, writePrm } from '../../../../src/core';

const FIXTURES = 'tests/fixtures/lattice-files/';
const fixture = (name: string) => readFileSync(FIXTURES + name, 'utf8');

/** Row-major 3×3 product. */
const mul = (a: number[], b: number[]) =>
  [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c]));
const rad = (d: number) => (d * Math.PI) / 180;
const rx = (d: number) => [1, 0, 0, 0, Math.cos(rad(d)), -Math.sin(rad(d)), 0, Math.sin(rad(d)), Math.cos(rad(d))];
const ry = (d: number) => [Math.cos(rad(d)), 0, Math.sin(rad(d)), 0, 1, 0, -Math.sin(rad(d)), 0, Math.cos(rad(d))];
const rz = (d: number) => [Math.cos(rad(d)), -Math.sin(rad(d)), 0, Math.sin(rad(d)), Math.cos(rad(d)), 0, 0, 0, 1];

const box = (angles: number[], lengths = [2, 3, 4], origin = [1, 2, 3], size = [2, 2, 2], weights = '') => `[Box info]
n control points x: ${size[0]}
n control points y: ${size[1]}
n control points z: ${size[2]}
box length x: ${lengths[0]}
box length y: ${lengths[1]}
box length z: ${lengths[2]}
box origin x: ${origin[0]}
box origin y: ${origin[1]}
box origin z: ${origin[2]}
rotation angle x: ${angles[0]}
rotation angle y: ${angles[1]}
rotation angle z: ${angles[2]}

[Parameters weights]
${weights || 'parameter x: 0 0 0 0\nparameter y: 0 0 0 0\nparameter z: 0 0 0 0'}
`;

describe('PyGeM .prm', () => {
  it('follows PyGeM: 90° about z turns the box x edge onto +y, the y edge onto −x', () => {
    const [{ lattice }] = readPrm(box([0, 0, 90]), 'z.prm');
    const p = (i: number, j: number, k: number) => Array.from(lattice.base.subarray(((i * 2 + j) * 2 + k) * 3, ((i * 2 + j) * 2 + k) * 3 + 3));
    [[1, 4, 3], [-2, 2, 3], [1, 2, 7]].forEach((want, n) => {
      const got = n === 0 ? p(1, 0, 0) : n === 1 ? p(0, 1, 0) : p(0, 0, 1);
      got.forEach((v, c) => expect(v).toBeCloseTo(want[c], 14));
    });
  });

  it('turns about z first, then y, then x: R = Rx·Ry·Rz (90° x and 90° z put the x edge on +z)', () => {
    const [{ lattice }] = readPrm(box([90, 0, 90]), 'xz.prm');
    const corner = Array.from(lattice.base.subarray(12, 15)); // (1, 0, 0)
    [1, 2, 5].forEach((v, c) => expect(corner[c]).toBeCloseTo(v, 14));
  });

  it('puts every edge where Rx(θx)·Ry(θy)·Rz(θz) puts it, for any angles', () => {
    const angles = [30, -20, 65];
    const r = mul(mul(rx(angles[0]), ry(angles[1])), rz(angles[2]));
    const [{ lattice }] = readPrm(box(angles), 'r.prm');
    const lengths = [2, 3, 4];
    for (let a = 0; a < 3; a++) for (let c = 0; c < 3; c++) expect(lattice.frame.axes[a * 3 + c]).toBeCloseTo(lengths[a] * r[c * 3 + a], 14);
  });

  it('reads the rotated fixture: the deformed control points and mapped points are what PyGeM computes', () => {
    const [{ lattice, name }] = PRM_FORMAT.read!(fixture('rotated.prm'), 'rotated.prm');
    expect(name).toBe('');
    expect(lattice.size).toEqual([3, 2, 2]);
    expect(lattice.basis).toBe('bernstein');
    // pygem.FFD.read_parameters('rotated.prm').control_points(deformed=True) and ffd(points), PyGeM at b482f27.
    const pygem = [
      [0.1, -0.2, 0.3], [0.27101007166283436, -0.43492315519647706, 0.7068988406746869],
      [-0.06317591116653481, 0.623172944645501, 0.8438381424823256], [0.1334856712457247, 0.35301131616955234, 1.3117718092582156],
      [1.0254165783983233, 0.1187957775971678, 0.09512587129713784], [1.1474738767111974, 0.13082450579434096, 0.6651761547165225],
      [0.8948758494650955, 0.7773341333135686, 0.5301963852829983], [1.0332507388946228, 0.7070455670461915, 1.0458628544541504],
      [2.135916472476312, 0.5013507107137694, -0.1507230831462968], [2.1218432284594813, 0.20266839999785852, 0.2971505832689626],
      [1.787657245630112, 1.2607644998398366, 0.43408988507660123], [1.9088781773688226, 0.9352309780845236, 0.9632008487902461],
    ].flat();
    const got = deformedControlPoints(lattice);
    pygem.forEach((v, i) => expect(got[i]).toBeCloseTo(v, 13));
    const mapped = mapPoints(lattice, [0.5, 0.2, 0.4, 1.0, 0.3, 0.5, 0.8, 0.1, 0.35]);
    const want = [0.5097927329649947, 0.18763879522703447, 0.3899451519078824, 1.0091326071321187, 0.31962081796410274, 0.518067609216643,
      0.8116748067226344, 0.12201245010640283, 0.3603665750296556];
    want.forEach((v, i) => expect(mapped.points[i]).toBeCloseTo(v, 13));
  });

  it('round trips FFD Lab → .prm → FFD Lab: the same lattice and deformed points to 1e-12', () => {
    const [{ lattice }] = readPrm(fixture('rotated.prm'), 'rotated.prm');
    const [{ lattice: back }] = readPrm(writePrm(lattice, { deformed: true }), 'back.prm');
    const close = (a: ArrayLike<number>, b: ArrayLike<number>) => Array.from(a).forEach((v, i) => expect(b[i]).toBeCloseTo(v, 12));
    expect(back.size).toEqual(lattice.size);
    close(lattice.frame.origin, back.frame.origin);
    close(lattice.frame.axes, back.frame.axes);
    close(lattice.base, back.base);
    close(lattice.displacements, back.displacements);
    const pts = [0.5, 0.2, 0.4, 1.0, 0.3, 0.5];
    close(mapPoints(lattice, pts).points, mapPoints(back, pts).points);
  });

  it('writes what PyGeM writes: every index, numbers that read back exactly, zero μ for the undeformed lattice', () => {
    const lattice = createLattice({ dim: 3, size: [2, 3, 2], basis: 'bernstein', frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 1, 0], [0, 0, 0.5]] } });
    lattice.displacements[3 * 3 + 1] = 0.25; // control point (0, 1, 1) up y by a quarter of the box's 1
    const text = writePrm(lattice, { deformed: true });
    expect(text).toContain('n control points y: 3');
    expect(text).toContain('rotation angle z: 0');
    expect(text).toMatch(/parameter y: 0 {3}0 {3}0 {3}0\n {13}0 {3}0 {3}1 {3}0\n {13}0 {3}1 {3}0 {3}0\n {13}0 {3}1 {3}1 {3}0\.25\n/);
    expect(writePrm(lattice)).not.toContain('0.25');
  });

  it('refuses what a .prm cannot hold: 2D, B-spline, a skewed frame, points off the box', () => {
    expect(() => writePrm(createLattice({ dim: 2, size: [3, 3], basis: 'bernstein' }))).toThrow(/lattice.dim must be 3: a PyGeM parameter file holds a 3D box/);
    expect(() => writePrm(createLattice({ dim: 3, size: [5, 3, 3] }))).toThrow(/must be Bernstein/);
    expect(() => writePrm(createLattice({ dim: 3, size: [2, 2, 2], basis: 'bernstein', frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [1, 1, 0], [0, 0, 1]] } }))).toThrow(/must be a rotated box/);
    const pts = Array.from({ length: 8 }, (_, n) => [n >> 2, (n >> 1) & 1, n & 1]);
    pts[7] = [1, 1, 1.5];
    expect(() => writePrm(createLattice({ dim: 3, size: [2, 2, 2], basis: 'bernstein', points: pts }))).toThrow(/lattice.points\[7\].*PyGeM spaces the control points evenly/);
  });

  it('refuses bad files with the file, the line and the rule', () => {
    const err = (text: string) => {
      try {
        readPrm(text, 'box.prm');
      } catch (e) {
        expect(e).toBeInstanceOf(FfdError);
        return (e as Error).message;
      }
      throw new Error('no error');
    };
    expect(err(fixture('bad-index.prm'))).toBe('box.prm line 17 ("5   0   0   0.1") index i must be from 0 to 2 (the lattice\'s 3 points along x) (got 5)');
    expect(err(box([0, 0, 0], undefined, undefined, undefined, 'parameter x: 0 0 -1 0\nparameter y: 0 0 0 0\nparameter z: 0 0 0 0'))).toMatch(/line 16 .* index k must be from 0 to 1/);
    expect(err(box([0, 0, 0], undefined, undefined, undefined, 'parameter x: 0 0 0\nparameter y: 0 0 0 0\nparameter z: 0 0 0 0'))).toMatch(/must be a line "i j k value"/);
    expect(err(box([0, 0, 0], undefined, undefined, undefined, 'parameter x: 0 0 0 nan\nparameter y: 0 0 0 0\nparameter z: 0 0 0 0'))).toMatch(/value must be a finite decimal number \(got "nan"\)/);
    expect(err(box([0, 0, 0], undefined, undefined, undefined, 'parameter x: 0 0 0 0\nparameter y: 0 0 0 0'))).toBe('box.prm [Parameters weights] "parameter z" must be set: PyGeM reads it (got nothing)');
    expect(err(box([0, 0, 'x' as unknown as number]))).toMatch(/line 13 .* rotation angle z must be a finite decimal number/);
    expect(err(box([0, 0, 0], undefined, undefined, [2, 1, 2]))).toMatch(/box.prm line 2 .*size\[v\] must be an integer from 2/);
    expect(err(box([0, 0, 0], [1, 0, 1]))).toMatch(/frame.axes must be linearly independent/);
    expect(err('n control points x: 2\n')).toMatch(/line 1 .* must follow a \[section\] header/);
    expect(err(box([0, 0, 0]) + '[Box info]\n')).toMatch(/section must appear once/);
  });
});
