/**
 * `ffd sensitivity` as a user runs it: ∂X/∂P and ∂X/∂w in every format against central finite differences of the
 * map, the adjoint product against the dense transpose product, --out's rules and the one-line errors.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { controlCount, createLattice, mapPoints, parseCsv, parseScene, serializeScene, type Lattice } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-sensitivity-'));

function scene(file: string, lattice: Lattice): string {
  const path = join(tmp, file);
  writeFileSync(path, serializeScene(lattice, 'test box'));
  return path;
}

/** A sheared 3D NURBS lattice with displacements and weights, and a 2D uniform B-spline lattice. */
const nurbs3 = createLattice({
  dim: 3,
  size: [4, 3, 3],
  degree: [2, 2, 1],
  basis: 'nurbs',
  knots: 'clamped',
  weights: Array.from({ length: 36 }, (_, i) => 0.5 + ((i * 7) % 11) / 8),
  frame: { origin: [0.5, -1, 0.25], axes: [[3, 0.2, 0], [0.1, 2, 0.3], [0, -0.2, 1.5]] },
  displacements: Array.from({ length: 108 }, (_, i) => Math.sin(i) / 4),
});
const uniform2 = createLattice({ size: [5, 4], degree: [3, 2], knots: 'uniform', displacements: Array.from({ length: 40 }, (_, i) => Math.cos(i) / 5) });
const NURBS = scene('nurbs3.json', nurbs3);
const UNIFORM = scene('uniform2.json', uniform2);

/** Points of the undeformed domain: inside the frame (world coordinates), and one outside. */
function pointsCsv(lattice: Lattice, file: string): { path: string; points: Float64Array } {
  const dim = lattice.dim;
  const local = dim === 2 ? [[0.5, 0.5], [0.1, 0.9], [0.73, 0.21], [1, 0], [2, 2]] : [[0.5, 0.5, 0.5], [0.1, 0.9, 0.3], [0.73, 0.21, 0.66], [1, 0, 1], [0.2, 2, 0.5]];
  const o = lattice.frame.origin;
  const a = lattice.frame.axes;
  const points = Float64Array.from(local.flatMap((s) => Array.from({ length: dim }, (_, c) => o[c] + s.reduce((v, sa, k) => v + sa * a[k * dim + c], 0))));
  const lines = ['x,y,z'.slice(0, 2 * dim - 1), ...local.map((_, r) => Array.from(points.subarray(r * dim, r * dim + dim)).join(','))];
  const path = join(tmp, file);
  writeFileSync(path, lines.join('\n') + '\n');
  return { path, points };
}

interface Csr {
  rows: number;
  cols: number;
  rowPtr: number[];
  colIdx: number[];
  values: number[];
}
const dense = (A: Csr) => {
  const d = Array.from({ length: A.rows }, () => new Float64Array(A.cols));
  for (let r = 0; r < A.rows; r++) for (let e = A.rowPtr[r]; e < A.rowPtr[r + 1]; e++) d[r][A.colIdx[e]] = A.values[e];
  return d;
};

/** Central difference of the mapped coordinates with respect to one number of `array` (restored after). */
function central(lattice: Lattice, points: Float64Array, array: Float64Array, at: number, h: number): Float64Array {
  const keep = array[at];
  array[at] = keep + h;
  const plus = mapPoints(lattice, points).points;
  array[at] = keep - h;
  const minus = mapPoints(lattice, points).points;
  array[at] = keep;
  return plus.map((p, e) => (p - minus[e]) / (2 * h));
}

function maxRelative(fd: ArrayLike<number>, exact: ArrayLike<number>): number {
  let scale = 1e-2;
  let err = 0;
  for (let e = 0; e < exact.length; e++) {
    scale = Math.max(scale, Math.abs(exact[e]));
    err = Math.max(err, Math.abs(fd[e] - exact[e]));
  }
  return err / scale;
}

describe('ffd sensitivity: the matrices equal central finite differences of the map', () => {
  for (const [name, lattice, file] of [['3D NURBS', nurbs3, NURBS], ['2D uniform B-spline', uniform2, UNIFORM]] as const)
    it(`dX/dP as JSON, ${name}`, () => {
      const lat = parseScene(readFileSync(file, 'utf8')).lattice;
      const { path, points } = pointsCsv(lattice, `${lattice.dim}d.csv`);
      const r = ffd(['sensitivity', '--scene', file, '--points', path, '--format', 'json']);
      expect(r.code, r.err).toBe(0);
      const doc = JSON.parse(r.out);
      expect(doc).toMatchObject({ format: 'ffd-lab-sensitivity', version: 1, matrix: 'dXdP', name: 'test box', rows: 5, cols: controlCount(lat) });
      expect(r.err).toMatch(/^ffd sensitivity: 5 points × \d+ control points, \d+ non-zeros in dX\/dP, 1 outside the frame \(zero rows\); dX\/dP as json\n$/);
      const S = dense(doc);
      const dim = lat.dim;
      for (let i = 0; i < doc.cols; i++)
        for (let d = 0; d < dim; d++) {
          const exact = new Float64Array(points.length);
          for (let m = 0; m < 5; m++) exact[m * dim + d] = S[m][i];
          expect(maxRelative(central(lat, points, lat.displacements, i * dim + d, 1e-3), exact)).toBeLessThan(1e-7);
        }
    });
  it('dX/dw (--weights) as CSV triplets, 3D NURBS: rows m·3 + d', () => {
    const lat = parseScene(readFileSync(NURBS, 'utf8')).lattice;
    const { path, points } = pointsCsv(nurbs3, 'w3d.csv');
    const r = ffd(['sensitivity', '--scene', NURBS, '--points', path, '--weights', '--format', 'csv']);
    expect(r.code, r.err).toBe(0);
    const rows = parseCsv(r.out);
    expect(rows[0]).toEqual(['row', 'col', 'value']);
    const W = Array.from({ length: 15 }, () => new Float64Array(36));
    for (const [row, col, value] of rows.slice(1).map((c) => c.map(Number))) W[row][col] = value;
    for (let i = 0; i < 36; i++)
      expect(maxRelative(central(lat, points, lat.weights!, i, 1e-5 * lat.weights![i]), W.map((w) => w[i])), `weight ${i}`).toBeLessThan(1e-7);
    expect(W.slice(12).every((w) => w.every((v) => v === 0))).toBe(true);
  });
});

describe('ffd sensitivity: formats and files', () => {
  it('Matrix Market on stdout: header, comments, 1-based entries (and scipy reads it when installed)', () => {
    const r = ffd(['sensitivity', '--scene', UNIFORM, '--grid', '3x2']);
    expect(r.code, r.err).toBe(0);
    const lines = r.out.split('\n');
    expect(lines[0]).toBe('%%MatrixMarket matrix coordinate real general');
    expect(lines[1]).toBe('% FFD Lab sensitivity dX/dP of "test box": 2D lattice 5x4, bspline, degree 3,2, uniform knots');
    const size = lines.find((l) => !l.startsWith('%'))!;
    const [rows, cols, nnz] = size.split(' ').map(Number);
    expect([rows, cols]).toEqual([6, 20]);
    const entries = lines.slice(lines.indexOf(size) + 1, -1).map((l) => l.split(' ').map(Number));
    expect(entries.length).toBe(nnz);
    // Grid sample (a, b) is row 1 + 2a + b; each row sums to 1 (partition of unity).
    for (let row = 1; row <= 6; row++) expect(entries.filter((e) => e[0] === row).reduce((s, e) => s + e[2], 0)).toBeCloseTo(1, 14);
    if (spawnSync('/usr/bin/python3', ['-c', 'import scipy.io']).status !== 0) return;
    const file = join(tmp, 'grid.mtx');
    writeFileSync(file, r.out);
    const py = spawnSync('/usr/bin/python3', ['-c', 'import sys, scipy.io\nA = scipy.io.mmread(sys.argv[1]).toarray()\nprint(A.shape, repr(A.sum(axis=1).tolist()))', file], { encoding: 'utf8' });
    expect(py.stdout.startsWith('(6, 20) [')).toBe(true);
    for (const s of JSON.parse(py.stdout.slice(py.stdout.indexOf('[')))) expect(s).toBeCloseTo(1, 14);
  });
  it('--out: the format from the extension, an existing file only with --force, never through a symbolic link', () => {
    const out = join(tmp, 'S.json');
    const r = ffd(['sensitivity', '--scene', UNIFORM, '--grid', '2', '--out', out]);
    expect(r.code, r.err).toBe(0);
    expect(r.out).toBe('');
    expect(r.err).toMatch(/dX\/dP as json → .*S\.json\n$/);
    expect(JSON.parse(readFileSync(out, 'utf8')).rows).toBe(4);
    const again = ffd(['sensitivity', '--scene', UNIFORM, '--grid', '3', '--out', out]);
    expect([again.code, again.err]).toEqual([2, `ffd: cannot write "${out}" (it exists; give --force to replace it)\n`]);
    expect(JSON.parse(readFileSync(out, 'utf8')).rows).toBe(4);
    expect(ffd(['sensitivity', '--scene', UNIFORM, '--grid', '3', '--out', out, '--force']).code).toBe(0);
    expect(JSON.parse(readFileSync(out, 'utf8')).rows).toBe(9);
    const link = join(tmp, 'link.mtx');
    symlinkSync(join(tmp, 'nowhere.mtx'), link);
    const viaLink = ffd(['sensitivity', '--scene', UNIFORM, '--grid', '3', '--out', link, '--force']);
    expect(viaLink.code).toBe(2);
    expect(viaLink.err).toMatch(/it is a symbolic link/);
    expect(existsSync(join(tmp, 'nowhere.mtx'))).toBe(false);
  });
  it('--parameters reads normalised u,v and gives the rows of the same world points', () => {
    const params = join(tmp, 'uv.csv');
    writeFileSync(params, 'u,v\n0.5,0.5\n0.1,0.9\n0.73,0.21\n1,0\n');
    const { path } = pointsCsv(uniform2, 'world2.csv');
    const a = JSON.parse(ffd(['sensitivity', '--scene', UNIFORM, '--points', params, '--parameters', '--format', 'json']).out);
    const b = JSON.parse(ffd(['sensitivity', '--scene', UNIFORM, '--points', path, '--format', 'json']).out);
    expect(a.rowPtr).toEqual(b.rowPtr.slice(0, 5));
    expect(a.colIdx).toEqual(b.colIdx);
    a.values.forEach((v: number, e: number) => expect(v).toBeCloseTo(b.values[e], 14));
  });
});

describe('ffd sensitivity --adjoint', () => {
  it('prints dI/dP = Sᵀ dI/dX per control point and dI/dw for NURBS, equal to the dense transpose product', () => {
    const { path } = pointsCsv(nurbs3, 'adj3.csv');
    const g = Array.from({ length: 5 }, (_, m) => [Math.sin(m + 1), Math.cos(2 * m), 0.5 - m / 7]);
    const gFile = join(tmp, 'dIdX.csv');
    writeFileSync(gFile, 'dI/dx,dI/dy,dI/dz\n' + g.map((row) => row.join(',')).join('\n') + '\n');
    const r = ffd(['sensitivity', '--scene', NURBS, '--points', path, '--adjoint', gFile]);
    expect(r.code, r.err).toBe(0);
    expect(r.err).toMatch(/dI\/dP and dI\/dw of 36 control points\n$/);
    const rows = parseCsv(r.out);
    expect(rows[0]).toEqual(['i', 'j', 'k', 'dI/dx', 'dI/dy', 'dI/dz', 'dI/dw']);
    expect(rows.length).toBe(37);
    const S = dense(JSON.parse(ffd(['sensitivity', '--scene', NURBS, '--points', path, '--format', 'json']).out));
    const W = dense(JSON.parse(ffd(['sensitivity', '--scene', NURBS, '--points', path, '--format', 'json', '--weights']).out));
    for (let i = 0; i < 36; i++) {
      const cells = rows[1 + i].map(Number);
      expect(cells.slice(0, 3)).toEqual([Math.floor(i / 9), Math.floor(i / 3) % 3, i % 3]);
      for (let d = 0; d < 3; d++) {
        let want = 0;
        for (let m = 0; m < 5; m++) want += S[m][i] * g[m][d];
        expect(cells[3 + d]).toBeCloseTo(want, 14);
      }
      let wantW = 0;
      for (let m = 0; m < 5; m++) for (let d = 0; d < 3; d++) wantW += W[m * 3 + d][i] * g[m][d];
      expect(cells[6]).toBeCloseTo(wantW, 14);
    }
  });
  it('a polynomial lattice has no dI/dw column; the gradient may come from standard input', () => {
    const r = ffd(['sensitivity', '--scene', UNIFORM, '--grid', '2', '--adjoint', '-'], '1,0\n0,1\n1,1\n0,0\n');
    expect(r.code, r.err).toBe(0);
    const rows = parseCsv(r.out);
    expect(rows[0]).toEqual(['i', 'j', 'dI/dx', 'dI/dy']);
    expect(rows.length).toBe(21);
  });
});

describe('ffd sensitivity: errors are one line, exit 2, nothing written', () => {
  const out = join(tmp, 'never.mtx');
  const { path } = pointsCsv(uniform2, 'errors.csv');
  const bad = join(tmp, 'bad-dIdX.csv');
  writeFileSync(bad, '1,2\n3,x4\n');
  const short = join(tmp, 'short-dIdX.csv');
  writeFileSync(short, '1,2\n3,4\n');
  const cases: [string[], RegExp][] = [
    [[], /needs either --points FILE\.csv .* or --grid N\[xM\[xK\]\]/],
    [['--points', path, '--grid', '3'], /needs either --points/],
    [['--grid', '3', '--parameters'], /--parameters applies to --points only/],
    [['--points', path, '--weights'], /--weights needs a NURBS lattice/],
    [['--points', path, '--format', 'xml'], /--format must be one of mtx, csv, json \(got "xml"\)/],
    [['--points', path, '--adjoint', short], /short-dIdX\.csv: 2 gradient rows, but there are 5 points/],
    [['--points', path, '--adjoint', bad], /bad-dIdX\.csv line 2: "x4" is not a finite number \(it .*; column 2\)/],
    [['--points', path, '--adjoint', short, '--format', 'csv'], /--format applies to the matrix; --adjoint prints CSV/],
    [['--points', '-', '--adjoint', '-'], /cannot both read standard input/],
    [['--grid', '4096x4096'], /must give at most 16777216 sensitivity entries \(MAX_SENSITIVITY_ENTRIES\)/],
    [['--points', join(tmp, 'missing.csv')], /cannot read points file ".*missing\.csv" \(no such file\)/],
  ];
  for (const [args, message] of cases)
    it(args.map((a) => (a.startsWith(tmp) ? basename(a) : a)).join(' ') || '(no points)', () => {
      const r = ffd(['sensitivity', '--scene', UNIFORM, ...args, '--out', out]);
      expect(r.code).toBe(2);
      expect(r.err).toMatch(message);
      expect(r.err.trim().split('\n').length).toBe(1);
      expect(r.out).toBe('');
      expect(existsSync(out)).toBe(false);
    });
});
