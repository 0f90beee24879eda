/**
 * Fuzzing the file readers: OBJ, STL (binary and ASCII), the grid CSV, RFC 4180 CSV and the CLI's points CSV.
 * Each input gives a valid mesh or table, or an FfdError (the points CSV of the CLI: its one-line CliError).
 */
import { describe, expect } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import {
  createLattice,
  cylinder,
  evaluateGrid,
  exportGridCsv,
  FfdError,
  parseCsv,
  parseGridCsv,
  parseObj,
  parseStl,
  serializeAsciiStl,
  serializeBinaryStl,
  serializeObj,
  subdividedBox,
  validateMesh,
  type Mesh,
} from '../../src/core';
import { CliError } from '../../src/cli/args';
import { parsePointsCsv } from '../../src/cli/map';
import { damaged, messyText, readOrRefuse, RUNS } from './arbitraries';

function expectMesh(m: Mesh): void {
  validateMesh(m);
  expect(m.indices.length).toBeGreaterThan(0);
  expect(m.indices.length % 3).toBe(0);
}

const box = subdividedBox([1, 2, 3], 1);
const objText = serializeObj(box);
const asciiStl = serializeAsciiStl(cylinder());
const binaryStl = serializeBinaryStl(box, 'solid box (binary)');
const encode = (s: string) => Uint8Array.from(s, (c) => c.charCodeAt(0) & 0xff);

/** A binary STL damaged: cut, a byte range overwritten, or the triangle count changed. */
const damagedBinary = fc.oneof(
  fc.nat({ max: binaryStl.length }).map((n) => binaryStl.slice(0, n)),
  fc.tuple(fc.nat({ max: binaryStl.length - 1 }), fc.uint8Array({ minLength: 1, maxLength: 16 })).map(([at, bytes]) => {
    const b = binaryStl.slice();
    b.set(bytes.subarray(0, b.length - at), at);
    return b;
  }),
  fc.oneof(fc.nat({ max: 40 }), fc.constantFrom(0, 2 ** 32 - 1, 12, 13)).map((n) => {
    const b = binaryStl.slice();
    new DataView(b.buffer).setUint32(80, n, true);
    return b;
  }),
  fc.uint8Array({ maxLength: 400 }),
);

describe('fuzz: meshes', () => {
  test.prop([fc.oneof(damaged(objText, 3), messyText)], RUNS(2000, 1320))('parseObj: a mesh with triangles or an FfdError', (text) => {
    const r = readOrRefuse(() => parseObj(text));
    if (!(r instanceof FfdError)) expectMesh(r);
  });
  test.prop([fc.oneof(damaged(asciiStl.slice(0, 1500) + 'endsolid\n', 3).map(encode), messyText.map(encode))], RUNS(1500, 1321))(
    'parseStl (ASCII): a mesh with triangles or an FfdError',
    (bytes) => {
      const r = readOrRefuse(() => parseStl(bytes));
      if (!(r instanceof FfdError)) expectMesh(r);
    },
  );
  test.prop([damagedBinary], RUNS(1500, 1322))('parseStl (binary): a mesh with triangles or an FfdError', (bytes) => {
    const r = readOrRefuse(() => parseStl(bytes));
    if (!(r instanceof FfdError)) expectMesh(r);
  });
});

describe('fuzz: CSV', () => {
  const l = createLattice({ size: [3, 3], displacements: Array.from({ length: 18 }, (_, i) => Math.sin(i) / 3) });
  const counts = [4, 3];
  const grid = exportGridCsv(evaluateGrid(l, counts), evaluateGrid(l, counts, { output: 'displacement' }), counts);
  test.prop([fc.oneof(damaged(grid, 3), messyText)], RUNS(2000, 1330))('parseGridCsv: a complete grid or an FfdError', (text) => {
    const r = readOrRefuse(() => parseGridCsv(text));
    if (!(r instanceof FfdError)) {
      const total = r.counts.reduce((a, b) => a * b, 1);
      expect(r.positions.length).toBe(total * r.dim);
      for (const v of r.positions) expect(Number.isFinite(v)).toBe(true);
      for (const v of r.displacements) expect(Number.isFinite(v)).toBe(true);
    }
  });
  test.prop([fc.oneof(damaged('a,"b ""q"", c",3\n"x\ny",,\r\n', 3), messyText)], RUNS(2000, 1331))('parseCsv: records of cells or an FfdError', (text) => {
    const r = readOrRefuse(() => parseCsv(text));
    if (!(r instanceof FfdError)) for (const row of r) for (const cell of row) expect(typeof cell).toBe('string');
  });
  const points = '# points\nx,y\n0.5,0.25\n-1e-3,2\n\n3.,.5\n';
  test.prop([fc.oneof(damaged(points, 3), messyText), fc.constantFrom(2, 3)], RUNS(2000, 1332))(
    "the CLI's points CSV: finite points, or its one-line error",
    (text, dim) => {
      const r = readOrRefuse(() => parsePointsCsv(text, dim, 'points.csv'), (e) => e instanceof CliError || e instanceof FfdError);
      if (r instanceof Float64Array) {
        expect(r.length % dim).toBe(0);
        for (const v of r) expect(Number.isFinite(v)).toBe(true);
      } else expect(r.message).toMatch(/^points\.csv/);
    },
  );
});
