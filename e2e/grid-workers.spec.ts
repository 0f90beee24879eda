/**
 * The CPU path's dense grids (WebGPU hidden, the cpu project only): a Lattice-mode grid above WORKER_MIN_POINTS
 * of an evaluator slower than `fast` (here pointwise) is evaluated in the page's grid workers
 * (src/ui/editor/compute/grid-workers.ts) — the status line and the pane title say so — and its numbers are the
 * core's f64 grid bit for bit, before and after a control point moves (four times: the later grids are evaluated
 * into the arrays of earlier ones, given back). The fast evaluator's grid of the same size
 * stays on the main thread, with the same numbers.
 */
import type { Page } from '@playwright/test';
import { evaluateGrid, parseScene, type Method } from '../src/core';
import { expect, test } from './fixtures';
import { collectErrors, handle, openReady } from './helpers';

/** How many samples of the page's surface differ in their bits from the core's grid of the page's scene (Node). */
async function differing(page: Page): Promise<number> {
  const [surface, scene, counts, state] = await page.evaluate(() => [window.ffdLab.surface(), window.ffdLab.scene(), window.ffdLab.counts(), window.ffdLab.state()] as const);
  const want = evaluateGrid(parseScene(JSON.stringify(scene)).lattice, counts, { method: state.method as Method });
  expect(surface).toHaveLength(want.length);
  let n = 0;
  for (let i = 0; i < want.length; i++) if (!Object.is(surface[i], want[i])) n++;
  return n;
}

test('a dense grid without WebGPU is evaluated in the grid workers, f64, bit for bit the core\'s grid', async ({ page }) => {
  test.slow(); // a 301² Canvas2D grid per frame on 2 shared cores
  const errors = collectErrors(page);
  // The page uses the workers from MIN_WORKER_CORES (3) cores on; this machine may have 2, so it says it has 4.
  await page.addInitScript(() => Object.defineProperty(navigator, 'hardwareConcurrency', { get: () => 4 }));
  await openReady(page);
  await page.getByTestId('mode-lattice').click();
  // 4×4 cubic lattice at density 100: 301² = 90,601 samples, above the workers' threshold (256²).
  await page.getByTestId('lattice-density').fill('100');
  await page.getByTestId('lattice-density').press('Enter');
  const status = page.locator('#status');
  await expect(status).toContainText('grid 301×301', { timeout: 20_000 });
  await expect(status).toContainText(/grid 301×301 = [\d,]+ points, on the CPU \(f64\)(?! in)/);
  expect(await differing(page)).toBe(0);
  await page.getByTestId('method').selectOption('pointwise');
  await expect(status).toContainText(/on the CPU \(f64\) in \d+ workers?, [\d.]+ ms round trip/);
  await expect(page.locator('.pane-title')).toContainText(/workers? \(f64\)/);
  expect(await differing(page)).toBe(0);

  await handle(page, 1, 1).focus();
  // Four moves: from the third grid on, the workers evaluate into the grids the page gave back (grid-job.ts), whose
  // old numbers must not show.
  for (let move = 0; move < 4; move++) {
    const before = await page.evaluate(() => window.ffdLab.surface()[2 * (150 * 301 + 150)]);
    await page.keyboard.press('Shift+ArrowRight');
    // The moved lattice's grid arrives from the workers a frame or two later.
    await expect.poll(() => page.evaluate(() => window.ffdLab.surface()[2 * (150 * 301 + 150)])).not.toBe(before);
    await expect(status).toContainText(/in \d+ workers?/);
    expect(await differing(page)).toBe(0);
  }
  expect(errors).toEqual([]);
});
