/**
 * One layout from phone to projector: nothing overflows horizontally or is cut in any tab at any width from 320 to
 * 2560 px, with and without Presentation; the figure takes the room (plot panes ≥ 50 % of a laptop's viewport,
 * ≥ 55 % in Presentation); the text inside figures scales with them (≥ 20 px at 1920×1080 in Presentation); the
 * controls collapse in Presentation and come back with one button; help and the first-run hint.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';

const WIDTHS = [320, 390, 768, 1024, 1280, 1366, 1920, 2560];
const TABS = ['mode-compare', 'mode-lattice', 'mode-direct', 'tab-3d', 'tab-theory'];

/**
 * What overflows: the document wider than the viewport; a box that clips or scrolls sideways (a cut select, a
 * panel that scrolls horizontally) — but for the displacement table's own scroller (`.table-scroll`, a wide table by
 * design) and one-line texts cut with an ellipsis whose title holds the whole text (the status line's reasons);
 * or an element past the viewport's edge that no box clips. Drawings inside a figure (SVG content) are clipped by
 * their figure by design and not checked.
 */
async function overflows(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const vw = document.documentElement.clientWidth;
    if (document.documentElement.scrollWidth > vw + 1) out.push(`document ${document.documentElement.scrollWidth} > ${vw}`);
    const name = (e: Element) =>
      `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}${typeof e.className === 'string' && e.className ? '.' + e.className.trim().split(/\s+/).join('.') : ''}${(e as HTMLElement).dataset?.testid ? `[${(e as HTMLElement).dataset.testid}]` : ''}`;
    const clipped = (el: Element): boolean => {
      for (let a = el.parentElement; a; a = a.parentElement) if (getComputedStyle(a).overflowX !== 'visible') return true;
      return false;
    };
    for (const e of document.querySelectorAll('body *')) {
      const el = e as HTMLElement;
      if (el.closest('dialog:not([open]), .visually-hidden, .skip-link') || (el instanceof SVGElement && el.ownerSVGElement !== null)) continue;
      if (el.getClientRects().length === 0) continue;
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) continue;
      const cs = getComputedStyle(el);
      if (cs.visibility === 'hidden') continue;
      const ellipsis = cs.textOverflow === 'ellipsis' && !!el.title;
      if (cs.overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 1 && !el.classList.contains('table-scroll') && !ellipsis)
        out.push(`${name(el)} overflows sideways: ${el.scrollWidth} > ${el.clientWidth}`);
      if ((r.right > vw + 1 || r.left < -1) && !clipped(el)) out.push(`${name(el)} spans ${Math.round(r.left)}..${Math.round(r.right)} of ${vw}`);
    }
    return out.slice(0, 12);
  });
}

async function show(page: Page, tab: string): Promise<void> {
  await page.getByTestId(tab).click();
  if (tab === 'tab-3d') await page.evaluate(() => (window.ffdLab.section() as { settled(): Promise<void> }).settled());
  else if (tab.startsWith('mode-')) await settle(page);
  else await expect(page.locator('.tp-root')).toBeVisible();
}

async function setPresentation(page: Page, on: boolean): Promise<void> {
  const now = await page.evaluate(() => (window.ffdLab.state() as { presentation: boolean }).presentation);
  if (now !== on) await page.getByTestId('presentation').click();
  await expect(page.locator('body')).toHaveClass(on ? /presentation/ : /^(?!.*presentation)/);
}

/** The plot panes' area over the viewport's. */
async function plotFraction(page: Page): Promise<number> {
  return page.evaluate(() => {
    let a = 0;
    for (const p of document.querySelectorAll('.pane')) {
      const r = p.getBoundingClientRect();
      const w = Math.max(0, Math.min(r.right, innerWidth) - Math.max(r.left, 0));
      const h = Math.max(0, Math.min(r.bottom, innerHeight) - Math.max(r.top, 0));
      a += w * h;
    }
    return a / (innerWidth * innerHeight);
  });
}

test.describe('no horizontal overflow', () => {
  test.describe.configure({ timeout: 240_000 });
  for (const width of WIDTHS)
    test(`at ${width} px, every tab, with and without Presentation`, async ({ page }) => {
      await page.setViewportSize({ width, height: width < 800 ? 844 : Math.round(width * 0.5625) });
      await openReady(page);
      for (const presentation of [false, true]) {
        await setPresentation(page, presentation);
        for (const tab of TABS) {
          await show(page, tab);
          expect(await overflows(page), `${tab}${presentation ? ' in Presentation' : ''}`).toEqual([]);
        }
      }
    });
});

// One test per laptop size: each opens the page once (two sizes in one test ran past the timeout on a loaded CI machine).
for (const [w, h] of [
  [1280, 800],
  [1366, 768],
]) {
  test(`the figure takes the room at ${w}×${h}: plot panes ≥ 50 % of the viewport, ≥ 55 % in Presentation`, async ({ page }) => {
    await page.setViewportSize({ width: w, height: h });
    await openReady(page);
    for (const mode of ['compare', 'lattice', 'direct']) {
      await show(page, `mode-${mode}`);
      expect(await plotFraction(page), `${mode} at ${w}×${h}`).toBeGreaterThanOrEqual(0.5);
    }
    await setPresentation(page, true);
    await show(page, 'mode-compare');
    expect(await plotFraction(page), `Presentation at ${w}×${h}`).toBeGreaterThanOrEqual(0.55);
    // One toolbar row in Presentation; the controls come back with one button (and the figure gives them room).
    const toolbar = await page.locator('#toolbar').boundingBox();
    expect(toolbar!.height).toBeLessThan(70);
    await expect(page.locator('#side')).toBeHidden();
    await page.getByTestId('controls').click();
    await expect(page.locator('#side')).toBeVisible();
    await expect(page.getByTestId('controls')).toHaveAttribute('aria-expanded', 'true');
    await page.getByTestId('controls').click();
    await expect(page.locator('#side')).toBeHidden();
  });
}

test('text inside the figure scales with it: ≥ 20 px at 1920×1080 in Presentation; type ≥ 17 px at 1920 without', async ({ page }) => {
  await page.setViewportSize({ width: 1920, height: 1080 });
  await openReady(page);
  const tickPx = () => page.evaluate(() => Math.min(...[...document.querySelectorAll('[data-pane="left"] .axes text')].map((t) => t.getBoundingClientRect().height)));
  const bodyPx = () => page.evaluate(() => parseFloat(getComputedStyle(document.body).fontSize));
  expect(await bodyPx()).toBeGreaterThanOrEqual(17);
  const before = await tickPx();
  await setPresentation(page, true);
  await settle(page);
  const size = await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('[data-pane="left"] .axes text')!).fontSize));
  expect(size).toBeGreaterThanOrEqual(20);
  expect(await tickPx()).toBeGreaterThan(before);
  // Ticks do not collide: neighbouring x labels leave a gap.
  const gaps = await page.evaluate(() => {
    const xs = [...document.querySelectorAll('[data-pane="left"] .axes text[text-anchor="middle"]')].map((t) => t.getBoundingClientRect()).sort((a, b) => a.left - b.left);
    return xs.slice(1).map((r, i) => r.left - xs[i].right);
  });
  expect(Math.min(...gaps)).toBeGreaterThan(4);
});

test('help: the Help button and the ? key list the shortcuts and the modes; Escape closes it and the focus returns', async ({ page }) => {
  await openReady(page);
  await page.getByTestId('help').click();
  const dialog = page.getByTestId('help-dialog');
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('Ctrl+Z');
  await expect(dialog).toContainText('Direct (FFD3)');
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect(page.getByTestId('help')).toBeFocused();
  await page.locator('body').press('?');
  await expect(dialog).toBeVisible();
  await page.getByTestId('help-close').click();
  await expect(dialog).toBeHidden();
  // Typing ? in a field does not open it.
  await page.getByTestId('density').fill('');
  await page.getByTestId('density').press('?');
  await expect(dialog).toBeHidden();
});

test.describe('first visit', () => {
  test.use({ firstRun: true });
  test('a hint in plain words until it is dismissed; dismissed, it stays away', async ({ page }) => {
    await openReady(page);
    const hint = page.getByTestId('first-run-hint');
    await expect(hint).toBeVisible();
    await expect(hint).toContainText('Drag a red control point');
    await page.getByTestId('dismiss-hint').click();
    await expect(hint).toHaveCount(0);
    await page.reload();
    await page.evaluate(() => window.ffdLab.ready);
    await expect(page.getByTestId('first-run-hint')).toHaveCount(0);
  });
});
