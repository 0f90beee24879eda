/**
 * ∂X/∂P and ∂X/∂w (docs/mathematics.md#sensitivities) against central finite differences of mapPoints and
 * evaluateAtNormalised on random lattices of every basis, 2D and 3D; the adjoint product against the dense
 * transpose product; the writers read back.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  adjointProduct,
  assertSensitivityFits,
  basisRow,
  controlCount,
  createLattice,
  evaluateAtNormalised,
  exportAdjointCsv,
  exportSensitivity,
  localToWorld,
  mapPoints,
  MAX_SENSITIVITY_ENTRIES,
  parseCsv,
  sensitivityMatrix,
  type CsrMatrix,
  type Lattice,
  worldToLocal,
  type LatticeOptions,
} from '../../../src/core';
import { mulberry32, randomKnots } from '../../util/random-lattice';

type Kind = 'bernstein' | 'bspline clamped' | 'bspline uniform' | 'bspline explicit' | 'nurbs clamped' | 'nurbs uniform';
const KINDS: Kind[] = ['bernstein', 'bspline clamped', 'bspline uniform', 'bspline explicit', 'nurbs clamped', 'nurbs uniform'];

/** A random lattice of the kind: sizes 2..5, degrees 1..3, a sheared frame, random displacements and weights. */
function lattice(kind: Kind, dim: 2 | 3, seed: number): Lattice {
  const rand = mulberry32(seed);
  const size: number[] = [];
  const degree: number[] = [];
  for (let a = 0; a < dim; a++) {
    const n = 2 + Math.floor(rand() * (dim === 2 ? 4 : 3));
    size.push(n);
    degree.push(kind === 'bernstein' ? n - 1 : 1 + Math.floor(rand() * Math.min(3, n - 1)));
  }
  const [basis, knots] = kind.split(' ') as [LatticeOptions['basis'], string | undefined];
  const options: LatticeOptions = { dim, size, degree, basis };
  if (knots === 'explicit') options.knots = size.map((n, a) => randomKnots(rand, n, degree[a]));
  else if (knots) options.knots = knots as 'clamped' | 'uniform';
  const count = size.reduce((x, y) => x * y, 1);
  if (basis === 'nurbs') options.weights = Array.from({ length: count }, () => 0.4 + 1.6 * rand());
  options.frame = {
    origin: Array.from({ length: dim }, () => 2 * rand() - 1),
    axes: Array.from({ length: dim }, (_, a) => Array.from({ length: dim }, (_, c) => (a === c ? 1 + 2 * rand() : 0.6 * rand() - 0.3))),
  };
  options.displacements = Array.from({ length: count * dim }, () => rand() - 0.5);
  return createLattice(options);
}

/** Normalised parameters: random, plus the corners and the middle (knots of every clamped vector). */
function parameters(dim: number, count: number, seed: number): Float64Array {
  const rand = mulberry32(seed);
  const out = new Float64Array(count * dim);
  for (let e = 0; e < out.length; e++) out[e] = rand();
  out.fill(0, 0, dim);
  out.fill(1, dim, 2 * dim);
  out.fill(0.5, 2 * dim, 3 * dim);
  return out;
}

/** World points at the parameters (inside the frame), then two outside it. */
function worldPoints(lat: Lattice, params: Float64Array): Float64Array {
  const dim = lat.dim;
  const m = params.length / dim;
  const out = new Float64Array((m + 2) * dim);
  for (let r = 0; r < m; r++) localToWorld(lat.frame, params, r * dim, out, r * dim);
  const far = new Float64Array(dim).fill(3);
  localToWorld(lat.frame, far, 0, out, m * dim);
  far[0] = -0.5;
  localToWorld(lat.frame, far, 0, out, (m + 1) * dim);
  return out;
}

function dense(A: CsrMatrix): Float64Array[] {
  const rows = Array.from({ length: A.rows }, () => new Float64Array(A.cols));
  for (let r = 0; r < A.rows; r++) for (let e = A.rowPtr[r]; e < A.rowPtr[r + 1]; e++) rows[r][A.colIdx[e]] = A.values[e];
  return rows;
}

/** All deformed coordinates of the points (world: mapPoints; parameters: evaluateAtNormalised, one at a time). */
function deformed(lat: Lattice, points: Float64Array, world: boolean): Float64Array {
  if (world) return mapPoints(lat, points).points;
  const dim = lat.dim;
  const out = new Float64Array(points.length);
  for (let r = 0; r < points.length / dim; r++) out.set(evaluateAtNormalised(lat, points.subarray(r * dim, r * dim + dim)), r * dim);
  return out;
}

/** Central difference of all deformed coordinates with respect to one number of `array` (restored after). */
function central(lat: Lattice, points: Float64Array, world: boolean, array: Float64Array, at: number, h: number): Float64Array {
  const keep = array[at];
  array[at] = keep + h;
  const plus = deformed(lat, points, world);
  array[at] = keep - h;
  const minus = deformed(lat, points, world);
  array[at] = keep;
  return plus.map((p, e) => (p - minus[e]) / (2 * h));
}

/** |a − b| over the largest |entry| of the analytic column (1e-7 relative; a zero column must be zero to 1e-9). */
function relative(fd: ArrayLike<number>, exact: ArrayLike<number>): number {
  let scale = 0;
  let err = 0;
  for (let e = 0; e < exact.length; e++) {
    scale = Math.max(scale, Math.abs(exact[e]));
    err = Math.max(err, Math.abs(fd[e] - exact[e]));
  }
  return err / Math.max(scale, 1e-2);
}

const CASES = KINDS.flatMap((kind) => [2, 3].flatMap((dim) => [1, 2, 3].map((seed) => ({ kind, dim: dim as 2 | 3, seed }))));

describe('sensitivityMatrix: ∂X/∂P equals central finite differences', () => {
  for (const { kind, dim, seed } of CASES)
    for (const input of ['parameters', 'world'] as const)
      it(`${kind}, ${dim}D, seed ${seed}, ${input}`, () => {
        const lat = lattice(kind, dim, 100 * seed + dim);
        const params = parameters(dim, 8, seed);
        const points = input === 'world' ? worldPoints(lat, params) : params;
        const sens = sensitivityMatrix(lat, points, { input });
        const S = dense(sens.dXdP);
        const m = points.length / dim;
        expect(sens.dXdP.rows).toBe(m);
        expect(sens.dXdP.cols).toBe(controlCount(lat));
        for (let i = 0; i < controlCount(lat); i++)
          for (let d = 0; d < dim; d++) {
            const fd = central(lat, points, input === 'world', lat.displacements, i * dim + d, 1e-3);
            const exact = new Float64Array(m * dim);
            for (let r = 0; r < m; r++) exact[r * dim + d] = S[r][i];
            expect(relative(fd, exact), `control ${i}, coordinate ${d}`).toBeLessThan(1e-7);
          }
        if (input === 'world') {
          expect(Array.from(sens.inside)).toEqual(Array.from(mapPoints(lat, points).inside));
          expect(Array.from(sens.inside.subarray(m - 2))).toEqual([0, 0]);
        }
        for (let r = 0; r < m; r++) {
          const sum = S[r].reduce((a, b) => a + b, 0);
          if (sens.inside[r]) expect(sum).toBeCloseTo(1, 13);
          else expect(sens.dXdP.rowPtr[r + 1] - sens.dXdP.rowPtr[r]).toBe(0);
        }
      });
});

describe('sensitivityMatrix: ∂X/∂w equals central finite differences (NURBS)', () => {
  for (const { kind, dim, seed } of CASES.filter((c) => c.kind.startsWith('nurbs')))
    for (const input of ['parameters', 'world'] as const)
      it(`${kind}, ${dim}D, seed ${seed}, ${input}`, () => {
        const lat = lattice(kind, dim, 100 * seed + dim);
        const params = parameters(dim, 8, seed + 10);
        const points = input === 'world' ? worldPoints(lat, params) : params;
        const sens = sensitivityMatrix(lat, points, { input, weights: true });
        const W = dense(sens.dXdW!);
        const m = points.length / dim;
        expect(sens.dXdW!.rows).toBe(m * dim);
        for (let i = 0; i < controlCount(lat); i++) {
          const fd = central(lat, points, input === 'world', lat.weights!, i, 1e-5 * lat.weights![i]);
          expect(relative(fd, W.map((row) => row[i])), `weight ${i}`).toBeLessThan(1e-7);
        }
      });
});

describe('sensitivityMatrix: ∂X/∂w is scale-invariant', () => {
  it('Σ_i w_i ∂X/∂w_i = Σ_i R_i (P_i − X) = 0 at every point', () => {
    for (const dim of [2, 3] as const) {
      const lat = lattice('nurbs uniform', dim, 31 + dim);
      const { dXdW } = sensitivityMatrix(lat, parameters(dim, 10, 4), { input: 'parameters', weights: true });
      for (let r = 0; r < dXdW!.rows; r++) {
        let sum = 0;
        for (let e = dXdW!.rowPtr[r]; e < dXdW!.rowPtr[r + 1]; e++) sum += lat.weights![dXdW!.colIdx[e]] * dXdW!.values[e];
        expect(Math.abs(sum)).toBeLessThan(1e-14);
      }
    }
  });
});

describe('sensitivityMatrix: layout and validation', () => {
  it('CSR: rows in input order, columns ascending, the basis row of basisRow, exact zeros not stored', () => {
    const lat = createLattice({ size: [4, 4], degree: [2, 3], basis: 'nurbs', weights: Array.from({ length: 16 }, (_, i) => 1 + (i % 3) / 2) });
    const params = Float64Array.from([0.5, 0.25, 0, 0, 1, 1, 0.3, 0.7]);
    const { dXdP } = sensitivityMatrix(lat, params, { input: 'parameters' });
    for (let r = 0; r < 4; r++) {
      const row = basisRow(lat, params.subarray(2 * r, 2 * r + 2));
      const cols = Array.from(dXdP.colIdx.subarray(dXdP.rowPtr[r], dXdP.rowPtr[r + 1]));
      expect(cols).toEqual(Array.from(row.keys()).filter((i) => row[i] !== 0));
      expect(Array.from(dXdP.values.subarray(dXdP.rowPtr[r], dXdP.rowPtr[r + 1]))).toEqual(cols.map((i) => row[i]));
    }
    // At the corner (0, 0) of a clamped lattice only P_00 acts; u = 0.5 is a knot of 0,0,0,0.5,1,1,1: 2 non-zeros.
    expect(dXdP.rowPtr[2] - dXdP.rowPtr[1]).toBe(1);
    expect(dXdP.colIdx[dXdP.rowPtr[1]]).toBe(0);
    expect(dXdP.values[dXdP.rowPtr[1]]).toBe(1);
    expect(dXdP.rowPtr[3] - dXdP.rowPtr[2]).toBe(1);
    expect(dXdP.colIdx[dXdP.rowPtr[2]]).toBe(15);
    expect(dXdP.rowPtr[1] - dXdP.rowPtr[0]).toBe(2 * 4);
  });
  it('refuses bad input, naming the field, value and rule', () => {
    const lat = createLattice({ size: [4, 4] });
    expect(() => sensitivityMatrix(lat, [0.5, 1.5], { input: 'parameters' })).toThrow(/points\[1\] must be a normalised parameter in \[0, 1\] \(got 1.5\)/);
    expect(() => sensitivityMatrix(lat, [0.5, NaN], { input: 'world' })).toThrow(/points\[1\] must be a finite number/);
    expect(() => sensitivityMatrix(lat, [0.5, 0.5, 0.5], { input: 'parameters' })).toThrow(/points must hold whole points of 2 coordinates/);
    expect(() => sensitivityMatrix(lat, [0.5, 0.5], { input: 'parameters', weights: true })).toThrow(/weights needs a NURBS lattice/);
    expect(() => sensitivityMatrix(lat, [0.5, 0.5], { input: 'uvw' as 'world' })).toThrow(/input must be one of parameters, world/);
  });
  it('checks MAX_SENSITIVITY_ENTRIES before reading or allocating anything', () => {
    const lat = createLattice({ size: [4, 4, 4], basis: 'nurbs' });
    const fits = MAX_SENSITIVITY_ENTRIES / 64;
    expect(() => assertSensitivityFits(lat, fits)).not.toThrow();
    expect(() => assertSensitivityFits(lat, fits + 1)).toThrow(/MAX_SENSITIVITY_ENTRIES/);
    expect(() => assertSensitivityFits(lat, fits / 4 + 1, true)).toThrow(/× \(1 \+ 3\) with the weights/);
    const huge = new Proxy({ length: 3 * (fits + 1) } as ArrayLike<number>, {
      get: (t, k) => (k === 'length' ? t.length : Number.NaN),
    });
    expect(() => sensitivityMatrix(lat, huge, { input: 'world' })).toThrow(/must give at most 16777216 sensitivity entries/);
  });
});

/** The dense transpose product Aᵀ Y (Y with k columns), written out. */
function denseTransposeProduct(A: Float64Array[], Y: ArrayLike<number>, k: number): Float64Array {
  const cols = A[0].length;
  const out = new Float64Array(cols * k);
  for (let i = 0; i < cols; i++) for (let c = 0; c < k; c++) for (let r = 0; r < A.length; r++) out[i * k + c] += A[r][i] * Y[r * k + c];
  return out;
}

describe('adjointProduct', () => {
  for (const kind of ['bspline clamped', 'nurbs uniform', 'bernstein'] as const)
    for (const dim of [2, 3] as const)
      it(`∂I/∂P = Sᵀ ∂I/∂X and ∂I/∂w = (∂X/∂w)ᵀ ∂I/∂X as dense products, ${kind} ${dim}D`, () => {
        const lat = lattice(kind, dim, 7 + dim);
        const points = worldPoints(lat, parameters(dim, 12, 5));
        const nurbs = lat.weights !== null;
        const sens = sensitivityMatrix(lat, points, { input: 'world', weights: nurbs });
        const rand = mulberry32(99);
        const g = Float64Array.from({ length: points.length }, () => 2 * rand() - 1);
        const { dIdP, dIdW } = adjointProduct(sens, g);
        const rows: Float64Array[] = [];
        for (let r = 0; r < points.length / dim; r++) {
          const row = new Float64Array(controlCount(lat));
          if (sens.inside[r]) basisRow(lat, mapParams(lat, points, r), row);
          rows.push(row);
        }
        const want = denseTransposeProduct(rows, g, dim);
        for (let e = 0; e < want.length; e++) expect(dIdP[e]).toBeCloseTo(want[e], 13);
        if (nurbs) {
          const wantW = denseTransposeProduct(dense(sens.dXdW!), g, 1);
          for (let e = 0; e < wantW.length; e++) expect(dIdW![e]).toBeCloseTo(wantW[e], 13);
        } else expect(dIdW).toBeNull();
      });
  it('refuses a gradient of the wrong length or with a non-finite entry', () => {
    const lat = createLattice({ size: [3, 3] });
    const sens = sensitivityMatrix(lat, [0.5, 0.5, 0.1, 0.2], { input: 'parameters' });
    expect(() => adjointProduct(sens, [1, 2, 3])).toThrow(/dIdX must hold 2 numbers for each of the 2 points \(4 numbers\) \(got 3\)/);
    expect(() => adjointProduct(sens, [1, 2, Infinity, 0])).toThrow(/dIdX\[2\] must be a finite number/);
  });
});

/** The frame's local coordinates of world point r, clamped to [0, 1] (inside points only), for basisRow. */
function mapParams(lat: Lattice, points: Float64Array, r: number): Float64Array {
  return worldToLocal(lat.frame, points, r * lat.dim, new Float64Array(lat.dim)).map((s) => Math.min(1, Math.max(0, s)));
}

/** A small Matrix Market coordinate reader (1-based), for the read-back test. */
function readMtx(text: string): { rows: number; cols: number; entries: [number, number, number][]; comments: string[] } {
  const lines = text.split('\n');
  expect(lines[0]).toBe('%%MatrixMarket matrix coordinate real general');
  let at = 1;
  const comments: string[] = [];
  while (lines[at].startsWith('%')) comments.push(lines[at++]);
  const [rows, cols, nnz] = lines[at++].split(' ').map(Number);
  const entries = lines.slice(at, at + nnz).map((l) => l.split(' ').map(Number) as [number, number, number]);
  expect(lines.slice(at + nnz)).toEqual(['']);
  return { rows, cols, entries, comments };
}

describe('the sensitivity writers', () => {
  const lat = lattice('nurbs clamped', 3, 42);
  const points = worldPoints(lat, parameters(3, 6, 8));
  const sens = sensitivityMatrix(lat, points, { input: 'world', weights: true });
  const triplets = (A: CsrMatrix, base: number) =>
    Array.from({ length: A.rows }, (_, r) => Array.from({ length: A.rowPtr[r + 1] - A.rowPtr[r] }, (_, q) => [r + base, A.colIdx[A.rowPtr[r] + q] + base, A.values[A.rowPtr[r] + q]])).flat();

  it('Matrix Market: 1-based triplets that read back to the same doubles, comments naming the lattice and the indices', () => {
    for (const matrix of ['dXdP', 'dXdw'] as const) {
      const A = matrix === 'dXdP' ? sens.dXdP : sens.dXdW!;
      const mtx = readMtx(exportSensitivity(lat, sens, { format: 'mtx', matrix, name: 'wing box' }));
      expect([mtx.rows, mtx.cols]).toEqual([A.rows, A.cols]);
      expect(mtx.entries).toEqual(triplets(A, 1));
      expect(mtx.comments[0]).toBe(`% FFD Lab sensitivity ${matrix === 'dXdP' ? 'dX/dP' : 'dX/dw'} of "wing box": 3D lattice ${lat.size.join('x')}, nurbs, degree ${lat.degree.join(',')}, clamped knots`);
      expect(mtx.comments.join('\n')).toContain(`column 1 + (i*${lat.size[1]} + j)*${lat.size[2]} + k is control point (i,j,k)`);
      expect(mtx.comments.join('\n')).toContain('2 of the 8 points lie outside the frame: their rows are zero');
    }
  });
  it.runIf(spawnSync('/usr/bin/python3', ['-c', 'import scipy.io']).status === 0)('Matrix Market: scipy.io.mmread reads the same matrix', () => {
    const dir = mkdtempSync(join(tmpdir(), 'ffd-mtx-'));
    const file = join(dir, 'S.mtx');
    writeFileSync(file, exportSensitivity(lat, sens, { format: 'mtx', matrix: 'dXdw', name: 'Flügel' }));
    const py = 'import sys, json, scipy.io\nA = scipy.io.mmread(sys.argv[1]).tocsr()\nA.sort_indices()\nprint(json.dumps({"shape": list(A.shape), "indptr": A.indptr.tolist(), "indices": A.indices.tolist(), "data": [repr(x) for x in A.data]}))';
    const r = spawnSync('/usr/bin/python3', ['-c', py, file], { encoding: 'utf8' });
    expect(r.stderr).toBe('');
    const got = JSON.parse(r.stdout);
    const A = sens.dXdW!;
    expect(got.shape).toEqual([A.rows, A.cols]);
    expect(got.indptr).toEqual(Array.from(A.rowPtr));
    expect(got.indices).toEqual(Array.from(A.colIdx));
    expect(got.data.map(Number)).toEqual(Array.from(A.values));
  });
  it('CSV triplets (0-based) and JSON CSR read back exactly', () => {
    const csv = parseCsv(exportSensitivity(lat, sens, { format: 'csv' }));
    expect(csv[0]).toEqual(['row', 'col', 'value']);
    expect(csv.slice(1).map((r) => r.map(Number))).toEqual(triplets(sens.dXdP, 0));
    const doc = JSON.parse(exportSensitivity(lat, sens, { format: 'json', matrix: 'dXdw' }));
    expect(doc).toMatchObject({ format: 'ffd-lab-sensitivity', version: 1, matrix: 'dXdw', rows: 24, cols: controlCount(lat), nnz: sens.dXdW!.values.length });
    expect(doc.rowPtr).toEqual(Array.from(sens.dXdW!.rowPtr));
    expect(doc.colIdx).toEqual(Array.from(sens.dXdW!.colIdx));
    expect(doc.values).toEqual(Array.from(sens.dXdW!.values));
    expect(doc.rowMeaning).toMatch(/^row m\*3 \+ d is coordinate d = 0\.\.2 \(x, y, z\) of point m \(m from 0\)/);
  });
  it('refuses ∂X/∂w without the weights and an unknown format', () => {
    const plain = sensitivityMatrix(lat, points, { input: 'world' });
    expect(() => exportSensitivity(lat, plain, { format: 'mtx', matrix: 'dXdw' })).toThrow(/matrix needs a sensitivity computed with the weights/);
    expect(() => exportSensitivity(lat, plain, { format: 'xml' as 'csv' })).toThrow(/format must be one of mtx, csv, json/);
  });
  it('the adjoint CSV: multi-index, gradient per coordinate, dI/dw last', () => {
    const g = new Float64Array(points.length).fill(0.25);
    const csv = parseCsv(exportAdjointCsv(lat, adjointProduct(sens, g)));
    expect(csv[0]).toEqual(['i', 'j', 'k', 'dI/dx', 'dI/dy', 'dI/dz', 'dI/dw']);
    expect(csv.length).toBe(1 + controlCount(lat));
    expect(csv[1].slice(0, 3)).toEqual(['0', '0', '0']);
    expect(csv[csv.length - 1].slice(0, 3)).toEqual(lat.size.map((n) => String(n - 1)));
  });
});
