/**
 * `npm run build` makes a static site that works from any base path: serve dist/ under a sub-path with a plain
 * static file server (no Vite) and check that the page and its assets load.
 */
import { expect, test } from './fixtures';
import { serveDist, type StaticSite } from './static-server';

const PREFIX = '/courses/geometry/ffd-lab/';

let site: StaticSite;

test.beforeAll(async () => {
  site = await serveDist(PREFIX);
});
test.afterAll(async () => {
  await site.close();
});

test('the built page works from a sub-path', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(site.url);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  expect(await page.locator('svg circle.control-point').count()).toBe(16);
  expect(site.requested.filter((p) => !p.startsWith(PREFIX))).toEqual([]);
  expect(errors).toEqual([]);
});
