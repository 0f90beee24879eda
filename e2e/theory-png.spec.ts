/**
 * PNG export of the Theory figures (src/ui/png.ts): every figure of every panel downloads a PNG whose IHDR size is
 * its CSS size times the scale (1×, 2×, 4×), that is not blank, drawn with the page's fonts embedded, and with no
 * Content-Security-Policy violation on the way.
 */
import type { Download, Locator, Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { decodePng, pixelsOffBackground } from './png';
import { openPanel, PANELS, settleFigures } from './theory-page';

async function bytes(d: Download): Promise<Uint8Array> {
  const chunks: Buffer[] = [];
  for await (const c of await d.createReadStream()) chunks.push(c as Buffer);
  return new Uint8Array(Buffer.concat(chunks));
}

/** Clicks a figure's PNG button of this scale; the download, decoded, and the figure's CSS size. */
async function png(page: Page, exports: Locator, figure: Locator, scale: number): Promise<{ name: string; png: ReturnType<typeof decodePng>; css: { width: number; height: number } }> {
  // The drawing's size on screen: the figure's box less its border.
  const css = await figure.evaluate((e) => {
    const r = e.getBoundingClientRect(), cs = getComputedStyle(e);
    const px = (v: string) => parseFloat(v);
    return { width: r.width - px(cs.borderLeftWidth) - px(cs.borderRightWidth), height: r.height - px(cs.borderTopWidth) - px(cs.borderBottomWidth) };
  });
  const dl = page.waitForEvent('download');
  await exports.locator(`[data-action=png-${scale}]`).click();
  const d = await dl;
  return { name: d.suggestedFilename(), png: decodePng(await bytes(d)), css: { width: css.width, height: css.height } };
}

test.describe('Theory PNG export', () => {
  test.describe.configure({ timeout: 180_000 });

  test.beforeEach(async ({ page }) => {
    await page.addInitScript(() => {
      const seen: string[] = [];
      (window as unknown as { cspViolations: string[] }).cspViolations = seen;
      document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI || 'inline'}`));
    });
  });

  test('the Basis and de Boor figures at 1×, 2× and 4×: PNG signature, IHDR = CSS size × scale, not blank', async ({ page }) => {
    for (const panel of ['basis', 'deboor']) {
      await openPanel(page, panel);
      const figure = page.locator('.tp-figure').first();
      const exports = page.locator('.tp-exports').first();
      for (const scale of [1, 2, 4]) {
        const r = await png(page, exports, figure, scale);
        expect(r.name).toBe(panel === 'basis' ? 'ffd-basis.png' : 'ffd-deboor.png');
        expect(r.png.width, `${panel} ${scale}×`).toBe(Math.round(r.css.width * scale));
        expect(r.png.height, `${panel} ${scale}×`).toBe(Math.round(r.css.height * scale));
        // Curves, ticks, labels and legend: a few per cent of the picture differs from the paper.
        const off = pixelsOffBackground(r.png) / (r.png.width * r.png.height);
        expect(off, `${panel} ${scale}×`).toBeGreaterThan(0.02);
        expect(off, `${panel} ${scale}×`).toBeLessThan(0.6);
      }
    }
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });

  test('the labels are drawn in the embedded page font: the PNG of a figure matches the figure on screen', async ({ page }) => {
    await openPanel(page, 'nurbs');
    const figure = page.locator('.tp-figure').first();
    const r = await png(page, page.locator('.tp-exports').first(), figure, 1);
    // The same picture drawn by the page itself (a screenshot of the element) differs in few pixels: text in a
    // fallback font would move every glyph.
    // (The screenshot holds the figure's 1 px border around the drawing.)
    const shot = decodePng(new Uint8Array(await figure.screenshot()));
    expect(Math.abs(shot.width - 2 - r.png.width)).toBeLessThanOrEqual(1);
    expect(Math.abs(shot.height - 2 - r.png.height)).toBeLessThanOrEqual(1);
    const w = Math.min(shot.width - 2, r.png.width), h = Math.min(shot.height - 2, r.png.height);
    // A pixel of the PNG differs when no pixel of the screenshot within 1 px matches it: the figure sits at a
    // fractional position on screen, so a line may fall one pixel over; a glyph of another font moves further.
    const near = (x: number, y: number): boolean => {
      const b = (y * r.png.width + x) * 4;
      for (let dy = 0; dy <= 2; dy++)
        for (let dx = 0; dx <= 2; dx++) {
          const a = ((y + dy) * shot.width + x + dx) * 4;
          const d = Math.abs(shot.rgba[a] - r.png.rgba[b]) + Math.abs(shot.rgba[a + 1] - r.png.rgba[b + 1]) + Math.abs(shot.rgba[a + 2] - r.png.rgba[b + 2]);
          if (d <= 96) return true;
        }
      return false;
    };
    let differing = 0;
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) if (!near(x, y)) differing++;
    // Measured on the NURBS figure: 0.35 % with the embedded fonts, 0.64 % when the PNG's @font-face names no
    // face the SVG uses (the system's fallback font draws the labels).
    expect(differing / (w * h)).toBeLessThan(0.005);
  });

  test('every figure of every panel exports a PNG of its size', async ({ page }) => {
    await openPanel(page, 'curves');
    for (const panel of PANELS) {
      await page.locator(`.tp-tabs [data-panel=${panel}]`).click();
      await settleFigures(page);
      if (panel === 'basis') await page.locator('[data-role=bernstein]').check();
      const figures = page.locator('.tp-figure');
      const n = await figures.count();
      for (let i = 0; i < n; i++) {
        const figure = figures.nth(i);
        const exports = figure.locator('xpath=following-sibling::div[contains(@class, "tp-exports")][1]');
        const r = await png(page, exports, figure, 2);
        expect(r.png.width, `${panel} ${i}`).toBe(Math.round(r.css.width * 2));
        expect(r.png.height, `${panel} ${i}`).toBe(Math.round(r.css.height * 2));
        expect(pixelsOffBackground(r.png), `${panel} ${i}`).toBeGreaterThan(1000);
      }
    }
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });
});
