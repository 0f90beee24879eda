/**
 * The GPU grid left where it was computed (src/ui/editor/compute/gpu-grid.ts, lazy-copy.ts), against a fake GPU
 * evaluator that counts its read-backs: the first grid of a size with its evaluation, then none while nothing asks
 * for the values, one per grid when something does (then the next grid is read with its evaluation), the deformed
 * grid in alternating slots so the one drawn is never the one written, the undeformed grid evaluated and read once
 * per structure, and grids of a lost device forgotten.
 */
import { describe, expect, it } from 'vitest';
import { createLattice } from '../../src/core';
import type { GridBuffer } from '../../src/gpu';
import { GpuGrid, type GridEvaluator } from '../../src/ui/editor/compute/gpu-grid';
import { LazyCopy } from '../../src/ui/editor/compute/lazy-copy';

const lattice = createLattice({ size: [4, 4] });
const COUNTS = [2, 3];

/** A GPU evaluator whose buffers remember what they hold; readBuffer copies it out and is counted. */
function fakeGpu() {
  const contents = new Map<object, Float32Array>();
  const log = { slots: [] as string[], reads: 0, failRead: null as Error | null };
  let evaluation = 0;
  const gpu = {
    generation: 1,
    async gridToBuffer(_l: unknown, counts: readonly number[], options: { output?: string; slot?: string } = {}): Promise<GridBuffer> {
      log.slots.push(options.slot ?? 'shared');
      evaluation++;
      const values = Float32Array.from({ length: 12 }, (_, i) => (options.output === 'undeformed' ? i / 2 : evaluation * 100 + i));
      const buffer = { label: options.slot } as unknown as GPUBuffer;
      contents.set(buffer, values);
      return { buffer, byteLength: 48, points: 6, floatsPerPoint: 2, counts: [...counts], generation: gpu.generation };
    },
    async readBuffer(grid: GridBuffer): Promise<Float32Array> {
      log.reads++;
      if (log.failRead) throw log.failRead;
      if (grid.generation !== gpu.generation) throw new RangeError("grid buffer of another device generation");
      return Float32Array.from(contents.get(grid.buffer)!);
    },
  };
  const ev: GridEvaluator = {
    backend: 'webgpu',
    gpu,
    evaluateGrid: () => Promise.reject(new Error('the GPU path must not evaluate on the CPU')),
  };
  return { gpu, ev, log };
}

/** The first grid of a size, read back with its evaluation; the read count starts again from 0 after it. */
async function firstOfItsSize(grid: GpuGrid, ev: GridEvaluator, log: { reads: number }): Promise<void> {
  await grid.request(ev, lattice, 'first', 'g', COUNTS, null);
  expect(grid.result!.surface).not.toBeNull();
  log.reads = 0;
}

/** Lets the read-backs started by requestCopy end. */
const flush = () => new Promise<void>((r) => setTimeout(r, 0));

describe('GpuGrid on the GPU', () => {
  it('reads the first grid of a size back with it, then nothing while nothing asks; the deformed grid alternates between two slots, the undeformed is made once', async () => {
    const { ev, log } = fakeGpu();
    const grid = new GpuGrid(() => undefined);
    const slots: string[] = [];
    for (let k = 0; k < 5; k++) {
      await grid.request(ev, lattice, `s${k}`, 'g', COUNTS, null);
      const r = grid.result!;
      expect(r.surface === null).toBe(k > 0);
      expect(r.resident).not.toBeNull();
      slots.push((r.resident!.surface.buffer as unknown as { label: string }).label);
    }
    expect(log.reads).toBe(2);
    expect(slots).toEqual(['surface 0', 'surface 1', 'surface 0', 'surface 1', 'surface 0']);
    expect(log.slots.filter((s) => s.startsWith('ghost'))).toEqual(['ghost 0']);
    // A new structure's undeformed grid goes to the other slot (the old one may still be drawn).
    await grid.request(ev, lattice, 's5', 'g2', COUNTS, null);
    expect(log.slots.filter((s) => s.startsWith('ghost'))).toEqual(['ghost 0', 'ghost 1']);
  });

  it('a copy asked for is read once (the deformed grid: the undeformed values are kept), tells the page, and gives deformed − undeformed', async () => {
    const { ev, log } = fakeGpu();
    let told = 0;
    const grid = new GpuGrid((e) => {
      expect(e).toBeNull();
      told++;
    });
    await firstOfItsSize(grid, ev, log);
    await grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    const r = grid.result!;
    r.resident!.requestCopy();
    r.resident!.requestCopy();
    expect(grid.copyPending).toBe(true);
    await flush();
    expect(grid.copyPending).toBe(false);
    expect(log.reads).toBe(1);
    expect(told).toBe(1);
    // The fake's evaluations count up: 'first' (1), its undeformed grid (2), this one (3).
    expect(Array.from(r.surface!)).toEqual(Array.from({ length: 12 }, (_, i) => 300 + i));
    expect(Array.from(r.displacement!)).toEqual(Array.from({ length: 12 }, (_, i) => Math.fround(300 + i - i / 2)));
    r.resident!.requestCopy();
    await flush();
    expect(log.reads).toBe(1);
  });

  it('after a copy was asked for, the next grid comes with its copy; unasked, the one after does not', async () => {
    const { ev, log } = fakeGpu();
    const grid = new GpuGrid(() => undefined);
    await firstOfItsSize(grid, ev, log);
    await grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    grid.result!.resident!.requestCopy();
    await flush();
    expect(log.reads).toBe(1);
    await grid.request(ev, lattice, 'b', 'g', COUNTS, null);
    expect(grid.result!.surface).not.toBeNull();
    expect(log.reads).toBe(2);
    await grid.request(ev, lattice, 'c', 'g', COUNTS, null);
    expect(grid.result!.surface).toBeNull();
    expect(log.reads).toBe(2);
  });

  it('a grid whose device was lost is not live: the page is told once (to evaluate again), its failed read is not an error, and it is forgotten', async () => {
    const { ev, gpu } = fakeGpu();
    const told: unknown[] = [];
    const grid = new GpuGrid((e) => told.push(e));
    await grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    const r = grid.result!;
    expect(r.resident!.live()).toBe(true);
    gpu.generation = 2;
    expect(r.resident!.live()).toBe(false);
    expect(r.resident!.live()).toBe(false);
    await flush();
    expect(told).toEqual([null]);
    r.resident!.requestCopy();
    await flush();
    expect(told).toEqual([null]);
    expect(grid.result).toBeNull();
  });

  it('a failed read is reported while its grid is shown, not after a newer grid replaced it', async () => {
    const { ev, log } = fakeGpu();
    const errors: unknown[] = [];
    const grid = new GpuGrid((e) => errors.push(e));
    await firstOfItsSize(grid, ev, log);
    log.failRead = new Error('mapAsync failed');
    await grid.request(ev, lattice, 'a', 'g', COUNTS, null);
    const old = grid.result!;
    old.resident!.requestCopy();
    await flush();
    expect(errors).toEqual([log.failRead]);
    // Asked once, so the next grid is read with its evaluation: that read fails in the request itself.
    await expect(grid.request(ev, lattice, 'b', 'g', COUNTS, null)).rejects.toThrow('mapAsync failed');
    log.failRead = null;
    await grid.request(ev, lattice, 'c', 'g', COUNTS, null);
    log.failRead = new Error('late');
    old.resident!.requestCopy();
    await flush();
    expect(errors).toHaveLength(1);
  });
});

describe('LazyCopy', () => {
  it('reads on the first request only, remembers that it was asked, and can start with its value', async () => {
    let reads = 0;
    const settled: unknown[] = [];
    const c = new LazyCopy(async () => ++reads, (e) => settled.push(e));
    expect(c.asked).toBe(false);
    expect(c.value).toBeNull();
    c.request();
    c.request();
    expect(c.pending).toBe(true);
    await flush();
    expect([reads, c.value, c.pending, c.asked, settled]).toEqual([1, 1, false, true, [null]]);
    const given = new LazyCopy(async () => 99, () => undefined, 7);
    given.request();
    expect([given.value, given.pending, given.asked]).toEqual([7, false, true]);
  });

  it('a failed read is told and may be tried again', async () => {
    let fail = true;
    const settled: unknown[] = [];
    const c = new LazyCopy(async () => {
      if (fail) throw new Error('lost');
      return 'x';
    }, (e) => settled.push(e instanceof Error ? e.message : e));
    c.request();
    await flush();
    fail = false;
    c.request();
    await flush();
    expect(settled).toEqual(['lost', null]);
    expect(c.value).toBe('x');
  });
});
