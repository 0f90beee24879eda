/**
 * The editor's grid source (src/ui/editor/grid-source.ts) on the CPU path: a dense Lattice grid goes to the grid
 * workers (here a stand-in Worker running the real worker's handler) and arrives a frame later as the primary side,
 * named for the workers, bit for bit the main thread's grid; a small grid stays on the main thread; without Worker
 * the dense grid is evaluated on the main thread and the status words say why.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { evaluateGrid } from '../../src/core';
import { GridJobRunner, type GridMessage } from '../../src/ui/editor/compute/grid-job';
import { WORKER_MIN_POINTS } from '../../src/ui/editor/compute/grid-workers';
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

function setUp(density: number) {
  const { lattice, name, view } = presetById('fig-3-8')!.build(); // 10×12 cubic, Lattice mode
  const store = new Store(lattice, name, view);
  store.setView((v) => {
    v.density = density;
    v.method = 'fast';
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
    expect(side.label).toMatch(/^separable, \d+ workers? \(f64\)$/);
    expect(side.detail).toMatch(/Web Workers? \(f64\)/);
    expect(source.whereText()).toMatch(/^on the CPU \(f64\) in \d+ workers?, [\d.]+ ms round trip$/);
    const want = evaluateGrid(store.lattice, counts, { method: 'fast' }) as Float64Array;
    expect(side.surface).toBeInstanceOf(Float64Array);
    expect(Buffer.from(side.surface!.buffer, side.surface!.byteOffset, side.surface!.byteLength).equals(Buffer.from(want.buffer))).toBe(true);
    expect(failures).toEqual([]);
  });

  it('a grid of at most WORKER_MIN_POINTS samples stays on the main thread', () => {
    vi.stubGlobal('Worker', StandInWorker);
    const { source } = setUp(20); // 181×221 = 40,001 samples
    source.recompute();
    expect(source.model!.sides[0].key).toBe('fast');
    expect(source.whereText()).toBe('on the CPU (f64)');
  });

  it('on two cores a dense grid is evaluated on the main thread (the workers slowed the drag there), and the status words say why', () => {
    vi.stubGlobal('Worker', StandInWorker);
    vi.stubGlobal('navigator', { hardwareConcurrency: 2 });
    const { source } = setUp(27);
    source.recompute();
    expect(source.model!.sides[0].key).toBe('fast');
    expect(source.whereText()).toBe('on the CPU (f64) on the main thread: this machine has too few cores for the workers to pay (on 2 cores they slowed the drag down)');
  });

  it('without Worker a dense grid is evaluated on the main thread, and the status words say why', () => {
    vi.stubGlobal('Worker', undefined);
    const { source } = setUp(27);
    source.recompute();
    expect(source.model!.sides[0].key).toBe('fast');
    expect(source.whereText()).toBe('on the CPU (f64) on the main thread: this browser has no Web Workers');
  });
});
