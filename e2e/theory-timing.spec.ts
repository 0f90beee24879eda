/**
 * The Theory section's Timing panel (#view=theory&t=p=timing), the one panel that runs on the page's backend: the
 * thesis's numbers per density, then a live run of the evaluators, its CSV. It runs in both projects; the other
 * panels draw SVG figures from the core alone and are checked once (e2e/theory.spec.ts, webgpu project).
 */
import { expect, test } from './fixtures';
import { auto, openPanel } from './theory-page';

test.describe('theory panels', () => {
  test('7 timing: four density rows with the thesis numbers, then a live run', async ({ page }) => {
    test.setTimeout(120_000);
    await openPanel(page, 'timing', 'runs=3');
    await expect(page.locator('.tp-root')).toBeVisible();
    const rows = page.locator('[data-table=timing] tbody tr');
    for (const [d, db, be] of [[1, '5.64', '0.56'], [2, '14.7', '3.54'], [4, '40.3', '11.7'], [8, '275', '54']] as const) {
      const r = page.locator(`[data-table=timing] tr[data-density="${d}"]`);
      await expect(r.locator('[data-col=thesis-deboor]')).toHaveText(db);
      await expect(r.locator('[data-col=thesis-bernstein]')).toHaveText(be);
    }
    await expect(rows).toHaveCount(5);
    await page.locator('[data-action=run]').click();
    await expect(page.locator('[data-role=status]')).toHaveText(/^done/, { timeout: 110_000 });
    const a = await auto(page);
    const t = a.timing as { density: number; ours: Record<string, { median: number; min: number; max: number }> }[];
    expect(t.map((r) => r.density).slice(0, 4)).toEqual([1, 2, 4, 8]);
    for (const r of t) for (const m of ['deboor', 'bernstein', 'fast']) {
      expect(r.ours[m].median).toBeGreaterThan(0);
      expect(r.ours[m].min).toBeLessThanOrEqual(r.ours[m].median);
      expect(r.ours[m].max).toBeGreaterThanOrEqual(r.ours[m].median);
    }
    const csvDownload = page.waitForEvent('download');
    await page.locator('[data-action=csv]').click();
    const csv = await (await csvDownload).createReadStream();
    let text = '';
    for await (const c of csv) text += c;
    expect(text.split('\n')[1]).toMatch(/^1,16,5\.64,0\.56,/);
  });
});
