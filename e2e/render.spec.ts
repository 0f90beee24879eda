/**
 * The 2D canvas renderer in both projects: webgpu draws with WebGPU, cpu (WebGPU hidden) with the Canvas2D
 * fallback and the reason, and the page says which. The WebGPU-only checks (the same picture from both renderers,
 * device loss) are in render.webgpu.spec.ts, which the cpu project does not run.
 */
import { expect, test } from './fixtures';
import { canvasStats, collectErrors, openReady } from './helpers';

test('the canvas is drawn by the renderer the project allows, and the page says which', async ({ page, webgpu }) => {
  const errors = collectErrors(page);
  await openReady(page);
  const r = await page.evaluate(() => window.ffdLab.renderer());
  if (webgpu) {
    expect(r).toEqual({ active: 'webgpu', reason: null });
    await expect(page.getByTestId('renderer')).toHaveText('webgpu');
  } else {
    expect(r.active).toBe('canvas2d');
    expect(r.reason).toMatch(/^no WebGPU: /);
    await expect(page.getByTestId('renderer')).toHaveText('canvas2d');
    await expect(page.locator('#status')).toContainText('drawn by canvas2d (no WebGPU');
  }
  await expect(page.locator('body')).toHaveAttribute('data-renderer', r.active);
  for (const pane of ['left', 'right'] as const) expect((await canvasStats(page, pane)).ink, pane).toBeGreaterThan(0.01);
  expect(errors).toEqual([]);
});
