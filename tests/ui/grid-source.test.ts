/**
 * The editor's grid source (src/ui/editor/grid-source.ts) on the CPU path: a dense Lattice grid of an evaluator
 * slower than `fast` goes to the grid workers (here a stand-in Worker running the real worker's handler) and arrives
 * a frame later as the primary side, named for the workers, bit for bit the main thread's grid; a small grid stays
 * on the main thread; without Worker the dense grid is evaluated on the main thread and the status words say why.
 * The fast evaluator's dense grids stay on the main thread, evaluated into two arrays used in turn.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { evaluateGrid } from '../../src/core';
import { GridJobRunner, type GridMessage } from '../../src/ui/editor/compute/grid-job';
import { WORKER_MIN_POINTS } from '../../src/ui/editor/compute/grid-workers';
import type { Method } from '../../src/core';
import { GridSource, type GridSourceHost } from '../../src/ui/editor/grid-source';
import { presetById } from '../../src/ui/state/presets';
import { Store } from '../../src/ui/state/store';

/** A Worker that runs GridJobRunner on the next macrotask, messages cloned and buffers transferred as a browser does. */
class StandInWorker {
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: ((e: unknown) => void) | null = null;
  onmessageerror: (() => void) | null = null;
  private readonly runner = new GridJobRunner();
  postMessage(m: GridMessage, transfer: Transferable[]): void {
    const received = structuredClone(m, { transfer });
    setTimeout(() => {
      for (const r of this.runner.handle(received)) this.onmessage?.({ data: structuredClone(r, { transfer: r.values ? [r.values.buffer] : [] }) });
    }, 0);
  }
  terminate(): void {}
}

function setUp(density: number, method: Method = 'pointwise') {
  const { lattice, name, view } = presetById('fig-3-8')!.build(); // 10×12 cubic, Lattice mode
  const store = new Store(lattice, name, view);
  store.setView((v) => {
    v.density = density;
    v.method = method;
  });
  let invalidated = 0;
  const failures: string[] = [];
  const host: GridSourceHost = {
    evaluator: () => null,
    takeInput: () => null,
    invalidate: () => invalidated++,
    gpuFailed: (e) => failures.push(e),
    workersFailed: (e) => failures.push(e),
  };
  const source = new GridSource(store, host);
  return { store, source, failures, invalidated: () => invalidated };
}

const nextTask = () => new Promise<void>((r) => setTimeout(r, 0));

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('GridSource on the CPU path', () => {
  it('a dense grid is evaluated in the workers: pending first, then the workers\' side, bit for bit the main thread\'s grid', async () => {
    vi.stubGlobal('Worker', StandInWorker);
    const { store, source, failures, invalidated } = setUp(27); // 244×298 = 72,712 samples
    source.recompute();
    const counts = [244, 298];
    expect(counts[0] * counts[1]).toBeGreaterThan(WORKER_MIN_POINTS);
    expect(source.model).toBeNull();
    expect(source.gridError).toMatch(/^evaluating in \d+ workers?…$/);
    for (let i = 0; i < 50 && invalidated() === 0; i++) await nextTask();
    expect(invalidated()).toBe(1);
    source.recompute();
    const side = source.model!.sides[0];
    expect(side.key).toBe('workers');
    expect(side.label).toMatch(/^pointwise, \d+ workers? \(f64\)$/);
    expect(side.detail).toMatch(/Web Workers? \(f64\)/);
    expect(source.whereText()).toMatch(/^on the CPU \(f64\) in \d+ workers?, [\d.]+ ms round trip$/);
    const want = evaluateGrid(store.lattice, counts, { method: 'pointwise' }) as Float64Array;
    expect(side.surface).toBeInstanceOf(Float64Array);
    expect(Buffer.from(side.surface!.buffer, side.surface!.byteOffset, side.surface!.byteLength).equals(Buffer.from(want.buffer))).toBe(true);
    expect(failures).toEqual([]);
  });

  it('the workers\' grids arrive with their displacements in two kept arrays used in turn, each surface − ghost', async () => {
    vi.stubGlobal('Worker', StandInWorker);
    const { store, source, invalidated } = setUp(27); // pointwise, 244×298
    const arrive = async () => {
      const before = invalidated();
      source.recompute();
      for (let i = 0; i < 100 && invalidated() === before; i++) await nextTask();
      source.recompute();
      const side = source.model!.sides[0];
      expect(side.key).toBe('workers');
      for (let i = 0; i < side.surface!.length; i += 997) expect(side.displacement![i]).toBe(side.surface![i] - side.ghost![i]);
      return side;
    };
    const a = await arrive();
    const aNumbers = Float64Array.from(a.displacement!);
    store.edit(() => (store.lattice.displacements[5] += 0.25));
    source.valuesChanged();
    const b = await arrive();
    expect(b.displacement).not.toBe(a.displacement);
    expect(Buffer.from(a.displacement!.buffer).equals(Buffer.from(aNumbers.buffer))).toBe(true); // the grid before keeps its numbers
    store.edit(() => (store.lattice.displacements[5] -= 0.5));
    source.valuesChanged();
    const c = await arrive();
    expect(c.displacement).toBe(a.displacement);
  });

  it('a grid of at most WORKER_MIN_POINTS samples stays on the main thread', () => {
    vi.stubGlobal('Worker', StandInWorker);
    const { source } = setUp(20); // 181×221 = 40,001 samples
    source.recompute();
    expect(source.model!.sides[0].key).toBe('pointwise');
    expect(source.whereText()).toBe('on the CPU (f64)');
  });

  it('a dense grid of the fast evaluator stays on the main thread, in two arrays used in turn, bit for bit the core\'s grid', () => {
    vi.stubGlobal('Worker', StandInWorker);
    const { store, source } = setUp(27, 'fast');
    const counts = [244, 298];
    const frame = () => {
      source.recompute();
      const side = source.model!.sides[0];
      expect(side.key).toBe('fast');
      const want = evaluateGrid(store.lattice, counts, { method: 'fast' }) as Float64Array;
      expect(Buffer.from(side.surface!.buffer).equals(Buffer.from(want.buffer))).toBe(true);
      // Above 129², the displacements are deformed − undeformed (frame-model.ts).
      for (const i of [0, 1, 2 * 1000 + 1, side.displacement!.length - 1]) expect(side.displacement![i]).toBe(side.surface![i] - side.ghost![i]);
      return side;
    };
    const a = frame();
    const aNumbers = Float64Array.from(a.surface!);
    store.edit(() => (store.lattice.displacements[5] += 0.25));
    source.valuesChanged();
    const b = frame();
    expect(b.surface).not.toBe(a.surface); // the model before keeps its numbers while this one is computed
    expect(b.displacement).not.toBe(a.displacement);
    expect(Buffer.from(a.surface!.buffer).equals(Buffer.from(aNumbers.buffer))).toBe(true);
    expect(Buffer.from(b.surface!.buffer).equals(Buffer.from(aNumbers.buffer))).toBe(false);
    store.edit(() => (store.lattice.displacements[5] -= 0.5));
    source.valuesChanged();
    const c = frame();
    expect(c.surface).toBe(a.surface); // the third frame takes the first one's array again
    expect(source.whereText()).toBe('on the CPU (f64)');
  });

  it('on two cores a dense grid is evaluated on the main thread (the workers slowed the drag there), and the status words say why', () => {
    vi.stubGlobal('Worker', StandInWorker);
    vi.stubGlobal('navigator', { hardwareConcurrency: 2 });
    const { source } = setUp(27);
    source.recompute();
    expect(source.model!.sides[0].key).toBe('pointwise');
    expect(source.whereText()).toBe('on the CPU (f64) on the main thread: this machine has too few cores for the workers to pay (on 2 cores they slowed the drag down)');
  });

  it('without Worker a dense grid is evaluated on the main thread, and the status words say why', () => {
    vi.stubGlobal('Worker', undefined);
    const { source } = setUp(27);
    source.recompute();
    expect(source.model!.sides[0].key).toBe('pointwise');
    expect(source.whereText()).toBe('on the CPU (f64) on the main thread: this browser has no Web Workers');
  });
});
