// `ffd eval` on worker threads: the slabs of a grid evaluated and formatted by a pool of workers and written in
// order give byte for byte the output of one thread (every streamed format, 2D and 3D, any slab size), and
// --threads is checked like every other flag.
import { afterAll, describe, expect, it } from 'vitest';
import { createLattice, exportGridJson, surfaceExportLines, type Lattice, type ValueExportOptions } from '../../src/core';
import { writeGridStreamed } from '../../src/cli/eval-stream';
import { LineWriter } from '../../src/cli/output';
import { AUTO_THREAD_POINTS, threadCount, ThreadPool } from '../../src/cli/thread-pool';
import { ffd } from '../util/ffd';

function wavy(size: number[], basis: 'bspline' | 'bernstein' | 'nurbs'): Lattice {
  const n = size.reduce((a, b) => a * b, 1);
  const dim = size.length as 2 | 3;
  return createLattice({
    dim,
    size,
    basis,
    degree: basis === 'bernstein' ? undefined : 2,
    weights: basis === 'nurbs' ? Array.from({ length: n }, (_, i) => 0.5 + (i % 3) * 0.4) : undefined,
    displacements: Array.from({ length: n * dim }, (_, i) => 0.2 * Math.sin(1.3 * i + 0.4)),
  });
}

function collect(): { w: LineWriter; text: () => string } {
  const parts: string[] = [];
  return { w: new LineWriter((c) => void parts.push(c)), text: () => parts.join('') };
}

const pool = new ThreadPool(3);
afterAll(() => pool.close());

describe('writeGridStreamed on worker threads', () => {
  const cases: [string, Lattice, number[]][] = [
    ['2D B-spline', wavy([5, 4], 'bspline'), [37, 23]],
    ['2D NURBS', wavy([4, 5], 'nurbs'), [29, 31]],
    ['3D Bernstein', wavy([3, 3, 4], 'bernstein'), [11, 7, 9]],
  ];
  const formats: ValueExportOptions[] = [
    { format: 'csv' },
    { format: 'text', output: 'displacements', digits: 6 },
    { format: 'table', decimal: ',' },
    { format: 'matlab', title: 'a title', name: 'M' },
  ];
  for (const [name, lattice, counts] of cases)
    for (const options of formats)
      it(`${name}, ${options.format}: the same bytes as one thread, in slabs of 100 points on 3 workers`, async () => {
        const one = [...surfaceExportLines(lattice, counts, options)].map((l) => l + '\n').join('');
        const out = collect();
        await writeGridStreamed(lattice, counts, { kind: 'lines', options }, out.w, { pool, slabPoints: 100 });
        out.w.flush();
        expect(out.text().length).toBe(one.length);
        expect(out.text()).toBe(one);
      });

  it('JSON: the same document as exportGridJson, positions and displacements, 2D and 3D', async () => {
    for (const [, lattice, counts] of cases)
      for (const output of ['positions', 'displacements'] as const) {
        const out = collect();
        await writeGridStreamed(lattice, counts, { kind: 'json', options: { output } }, out.w, { pool, slabPoints: 50 });
        out.w.flush();
        expect(out.text()).toBe(exportGridJson(lattice, counts, { output }));
        expect(JSON.parse(out.text()).values).toHaveLength(counts.reduce((a, b) => a * b, 1));
      }
  });

  it("copies a stream's lattice to each worker once; a lattice changed between two streams reaches the workers", async () => {
    const lattice = wavy([5, 4], 'bspline');
    const counts = [40, 10];
    const stream = async () => {
      const out = collect();
      const before = pool.latticesSent;
      await writeGridStreamed(lattice, counts, { kind: 'lines', options: { format: 'csv' } }, out.w, { pool, slabPoints: 40 });
      out.w.flush();
      return { text: out.text(), sent: pool.latticesSent - before };
    };
    const first = await stream();
    // Ten slabs on three workers: one copy per worker that took a slab (before: one per slab).
    expect(first.sent).toBeGreaterThanOrEqual(1);
    expect(first.sent).toBeLessThanOrEqual(3);
    lattice.displacements[3] += 0.5;
    const second = await stream();
    expect(second.sent).toBeGreaterThanOrEqual(1);
    expect(second.text).toBe([...surfaceExportLines(lattice, counts, { format: 'csv' })].map((l) => l + '\n').join(''));
    expect(second.text).not.toBe(first.text);
  });

  it('waits for the sink after every slab (the backpressure of a slow pipe)', async () => {
    const lattice = wavy([5, 4], 'bspline');
    let waits = 0;
    const out = collect();
    await writeGridStreamed(lattice, [40, 10], { kind: 'lines', options: { format: 'csv' } }, out.w, { pool, slabPoints: 100, drained: async () => void waits++ });
    expect(waits).toBe(4);
  });
});

describe('threadCount', () => {
  it('is what --threads asks; else 1 below AUTO_THREAD_POINTS and between 1 and 4 from it on', () => {
    expect(threadCount(10, 3)).toBe(3);
    expect(threadCount(AUTO_THREAD_POINTS - 1, undefined)).toBe(1);
    const auto = threadCount(AUTO_THREAD_POINTS, undefined);
    expect(auto).toBeGreaterThanOrEqual(1);
    expect(auto).toBeLessThanOrEqual(4);
  });
});

describe('ffd eval --threads', () => {
  it('writes the same CSV on 2 threads as on one', () => {
    const one = ffd(['eval', '--grid', '200x150', '--threads', '1']);
    const two = ffd(['eval', '--grid', '200x150', '--threads', '2']);
    expect(one.code).toBe(0);
    expect(two.code).toBe(0);
    expect(two.out.split('\n')).toHaveLength(200 * 150 + 2);
    expect(two.out).toBe(one.out);
  });

  it('refuses a count out of range and a format written whole, in one line with exit 2', () => {
    const zero = ffd(['eval', '--threads', '0']);
    expect(zero.code).toBe(2);
    expect(zero.err).toBe('ffd: --threads must be an integer from 1 to 64 (got "0")\n');
    const latex = ffd(['eval', '--threads', '2', '--format', 'latex']);
    expect(latex.code).toBe(2);
    expect(latex.err).toBe('ffd: --threads applies to the streamed formats (csv, text, table, matlab, json), not to --format latex\n');
  });
});
