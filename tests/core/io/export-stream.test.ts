// Streamed exports: a grid evaluated slab by slab (evaluateGrid's `rows`, gridSlabs) holds exactly the numbers of
// one whole evaluation, and the streamed writers (surfaceExportLines, gridJsonChunks) write exactly the bytes of
// the whole-grid writers, whatever the slab size — including slabs that split the grid unevenly.
import { describe, expect, it } from 'vitest';
import {
  assertExportFits,
  createLattice,
  evaluateGrid,
  evaluationControl,
  exportValues,
  FfdError,
  exportWorkEstimate,
  gridJsonChunks,
  gridSlabs,
  METHODS,
  slabRowCount,
  splitRows,
  MAX_STREAM_POINTS,
  STREAM_SLAB_POINTS,
  STREAMED_FORMATS,
  surfaceExportLines,
  surfaceSlabs,
  surfaceValues,
  VALUE_FORMATS,
  type Lattice,
  type Method,
} from '../../../src/core';

function wavy(dim: 2 | 3, basis: 'bspline' | 'bernstein' | 'nurbs', size: number[]): Lattice {
  const n = size.reduce((a, b) => a * b, 1);
  return createLattice({
    dim,
    size,
    basis,
    displacements: Array.from({ length: n * dim }, (_, i) => 0.3 * Math.sin(1.7 * i + 0.4)),
    weights: basis === 'nurbs' ? Array.from({ length: n }, (_, i) => 1 + 0.5 * Math.cos(i)) : undefined,
  });
}

const joined = (lines: Iterable<string>) => {
  const parts = Array.from(lines);
  return parts.length === 0 ? '' : parts.join('\n') + '\n';
};

describe('evaluateGrid rows', () => {
  const cases: [string, Lattice, number[], Method[]][] = [
    ['2D B-spline', wavy(2, 'bspline', [6, 5]), [11, 9], ['fast', 'deboor', 'pointwise']],
    ['2D NURBS', wavy(2, 'nurbs', [5, 4]), [10, 7], ['fast', 'deboor', 'pointwise']],
    ['2D Bernstein', wavy(2, 'bernstein', [4, 4]), [9, 8], [...METHODS]],
    ['3D B-spline', wavy(3, 'bspline', [5, 4, 4]), [7, 5, 6], ['fast', 'deboor', 'pointwise']],
    ['3D NURBS Bézier', wavy(3, 'nurbs', [3, 3, 3]), [5, 4, 3], [...METHODS]],
  ];
  for (const [name, lattice, counts, methods] of cases)
    for (const method of methods)
      it(`${name}, ${method}: every row range equals its part of the whole grid, bit for bit`, () => {
        const whole = evaluateGrid(lattice, counts, { method });
        const perRow = (whole.length / counts[0]);
        for (const [start, end] of [[0, 1], [2, 5], [counts[0] - 1, counts[0]], [0, counts[0]]]) {
          const part = evaluateGrid(lattice, counts, { method, rows: { start, end } });
          expect(part.length).toBe((end - start) * perRow);
          expect(Array.from(part)).toEqual(Array.from(whole.subarray(start * perRow, end * perRow)));
        }
      });

  it('writes a range into the matching part of a shared output (a worker\'s rows)', () => {
    const lattice = wavy(2, 'bspline', [6, 6]);
    const counts = [12, 10];
    const shared = new Float64Array(new SharedArrayBuffer(12 * 10 * 2 * 8));
    evaluateGrid(lattice, counts, { rows: { start: 0, end: 5 }, out: shared.subarray(0, 5 * 20) });
    evaluateGrid(lattice, counts, { rows: { start: 5, end: 12 }, out: shared.subarray(5 * 20) });
    expect(Array.from(shared)).toEqual(Array.from(evaluateGrid(lattice, counts)));
  });

  it('a control made once (evaluationControl) gives every range the bits of a fresh one; one of another lattice is refused', () => {
    for (const [name, lattice, counts] of cases)
      for (const output of ['deformed', 'displacement'] as const) {
        const control = evaluationControl(lattice, output);
        const whole = evaluateGrid(lattice, counts, { output });
        const perRow = whole.length / counts[0];
        const part = evaluateGrid(lattice, counts, { output, rows: { start: 1, end: 3 }, control });
        expect(Array.from(part), `${name} ${output}`).toEqual(Array.from(whole.subarray(perRow, 3 * perRow)));
      }
    const [, lattice, counts] = cases[0];
    const other = evaluationControl(cases[1][1], 'deformed');
    // The 2D NURBS control has the same length (20 points × 3) but three numbers per point.
    expect(() => evaluateGrid(lattice, counts, { control: other })).toThrow(
      'control must be evaluationControl of this lattice: 60 numbers, 2 per control point (got "60 numbers, 3 per control point")',
    );
    expect(() => evaluateGrid(lattice, counts, { control: { ctrl: new Float64Array(59), comps: 2 } })).toThrow(FfdError);
  });

  it('refuses a range outside the grid, naming the field and the rule', () => {
    const lattice = wavy(2, 'bspline', [4, 4]);
    expect(() => evaluateGrid(lattice, [5, 5], { rows: { start: 5, end: 6 } })).toThrow(/rows\.start must be an integer from 0 to 4/);
    expect(() => evaluateGrid(lattice, [5, 5], { rows: { start: 2, end: 2 } })).toThrow(/rows\.end must be an integer from 3 to 5/);
    expect(() => evaluateGrid(lattice, [5, 5], { rows: { start: 1.5, end: 3 } })).toThrow(/rows\.start/);
    expect(() => evaluateGrid(lattice, [5, 5], { rows: { start: 0, end: 2 }, out: new Float64Array(19) })).toThrow(/out must have room for 20 numbers/);
  });
});

describe('splitRows', () => {
  it('covers [0, count) with contiguous ranges whose sizes differ by at most one', () => {
    for (const count of [1, 2, 3, 7, 100, 1025])
      for (const parts of [1, 2, 3, 4, 16]) {
        const r = splitRows(count, parts);
        expect(r.length).toBe(Math.min(count, parts));
        expect(r[0].start).toBe(0);
        expect(r[r.length - 1].end).toBe(count);
        for (let i = 1; i < r.length; i++) expect(r[i].start).toBe(r[i - 1].end);
        const sizes = r.map((x) => x.end - x.start);
        expect(Math.min(...sizes)).toBeGreaterThanOrEqual(1);
        expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
      }
    expect(splitRows(10, 3)).toEqual([{ start: 0, end: 3 }, { start: 3, end: 6 }, { start: 6, end: 10 }]);
  });
  it('refuses a count or a number of parts that is not a positive integer, naming it', () => {
    expect(() => splitRows(0, 2)).toThrow(/count.*at least 1/);
    expect(() => splitRows(10, 1.5)).toThrow(/parts.*integer/);
  });
});

describe('gridSlabs', () => {
  it('slabs are whole first-axis samples, at most slabPoints points (at least one sample)', () => {
    expect(slabRowCount([100, 10], 35)).toBe(3);
    expect(slabRowCount([100, 10], 5)).toBe(1);
    expect(slabRowCount([4, 10], 1000)).toBe(4);
    expect(slabRowCount([4, 3, 5], 31)).toBe(2);
    expect(slabRowCount([4096, 4096])).toBe(STREAM_SLAB_POINTS / 4096);
    expect(() => slabRowCount([4, 4], 0)).toThrow(/slabPoints must be an integer of at least 1/);
  });

  it('together hold the whole grid, in order, in one reused buffer', () => {
    const lattice = wavy(3, 'nurbs', [4, 4, 3]);
    const counts = [9, 4, 5];
    const whole = evaluateGrid(lattice, counts, { output: 'displacement' });
    const got: number[] = [];
    const buffers = new Set<ArrayBufferLike>();
    let next = 0;
    for (const slab of gridSlabs(lattice, counts, { output: 'displacement', slabPoints: 45 })) {
      expect(slab.rows.start).toBe(next);
      expect(slab.rows.end - slab.rows.start).toBeLessThanOrEqual(2);
      next = slab.rows.end;
      got.push(...slab.values);
      buffers.add(slab.values.buffer);
    }
    expect(next).toBe(9);
    expect(buffers.size).toBe(1);
    expect(got).toEqual(Array.from(whole));
  });

  it('read the lattice once, at the first slab: a change after it does not reach the later slabs', () => {
    const lattice = wavy(2, 'bspline', [6, 5]);
    const counts = [10, 7];
    const whole = evaluateGrid(lattice, counts);
    const got: number[] = [];
    for (const slab of gridSlabs(lattice, counts, { slabPoints: 14 })) {
      got.push(...slab.values);
      lattice.displacements[7] += 1;
    }
    expect(got).toEqual(Array.from(whole));
  });
});

describe('streamed value exports', () => {
  const lattices: [string, Lattice, number[]][] = [
    ['2D', wavy(2, 'bspline', [5, 4]), [13, 7]],
    ['3D', wavy(3, 'bspline', [4, 3, 3]), [7, 3, 4]],
  ];
  for (const [name, lattice, counts] of lattices)
    for (const format of VALUE_FORMATS)
      for (const output of ['positions', 'displacements'] as const)
        it(`${name} ${format} (${output}): slab by slab, the same bytes as the whole-grid writer`, () => {
          const options = { format, output, name: 'S3', title: 'Surface', decimal: format === 'csv' || format === 'matlab' ? undefined : (',' as const) };
          const expected = exportValues(surfaceValues(lattice, counts, 'fast'), options);
          for (const slabPoints of [1, 10, 29, 10_000])
            expect(joined(surfaceExportLines(lattice, counts, { ...options, method: 'fast', slabPoints }))).toBe(expected);
        });

  it('digits and a non-fast method stream the same bytes too', () => {
    const lattice = wavy(2, 'bernstein', [4, 4]);
    for (const format of STREAMED_FORMATS) {
      const options = { format, digits: 3 };
      const expected = exportValues(surfaceValues(lattice, [10, 10], 'bernstein'), options);
      expect(joined(surfaceExportLines(lattice, [10, 10], { ...options, method: 'bernstein', slabPoints: 23 }))).toBe(expected);
    }
  });

  it('a slab of a whole-document format is refused, naming the streamed formats', () => {
    const lattice = wavy(2, 'bspline', [4, 4]);
    const [slab] = surfaceSlabs(lattice, [8, 8], 'fast', 16);
    expect(() => exportValues(slab, { format: 'latex' })).toThrow(/format is written whole, not in slabs \(the streamed formats: csv, text, table, matlab\) \(got "latex"\)/);
  });
});

describe('streamed JSON grid', () => {
  it('is the same text at any slab size, and holds every evaluated point', () => {
    const lattice = wavy(3, 'nurbs', [4, 4, 4]);
    const counts = [6, 5, 7];
    const whole = evaluateGrid(lattice, counts, { output: 'displacement' });
    const text = Array.from(gridJsonChunks(lattice, counts, { output: 'displacements', slabPoints: 1 << 20 })).join('');
    for (const slabPoints of [1, 34, 70]) expect(Array.from(gridJsonChunks(lattice, counts, { output: 'displacements', slabPoints })).join('')).toBe(text);
    const doc = JSON.parse(text);
    expect(doc).toMatchObject({ format: 'ffd-lab-grid', version: 1, method: 'fast', output: 'displacements', counts });
    expect(doc.values.flat()).toEqual(Array.from(whole));
  });
});

describe('work estimate of streamed formats', () => {
  it('a streamed format needs one slab of arrays, whatever the grid; a whole document needs the grid', () => {
    const streamed = exportWorkEstimate(2, [4096, 4096], ['csv']);
    expect(streamed.bytes).toBe(2 * STREAM_SLAB_POINTS * 2 * 8);
    expect(streamed.largestDocument).toBe(0);
    expect(exportWorkEstimate(2, [4096, 4096], ['json']).bytes).toBe(STREAM_SLAB_POINTS * 2 * 8);
    const latex = exportWorkEstimate(2, [100, 100], ['latex']);
    expect(latex.bytes).toBe(2 * 100 * 100 * 2 * 8 + 2 * 100 * 100 * 2 * 25);
    // A plane larger than a slab is still one whole first-axis sample.
    expect(exportWorkEstimate(3, [2, 512, 512], ['text']).bytes).toBe(2 * 512 * 512 * 3 * 8);
  });

  it('a streamed export is bounded by MAX_STREAM_POINTS, checked before the work: 4096² passes, 8192² does not', () => {
    expect(MAX_STREAM_POINTS).toBe(2 ** 25);
    expect(() => assertExportFits([4096, 4096], exportWorkEstimate(2, [4096, 4096], ['csv']), '--format csv')).not.toThrow();
    expect(() => assertExportFits([8192, 4096], exportWorkEstimate(2, [8192, 4096], ['json']), '--format json')).not.toThrow();
    expect(() => assertExportFits([8192, 4097], exportWorkEstimate(2, [8192, 4097], ['json']), '--format json')).toThrow(
      'grid gives 33562624 samples for --format json, more than the 33554432 samples one streamed export writes (MAX_STREAM_POINTS): sample fewer points (got "8192x4097")',
    );
    // Formats built whole are bounded by memory and document size instead.
    expect(exportWorkEstimate(2, [8192, 8192], ['latex']).streamedPoints).toBe(0);
  });
});
