/**
 * Offline and public/: the service worker (build/offline.ts, registered by src/ui/offline.ts) precaches the site,
 * so that a page opened once starts again with the network gone — reload included, under a sub-path (its scope is
 * the site's folder); the web app manifest and its icons are served and valid; the samples download from the page.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from './fixtures';
import { canvasStats, collectErrors, openReady } from './helpers';
import { serveDist, type StaticSite } from './static-server';

const PREFIX = '/lectures/ffd-lab/';

let site: StaticSite;

test.beforeAll(async () => {
  site = await serveDist(PREFIX);
});
test.afterAll(async () => {
  await site.close();
});

/** Width and height from a PNG's IHDR chunk (after the 8-byte signature and the chunk's length and type). */
function pngSize(bytes: Buffer): [number, number] {
  expect(bytes.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect(bytes.subarray(12, 16).toString('latin1')).toBe('IHDR');
  return [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
}

test('once opened, the page reloads, starts and draws with the network gone', async ({ page, context, webgpu }) => {
  const errors = collectErrors(page);
  await page.goto(site.url);
  await page.evaluate(() => window.ffdLab.ready);
  // The worker is active (everything precached) and controls the page; its scope is the site's folder.
  const scope = await page.evaluate(async () => (await navigator.serviceWorker.ready).scope);
  expect(scope).toBe(site.url);
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
  const cached = await page.evaluate(async () => {
    const names = await caches.keys();
    return names.length === 1 ? (await (await caches.open(names[0])).keys()).map((r) => new URL(r.url).pathname) : names;
  });
  for (const p of ['index.html', 'manifest.webmanifest', 'icons/icon-192.png', 'scenes/fig-3-3.json', 'models/bunny.obj'])
    expect(cached).toContain(PREFIX + p);
  expect(cached.filter((p) => p.endsWith('.woff2')).length).toBeGreaterThanOrEqual(4);

  await context.setOffline(true);
  const failed: string[] = [];
  page.on('requestfailed', (r) => failed.push(r.url()));
  await page.reload();
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  expect(failed).toEqual([]);
  expect(await page.locator('svg circle.control-point').count()).toBe(16);
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.01);
  // The status line says which backend evaluates; the shipped fonts came from the cache.
  await expect(page.getByTestId('backend')).toHaveText(webgpu ? 'webgpu' : 'cpu');
  expect(await page.evaluate(() => document.fonts.check('16px "Atkinson Hyperlegible Next Variable"'))).toBe(true);
  // A thesis preset evaluates offline too.
  await page.getByTestId('presets').selectOption('fig-3-4');
  await expect.poll(() => page.evaluate(() => window.ffdLab.lattice().displacements.some((d) => d === -0.2))).toBe(true);
  expect(errors).toEqual([]);
});

test('the web app manifest and its icons are served, linked from the page and valid', async ({ page }) => {
  await openReady(page);
  const manifestUrl = await page.locator('link[rel="manifest"]').evaluate((l: HTMLLinkElement) => l.href);
  const response = await page.request.get(manifestUrl);
  expect(response.ok()).toBe(true);
  const manifest = (await response.json()) as Record<string, unknown> & { icons: { src: string; sizes: string; type: string }[] };
  expect(manifest).toMatchObject({ name: 'FFD Lab', short_name: 'FFD Lab', start_url: './', scope: './', display: 'standalone' });
  expect(manifest.theme_color).toMatch(/^#[0-9a-f]{6}$/);
  expect(await page.locator('meta[name="theme-color"]').getAttribute('content')).toBe(manifest.theme_color);
  const sizes: Record<string, number[]> = {};
  for (const icon of manifest.icons) {
    const r = await page.request.get(new URL(icon.src, manifestUrl).href);
    expect(r.ok(), icon.src).toBe(true);
    expect(r.headers()['content-type'], icon.src).toContain(icon.type);
    if (icon.type === 'image/png') {
      sizes[icon.sizes] = pngSize(await r.body());
    } else expect(await r.text()).toMatch(/^<svg[^>]*viewBox="0 0 512 512"/);
  }
  expect(sizes).toEqual({ '192x192': [192, 192], '512x512': [512, 512] });
  // The favicon is the SVG icon.
  const icon = await page.locator('link[rel="icon"]').evaluate((l: HTMLLinkElement) => l.href);
  expect(icon).toBe(new URL('icons/icon.svg', manifestUrl).href);
});

test('the samples download from the page: a thesis figure from Files, a model from the 3D section', async ({ page }) => {
  await openReady(page);
  const scenes = page.getByTestId('samples-scenes');
  await scenes.locator('summary').click();
  await expect(scenes.getByRole('link')).toHaveCount(9);
  let download = page.waitForEvent('download');
  await scenes.getByRole('link', { name: /^Fig\. 3\.4/ }).click();
  const scene = await download;
  expect(scene.suggestedFilename()).toBe('fig-3-4.json');
  const text = readFileSync((await scene.path())!, 'utf8');
  expect(text).toBe(readFileSync('public/scenes/fig-3-4.json', 'utf8'));
  expect(JSON.parse(text)).toMatchObject({ format: 'ffd-lab-scene', size: [4, 4], name: 'Fig. 3.4 — plus [2;2] by (0.1, −0.2)' });

  await page.getByTestId('tab-3d').click();
  const models = page.getByTestId('3d-samples');
  await models.locator('summary').click();
  download = page.waitForEvent('download');
  await models.getByRole('link', { name: /Bunny/ }).click();
  const model = await download;
  expect(model.suggestedFilename()).toBe('bunny.obj');
  expect(readFileSync((await model.path())!, 'utf8')).toBe(readFileSync('public/models/bunny.obj', 'utf8'));
});
