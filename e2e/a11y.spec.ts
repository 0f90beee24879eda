/**
 * Accessible in every state: an axe-core scan (WCAG 2.x A and AA rules) of every tab and mode, in the light and
 * dark themes and in Presentation, at phone and projector sizes, with the help dialog and the first-run
 * hint — zero violations.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';

const TABS = ['mode-compare', 'mode-lattice', 'mode-direct', 'tab-3d', 'tab-theory'];

async function scan(page: Page, what: string): Promise<void> {
  const r = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
  const found = r.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
  expect(found, what).toEqual([]);
}

async function show(page: Page, tab: string): Promise<void> {
  await page.getByTestId(tab).click();
  if (tab === 'tab-3d') await page.evaluate(() => (window.ffdLab.section() as { settled(): Promise<void> }).settled());
  else if (tab.startsWith('mode-')) await settle(page);
  else await expect(page.locator('.tp-root')).toBeVisible();
}

async function theme(page: Page, want: 'light' | 'dark'): Promise<void> {
  if ((await page.locator('body').getAttribute('data-theme')) !== want) await page.getByTestId('theme').click();
  await expect(page.locator('body')).toHaveAttribute('data-theme', want);
}

test.describe.configure({ timeout: 180_000 });

// A phone and a projector (the sizes the page is taught on), both themes on the projector: contrast depends on the
// theme, not on the size, and a laptop's layout lies between the two.
for (const [w, h, t] of [
  [390, 844, 'light'],
  [1920, 1080, 'light'],
  [1920, 1080, 'dark'],
] as const)
  test(`axe: every tab, ${t} theme, with and without Presentation, at ${w}×${h}`, async ({ page }) => {
    await page.setViewportSize({ width: w, height: h });
    await openReady(page);
    await theme(page, t);
    for (const presentation of [false, true]) {
      if ((await page.locator('body').getAttribute('class'))?.includes('presentation') !== presentation) await page.getByTestId('presentation').click();
      for (const tab of TABS) {
        await show(page, tab);
        await scan(page, `${tab}, ${t}${presentation ? ', Presentation' : ''}, ${w}×${h}`);
      }
    }
  });

test('axe: Direct mode with a held surface point, the help dialog, Presentation with the controls open', async ({ page }) => {
  await openReady(page);
  await show(page, 'mode-direct');
  const box = (await page.getByTestId('overlay-left').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await settle(page);
  await scan(page, 'Direct with a surface point');
  await page.getByTestId('help').click();
  await scan(page, 'help dialog');
  await page.keyboard.press('Escape');
  await page.getByTestId('presentation').click();
  await page.getByTestId('controls').click();
  await scan(page, 'Presentation, controls open');
});

test.describe('first visit', () => {
  test.use({ firstRun: true });
  test('axe: the first-run hint', async ({ page }) => {
    await openReady(page);
    await expect(page.getByTestId('first-run-hint')).toBeVisible();
    await scan(page, 'first-run hint');
  });
});
