/**
 * Screenshot baselines of every tab at a laptop's 1280×800 and a phone's 390×844: what a class and a student see.
 * The canvas is drawn by WebGPU in one project and by Canvas2D in the other, so each project has its own baselines
 * (names carry the project); timings (pane titles, the status line, the 3D status) are hidden. At most 0.2 % of
 * the pixels may differ.
 */
import { fileURLToPath } from 'node:url';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';

const HIDE_TIMINGS = fileURLToPath(new URL('./hide-timings.css', import.meta.url));
const TABS = ['mode-compare', 'mode-lattice', 'mode-direct', 'tab-3d', 'tab-theory'];

// The hiding stylesheet is an inline <style> Playwright injects, which the page's CSP refuses (e2e/csp.spec.ts).
test.use({ bypassCSP: true });
test.describe.configure({ timeout: 120_000 });

for (const [w, h] of [
  [1280, 800],
  [390, 844],
] as const)
  test(`every tab at ${w}×${h}`, async ({ page }, info) => {
    await page.setViewportSize({ width: w, height: h });
    await openReady(page);
    for (const tab of TABS) {
      await page.getByTestId(tab).click();
      if (tab === 'tab-3d') await page.evaluate(() => (window.ffdLab.section() as { settled(): Promise<void> }).settled());
      else if (tab.startsWith('mode-')) await settle(page);
      else await expect(page.locator('.tp-root')).toBeVisible();
      await page.evaluate(() => document.fonts.ready);
      await expect(page).toHaveScreenshot(`${info.project.name}-${tab}-${w}x${h}.png`, { maxDiffPixelRatio: 0.002, stylePath: HIDE_TIMINGS, animations: 'disabled' });
    }
  });
