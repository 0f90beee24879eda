/**
 * Printing (src/ui/chrome/print.css, print.ts): the figure and its text, black on white, nothing cut off — no
 * toolbar, control or status line; in the editor the plot, caption, legend and displacement table; in Theory the
 * figures with their prose; in 3D the view. The page is laid out at the width of an A4 page's text (18 cm = 680 px).
 * A browser prints a WebGPU canvas blank: while printing, the panes draw with Canvas2D.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { canvasStats, openReady } from './helpers';

const PAGE_WIDTH = 680;

test.use({ viewport: { width: PAGE_WIDTH, height: 960 } });

/** Visible controls and chrome, the widest right edge of anything visible, and the body's colours. */
async function printed(page: Page) {
  return page.evaluate(() => {
    const shown = (e: Element) => e.checkVisibility() && e.getClientRects().length > 0;
    const all = [...document.body.querySelectorAll('*')].filter(shown);
    const body = getComputedStyle(document.body);
    return {
      controls: all.filter((e) => e.matches('button, input, select, textarea, #toolbar, #side, #status, .tp-tabs, .ffd3d-panel')).map((e) => e.outerHTML.slice(0, 80)),
      right: Math.max(...all.map((e) => e.getBoundingClientRect().right)),
      scrollWidth: document.documentElement.scrollWidth,
      ink: body.color,
      paper: body.backgroundColor,
    };
  });
}

/** The number of pages of the page printed to an A4 PDF (Skia writes one "/Type /Page" object per page). */
async function pdfPages(page: Page): Promise<number> {
  const pdf = await page.pdf({ format: 'A4', preferCSSPageSize: true });
  return (pdf.toString('latin1').match(/\/Type\s*\/Page\b/g) ?? []).length;
}

async function expectClean(page: Page): Promise<void> {
  const p = await printed(page);
  expect(p.controls).toEqual([]);
  expect(p.right).toBeLessThanOrEqual(PAGE_WIDTH + 0.5);
  expect(p.scrollWidth).toBeLessThanOrEqual(PAGE_WIDTH);
  expect(p.ink).toBe('rgb(0, 0, 0)');
  expect(p.paper).toBe('rgb(255, 255, 255)');
}

test('Compare prints its plot, caption, legend and the whole displacement table, on one page', async ({ page }) => {
  await openReady(page, '/');
  await page.emulateMedia({ media: 'print' });
  await expectClean(page);
  await expect(page.locator('#plots .pane')).toHaveCount(2);
  for (const pane of await page.locator('#plots .pane').all()) await expect(pane).toBeVisible();
  const caption = page.locator('#caption');
  await expect(caption).toBeVisible();
  expect(await caption.evaluate((c) => c.scrollHeight <= c.clientHeight + 1)).toBe(true);
  await expect(page.locator('#legend')).toBeVisible();
  const table = page.getByTestId('displacement-table');
  await expect(table).toBeVisible();
  await expect(table.locator('tbody tr')).toHaveCount(13);
  expect((await table.boundingBox())!.width).toBeLessThanOrEqual(PAGE_WIDTH);
  expect(await pdfPages(page)).toBe(1);
});

test('a dense Compare table still fits the page width; a dark page prints black on white', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await openReady(page, '/');
  await expect(page.locator('body')).toHaveAttribute('data-theme', 'dark');
  await page.getByTestId('presets').selectOption('fig-3-12');
  await expect(page.getByTestId('displacement-table').locator('tbody tr')).toHaveCount(25);
  await page.emulateMedia({ media: 'print', colorScheme: 'dark' });
  await expectClean(page);
  expect((await page.getByTestId('displacement-table').boundingBox())!.width).toBeLessThanOrEqual(PAGE_WIDTH);
});

test('while printing the panes draw with Canvas2D (a WebGPU canvas prints blank), and WebGPU again after', async ({ page, webgpu }) => {
  await openReady(page, '/');
  const before = await page.evaluate(() => window.ffdLab.renderer().active);
  expect(before).toBe(webgpu ? 'webgpu' : 'canvas2d');
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  expect(await page.evaluate(() => window.ffdLab.renderer().active)).toBe('canvas2d');
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.01);
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  // (WebGPU builds its renderer again: shaders compile anew, slowly on SwiftShader.)
  await expect.poll(() => page.evaluate(() => window.ffdLab.renderer().active), { timeout: 20_000 }).toBe(before);
});

test('a Theory panel prints its figures and prose without its tabs or controls', async ({ page }) => {
  await openReady(page, '/#view=theory&t=p%3Ddeboor');
  await page.emulateMedia({ media: 'print' });
  await expectClean(page);
  const figures = page.locator('.tp-figure');
  expect(await figures.count()).toBeGreaterThan(0);
  for (const f of await figures.all()) await expect(f).toBeVisible();
  await expect(page.locator('.tp-note').first()).toBeVisible();
  expect(await pdfPages(page)).toBeLessThanOrEqual(3);
});

test('the 3D section prints its view across the page, without its panel', async ({ page }) => {
  await openReady(page, '/#view=3d');
  await page.evaluate(() => (window.ffdLab.section() as { settled: () => Promise<void> }).settled());
  await page.emulateMedia({ media: 'print' });
  await expectClean(page);
  const view = (await page.locator('.ffd3d-view').boundingBox())!;
  expect(view.width).toBeGreaterThan(PAGE_WIDTH * 0.95);
  expect(view.height).toBeGreaterThan(300);
  expect(await pdfPages(page)).toBe(1);
});
