/**
 * GPU (WGSL on Dawn, SwiftShader here) against the f64 CPU reference: dense grids (all three outputs), Jacobian
 * determinants and point mapping, on random lattices of every basis, degree 1..5, clamped/uniform/explicit knots
 * with multiplicities, NURBS weights, 2D and 3D, grid edges (u = 1) and samples exactly at knots; the staged and
 * direct paths of the grid shaders, chunked dispatches, other workgroup sizes, the buffer-resident result and the
 * timer. Tolerances: tests/gpu/scales.ts. These tests fail, never skip, when Dawn gives no adapter.
 */
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import {
  createLattice,
  evaluateGrid,
  evaluateAtNormalised,
  jacobianGrid,
  localToWorld,
  mapPoints,
  worldToLocal,
  type BasisKind,
  type Lattice,
  type OutputKind,
} from '../../src/core';
import { createGpuEvaluator, GpuEvaluator } from '../../src/gpu';
import { extent, maxAbsDiff, mulberry32, randomKnots, randomLattice } from '../util/random-lattice';
import { nodeGpu } from './dawn';
import { derivativeScale, controlRadius, jacobianTolerance, POSITION_TOL, rationalFactor } from './scales';

// Building a pipeline takes seconds on SwiftShader (and longer while other test files share the two cores).
vi.setConfig({ testTimeout: 60_000, hookTimeout: 60_000 });

let gpu: GpuEvaluator;
const worst = { position: 0, displacement: 0, jacobian: 0, map: 0 };

beforeAll(async () => {
  const dawn = nodeGpu();
  gpu = await createGpuEvaluator({ gpu: dawn.gpu }).catch((e: Error) => {
    throw new Error(`${e.message}. Dawn: ${dawn.how}. Without a GPU, Debian's chromium provides SwiftShader's Vulkan driver.`);
  });
  // The GPU path must really run: an adapter and the webgpu backend, or every test below fails.
  expect(gpu.backend).toBe('webgpu');
  expect(gpu.adapter.vendor + gpu.adapter.architecture + gpu.adapter.description).not.toBe('');
});

afterAll(() => {
  gpu?.destroy();
  // Measured margins (worst error / tolerance) of this run, for the record.
  console.log(
    `GPU parity, worst error / tolerance: positions ${worst.position.toExponential(2)}, displacements ` +
      `${worst.displacement.toExponential(2)}, Jacobians ${worst.jacobian.toExponential(2)}, mapping ${worst.map.toExponential(2)}`,
  );
});

/** Max |displacement| of the control points (the scale of the displacement output). */
function displacementExtent(l: Lattice): number {
  let m = 0;
  for (const d of l.displacements) m = Math.max(m, Math.abs(d));
  return Math.max(m, 1e-3);
}

function describeLattice(l: Lattice): string {
  return `${l.dim}D ${l.basis} size ${l.size.join('×')} degree ${l.degree.join(',')} knots ${l.knotKind}`;
}

async function checkGrid(ev: GpuEvaluator, l: Lattice, counts: number[], outputs: OutputKind[] = ['deformed']): Promise<void> {
  for (const output of outputs) {
    const got = await ev.evaluateGrid(l, counts, { output });
    // The f64 reference: de Boor per point on small grids, the separable f64 `fast` path (equal to 1e-12,
    // tests/core/lattice/evaluators.test.ts) on large ones.
    const points = counts.reduce((a, b) => a * b, 1);
    const ref = evaluateGrid(l, counts, { method: points <= 400 ? 'deboor' : 'fast', output });
    expect(got.length).toBe(ref.length);
    const scale = output === 'displacement' ? displacementExtent(l) * rationalFactor(l) : extent(l);
    const ratio = maxAbsDiff(got, ref) / (POSITION_TOL * scale);
    if (output === 'displacement') worst.displacement = Math.max(worst.displacement, ratio);
    else worst.position = Math.max(worst.position, ratio);
    expect(ratio, `${output} on ${describeLattice(l)}, grid ${counts.join('×')}`).toBeLessThan(1);
  }
}

async function checkJacobian(ev: GpuEvaluator, l: Lattice, counts: number[]): Promise<void> {
  const got = await ev.jacobianGrid(l, counts);
  const ref = jacobianGrid(l, counts, { respectTo: 'world', summation: 'separable' });
  expect(got.length).toBe(ref.length);
  const ratio = maxAbsDiff(got, ref) / jacobianTolerance(l, counts);
  worst.jacobian = Math.max(worst.jacobian, ratio);
  expect(ratio, `Jacobian on ${describeLattice(l)}, grid ${counts.join('×')}`).toBeLessThan(1);
}

const gridsFor = (l: Lattice, rand: () => number): number[][] => {
  const r = (lo: number, hi: number) => lo + Math.floor(rand() * (hi - lo + 1));
  return l.dim === 2 ? [[r(1, 4), r(2, 40)], [r(15, 35), r(15, 35)]] : [[r(1, 3), r(2, 6), r(2, 20)], [r(5, 9), r(5, 9), r(5, 9)]];
};

describe('dense grids match the f64 reference', () => {
  it('random lattices of every basis, degree, knot kind, 2D and 3D; all three outputs', async () => {
    const rand = mulberry32(4);
    for (let seed = 1; seed <= 80; seed++) {
      const l = randomLattice(seed);
      const [small, big] = gridsFor(l, rand);
      await checkGrid(gpu, l, small, ['deformed', 'displacement', 'undeformed']);
      await checkGrid(gpu, l, big);
    }
  });

  it('degrees 1..5 on every axis with clamped, uniform and explicit knots (multiplicities), samples on the knots', async () => {
    for (const basis of ['bspline', 'nurbs'] as BasisKind[])
      for (let p = 1; p <= 5; p++)
        for (const dim of [2, 3] as const) {
          // Dyadic knots: grid samples a/(n−1) with n − 1 = 16 land exactly on them; 0.5 repeats p times (C0).
          const n = p + 3;
          const interior = [0.25, ...new Array<number>(p).fill(0.5)].slice(0, n - p - 1);
          const explicit = [...new Array<number>(p + 1).fill(0), ...interior, ...new Array<number>(p + 1).fill(1)];
          for (const knots of ['clamped', 'uniform', 'explicit'] as const) {
            const size = new Array<number>(dim).fill(n);
            const rand = mulberry32(p * 10 + dim);
            const count = size.reduce((a, b) => a * b, 1);
            const l = createLattice({
              size,
              degree: p,
              basis,
              knots: knots === 'explicit' ? size.map(() => explicit) : knots,
              weights: basis === 'nurbs' ? Array.from({ length: count }, () => 0.3 + 2 * rand()) : undefined,
              displacements: Array.from({ length: count * dim }, () => rand() - 0.5),
              placement: 'greville',
            });
            const counts = dim === 2 ? [17, 17] : [17, 9, 5];
            await checkGrid(gpu, l, counts, ['deformed', 'displacement']);
            await checkJacobian(gpu, l, counts);
          }
        }
  });

  it('Bernstein (clamped Bézier) lattices of degree 1..7 in 2D and 1..4 in 3D', async () => {
    const rand = mulberry32(7);
    for (let p = 1; p <= 7; p++) {
      const l = createLattice({ size: [p + 1, Math.max(2, 8 - p)], basis: 'bernstein' });
      for (let i = 0; i < l.displacements.length; i++) l.displacements[i] = rand() - 0.5;
      await checkGrid(gpu, l, [25, 19]);
    }
    for (let p = 1; p <= 4; p++) {
      const l = createLattice({ size: [p + 1, 5 - p + 1, 3], basis: 'bernstein' });
      for (let i = 0; i < l.displacements.length; i++) l.displacements[i] = rand() - 0.5;
      await checkGrid(gpu, l, [6, 7, 9]);
    }
  });

  it('a frame far from the origin keeps its precision (control points relative to the frame centre)', async () => {
    const l = createLattice({ size: [6, 5], frame: { origin: [1000, -2000], axes: [[5, 0.5], [-0.3, 4]] }, placement: 'greville' });
    const rand = mulberry32(11);
    for (let i = 0; i < l.displacements.length; i++) l.displacements[i] = rand() - 0.5;
    const got = await gpu.evaluateGrid(l, [33, 33], { output: 'displacement' });
    const ref = evaluateGrid(l, [33, 33], { output: 'displacement' });
    // Relative to the displacements, not to |X| ≈ 2000: the f32 sums never see the frame's position.
    expect(maxAbsDiff(got, ref)).toBeLessThan(POSITION_TOL * displacementExtent(l));
    await checkGrid(gpu, l, [33, 33]);
  });

  it('the direct path (a grid coarser than the lattice: the footprint exceeds the staged tile)', async () => {
    const rand = mulberry32(12);
    const l2 = createLattice({ size: [5, 80], degree: [2, 3], knots: [randomKnots(rand, 5, 2), randomKnots(rand, 80, 3)] });
    const l3 = createLattice({ size: [4, 3, 70], degree: [3, 2, 4], basis: 'nurbs', weights: Array.from({ length: 840 }, () => 0.5 + rand()) });
    for (const l of [l2, l3]) for (let i = 0; i < l.displacements.length; i++) l.displacements[i] = rand() - 0.5;
    // 16 columns over 80 (70) control columns: each tile's footprint is wider than TILE_COLS = 24.
    await checkGrid(gpu, l2, [7, 20], ['deformed', 'displacement']);
    await checkJacobian(gpu, l2, [7, 20]);
    await checkGrid(gpu, l3, [3, 4, 18]);
    await checkJacobian(gpu, l3, [3, 4, 18]);
  });

  it('large grids: many tiles, partial edge tiles', async () => {
    const l2 = randomLattice(123, { dim: 2, basis: 'bspline', maxSize: 8 });
    const l3 = randomLattice(321, { dim: 3, basis: 'nurbs', maxSize: 5 });
    await checkGrid(gpu, l2, [301, 257]);
    await checkJacobian(gpu, l2, [301, 257]);
    await checkGrid(gpu, l3, [41, 37, 35]);
    await checkJacobian(gpu, l3, [41, 37, 35]);
  });
});

describe('Jacobian determinants match the f64 reference', () => {
  it('random lattices, 2D and 3D, every basis', async () => {
    const rand = mulberry32(5);
    for (let seed = 200; seed < 260; seed++) {
      const l = randomLattice(seed);
      for (const counts of gridsFor(l, rand)) await checkJacobian(gpu, l, counts);
    }
  });
});

describe('chunked dispatches and other workgroup sizes give the same results', () => {
  it('a 2 KiB binding limit splits the output into many aligned chunks', async () => {
    // Both share the device of `gpu` (and so its compiled pipelines).
    const small = new GpuEvaluator(gpu.gpu, { maxBindingBytes: 2048 });
    const medium = new GpuEvaluator(gpu.gpu, { maxBindingBytes: 12 * 1024 });
    try {
      for (const seed of [31, 32, 33, 34, 35, 36]) {
        const l = randomLattice(seed);
        // Rows of 256·k bytes chunk row by row (2D: 64 columns, 3D: 64 columns × 3 floats). 41 columns give
        // 328-byte rows, whose chunks must start on 32-row steps to keep 256-byte binding offsets.
        for (const [ev, counts] of (l.dim === 2
          ? [[small, [37, 64]], [medium, [70, 41]]]
          : [[small, [9, 10, 64]], [medium, [3, 50, 7]]]) as [GpuEvaluator, number[]][]) {
          await checkGrid(ev, l, counts, ['deformed', 'displacement']);
          await checkJacobian(ev, l, counts);
          const same = await gpu.evaluateGrid(l, counts);
          expect(Array.from(await ev.evaluateGrid(l, counts))).toEqual(Array.from(same));
        }
      }
      const l = randomLattice(37, { dim: 3 });
      const pts = randomPoints(l, 3000, mulberry32(1));
      const a = await small.mapPoints(l, pts);
      const b = await gpu.mapPoints(l, pts);
      expect(Array.from(a.points)).toEqual(Array.from(b.points));
      expect(Array.from(a.inside)).toEqual(Array.from(b.inside));
    } finally {
      small.destroy();
      medium.destroy();
    }
    // Shared devices outlive their evaluators.
    expect(gpu.gpu.state).toBe('ready');
  });

  it('8×4 tiles with 12 staged columns (degree 5 then takes the direct path)', async () => {
    const other = new GpuEvaluator(gpu.gpu, {
      workgroups: { gridX: 8, gridY: 4, jacobianX: 4, jacobianY: 8, tileCols: 12 },
    });
    try {
      for (const seed of [41, 42, 43, 44, 45, 46, 47, 48]) {
        const l = randomLattice(seed);
        const counts = l.dim === 2 ? [23, 29] : [7, 6, 13];
        await checkGrid(other, l, counts);
        await checkJacobian(other, l, counts);
      }
    } finally {
      other.destroy();
    }
  });
});

/** Random world points covering the frame and a margin around it, rounded to f32 (what the GPU receives). */
function randomPoints(l: Lattice, m: number, rand: () => number): Float32Array {
  const dim = l.dim;
  const pts = new Float32Array(m * dim);
  const local = new Float64Array(3);
  const world = new Float64Array(3);
  for (let i = 0; i < m; i++) {
    for (let a = 0; a < dim; a++) local[a] = -0.2 + 1.4 * rand();
    localToWorld(l.frame, local, 0, world, 0);
    for (let c = 0; c < dim; c++) pts[i * dim + c] = world[c];
  }
  return pts;
}

/** Frame corners and edge midpoints: local coordinates exactly 0, ½ or 1. */
function borderPoints(l: Lattice): Float32Array {
  const dim = l.dim;
  const out: number[] = [];
  const local = new Float64Array(3);
  const world = new Float64Array(3);
  const values = [0, 0.5, 1];
  const total = 3 ** dim;
  for (let k = 0; k < total; k++) {
    let r = k;
    for (let a = 0; a < dim; a++) {
      local[a] = values[r % 3];
      r = Math.floor(r / 3);
    }
    localToWorld(l.frame, local, 0, world, 0);
    for (let c = 0; c < dim; c++) out.push(world[c]);
  }
  return Float32Array.from(out);
}

describe('point mapping matches src/core mapPoints', () => {
  it('random points inside and outside the frame, and on its border', async () => {
    for (let seed = 500; seed < 560; seed++) {
      const l = randomLattice(seed);
      const rand = mulberry32(seed);
      const random = randomPoints(l, 400, rand);
      const border = borderPoints(l);
      const pts = new Float32Array(random.length + border.length);
      pts.set(random);
      pts.set(border, random.length);
      const got = await gpu.mapPoints(l, pts);
      const ref = mapPoints(l, pts); // the same f32 inputs, in f64
      const dim = l.dim;
      // |∂X/∂s| ≤ D·R·ρ per axis, and the f32 local coordinates are off by a few u (times the frame's condition).
      let slope = 0;
      for (let a = 0; a < dim; a++) slope = Math.max(slope, derivativeScale(l, a, 513) * controlRadius(l) * rationalFactor(l));
      const tol = POSITION_TOL * extent(l) + 64 * 2 ** -24 * dim * slope;
      const local = new Float64Array(3);
      for (let i = 0; i < pts.length / dim; i++) {
        worldToLocal(l.frame, pts, i * dim, local, 0);
        const what = `point ${i} (local ${Array.from(local.subarray(0, dim)).join(', ')}) on ${describeLattice(l)}`;
        let outside = 0; // how far outside [0, 1] the point is, in local units
        for (let a = 0; a < dim; a++) outside = Math.max(outside, -local[a], local[a] - 1);
        // Inside for the CPU (1e-12) ⇒ inside for the GPU (4e-6); well outside (> 1e-4) ⇒ outside for both. In
        // between, f32 rounding of the point itself decides: the GPU may deform a point the CPU leaves alone.
        if (ref.inside[i]) expect(got.inside[i], what).toBe(1);
        else if (outside > 1e-4) expect(got.inside[i], what).toBe(0);
        if (got.inside[i]) {
          const clamped = Array.from(local.subarray(0, dim), (s) => Math.min(1, Math.max(0, s)));
          const expected = evaluateAtNormalised(l, clamped);
          for (let c = 0; c < dim; c++) {
            const err = Math.abs(got.points[i * dim + c] - expected[c]);
            worst.map = Math.max(worst.map, err / tol);
            expect(err, `${what}, coordinate ${c}`).toBeLessThan(tol);
          }
        } else for (let c = 0; c < dim; c++) expect(got.points[i * dim + c], what).toBe(pts[i * dim + c]);
      }
      for (let i = random.length / dim; i < pts.length / dim; i++) expect(got.inside[i], 'border point').toBe(1);
      expect(got.inside.reduce((a, b) => a + b, 0)).toBeGreaterThan(100);
    }
  });

  it('maps no points to no points', async () => {
    const got = await gpu.mapPoints(randomLattice(1), new Float32Array(0));
    expect(got.points.length).toBe(0);
  });
});

describe('results left on the GPU, timing, shader messages', () => {
  /** Copies a GPU buffer's first bytes back (the renderer's view of a result). */
  async function readBack(buffer: GPUBuffer, bytes: number): Promise<ArrayBuffer> {
    const device = gpu.gpu.device;
    const read = device.createBuffer({ label: 'test readback', size: bytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const enc = device.createCommandEncoder({ label: 'test copy' });
    enc.copyBufferToBuffer(buffer, 0, read, 0, bytes);
    device.queue.submit([enc.finish()]);
    await read.mapAsync(GPUMapMode.READ);
    const data = read.getMappedRange().slice(0);
    read.destroy();
    return data;
  }

  it('gridToBuffer leaves exactly the read-back result in a STORAGE | VERTEX buffer, and read-backs leave it alone', async () => {
    const l = randomLattice(77, { dim: 3 });
    const counts = [5, 6, 7];
    const expected = await gpu.evaluateGrid(l, counts);
    const res = await gpu.gridToBuffer(l, counts);
    expect(res.points).toBe(210);
    expect(res.floatsPerPoint).toBe(3);
    expect(res.byteLength).toBe(210 * 3 * 4);
    expect(res.buffer.usage & GPUBufferUsage.VERTEX).toBeTruthy();
    expect(res.buffer.usage & GPUBufferUsage.STORAGE).toBeTruthy();
    expect(res.buffer.label).toBe('ffd grid output');
    expect(res.generation).toBe(gpu.generation);
    // Other work in between: a different lattice read back, timed, its Jacobian read back.
    const other = randomLattice(78, { dim: 3 });
    await gpu.evaluateGrid(other, counts);
    await gpu.jacobianGrid(other, counts);
    await gpu.timeGrid(other, counts, { repeats: 1 });
    expect(Array.from(new Float32Array(await readBack(res.buffer, res.byteLength)))).toEqual(Array.from(expected));

    const jac = await gpu.jacobianToBuffer(l, counts);
    expect(jac.floatsPerPoint).toBe(1);
    expect(jac.buffer).not.toBe(res.buffer);
    expect(Array.from(new Float32Array(await readBack(jac.buffer, jac.byteLength)))).toEqual(Array.from(await gpu.jacobianGrid(l, counts)));
  });

  it('mapPointsToBuffer leaves the mapped points and inside flags on the GPU', async () => {
    const l = randomLattice(501, { dim: 2 });
    const pts = randomPoints(l, 300, mulberry32(3));
    const expected = await gpu.mapPoints(l, pts);
    const res = await gpu.mapPointsToBuffer(l, pts);
    expect(res.points).toBe(300);
    expect(res.floatsPerPoint).toBe(2);
    expect(Array.from(new Float32Array(await readBack(res.buffer, res.byteLength)))).toEqual(Array.from(expected.points));
    expect(Array.from(new Uint32Array(await readBack(res.inside, 300 * 4)))).toEqual(Array.from(expected.inside));
  });

  it('gridToBuffer into named slots: each slot keeps its own result, and readBuffer gives back exactly it', async () => {
    const l = randomLattice(79, { dim: 2 });
    const m = randomLattice(80, { dim: 2 });
    const counts = [33, 41];
    const a = await gpu.gridToBuffer(l, counts, { slot: 'test a' });
    const b = await gpu.gridToBuffer(m, counts, { slot: 'test b', output: 'undeformed' });
    const shared = await gpu.gridToBuffer(m, counts);
    expect(new Set([a.buffer, b.buffer, shared.buffer]).size).toBe(3);
    expect(a.buffer.label).toBe('ffd grid output (test a)');
    expect(a.buffer.usage & GPUBufferUsage.STORAGE).toBeTruthy();
    expect(Array.from(await gpu.readBuffer(a))).toEqual(Array.from(await gpu.evaluateGrid(l, counts)));
    expect(Array.from(await gpu.readBuffer(b))).toEqual(Array.from(await gpu.evaluateGrid(m, counts, { output: 'undeformed' })));
    await expect(gpu.readBuffer({ ...a, generation: a.generation + 1 })).rejects.toThrow(/device generation/);
  });

  it('the buffers are reused: same grid, same buffer; a larger grid grows it once', async () => {
    const l = randomLattice(78, { dim: 2 });
    const a = await gpu.gridToBuffer(l, [40, 40]);
    const b = await gpu.gridToBuffer(l, [40, 40]);
    const c = await gpu.gridToBuffer(l, [30, 30]);
    expect(b.buffer).toBe(a.buffer);
    expect(c.buffer).toBe(a.buffer);
    const d = await gpu.gridToBuffer(l, [400, 400]);
    expect(d.buffer).not.toBe(a.buffer);
    const e = await gpu.gridToBuffer(l, [400, 400]);
    expect(e.buffer).toBe(d.buffer);
  });

  it('timeGrid uses timestamp queries when the adapter has them', async () => {
    const l = randomLattice(79, { dim: 2 });
    const t = await gpu.timeGrid(l, [64, 64], { repeats: 4 });
    expect(t.source).toBe(gpu.adapter.timestampQuery ? 'timestamp-query' : 'submitted-work-done');
    expect(t.kernelMs).toBeGreaterThan(0);
    expect(t.submittedMs).toBeGreaterThan(0);
    expect(t.repeats).toBe(4);
    const j = await gpu.timeGrid(l, [64, 64], { pass: 'jacobian', repeats: 2 });
    expect(j.kernelMs).toBeGreaterThan(0);
  });

  it('rejects grids and options the core rejects', async () => {
    const l = randomLattice(80, { dim: 2 });
    await expect(gpu.evaluateGrid(l, [3])).rejects.toThrow(/grid/);
    await expect(gpu.evaluateGrid(l, [3, 0])).rejects.toThrow(/grid\[v\]/);
    await expect(gpu.evaluateGrid(l, [3, 3], { output: 'nope' as OutputKind })).rejects.toThrow(/output/);
    await expect(gpu.mapPoints(l, [1, 2, 3])).rejects.toThrow(/whole points/);
    // The evaluator still works after rejected calls.
    await checkGrid(gpu, l, [5, 5]);
  });
});
