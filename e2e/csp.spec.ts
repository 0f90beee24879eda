/**
 * The Content-Security-Policy (vite.config.ts): the built page carries it as a <meta> tag and the preview server as
 * a header, and nothing the page does breaks it — every mode, section, theory panel, theme and presentation, with
 * the exports downloaded. A violation fires `securitypolicyviolation` (recorded from before any page script) and
 * logs a console error.
 */
import { expect, test } from './fixtures';
import { collectErrors, openReady, settle } from './helpers';

test('the page runs under its CSP in every tab and mode: no violation', async ({ page }) => {
  test.setTimeout(180_000); // every mode, section and theory panel, with their downloads
  await page.addInitScript(() => {
    // Each distinct violation once (where it comes from), so a failure lists what to fix.
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => {
      const what = `${e.violatedDirective} blocked ${e.blockedURI || 'inline'} at ${e.sourceFile}:${e.lineNumber}:${e.columnNumber}`;
      if (!seen.includes(what)) seen.push(what);
    });
  });
  const errors = collectErrors(page);
  const response = await page.goto('/');
  expect(response!.headers()['content-security-policy']).toContain("script-src 'self'");
  const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(meta).toContain("default-src 'none'");
  expect(meta).toContain("style-src 'self';");
  expect(meta).not.toContain('unsafe');
  await openReady(page);

  for (const mode of ['compare', 'lattice', 'direct'] as const) {
    await page.getByTestId(`mode-${mode}`).click();
    await settle(page);
  }
  // Direct mode: hold a surface point, so its handle and the guard are drawn.
  const box = (await page.getByTestId('overlay-left').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await settle(page);
  for (const testid of ['export-latex', 'export-csv', 'save-scene']) {
    const download = page.waitForEvent('download');
    await page.getByTestId(testid).click();
    await download;
  }
  await page.getByTestId('theme').click();
  await page.getByTestId('presentation').click();
  await settle(page);
  await page.getByTestId('presentation').click();

  await page.getByTestId('tab-3d').click();
  await page.evaluate(() => (window.ffdLab.section() as { settled: () => Promise<void> }).settled());
  await page.getByTestId('tab-theory').click();
  const panels = page.locator('.tp-tabs [role="tab"]');
  const n = await panels.count();
  expect(n).toBeGreaterThanOrEqual(7);
  for (let i = 0; i < n; i++) {
    await panels.nth(i).click();
    await expect(panels.nth(i)).toHaveAttribute('aria-selected', 'true');
    for (const label of ['Export SVG', 'Export TikZ']) {
      const b = page.locator('.tp-exports button', { hasText: label }).first();
      if ((await b.count()) === 0) continue;
      const download = page.waitForEvent('download');
      await b.click();
      await download;
    }
  }
  expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  expect(errors).toEqual([]);
});
