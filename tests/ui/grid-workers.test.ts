/**
 * The page's grid workers (src/ui/editor/compute/grid-workers.ts, grid-job.ts) with fake workers that run the real
 * worker's message handler (GridJobRunner) on the next macrotask and pass messages as a browser does (structured
 * clone, transferred buffers detached): the assembled grid equals one evaluateGrid call bit for bit, for every
 * pool size and evaluator, 2D and 3D, transferred or shared; the main thread copies nothing; failures.
 */
import { describe, expect, it } from 'vitest';
import { createLattice, evaluateGrid, type Lattice, type Method, type OutputKind } from '../../src/core';
import { computeFrame, EXACT_DISPLACEMENT_POINTS, ghostMethod, viewCounts } from '../../src/ui/editor/compute/frame-model';
import { GpuGrid, type GridEvaluator } from '../../src/ui/editor/compute/gpu-grid';
import { GridJobRunner, type GridJobReply, type GridMessage } from '../../src/ui/editor/compute/grid-job';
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
  fail: ((error: string) => void)[];
}

/** Workers that run GridJobRunner asynchronously and pass messages through structuredClone with their transfer lists. */
function fakeWorkers(): { factory: JobWorkerFactory; log: FakeLog } {
  const log: FakeLog = { posts: [], transferred: [], wholeGrids: [], fail: [] };
  let n = 0;
  const factory: JobWorkerFactory = (reply, failed) => {
    const index = n++;
    const runner = new GridJobRunner();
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

describe('GridJobRunner', () => {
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
