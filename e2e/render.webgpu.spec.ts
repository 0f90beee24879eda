/**
 * WebGPU only (the cpu project ignores *.webgpu.spec.ts, see playwright.config.ts): for every layer (grids, dots,
 * arrows, heat maps, the warped picture, fold markers; light, dark and presentation styles; a GPU-evaluated dense
 * grid) the WebGPU picture has the same geometry as the Canvas2D fallback's — every inked pixel of one lies within
 * one pixel of an inked pixel of the other, and the mean colour difference is a few levels. A lost device is
 * rebuilt (WebGPU again); repeated losses end on the CPU and Canvas2D, and the page says why.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { canvasStats, collectErrors, openReady, settle } from './helpers';

interface Parity {
  size: number[];
  /** Inked pixels of WebGPU / Canvas2D, and the share of each within 1 px of the other's ink. */
  inkGpu: number;
  inkCpu: number;
  gpuCovered: number;
  cpuCovered: number;
  /** Mean |Δ| over all pixels and channels, in 0..255 levels. */
  meanDiff: number;
  renderers: string[];
}

/** Draws the current scene with WebGPU and with Canvas2D and compares the two pictures in the page. */
async function parity(page: Page, pane: 'left' | 'right' = 'left'): Promise<Parity> {
  return page.evaluate(async (which) => {
    const L = window.ffdLab;
    const first = L.renderer().active;
    const a = L.canvasPixels(which);
    await L.setRenderer('canvas2d');
    const second = L.renderer().active;
    const b = L.canvasPixels(which);
    await L.setRenderer('auto');
    const W = a.width;
    const H = a.height;
    const base = { renderers: [first, second, L.renderer().active], size: [W, H, b.width, b.height] };
    if (b.width !== W || b.height !== H) return { ...base, inkGpu: 0, inkCpu: 0, gpuCovered: 0, cpuCovered: 0, meanDiff: 255 };
    // Ink: off the background (the corner pixel is paper in every scene) by more than 60 levels summed.
    const bg = [b.data[0], b.data[1], b.data[2]];
    const ink = (d: Uint8ClampedArray, i: number) => Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 60;
    const cover = (p: Uint8ClampedArray, q: Uint8ClampedArray): [number, number] => {
      let n = 0;
      let hit = 0;
      for (let y = 1; y < H - 1; y++)
        for (let x = 1; x < W - 1; x++) {
          const i = (y * W + x) * 4;
          if (!ink(p, i)) continue;
          n++;
          let found = false;
          for (let dy = -1; dy <= 1 && !found; dy++) for (let dx = -1; dx <= 1 && !found; dx++) found = ink(q, i + (dy * W + dx) * 4);
          if (found) hit++;
        }
      return [n, n ? hit / n : 1];
    };
    let diff = 0;
    for (let i = 0; i < a.data.length; i += 4) diff += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
    const [inkGpu, gpuCovered] = cover(a.data, b.data);
    const [inkCpu, cpuCovered] = cover(b.data, a.data);
    return { ...base, inkGpu, inkCpu, gpuCovered, cpuCovered, meanDiff: diff / (3 * W * H) };
  }, pane);
}

function expectSameGeometry(p: Parity, what: string, maxMeanDiff = 6): void {
  expect(p.renderers, what).toEqual(['webgpu', 'canvas2d', 'webgpu']);
  expect(p.size[0], what).toBe(p.size[2]);
  expect(p.size[1], what).toBe(p.size[3]);
  // Something is drawn, about as much by both.
  expect(p.inkGpu, what).toBeGreaterThan(500);
  expect(p.inkGpu / p.inkCpu, what).toBeGreaterThan(0.9);
  expect(p.inkGpu / p.inkCpu, what).toBeLessThan(1.1);
  expect(p.gpuCovered, what).toBeGreaterThan(0.99);
  expect(p.cpuCovered, what).toBeGreaterThan(0.99);
  expect(p.meanDiff, what).toBeLessThan(maxMeanDiff);
}

/** Console errors and page errors of the test's page, from before it loads. */
let errors: string[] = [];

test.beforeEach(async ({ page, webgpu }) => {
  expect(webgpu, 'this file runs in the webgpu project only').toBe(true);
  test.slow(); // each test draws several scenes twice and compares pixels; the machine has 2 shared cores
  errors = collectErrors(page);
  await openReady(page);
});

test('Compare mode: grids, dots, ghost, both panes; dark theme; presentation mode', async ({ page }) => {
  expectSameGeometry(await parity(page, 'left'), 'compare left');
  expectSameGeometry(await parity(page, 'right'), 'compare right');
  await page.getByTestId('theme').click();
  await settle(page);
  expectSameGeometry(await parity(page), 'dark theme');
  await page.getByTestId('presentation').click();
  await settle(page);
  expectSameGeometry(await parity(page), 'presentation');
  expect(errors).toEqual([]);
});

test('Lattice mode: heat maps, vectors, the warped picture, a dense GPU-evaluated grid', async ({ page }) => {
  await page.evaluate(() => window.ffdLab.preset('fig-3-8'));
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  await settle(page);
  await page.getByLabel('surface displacement vectors').check();
  await settle(page);
  expectSameGeometry(await parity(page), 'vectors');
  for (const heat of ['displacement', 'jacobian'] as const) {
    await page.getByTestId('heat').selectOption(heat);
    await settle(page);
    expectSameGeometry(await parity(page), `heat ${heat}`);
  }
  await page.getByTestId('heat').selectOption('none');
  await page.getByTestId('picture').check();
  await settle(page);
  expectSameGeometry(await parity(page), 'picture');
  await page.getByTestId('picture').uncheck();
  await page.getByTestId('lattice-density').fill('20');
  await page.getByTestId('lattice-density').press('Enter');
  // 181×221 samples evaluated by SwiftShader's software compute: seconds on a loaded 2-core machine.
  await expect(page.locator('#status')).toContainText('on the GPU (f32', { timeout: 30_000 });
  await settle(page);
  expectSameGeometry(await parity(page), 'dense grid evaluated on the GPU');
  // The thesis's point plots on a dense grid: thousands of small square dots, the same in both.
  await page.getByTestId('surface-style').selectOption('points');
  await settle(page);
  expectSameGeometry(await parity(page), 'dense grid as points');
  expect(errors).toEqual([]);
});

test('Direct mode: fold markers over the det J map', async ({ page }) => {
  const scene = await page.evaluate(() => window.ffdLab.scene());
  const disp = Array.from({ length: 16 }, () => [0, 0]);
  disp[5] = [8, 0];
  await page.evaluate((s) => window.ffdLab.setScene(s), JSON.stringify({ ...scene, displacements: disp }));
  await page.evaluate(() => window.ffdLab.setMode('direct'));
  await expect(page.getByTestId('fold-state')).toContainText('Fold: det J ≤ 0');
  await settle(page);
  const p = await parity(page);
  expectSameGeometry(p, 'folds');
  expect((await canvasStats(page)).red).toBeGreaterThan(20);
  expect(errors).toEqual([]);
});

test('a lost device is rebuilt and drawn on again; repeated losses end on the CPU, said on the page', async ({ page }) => {
  await page.evaluate(() => window.ffdLab.loseGpu());
  expect(await page.evaluate(() => window.ffdLab.renderer())).toEqual({ active: 'webgpu', reason: null });
  expect(await page.evaluate(() => window.ffdLab.backend().active)).toBe('webgpu');
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.01);
  // The device helper tolerates 3 losses (src/gpu/device.ts): two more end the GPU path.
  await page.evaluate(() => window.ffdLab.loseGpu());
  await page.evaluate(() => window.ffdLab.loseGpu());
  await expect(page.getByTestId('backend')).toHaveText('cpu');
  await expect(page.getByTestId('renderer')).toHaveText('canvas2d');
  await expect(page.locator('#status')).toContainText('lost 3 times');
  const r = await page.evaluate(() => window.ffdLab.renderer());
  expect(r.reason).toMatch(/^no WebGPU: .*lost 3 times/);
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.01);
});
