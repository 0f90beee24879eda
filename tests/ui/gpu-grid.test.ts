/**
 * The page's GPU grid source (src/ui/editor/compute/gpu-grid.ts) against a fake evaluator whose evaluations resolve when
 * the test says so: the in-flight flag, results keyed by the lattice state and grid size, the cached undeformed
 * grid, reset, input stamps and failures.
 */
import { describe, expect, it } from 'vitest';
import { createLattice, type Lattice, type OutputKind } from '../../src/core';
import { GpuGrid, type GridEvaluator } from '../../src/ui/editor/compute/gpu-grid';

interface Call {
  readonly lattice: Lattice;
  readonly counts: readonly number[];
  readonly output: OutputKind;
  resolve(values: Float32Array): void;
  reject(e: Error): void;
}

/** An evaluator that records every evaluateGrid call and leaves it pending until the test settles it. */
function fakeEvaluator(backend: 'webgpu' | 'cpu' = 'webgpu') {
  const calls: Call[] = [];
  const ev = {
    backend,
    evaluateGrid(lattice: Lattice, counts: readonly number[], options: { output?: OutputKind } = {}): Promise<Float32Array> {
      return new Promise<Float32Array>((resolve, reject) => calls.push({ lattice, counts, output: options.output ?? 'deformed', resolve, reject }));
    },
  } satisfies GridEvaluator;
  /** The pending call for `output` (the oldest one not settled yet). */
  const take = (output: OutputKind): Call => {
    const i = calls.findIndex((c) => c.output === output);
    if (i < 0) throw new Error(`no pending ${output} evaluation (pending: ${calls.map((c) => c.output).join(', ') || 'none'})`);
    return calls.splice(i, 1)[0];
  };
  return { ev, calls, take };
}

const lattice = createLattice({ size: [4, 4] });
const COUNTS = [2, 3];
const surfaceOf = (k: number) => Float32Array.from({ length: 12 }, (_, i) => k + i);
const ghostOf = (k: number) => Float32Array.from({ length: 12 }, (_, i) => k + i / 2);

/** Lets the awaits inside GpuGrid.request run. */
const flush = () => new Promise<void>((r) => setTimeout(r, 0));

describe('GpuGrid', () => {
  it('is in flight from the request until its evaluations end, and holds no result meanwhile', async () => {
    const { ev, take } = fakeEvaluator();
    const grid = new GpuGrid();
    expect(grid.inFlight).toBe(false);
    const done = grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    expect(grid.inFlight).toBe(true);
    take('deformed').resolve(surfaceOf(10));
    await flush();
    expect(grid.inFlight).toBe(true);
    expect(grid.result).toBeNull();
    take('undeformed').resolve(ghostOf(10));
    await done;
    expect(grid.inFlight).toBe(false);
    expect(grid.result).not.toBeNull();
  });

  it('evaluates the deformed and the undeformed grid of the lattice and counts it is given', async () => {
    const { ev, calls, take } = fakeEvaluator();
    const grid = new GpuGrid();
    const done = grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    expect(calls.map((c) => c.output).sort()).toEqual(['deformed', 'undeformed']);
    for (const c of calls) {
      expect(c.lattice).toBe(lattice);
      expect(c.counts).toEqual(COUNTS);
    }
    take('deformed').resolve(surfaceOf(10));
    take('undeformed').resolve(ghostOf(10));
    await done;
  });

  it('the result carries the key, the counts key, the stamp, the grids and deformed − undeformed', async () => {
    const { ev, take } = fakeEvaluator();
    const grid = new GpuGrid();
    const done = grid.request(ev, lattice, '7|3|2x3', '7|2x3', COUNTS, 1234.5);
    const surface = surfaceOf(10);
    const ghost = ghostOf(10);
    take('deformed').resolve(surface);
    take('undeformed').resolve(ghost);
    await done;
    const r = grid.result!;
    expect(r.key).toBe('7|3|2x3');
    expect(r.countsKey).toBe('2x3');
    expect(r.stamp).toBe(1234.5);
    expect(r.drawn).toBe(false);
    expect(r.surface).toBe(surface);
    expect(r.ghost).toBe(ghost);
    expect(Array.from(r.displacement!)).toEqual(Array.from(surface, (s, i) => Math.fround(s - ghost[i])));
    expect(r.label).toBe('WebGPU (f32)');
    expect(r.detail).toBe('grid evaluated by src/gpu');
    expect(r.evalMs).toBeGreaterThanOrEqual(0);
  });

  it('a request without an input event has stamp null; an evaluator on the CPU is labelled so', async () => {
    const { ev, take } = fakeEvaluator('cpu');
    const grid = new GpuGrid();
    const done = grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghostOf(1));
    await done;
    expect(grid.result!.stamp).toBeNull();
    expect(grid.result!.label).toBe('CPU fallback (f32)');
  });

  it('the newest request wins: each finished request replaces the result with its own state', async () => {
    const { ev, take } = fakeEvaluator();
    const grid = new GpuGrid();
    let done = grid.request(ev, lattice, 'state 1', 'g', COUNTS, 1);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghostOf(1));
    await done;
    done = grid.request(ev, lattice, 'state 2', 'g', COUNTS, 2);
    // Until the newer grid arrives, the older one stays (the page shows it, at most one frame behind).
    expect(grid.result!.key).toBe('state 1');
    take('deformed').resolve(surfaceOf(2));
    await done;
    expect(grid.result!.key).toBe('state 2');
    expect(grid.result!.stamp).toBe(2);
    expect(Array.from(grid.result!.surface!)).toEqual(Array.from(surfaceOf(2)));
  });

  it('the undeformed grid is evaluated once per structure and grid size (ghost key), again when that changes', async () => {
    const { ev, calls, take } = fakeEvaluator();
    const grid = new GpuGrid();
    const ghost = ghostOf(5);
    let done = grid.request(ev, lattice, 'a', 'struct 1|2x3', COUNTS, null);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghost);
    await done;

    done = grid.request(ev, lattice, 'b', 'struct 1|2x3', COUNTS, null);
    expect(calls.map((c) => c.output)).toEqual(['deformed']);
    take('deformed').resolve(surfaceOf(2));
    await done;
    expect(grid.result!.ghost).toBe(ghost);
    expect(grid.result!.displacement![0]).toBe(Math.fround(surfaceOf(2)[0] - ghost[0]));

    done = grid.request(ev, lattice, 'c', 'struct 2|2x3', COUNTS, null);
    expect(calls.map((c) => c.output).sort()).toEqual(['deformed', 'undeformed']);
    const other = ghostOf(9);
    take('deformed').resolve(surfaceOf(3));
    take('undeformed').resolve(other);
    await done;
    expect(grid.result!.ghost).toBe(other);
  });

  it('a failed evaluation rejects with its error, ends the flight and keeps the previous result and ghost', async () => {
    const { ev, calls, take } = fakeEvaluator();
    const grid = new GpuGrid();
    let done = grid.request(ev, lattice, 'good', 'g', COUNTS, null);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghostOf(1));
    await done;
    const before = grid.result;

    done = grid.request(ev, lattice, 'bad', 'g', COUNTS, null);
    take('deformed').reject(new Error('device lost'));
    await expect(done).rejects.toThrow('device lost');
    expect(grid.inFlight).toBe(false);
    expect(grid.result).toBe(before);

    done = grid.request(ev, lattice, 'again', 'g', COUNTS, null);
    expect(calls.map((c) => c.output)).toEqual(['deformed']);
    take('deformed').resolve(surfaceOf(2));
    await done;
    expect(grid.result!.key).toBe('again');
  });

  it('reset forgets the result and the cached undeformed grid', async () => {
    const { ev, calls, take } = fakeEvaluator();
    const grid = new GpuGrid();
    let done = grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghostOf(1));
    await done;
    grid.reset();
    expect(grid.result).toBeNull();
    expect(grid.inFlight).toBe(false);
    done = grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    expect(calls.map((c) => c.output).sort()).toEqual(['deformed', 'undeformed']);
    take('deformed').resolve(surfaceOf(1));
    take('undeformed').resolve(ghostOf(1));
    await done;
  });

  it('an evaluation still running at a reset is dropped when it ends, and leaves a newer flight alone', async () => {
    const { ev, calls, take } = fakeEvaluator();
    const grid = new GpuGrid();
    const old = grid.request(ev, lattice, 'before reset', 'g', COUNTS, 1);
    const [oldSurface, oldGhost] = [take('deformed'), take('undeformed')];
    grid.reset();
    expect(grid.inFlight).toBe(false);

    const newer = grid.request(ev, lattice, 'after reset', 'g', COUNTS, 2);
    oldSurface.resolve(surfaceOf(1));
    oldGhost.resolve(ghostOf(1));
    await old;
    expect(grid.result).toBeNull();
    expect(grid.inFlight).toBe(true);

    // The dropped request cached no undeformed grid: the newer one evaluates its own.
    expect(calls.map((c) => c.output).sort()).toEqual(['deformed', 'undeformed']);
    take('deformed').resolve(surfaceOf(2));
    take('undeformed').resolve(ghostOf(2));
    await newer;
    expect(grid.inFlight).toBe(false);
    expect(grid.result!.key).toBe('after reset');
    expect(grid.result!.stamp).toBe(2);
  });
});
