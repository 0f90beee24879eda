/**
 * The device helper and the backend switch: missing navigator.gpu, null adapter, failed requestDevice,
 * device.lost (rebuild unless destroyed; CPU after repeated loss), uncaptured errors, WGSL messages with file and
 * line. Real devices come from Dawn; a loss that is not a destroy() cannot be caused from JavaScript, so a proxy
 * around Dawn's device replaces only its `lost` promise.
 */
import { afterAll, describe, expect, it, vi } from 'vitest';
import { createLattice, evaluateGrid } from '../../src/core';
import {
  acquireGpu,
  createEvaluator,
  describeBackend,
  GpuEvaluator,
  GpuShaderError,
  GpuUnavailableError,
  WGSL_FILES,
} from '../../src/gpu';
import { maxAbsDiff, randomLattice } from '../util/random-lattice';
import { nodeGpu } from './dawn';

const dawn = nodeGpu();
const cleanup: (() => void)[] = [];
// Small tiles: these tests are about the device's life, and SwiftShader compiles small workgroup arrays faster.
const workgroups = { gridX: 8, gridY: 8, tileCols: 8 };
vi.setConfig({ testTimeout: 30_000 });

/** Lets the loss handler run, then waits for its rebuild. */
async function settle(gpu: { whenSettled(): Promise<void> }): Promise<void> {
  await new Promise((r) => setTimeout(r, 0));
  await gpu.whenSettled();
}
afterAll(() => cleanup.forEach((f) => f()));

/** A lattice and its f64 reference on a small grid. */
function sample() {
  const lattice = randomLattice(9, { dim: 2, basis: 'bspline' });
  const counts = [9, 11];
  return { lattice, counts, ref: evaluateGrid(lattice, counts) };
}

/** Wraps Dawn: every device it hands out has a `lost` promise the test resolves with loseDevice(). */
function losableGpu() {
  const real = dawn.gpu;
  const devices: { real: GPUDevice; lose: (info: Partial<GPUDeviceLostInfo>) => void }[] = [];
  const bind = <T extends object>(target: T, override: Record<string | symbol, unknown>) =>
    new Proxy(target, {
      get(t, key) {
        if (key in override) return override[key];
        const v = Reflect.get(t, key, t);
        return typeof v === 'function' ? v.bind(t) : v;
      },
    });
  const gpu = bind(real, {
    requestAdapter: async (opts?: GPURequestAdapterOptions) => {
      const adapter = await real.requestAdapter(opts);
      if (!adapter) return null;
      return bind(adapter, {
        requestDevice: async (desc?: GPUDeviceDescriptor) => {
          const device = await adapter.requestDevice(desc);
          let lose!: (info: Partial<GPUDeviceLostInfo>) => void;
          const lost = new Promise<GPUDeviceLostInfo>((resolve) => {
            lose = (info) => resolve({ reason: 'unknown', message: 'simulated', ...info } as GPUDeviceLostInfo);
          });
          devices.push({ real: device, lose });
          cleanup.push(() => device.destroy());
          return bind(device, { lost });
        },
      });
    },
  }) as GPU;
  return { gpu, devices };
}

describe('acquireGpu reports why WebGPU is not usable', () => {
  it('no navigator.gpu', async () => {
    const r = await acquireGpu({ gpu: null });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.reason).toMatch(/navigator\.gpu is missing/);
  });
  it('requestAdapter() gives null', async () => {
    const r = await acquireGpu({ gpu: { requestAdapter: async () => null } as unknown as GPU });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.reason).toMatch(/returned no adapter/);
  });
  it('requestAdapter() rejects or never answers', async () => {
    const rejects = await acquireGpu({ gpu: { requestAdapter: async () => Promise.reject(new Error('blocked')) } as unknown as GPU });
    expect(rejects.ok || rejects.reason).toMatch(/requestAdapter\(\) failed: blocked/);
    const hangs = await acquireGpu({ gpu: { requestAdapter: () => new Promise(() => {}) } as unknown as GPU, timeoutMs: 50 });
    expect(hangs.ok || hangs.reason).toMatch(/gave no answer in 50 ms/);
  });
  it('requestDevice() fails', async () => {
    const adapter = (await dawn.gpu.requestAdapter())!;
    const broken = new Proxy(adapter, {
      get: (t, k) => (k === 'requestDevice' ? async () => Promise.reject(new Error('out of devices')) : Reflect.get(t, k, t)),
    });
    const r = await acquireGpu({ gpu: { requestAdapter: async () => broken } as unknown as GPU });
    expect(r.ok || r.reason).toMatch(/requestDevice\(\) failed: out of devices/);
  });
  it('a real adapter gives a ready device with raised limits and timestamp queries when offered', async () => {
    const r = await acquireGpu({ gpu: dawn.gpu });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    cleanup.push(() => r.gpu.destroy());
    const adapter = (await dawn.gpu.requestAdapter())!;
    expect(r.gpu.state).toBe('ready');
    expect(r.gpu.device.limits.maxStorageBufferBindingSize).toBe(adapter.limits.maxStorageBufferBindingSize);
    expect(r.gpu.adapter.timestampQuery).toBe(adapter.features.has('timestamp-query'));
    expect(r.gpu.device.label).toBe('ffd-lab device');
  });
});

describe('device loss', () => {
  it('rebuilds after a loss, and the evaluator carries on with new buffers and pipelines', async () => {
    const { gpu, devices } = losableGpu();
    const got = await acquireGpu({ gpu, maxLosses: 3 });
    if (!got.ok) throw new Error(got.reason);
    const ev = new GpuEvaluator(got.gpu, { ownsDevice: true, workgroups });
    cleanup.push(() => ev.destroy());
    const { lattice, counts, ref } = sample();
    expect(maxAbsDiff(await ev.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-5);
    const first = await ev.gridToBuffer(lattice, counts);

    devices[0].lose({ reason: 'unknown' });
    await new Promise((r) => setTimeout(r, 0));
    expect(got.gpu.state).not.toBe('failed');
    await settle(got.gpu);
    expect(got.gpu.state).toBe('ready');
    expect(got.gpu.generation).toBe(1);
    expect(got.gpu.lossCount).toBe(1);
    expect(devices).toHaveLength(2);
    expect(got.gpu.messages.map((m) => m.kind)).toEqual(['device-lost', 'rebuilt']);

    expect(maxAbsDiff(await ev.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-5);
    const second = await ev.gridToBuffer(lattice, counts);
    expect(second.generation).toBe(1);
    expect(second.buffer).not.toBe(first.buffer);
  });

  it('falls back to the CPU after repeated losses, and says why', async () => {
    const { gpu, devices } = losableGpu();
    const auto = await createEvaluator({ gpu, maxLosses: 2, workgroups });
    cleanup.push(() => auto.destroy());
    expect(auto.backend).toBe('webgpu');
    expect(describeBackend(auto)).toMatch(/^WebGPU \(google/);
    const changes: string[] = [];
    auto.onBackendChange((e) => changes.push(e.backend));
    const { lattice, counts, ref } = sample();

    expect(maxAbsDiff(await auto.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-5);
    devices[0].lose({ message: 'first' });
    await settle(auto.gpu!.gpu);
    expect(auto.backend).toBe('webgpu');
    expect(maxAbsDiff(await auto.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-5);
    devices[1].lose({ message: 'second' });
    await new Promise((r) => setTimeout(r, 0));
    expect(auto.backend).toBe('cpu');
    expect(auto.reason).toMatch(/lost 2 times \(last: unknown: second\)/);
    expect(auto.gpu).toBeNull();
    expect(changes).toEqual(['cpu']);
    expect(describeBackend(auto)).toMatch(/^CPU \(the GPU device was lost 2 times/);
    // Still answers, now from the CPU, with the f64 result rounded to f32.
    expect(maxAbsDiff(await auto.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-6);
    expect(devices).toHaveLength(2);
  });

  it('does not rebuild a device destroyed on purpose; its evaluator then refuses work with the reason', async () => {
    const got = await acquireGpu({ gpu: dawn.gpu });
    if (!got.ok) throw new Error(got.reason);
    const ev = new GpuEvaluator(got.gpu, { ownsDevice: true, workgroups });
    const { lattice, counts } = sample();
    await ev.evaluateGrid(lattice, counts);
    got.gpu.device.destroy(); // not through the helper
    await new Promise((r) => setTimeout(r, 0));
    expect(got.gpu.state).toBe('destroyed');
    expect(got.gpu.lossCount).toBe(0);
    expect(ev.usable).toBe(false);
    await expect(ev.evaluateGrid(lattice, counts)).rejects.toBeInstanceOf(GpuUnavailableError);
    await expect(ev.evaluateGrid(lattice, counts)).rejects.toThrow(/the GPU device was destroyed/);
  });

  it('an evaluator whose device was destroyed under it falls back to the CPU on the next call', async () => {
    const auto = await createEvaluator({ gpu: dawn.gpu, warmUp: 'none', workgroups });
    const { lattice, counts, ref } = sample();
    expect(maxAbsDiff(await auto.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-5);
    auto.gpu!.gpu.device.destroy();
    await new Promise((r) => setTimeout(r, 10));
    expect(maxAbsDiff(await auto.evaluateGrid(lattice, counts), ref)).toBeLessThan(1e-6);
    expect(auto.backend).toBe('cpu');
    expect(auto.reason).toMatch(/destroyed/);
  });
});

describe('timing without timestamp queries', () => {
  it('falls back to the CPU-side time of onSubmittedWorkDone', async () => {
    const real = (await dawn.gpu.requestAdapter())!;
    // The same adapter, minus the feature: requestDevice then asks for no timestamp-query.
    const adapter = new Proxy(real, {
      get: (t, k) => {
        if (k === 'features') return new Set([...t.features].filter((f) => f !== 'timestamp-query'));
        const v = Reflect.get(t, k, t);
        return typeof v === 'function' ? v.bind(t) : v;
      },
    });
    const got = await acquireGpu({ gpu: { requestAdapter: async () => adapter } as unknown as GPU });
    if (!got.ok) throw new Error(got.reason);
    const ev = new GpuEvaluator(got.gpu, { ownsDevice: true, workgroups });
    cleanup.push(() => ev.destroy());
    expect(ev.adapter.timestampQuery).toBe(false);
    const { lattice, counts } = sample();
    const t = await ev.timeGrid(lattice, counts, { repeats: 3 });
    expect(t.source).toBe('submitted-work-done');
    expect(t.kernelMs).toBeGreaterThan(0);
    expect(t.kernelMs).toBe(t.submittedMs);
  });
});

describe('errors and messages', () => {
  it('records uncaptured errors', async () => {
    const got = await acquireGpu({ gpu: dawn.gpu });
    if (!got.ok) throw new Error(got.reason);
    cleanup.push(() => got.gpu.destroy());
    const seen: string[] = [];
    const got2 = await acquireGpu({ gpu: dawn.gpu, onMessage: (m) => seen.push(m.kind) });
    if (!got2.ok) throw new Error(got2.reason);
    cleanup.push(() => got2.gpu.destroy());
    // A mapped-at-creation buffer with MAP_READ | STORAGE is invalid: a validation error nobody captures.
    got2.gpu.device.createBuffer({ label: 'invalid on purpose', size: 16, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.STORAGE });
    await got2.gpu.device.queue.onSubmittedWorkDone();
    for (let i = 0; i < 50 && seen.length === 0; i++) await new Promise((r) => setTimeout(r, 10));
    expect(seen).toContain('uncaptured-error');
    expect(got2.gpu.messages.find((m) => m.kind === 'uncaptured-error')!.text).toMatch(/invalid on purpose|usage/i);
  });

  it('a shader that does not compile names the file, line and column of the original source', async () => {
    const got = await acquireGpu({ gpu: dawn.gpu });
    if (!got.ok) throw new Error(got.reason);
    cleanup.push(() => got.gpu.destroy());
    const broken = { name: 'broken.wgsl', code: 'fn f() -> u32 {\n  return 1.5;\n}\n' };
    const err = await got.gpu.compile('broken module', [WGSL_FILES.structs, broken]).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(GpuShaderError);
    expect((err as Error).message).toMatch(/^WGSL module "broken module" did not compile:\nbroken\.wgsl:2:\d+ error: /);
    expect((err as Error).message).toContain('return 1.5;');
    expect(got.gpu.messages.at(-1)!.kind).toBe('compilation');
  });

  it('createModule gives the module at once; its check reports what compile() reports', async () => {
    const got = await acquireGpu({ gpu: dawn.gpu });
    if (!got.ok) throw new Error(got.reason);
    cleanup.push(() => got.gpu.destroy());
    const good = got.gpu.createModule('mesh module', [WGSL_FILES.mesh3d]);
    expect(good.module.label).toBe('mesh module');
    expect(await good.checked).toBe(good.module);
    const broken = { name: 'broken.wgsl', code: 'fn f() -> u32 {\n  return 1.5;\n}\n' };
    const bad = got.gpu.createModule('broken at once', [broken]);
    expect(bad.module.label).toBe('broken at once');
    const err = await bad.checked.catch((e: unknown) => e);
    expect(err).toBeInstanceOf(GpuShaderError);
    expect((err as Error).message).toMatch(/^WGSL module "broken at once" did not compile:\nbroken\.wgsl:2:\d+ error: /);
    expect(got.gpu.messages.at(-1)!.text).toMatch(/^broken at once:\nbroken\.wgsl:2:/);
  });

  it('createEvaluator() without WebGPU is the CPU backend with its reason, and matches the reference', async () => {
    const auto = await createEvaluator({ gpu: null });
    expect(auto.backend).toBe('cpu');
    expect(auto.reason).toMatch(/navigator\.gpu is missing/);
    expect(auto.adapter).toBeNull();
    expect(describeBackend(auto)).toMatch(/^CPU \(navigator\.gpu is missing/);
    const l = createLattice({ size: [4, 4] });
    l.displacements[10] = 0.9;
    expect(Array.from(await auto.evaluateGrid(l, [7, 7]))).toEqual(Array.from(Float32Array.from(evaluateGrid(l, [7, 7]))));
    expect((await createEvaluator({ prefer: 'cpu' })).reason).toBe('CPU requested');
  });
});
