/**
 * WebGPU only (the cpu project ignores *.webgpu.spec.ts): dragging a control point on a dense GPU-evaluated grid
 * (fig. 3.8 at density 13: 118 × 144 samples, default layers) reads nothing back — the page draws each grid from
 * the buffer it was computed in — and afterwards the values, asked for, arrive in exactly one read-back (the
 * deformed grid; the undeformed values were read with the first grid of the size), equal to the f64 CPU reference
 * within f32 accuracy. The WebGPU calls are
 * counted by wrapping their prototypes before the page loads.
 */
import { evaluateGrid, sceneFromObject } from '../src/core';
import { POSITION_TOL } from '../tests/gpu/scales';
import { extent, maxAbsDiff } from '../tests/util/random-lattice';
import { expect, test } from './fixtures';
import { centre, collectErrors, handle, openReady, settle } from './helpers';

interface GpuCounts {
  maps: number;
  mapBytes: number;
  writeBytes: number;
  computePasses: number;
}

declare global {
  interface Window {
    gpuCounts: GpuCounts;
  }
}

test('a drag on a dense GPU grid reads nothing back; the values come once, when asked for', async ({ page }) => {
  test.setTimeout(90_000);
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const c = { maps: 0, mapBytes: 0, writeBytes: 0, computePasses: 0 };
    window.gpuCounts = c;
    const map = GPUBuffer.prototype.mapAsync;
    GPUBuffer.prototype.mapAsync = function (this: GPUBuffer, mode: number, offset?: number, size?: number) {
      c.maps++;
      c.mapBytes += size ?? this.size - (offset ?? 0);
      return map.call(this, mode, offset, size);
    };
    const write = GPUQueue.prototype.writeBuffer;
    GPUQueue.prototype.writeBuffer = function (this: GPUQueue, buffer: GPUBuffer, offset: number, data: BufferSource, dataOffset?: number, size?: number) {
      const element = ArrayBuffer.isView(data) ? ((data as unknown as { BYTES_PER_ELEMENT?: number }).BYTES_PER_ELEMENT ?? 1) : 1;
      c.writeBytes += size !== undefined ? size * element : data.byteLength - (dataOffset ?? 0) * element;
      return write.call(this, buffer, offset, data, dataOffset, size);
    } as GPUQueue['writeBuffer'];
    const begin = GPUCommandEncoder.prototype.beginComputePass;
    GPUCommandEncoder.prototype.beginComputePass = function (this: GPUCommandEncoder, d?: GPUComputePassDescriptor) {
      c.computePasses++;
      return begin.call(this, d);
    };
  });
  await openReady(page);
  await page.evaluate(() => window.ffdLab.preset('fig-3-8'));
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  await page.getByTestId('lattice-density').fill('13');
  await page.getByTestId('lattice-density').press('Enter');
  await expect(page.locator('#status')).toContainText('on the GPU (f32', { timeout: 30_000 });
  await settle(page);
  expect(await page.evaluate(() => window.ffdLab.counts())).toEqual([118, 144]);
  expect(await page.evaluate(() => window.ffdLab.renderer().active)).toBe('webgpu');

  await page.evaluate(() => Object.assign(window.gpuCounts, { maps: 0, mapBytes: 0, writeBytes: 0, computePasses: 0 }));
  const p = await centre(handle(page, 4, 5));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  const steps = 6;
  for (let k = 1; k <= steps; k++) {
    const before = await page.evaluate(() => window.gpuCounts.computePasses);
    await page.mouse.move(p.x + 7 * k, p.y - 5 * k);
    // Each step's grid is evaluated (one compute pass: the undeformed grid is cached) and drawn.
    await expect.poll(() => page.evaluate(() => window.gpuCounts.computePasses), { timeout: 20_000 }).toBeGreaterThan(before);
    await settle(page);
  }
  await page.mouse.up();
  await settle(page);
  const drag = await page.evaluate(() => ({ ...window.gpuCounts }));
  test.info().annotations.push({ type: 'drag', description: `${steps} steps: ${JSON.stringify(drag)} (${118 * 144 * 8} bytes per grid)` });
  expect(drag.maps, 'read-backs during the drag').toBe(0);
  expect(drag.computePasses).toBeGreaterThanOrEqual(steps);
  // Uploads per evaluation are the lattice's tables and control points, never the grid itself.
  expect(drag.writeBytes / drag.computePasses).toBeLessThan(118 * 144 * 8);

  // Asked for (here by the automation getter), the values arrive in one read-back: the f64 reference's.
  await expect.poll(() => page.evaluate(() => window.ffdLab.surface().length), { timeout: 20_000 }).toBe(118 * 144 * 2);
  const surface = await page.evaluate(() => window.ffdLab.surface());
  const after = await page.evaluate(() => ({ ...window.gpuCounts }));
  expect(after.maps - drag.maps).toBe(1);
  const lattice = sceneFromObject(await page.evaluate(() => window.ffdLab.scene())).lattice;
  expect(lattice.displacements.some((d) => d !== 0)).toBe(true);
  expect(maxAbsDiff(surface, evaluateGrid(lattice, [118, 144], { method: 'deboor' }))).toBeLessThan(POSITION_TOL * extent(lattice));
  expect(errors).toEqual([]);
});
