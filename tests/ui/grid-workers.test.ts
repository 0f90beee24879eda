/**
 * The page's grid workers (src/ui/editor/compute/grid-workers.ts, grid-job.ts) with fake workers that run the real
 * worker's message handler (GridJobRunner) on the next macrotask and pass messages as a browser does (structured
 * clone, transferred buffers detached): the assembled grid equals one evaluateGrid call bit for bit, for every
 * pool size and evaluator, 2D and 3D, transferred or shared; the main thread copies nothing; failures.
 */
import { describe, expect, it } from 'vitest';
import { createLattice, evaluateGrid, type Lattice, type Method, type OutputKind } from '../../src/core';
import { computeFrame, EXACT_DISPLACEMENT_POINTS, ghostMethod, viewCounts } from '../../src/ui/editor/compute/frame-model';
import { GpuGrid, RECYCLE_AFTER, type GridEvaluator } from '../../src/ui/editor/compute/gpu-grid';
import { GridJobRunner, KEPT_ARRAYS, type GridJobReply, type GridMessage } from '../../src/ui/editor/compute/grid-job';
import { gridWorkerCount, GridWorkers, MAX_GRID_WORKERS, startGridWorkers, type JobWorkerFactory } from '../../src/ui/editor/compute/grid-workers';
import { presetById } from '../../src/ui/state/presets';
import { Store } from '../../src/ui/state/store';

interface FakeLog {
  /** Every message posted to a worker, as its worker index and kind. */
  readonly posts: { worker: number; kind: GridMessage['kind'] }[];
  /** The buffers the main thread transferred (forwarded rows). */
  readonly transferred: ArrayBuffer[];
  /** The grids the workers sent back whole. */
  readonly wholeGrids: Float64Array[];
  /** Each worker's message handler. */
  readonly runners: GridJobRunner[];
  fail: ((error: string) => void)[];
}

/** Workers that run GridJobRunner asynchronously and pass messages through structuredClone with their transfer lists. */
function fakeWorkers(): { factory: JobWorkerFactory; log: FakeLog } {
  const log: FakeLog = { posts: [], transferred: [], wholeGrids: [], runners: [], fail: [] };
  let n = 0;
  const factory: JobWorkerFactory = (reply, failed) => {
    const index = n++;
    const runner = new GridJobRunner();
    log.runners.push(runner);
    log.fail.push(failed);
    let stopped = false;
    return {
      post(message, transfer) {
        log.posts.push({ worker: index, kind: message.kind });
        log.transferred.push(...(transfer as ArrayBuffer[]));
        const received = structuredClone(message, { transfer });
        setTimeout(() => {
          if (stopped) return;
          for (const r of runner.handle(received)) {
            const sent: GridJobReply = structuredClone(r, { transfer: r.values && !(r.values.buffer instanceof SharedArrayBuffer) ? [r.values.buffer] : [] });
            if (sent.rows === null && sent.values) log.wholeGrids.push(sent.values);
            reply(sent);
          }
        }, 0);
      },
      terminate() {
        stopped = true;
      },
    };
  };
  return { factory, log };
}

const bezier = createLattice({ size: [4, 4] });
bezier.displacements.set([0.9, 0.6], 2 * 5);
const nurbs = createLattice({ size: [6, 5], degree: [3, 2], basis: 'nurbs', weights: Array.from({ length: 30 }, (_, i) => 1 + (i % 4) / 3) });
for (let i = 0; i < nurbs.displacements.length; i++) nurbs.displacements[i] = Math.sin(1.7 * i) / 5;
const solid = createLattice({ dim: 3, size: [4, 3, 3], degree: [2, 2, 2] });
for (let i = 0; i < solid.displacements.length; i++) solid.displacements[i] = Math.cos(0.9 * i) / 7;

function expectBitForBit(got: Float64Array, want: Float64Array): void {
  expect(got).toBeInstanceOf(Float64Array);
  expect(got.length).toBe(want.length);
  // Object.is tells -0 from 0 and NaN from numbers: equal bits, not just equal values.
  let differing = 0;
  for (let i = 0; i < want.length; i++) if (!Object.is(got[i], want[i])) differing++;
  expect(differing).toBe(0);
}

describe('GridWorkers', () => {
  const cases: [string, Lattice, number[], Method, OutputKind][] = [
    ['Bézier 4×4, fast, deformed', bezier, [37, 29], 'fast', 'deformed'],
    ['Bézier 4×4, bernstein, undeformed', bezier, [31, 17], 'bernstein', 'undeformed'],
    ['NURBS 6×5, deboor, displacement', nurbs, [23, 41], 'deboor', 'displacement'],
    ['NURBS 6×5, pointwise, deformed', nurbs, [19, 7], 'pointwise', 'deformed'],
    ['3D 4×3×3, fast, deformed', solid, [9, 7, 5], 'fast', 'deformed'],
  ];
  for (const [name, lattice, counts, method, output] of cases)
    it(`assembles one evaluateGrid call bit for bit (${name}), for 1 to ${MAX_GRID_WORKERS} workers, transferred and shared`, async () => {
      const want = evaluateGrid(lattice, counts, { method, output }) as Float64Array;
      for (let size = 1; size <= MAX_GRID_WORKERS; size++)
        for (const share of [false, true]) {
          const pool = new GridWorkers(size, fakeWorkers().factory, share);
          const got = await pool.evaluate(lattice, counts, method, output);
          expectBitForBit(got, want);
          if (share) expect(got.buffer).toBeInstanceOf(SharedArrayBuffer);
          pool.terminate();
        }
    });

  it('a grid with fewer first-axis samples than workers uses one worker per sample', async () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(4, factory, false);
    expectBitForBit(await pool.evaluate(bezier, [2, 50], 'fast', 'deformed'), evaluateGrid(bezier, [2, 50]) as Float64Array);
    expect(log.posts.filter((p) => p.kind === 'evaluate')).toHaveLength(2);
  });

  it('one worker per range assembles the grid: the others\' rows reach it transferred, and its grid is the result (the main thread copies nothing)', async () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(3, factory, false);
    const got = await pool.evaluate(bezier, [40, 40], 'fast', 'deformed');
    expect(log.posts.filter((p) => p.kind === 'evaluate').map((p) => p.worker)).toEqual([0, 1, 2]);
    // The two other ranges went on to the assembler (worker 0), their buffers transferred (detached here).
    expect(log.posts.filter((p) => p.kind === 'place').map((p) => p.worker)).toEqual([0, 0]);
    expect(log.transferred).toHaveLength(2);
    for (const b of log.transferred) expect(b.byteLength).toBe(0);
    expect(log.wholeGrids).toHaveLength(1);
    expect(got).toBe(log.wholeGrids[0]);
  });

  it('the workers take turns assembling, so that a frame\'s deformed and undeformed grids share the copying', async () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(2, factory, false);
    const [a, b] = await Promise.all([pool.evaluate(bezier, [30, 30], 'fast', 'deformed'), pool.evaluate(bezier, [30, 30], 'fast', 'undeformed')]);
    expect(log.posts.filter((p) => p.kind === 'place').map((p) => p.worker)).toEqual([0, 1]);
    expectBitForBit(a, evaluateGrid(bezier, [30, 30]) as Float64Array);
    expectBitForBit(b, evaluateGrid(bezier, [30, 30], { output: 'undeformed' }) as Float64Array);
  });

  it('a grid given back goes to the next grid\'s assembler, transferred, and the grids evaluated into kept arrays are still bit for bit', async () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(2, factory, false);
    const want = evaluateGrid(bezier, [30, 30]) as Float64Array;
    const first = await pool.evaluate(bezier, [30, 30], 'fast', 'deformed');
    expectBitForBit(first, want);
    // Whatever the kept arrays held, every number of the next grids is written anew.
    first.fill(Number.NaN);
    pool.recycle(first);
    expect(first.length).toBe(0); // transferred
    // Worker 1 assembles the second grid: it was given the first one back, and it kept nothing else yet.
    expect(log.posts.at(-1)).toEqual({ worker: 1, kind: 'recycle' });
    await new Promise((r) => setTimeout(r, 5));
    expect(log.runners.map((r) => r.keptArrays)).toEqual([1, 1]); // worker 0 kept worker 1's rows of the first grid
    expectBitForBit(await pool.evaluate(bezier, [30, 30], 'fast', 'deformed'), want);
    // Worker 1 assembled into the given-back grid; worker 0 evaluated its rows into the rows it had kept, which
    // worker 1 now keeps, with them its own: each worker keeps what it can use for its next turn.
    expect(log.runners.map((r) => r.keptArrays)).toEqual([0, 1]);
    for (let k = 0; k < 4; k++) expectBitForBit(await pool.evaluate(bezier, [30, 30], 'fast', 'deformed'), want);
    expect(Math.max(...log.runners.map((r) => r.keptArrays))).toBeLessThanOrEqual(KEPT_ARRAYS);
    pool.terminate();
  });

  it('recycle leaves alone what it cannot take: a shared grid, a view into a larger buffer, a stopped pool', () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(2, factory, false);
    const shared = new Float64Array(new SharedArrayBuffer(80));
    const view = new Float64Array(20).subarray(5);
    pool.recycle(shared);
    pool.recycle(view);
    pool.terminate();
    const whole = new Float64Array(10);
    pool.recycle(whole);
    expect(log.posts).toEqual([]);
    expect([shared.length, view.length, whole.length]).toEqual([10, 15, 10]);
  });

  it('a worker that cannot run rejects the waiting grids and every later one with its reason', async () => {
    const { factory, log } = fakeWorkers();
    const pool = new GridWorkers(2, factory, false);
    const waiting = pool.evaluate(bezier, [30, 30], 'fast', 'deformed');
    log.fail[1]('the worker script did not load');
    await expect(waiting).rejects.toThrow('the worker script did not load');
    expect(pool.failure).toBe('the worker script did not load');
    await expect(pool.evaluate(bezier, [30, 30], 'fast', 'deformed')).rejects.toThrow('the worker script did not load');
  });

  it('an evaluation error in a worker rejects with the core\'s message and stops the pool', async () => {
    const pool = new GridWorkers(2, fakeWorkers().factory, false);
    // Bernstein needs a Bézier lattice: the NURBS one is refused by the core inside the worker.
    const e = await pool.evaluate(nurbs, [20, 20], 'bernstein', 'deformed').catch((x: Error) => x);
    expect(e).toBeInstanceOf(Error);
    expect(String(e)).toMatch(/bernstein|Bézier|method/i);
    expect(pool.failure).not.toBeNull();
  });

  it('terminate stops the workers and rejects what still waits', async () => {
    const pool = new GridWorkers(2, fakeWorkers().factory, false);
    const waiting = pool.evaluate(bezier, [30, 30], 'fast', 'deformed');
    pool.terminate();
    await expect(waiting).rejects.toThrow('the grid workers were stopped');
  });

  it('a factory that throws (a browser refusing a worker) throws from the constructor', () => {
    const refuse: JobWorkerFactory = () => {
      throw new Error('SecurityError: worker-src');
    };
    expect(() => new GridWorkers(2, refuse, false)).toThrow('worker-src');
  });
});

describe('GpuGrid over the grid workers (the page\'s CPU path for dense grids)', () => {
  it('gives the primary side of the main thread\'s frame model bit for bit: surface, undeformed grid and displacement', async () => {
    const { lattice, name, view } = presetById('fig-3-8')!.build();
    const store = new Store(lattice, name, view);
    store.setView((v) => (v.method = 'deboor'));
    const counts = viewCounts(store.lattice, 15);
    expect(counts[0] * counts[1]).toBeGreaterThan(EXACT_DISPLACEMENT_POINTS);
    const main = computeFrame(store, counts, false).sides[0];
    const pool = new GridWorkers(2, fakeWorkers().factory, false);
    const method = store.view.method;
    const ev: GridEvaluator = { backend: 'cpu', evaluateGrid: (l, c, { output }) => pool.evaluate(l, c, output === 'undeformed' ? ghostMethod(method) : method, output) };
    const grid = new GpuGrid();
    await grid.request(ev, store.lattice, 'k', 'g', counts, null);
    const r = grid.result!;
    expectBitForBit(r.surface as Float64Array, main.surface as Float64Array);
    expectBitForBit(r.ghost as Float64Array, main.ghost as Float64Array);
    expectBitForBit(r.displacement as Float64Array, main.displacement as Float64Array);
    pool.terminate();
  });
});

describe('GpuGrid gives CPU grids back', () => {
  it('the deformed grid RECYCLE_AFTER results back goes to its evaluator; never the undeformed one; a reset forgets the grids shown', async () => {
    const given: (Float32Array | Float64Array)[] = [];
    const made: Float64Array[] = [];
    const ev: GridEvaluator = {
      backend: 'cpu',
      evaluateGrid: (l, c, { output }) => {
        const g = evaluateGrid(l, c, { output }) as Float64Array;
        if (output === 'deformed') made.push(g);
        return Promise.resolve(g);
      },
      recycle: (g) => given.push(g),
    };
    const grid = new GpuGrid();
    for (let k = 0; k < 4; k++) {
      await grid.request(ev, bezier, `k${k}`, 'g', [20, 20], null);
      // The newest result and the one before are still the page's.
      expect(given).not.toContain(grid.result!.surface);
    }
    expect(RECYCLE_AFTER).toBe(2);
    expect(given).toEqual([made[0], made[1]]);
    expect(given[0]).toBe(made[0]);
    grid.reset();
    await grid.request(ev, bezier, 'k4', 'g', [20, 20], null);
    await grid.request(ev, bezier, 'k5', 'g', [20, 20], null);
    expect(given).toHaveLength(2);
    await grid.request(ev, bezier, 'k6', 'g', [20, 20], null);
    expect(given.at(-1)).toBe(made[4]);
  });
});

describe('GridJobRunner', () => {
  it('evaluates into the arrays it was given back or kept, newest first, keeping at most KEPT_ARRAYS, bit for bit', () => {
    const runner = new GridJobRunner();
    const counts = [12, 10];
    const n = 12 * 10 * 2;
    const job = (id: number, rows: { start: number; end: number }, assemble: number): GridMessage => ({ kind: 'evaluate', id, lattice: bezier, counts, method: 'fast', output: 'deformed', rows, assemble, shared: null });
    const want = evaluateGrid(bezier, counts) as Float64Array;
    const given = [0, 1, 2].map(() => new Float64Array(n).fill(Number.NaN));
    for (const values of given) expect(runner.handle({ kind: 'recycle', values })).toEqual([]);
    expect(runner.keptArrays).toBe(KEPT_ARRAYS);
    const grids = [1, 2, 3].map((id) => runner.handle(job(id, { start: 0, end: 12 }, 1))[0].values!);
    // The newest kept first; the oldest was let go (only KEPT_ARRAYS are kept), so the third grid is new.
    expect(grids[0]).toBe(given[2]);
    expect(grids[1]).toBe(given[1]);
    expect(given).not.toContain(grids[2]);
    for (const g of grids) expectBitForBit(g, want);
    // Assembling from two ranges: the other range's rows are kept once copied into place, and the next job for a
    // range of their length evaluates into them.
    expect(runner.handle(job(4, { start: 0, end: 6 }, 2))).toEqual([]);
    const rows = new Float64Array(want.subarray(6 * 20));
    const [whole] = runner.handle({ kind: 'place', id: 4, rows: { start: 6, end: 12 }, values: rows });
    expectBitForBit(whole.values!, want);
    const [again] = runner.handle(job(5, { start: 6, end: 12 }, 0));
    expect(again.values).toBe(rows);
    expectBitForBit(again.values!, want.subarray(6 * 20));
  });


  it('rows for a grid it does not assemble come back as an error naming the grid and the rows', () => {
    const [r] = new GridJobRunner().handle({ kind: 'place', id: 7, rows: { start: 3, end: 5 }, values: new Float64Array(4) });
    expect(r.error).toMatch(/rows 3–5 of grid 7.*assembles no such grid/);
  });
});

describe('gridWorkerCount and startGridWorkers', () => {
  it('one worker per logical core, from 1 to 4', () => {
    expect([undefined, 0, 1, 2, 3.7, 4, 16].map(gridWorkerCount)).toEqual([1, 1, 1, 2, 3, 4, 4]);
  });

  it('says why no worker can run where there is no Worker (Node here)', () => {
    expect(startGridWorkers(2)).toBe('this browser has no Web Workers');
  });
});
