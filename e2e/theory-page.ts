/** Opening a Theory panel and reading its numbers, for the theory-*.spec.ts files. */
import type { Page } from '@playwright/test';
import { expect } from './fixtures';

export type Auto = Record<string, unknown>;

/** The panels in tab order. */
export const PANELS = ['curves', 'basis', 'deboor', 'nurbs', 'pinv', 'onetoone', 'timing'] as const;

/** Opens the page on a Theory panel (with URL parameters), its fonts loaded and its figures drawn. */
export async function openPanel(page: Page, panel: string, extra = ''): Promise<void> {
  const t = encodeURIComponent(`p=${panel}${extra ? '&' + extra : ''}`);
  await page.goto('about:blank'); // a fresh document: a change of the fragment alone is not a new page
  await page.goto(`/#view=theory&t=${t}`);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('.tp-tabs [role=tab][aria-selected=true]')).toHaveAttribute('data-panel', panel);
  await page.evaluate(() => document.fonts.ready);
  await settleFigures(page);
}

/** Waits two animation frames (the figures' resize observers redraw in between). */
export async function settleFigures(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

export async function auto(page: Page): Promise<Auto> {
  return page.evaluate(() => window.ffdLab.section() as Record<string, unknown>);
}

/** Switches presentation mode with the page's own button and waits for the Theory section to follow. */
export async function present(page: Page, on: boolean): Promise<void> {
  await page.getByTestId('presentation').click();
  if (on) await expect(page.locator('.tp-root')).toHaveClass(/tp-present/);
  else await expect(page.locator('.tp-root')).not.toHaveClass(/tp-present/);
  await settleFigures(page);
}
