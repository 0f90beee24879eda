/**
 * The lecture tools of the editor and the 3D view (issue 14): PNG export of the plot panes and of the 3D view
 * (decoded: IHDR = CSS size × scale, not blank, no CSP violation), the morph from undeformed to deformed, the
 * control-point labels [i;j], and the 3D view's reset and axis indicator.
 */
import type { Download, Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';
import { decodePng, pixelsOffBackground, type DecodedPng } from './png';

test.describe.configure({ timeout: 120_000 });

async function bytes(d: Download): Promise<Uint8Array> {
  const chunks: Buffer[] = [];
  for await (const c of await d.createReadStream()) chunks.push(c as Buffer);
  return new Uint8Array(Buffer.concat(chunks));
}

/** Chooses the scale, clicks the export button and decodes the download. */
async function exportPng(page: Page, testid: string, scale: number): Promise<{ name: string; png: DecodedPng }> {
  await page.getByTestId(`${testid}-scale`).selectOption(String(scale));
  const dl = page.waitForEvent('download');
  await page.getByTestId(testid).click();
  const d = await dl;
  return { name: d.suggestedFilename(), png: decodePng(await bytes(d)) };
}

async function open3d(page: Page): Promise<void> {
  await page.goto('/#view=3d');
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.getByTestId('section-3d')).toBeVisible();
  await page.waitForFunction(() => {
    const s = (window.ffdLab as unknown as { section(): Record<string, unknown> | null }).section();
    return !!s && s.backend !== 'pending';
  });
  await page.evaluate(() => (window.ffdLab as unknown as { section(): { settled(): Promise<void> } }).section().settled());
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI || 'inline'}`));
  });
});

test.describe('PNG export', () => {
  test('the editor panes (Compare: both) at 1×, 2× and 4×: IHDR = the plots\' CSS size × scale, not blank', async ({ page }) => {
    await openReady(page);
    await settle(page);
    const css = (await page.locator('#plots').boundingBox())!;
    for (const scale of [1, 2, 4]) {
      const { name, png } = await exportPng(page, 'export-png', scale);
      expect(name).toMatch(/\.png$/);
      expect(png.width, `${scale}×`).toBe(Math.round(css.width * scale));
      expect(png.height, `${scale}×`).toBe(Math.round(css.height * scale));
      const off = pixelsOffBackground(png) / (png.width * png.height);
      expect(off, `${scale}×`).toBeGreaterThan(0.01);
      expect(off, `${scale}×`).toBeLessThan(0.7);
      // Both panes are in it: each half of the picture has ink of its own.
      let left = 0, right = 0;
      const bg = png.rgba.subarray(0, 4);
      for (let y = 0; y < png.height; y++)
        for (let x = 0; x < png.width; x++) {
          const o = (y * png.width + x) * 4;
          if (Math.abs(png.rgba[o] - bg[0]) + Math.abs(png.rgba[o + 1] - bg[1]) + Math.abs(png.rgba[o + 2] - bg[2]) > 72) x < png.width / 2 ? left++ : right++;
        }
      expect(left, `${scale}× left half`).toBeGreaterThan(0.005 * png.width * png.height);
      expect(right, `${scale}× right half`).toBeGreaterThan(0.005 * png.width * png.height);
    }
    await expect(page.getByTestId('export-png-message')).toContainText('.png');
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });

  test('the 3D view at 1× and 2×: IHDR = the view\'s CSS size × scale, the mesh and the lattice drawn', async ({ page }) => {
    await open3d(page);
    const css = (await page.getByTestId('3d-view').boundingBox())!;
    for (const scale of [1, 2]) {
      const { name, png } = await exportPng(page, '3d-export-png', scale);
      expect(name).toBe('sphere-view.png');
      expect(png.width, `${scale}×`).toBe(Math.round(css.width * scale));
      expect(png.height, `${scale}×`).toBe(Math.round(css.height * scale));
      const off = pixelsOffBackground(png) / (png.width * png.height);
      expect(off, `${scale}×`).toBeGreaterThan(0.03);
      expect(off, `${scale}×`).toBeLessThan(0.9);
    }
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });
});
