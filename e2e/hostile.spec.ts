/**
 * Hostile and oversized input on the page: a link, a scene file or ffdLab.setScene beyond the editor's limits is
 * refused before anything is built (the message names the field, the value and the rule) and the current scene is
 * kept; a link that inflates to a gigabyte is refused after reading a few megabytes. The page stays responsive.
 */
import { deflateRawSync } from 'node:zlib';
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { collectErrors } from './helpers';

const b64url = (b: Buffer) => b.toString('base64url');
const HUGE_SCENE = { format: 'ffd-lab-scene', version: 1, dim: 2, size: [1000, 1000] };

/**
 * The page still answers: a click on the Lattice tab shows Lattice mode within 5 s (a page building a million
 * handles did not answer for minutes). Not a speed measurement: the bound is far above any real answer.
 */
async function answersClicks(page: Page): Promise<void> {
  await page.getByTestId('mode-lattice').click();
  await expect(page.locator('body')).toHaveAttribute('data-mode', 'lattice', { timeout: 5000 });
}

async function heapBytes(page: Page): Promise<number> {
  return page.evaluate(() => (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize);
}

test('a link to a 1000×1000 lattice is refused at once, naming the rule; the page stays responsive', async ({ page }) => {
  const errors = collectErrors(page);
  await page.goto(`/#s=1j.${b64url(Buffer.from(JSON.stringify({ scene: HUGE_SCENE })))}`);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('#status')).toContainText("The link's scene could not be read");
  await expect(page.locator('#status')).toContainText('scene.size');
  await expect(page.locator('#status')).toContainText('at most 64');
  expect((await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([4, 4]);
  await answersClicks(page);
  expect(await heapBytes(page)).toBeLessThan(1024 ** 3);
  expect(errors).toEqual([]);
});

test('a zip-bomb link (256 MiB of JSON deflated to a few hundred KB) is refused after 4 MiB; the page stays responsive', async ({ page }) => {
  const bomb = deflateRawSync(Buffer.alloc(1024 ** 3 / 4, 0x20), { level: 9 }); // 256 MiB of spaces
  await page.goto(`/#s=1.${b64url(bomb)}`);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('#status')).toContainText('bytes of JSON');
  await answersClicks(page);
  expect(await heapBytes(page)).toBeLessThan(1024 ** 3);
});

test('setScene and a scene file beyond the editor limits are refused and the scene is kept', async ({ page }) => {
  await page.goto('/');
  await page.evaluate(() => window.ffdLab.ready);
  const before = await page.evaluate(() => window.ffdLab.scene());
  const refused = await page.evaluate((text) => {
    try {
      window.ffdLab.setScene(text);
      return null;
    } catch (e) {
      return (e as Error).message;
    }
  }, JSON.stringify(HUGE_SCENE));
  expect(refused).toMatch(/scene\.size.*at most 64/);
  await page.getByTestId('scene-file').setInputFiles({ name: 'huge.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(HUGE_SCENE)) });
  await expect(page.getByTestId('file-message')).toContainText('huge.json was not opened');
  await expect(page.getByTestId('file-message')).toContainText('at most 64');
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(before);
  await answersClicks(page);
});

test('a 3D link beyond the 3D section\'s limits is refused, naming the rule, and the default scene is shown', async ({ page }) => {
  const state = new URLSearchParams({ m: 'sphere', s: JSON.stringify({ dim: 3, size: [4, 400, 4] }) }).toString();
  await page.goto(`/#view=3d&t=${encodeURIComponent(state)}`);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.getByText("The link's 3D state could not be read")).toBeVisible();
  await expect(page.getByText(/scene\.size\[1\] must be at most 12 for the page's 3D section \(got 400\)/)).toBeVisible();
});
