/**
 * Embed (`embed=1` in the URL fragment, beside `s=…` and `view=…&t=…`): only the figure, filling any iframe size —
 * the editor's plot panes, the 3D view, the Theory panel's figures — with nothing else visible, no horizontal
 * overflow, and a small "Open in FFD Lab" link to the same address without embed=1 (new tab, no opener).
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { canvasStats, centre, collectErrors, drag, handle, openReady, settle } from './helpers';

const SIZES = [
  [320, 240],
  [800, 450],
  [1920, 1080],
] as const;

/**
 * What is visible besides `figure` (a selector) and the link: every element with a box that neither holds nor is
 * inside a figure or the link (the page's own wrappers hold them, and are empty around them). Also the boxes of the
 * figures and the link, and the document's width.
 */
async function visible(page: Page, figure: string) {
  return page.evaluate((sel) => {
    const keep = [...document.querySelectorAll(sel), document.querySelector('.embed-nav')!];
    const shown = (e: Element) => e.checkVisibility({ opacityProperty: true, visibilityProperty: true }) && e.getClientRects().length > 0;
    const others = [...document.body.querySelectorAll('*')]
      .filter((e) => shown(e) && !keep.some((k) => k === e || k.contains(e) || e.contains(k)))
      // (A box of at most 1 px is the visually hidden live region screen readers read.)
      .filter((e) => e.getBoundingClientRect().width > 1 && e.getBoundingClientRect().height > 1)
      .map((e) => `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}.${[...e.classList].join('.')}`);
    const box = (e: Element) => {
      const r = e.getBoundingClientRect();
      return { x: r.x, y: r.y, w: r.width, h: r.height };
    };
    return {
      others,
      figures: [...document.querySelectorAll(sel)].filter(shown).map(box),
      link: box(document.getElementById('embed-open')!),
      scrollWidth: document.documentElement.scrollWidth,
      scrollHeight: document.documentElement.scrollHeight,
    };
  }, figure);
}

/** Checks the frame: only the figures, together covering the viewport; the link small, inside, in a corner. */
async function expectOnlyFigure(page: Page, figure: string, w: number, h: number, cover = 0.97): Promise<void> {
  const v = await visible(page, figure);
  expect(v.others, `visible besides ${figure}`).toEqual([]);
  expect(v.scrollWidth).toBeLessThanOrEqual(w);
  expect(v.scrollHeight).toBeLessThanOrEqual(h);
  expect(v.figures.length).toBeGreaterThan(0);
  let area = 0;
  for (const f of v.figures) {
    expect(f.x).toBeGreaterThanOrEqual(-0.5);
    expect(f.y).toBeGreaterThanOrEqual(-0.5);
    expect(f.x + f.w).toBeLessThanOrEqual(w + 0.5);
    expect(f.y + f.h).toBeLessThanOrEqual(h + 0.5);
    area += f.w * f.h;
  }
  expect(area / (w * h)).toBeGreaterThan(cover);
  expect(v.link.x + v.link.w).toBeLessThanOrEqual(w);
  expect(v.link.y + v.link.h).toBeLessThanOrEqual(h);
  expect(v.link.w).toBeLessThan(Math.max(160, w * 0.5));
  expect(v.link.h).toBeLessThan(40);
}

async function expectLink(page: Page): Promise<void> {
  const link = page.getByRole('link', { name: /Open in FFD Lab/ });
  await expect(link).toBeVisible();
  await expect(link).toHaveAttribute('target', '_blank');
  await expect(link).toHaveAttribute('rel', 'noopener');
  const href = await link.getAttribute('href');
  const here = new URL(page.url());
  const params = new URLSearchParams(here.hash.slice(1));
  expect(params.get('embed')).toBe('1');
  params.delete('embed');
  expect(href).toBe(`${here.origin}${here.pathname}${params.size ? '#' + params.toString() : ''}`);
}

test('the editor embedded shows only its plot panes, drawn, with the link, at 320×240, 800×450 and 1920×1080', async ({ page }) => {
  const errors = collectErrors(page);
  await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
  await openReady(page, '/#embed=1');
  await expect(page.locator('body')).toHaveAttribute('data-embed', 'true');
  // The frame resized, as an iframe's would be: the panes follow.
  for (const [w, h] of SIZES) {
    await page.setViewportSize({ width: w, height: h });
    await settle(page);
    await expectOnlyFigure(page, '#plots', w, h);
    // Both panes of Compare share the frame and are drawn.
    const panes = await page.locator('#plots .pane').evaluateAll((ps) => ps.map((p) => p.getBoundingClientRect().width * p.getBoundingClientRect().height));
    expect(panes).toHaveLength(2);
    for (const a of panes) expect(a, `${w}×${h}`).toBeGreaterThan((w * h) / 3);
    const [left, right] = [await canvasStats(page, 'left'), await canvasStats(page, 'right')];
    expect(left.ink, `${w}×${h}`).toBeGreaterThan(0.01);
    expect(right.ink, `${w}×${h}`).toBeGreaterThan(0.01);
    await expectLink(page);
  }
  expect(errors).toEqual([]);
});

test('an embedded scene keeps embed=1 as it is edited; its link opens it whole (no embed=1, no link)', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 450 });
  await openReady(page, '/');
  await page.getByTestId('presets').selectOption('fig-3-4');
  const full = await page.evaluate(() => window.ffdLab.url());
  await openReady(page, `/#${full.replace(/^#/, '')}&embed=1`);
  await expect(page.locator('body')).toHaveAttribute('data-embed', 'true');
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements[(2 * 4 + 2) * 2 + 1]).toBeCloseTo(-0.2, 12);
  // A drag in the embedded figure is written to its URL, which stays embedded; the link follows it.
  await drag(page, await centre(handle(page, 1, 2)), 25, -15);
  const after = await page.evaluate(() => window.ffdLab.url());
  expect(new URLSearchParams(after.replace(/^#/, '')).get('embed')).toBe('1');
  await expectLink(page);
  const href = (await page.getByRole('link', { name: /Open in FFD Lab/ }).getAttribute('href'))!;
  const opened = await page.context().newPage();
  await openReady(opened, href);
  // Without embed=1 the page is whole, and the link is not shown.
  await expect(opened.locator('body')).toHaveAttribute('data-embed', 'false');
  await expect(opened.locator('#toolbar')).toBeVisible();
  await expect(opened.locator('#side')).toBeVisible();
  await expect(opened.getByRole('link', { name: /Open in FFD Lab/ })).toBeHidden();
  expect((await opened.evaluate(() => window.ffdLab.lattice())).displacements).toEqual((await page.evaluate(() => window.ffdLab.lattice())).displacements);
});

test('the 3D section embedded shows only its view in a landscape and a portrait frame', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 450 });
  await openReady(page, '/#view=3d&embed=1');
  for (const [w, h] of [
    [800, 450],
    [360, 640],
  ] as const) {
    await page.setViewportSize({ width: w, height: h });
    await page.evaluate(() => (window.ffdLab.section() as { settled: () => Promise<void> }).settled());
    await expectOnlyFigure(page, '.ffd3d-view', w, h);
    await expectLink(page);
  }
});

test('a Theory panel embedded shows only its figures, side by side in a landscape frame and stacked in a portrait one', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 450 });
  await openReady(page, '/#view=theory&t=p%3Dcurves&embed=1');
  for (const [w, h] of [
    [800, 450],
    [450, 800],
  ] as const) {
    await page.setViewportSize({ width: w, height: h });
    const figs = await visible(page, '.tp-figure');
    expect(figs.figures.length).toBe(2);
    const [a, b] = figs.figures;
    if (w > h) expect(b.x).toBeGreaterThanOrEqual(a.x + a.w - 0.5);
    else expect(b.y).toBeGreaterThanOrEqual(a.y + a.h - 0.5);
    await expectOnlyFigure(page, '.tp-figure', w, h, 0.95);
    await expectLink(page);
  }
});

test.describe('first visit', () => {
  test.use({ firstRun: true });
  test('an embedded figure shows no first-run hint (a slide is not a first visit to the page)', async ({ page }) => {
    await page.setViewportSize({ width: 800, height: 450 });
    await openReady(page, '/#embed=1');
    await settle(page);
    await expect(page.getByTestId('first-run-hint')).toBeHidden();
    await expectOnlyFigure(page, '#plots', 800, 450);
  });
});
