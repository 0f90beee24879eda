/**
 * The Theory section's layout from phone to projector: nothing overflows horizontally (320–3840 px, with and
 * without Presentation), figures fill their column, one column with the figure first on a phone, the text inside
 * the figures scales (≥ 20 px at 1920×1080 in Presentation), labels never overlap.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { openPanel, PANELS, present, settleFigures } from './theory-page';

const WIDTHS = [320, 390, 768, 1024, 1280, 1366, 1920, 2560, 3840];
/** The widths also checked in Presentation (a phone, a laptop, a projector, a 4K screen). */
const PRESENTING = [320, 1280, 1920, 3840];

/**
 * What of the Theory section sticks out horizontally: the section wider than the viewport, or an element of it
 * outside the section's box (tables scroll inside their own box and count as that box). The page's chrome
 * (toolbar) is not the section's and is checked by its own tests.
 */
async function overflow(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const vw = document.documentElement.clientWidth;
    const root = document.querySelector('.tp-root')!;
    const box = root.getBoundingClientRect();
    const right = Math.min(vw, document.querySelector('.section-host')!.getBoundingClientRect().right);
    if (box.right > right + 1) out.push(`.tp-root ends at ${Math.round(box.right)} > ${Math.round(right)}`);
    if (root.scrollWidth > root.clientWidth + 1) out.push(`.tp-root scrollWidth ${root.scrollWidth} > ${root.clientWidth}`);
    for (const e of Array.from(root.querySelectorAll('*'))) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || e.parentElement?.closest('.tp-scroll')) continue;
      if (r.left < box.left - 1 || r.right > box.right + 1) out.push(`${e.tagName.toLowerCase()}.${e.getAttribute('class') ?? ''} spans ${Math.round(r.left)}…${Math.round(r.right)} of ${Math.round(box.left)}…${Math.round(box.right)}`);
    }
    return out.slice(0, 5);
  });
}

/** Pairs of label boxes (text of the figures, as rendered) that overlap by more than a pixel. */
async function overlappingLabels(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    for (const svg of Array.from(document.querySelectorAll('.tp-figure'))) {
      const boxes = Array.from(svg.querySelectorAll('text.tp-label, text.tp-legend, text.tp-tick')).map((t) => ({ t: t.textContent, r: t.getBoundingClientRect() }));
      for (let i = 0; i < boxes.length; i++)
        for (let j = i + 1; j < boxes.length; j++) {
          const a = boxes[i].r, b = boxes[j].r;
          const w = Math.min(a.right, b.right) - Math.max(a.left, b.left), h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
          if (w > 1 && h > 1) out.push(`${svg.getAttribute('aria-label')}: "${boxes[i].t}" and "${boxes[j].t}"`);
        }
    }
    return out;
  });
}

test.describe('Theory layout', () => {
  test.describe.configure({ timeout: 180_000 });
  test('no horizontal overflow at any width from 320 to 3840 px, every panel, with and without Presentation (320, 1280, 1920, 3840)', async ({ page }) => {
    test.setTimeout(300_000);
    // One page, resized from width to width (a window dragged wider; each figure redraws on its resize observer).
    await page.setViewportSize({ width: WIDTHS[0], height: 900 });
    await openPanel(page, 'curves');
    for (const width of WIDTHS) {
      await page.setViewportSize({ width, height: 900 });
      await settleFigures(page);
      // The section host spans the viewport (as the page's layout makes it, whatever the toolbar above needs).
      await page.evaluate(() => { document.querySelector<HTMLElement>('.section-host')!.style.maxWidth = `${document.documentElement.clientWidth}px`; });
      for (const presentation of PRESENTING.includes(width) ? [false, true] : [false]) {
        if (presentation) await present(page, true);
        for (const panel of PANELS) {
          await page.locator(`.tp-tabs [data-panel=${panel}]`).click();
          await settleFigures(page);
          expect(await overflow(page), `${panel} at ${width} px${presentation ? ', Presentation' : ''}`).toEqual([]);
        }
        if (presentation) await present(page, false);
      }
    }
  });

  test('figures fill their column at 1280×800; on a phone one column, the figure first, the text not clipped', async ({ page }) => {
    test.setTimeout(120_000);
    await openPanel(page, 'basis');
    const fill = async (): Promise<{ fig: number; col: number; height: number; vh: number }> =>
      page.locator('.tp-fig').first().evaluate((col) => {
        const fig = col.querySelector('.tp-figure')!.getBoundingClientRect();
        return { fig: fig.width, col: col.getBoundingClientRect().width, height: fig.height, vh: innerHeight };
      });
    let f = await fill();
    expect(f.fig / f.col).toBeGreaterThan(0.97);
    expect(f.col).toBeGreaterThan(600);
    // A square figure is bounded by the viewport's height instead.
    await page.locator('.tp-tabs [data-panel=onetoone]').click();
    await settleFigures(page);
    f = await fill();
    expect(f.fig / f.col > 0.97 || f.height > 0.75 * f.vh).toBe(true);

    await page.setViewportSize({ width: 390, height: 844 });
    for (const panel of ['basis', 'deboor', 'nurbs']) {
      await openPanel(page, panel);
      const layout = await page.locator('.tp-block').first().evaluate((b) => {
        const fig = b.querySelector('.tp-fig')!.getBoundingClientRect(), side = b.querySelector('.tp-side')!.getBoundingClientRect();
        const text = Array.from(document.querySelectorAll('.tp-root p, .tp-root h2')).map((e) => e.getBoundingClientRect());
        return { figBottom: fig.bottom, sideTop: side.top, figWidth: fig.width, rowWidth: b.getBoundingClientRect().width, minLeft: Math.min(...text.map((r) => r.left)), maxRight: Math.max(...text.map((r) => r.right)) };
      });
      expect(layout.figBottom, panel).toBeLessThanOrEqual(layout.sideTop + 1);
      expect(layout.figWidth / layout.rowWidth, panel).toBeGreaterThan(0.97);
      expect(layout.minLeft, panel).toBeGreaterThanOrEqual(0);
      expect(layout.maxRight, panel).toBeLessThanOrEqual(390);
    }
  });

  test('text inside the figures scales: at 1920×1080 in Presentation every label, tick and legend is ≥ 20 px', async ({ page }) => {
    test.setTimeout(120_000);
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openPanel(page, 'curves');
    const sizes = async (): Promise<{ min: number; minScript: number; count: number }> =>
      page.evaluate(() => {
        let min = Infinity, minScript = Infinity, count = 0;
        for (const svg of Array.from(document.querySelectorAll<SVGSVGElement>('svg.tp-figure'))) {
          const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
          for (const t of Array.from(svg.querySelectorAll('text'))) {
            count++;
            min = Math.min(min, parseFloat(t.getAttribute('font-size')!) * scale);
            for (const s of Array.from(t.querySelectorAll('tspan'))) minScript = Math.min(minScript, parseFloat(s.getAttribute('font-size')!) * scale);
          }
        }
        return { min, minScript, count };
      });
    const before = await sizes();
    await present(page, true);
    for (const panel of PANELS) {
      await page.locator(`.tp-tabs [data-panel=${panel}]`).click();
      await settleFigures(page);
      const s = await sizes();
      expect(s.count, panel).toBeGreaterThan(5);
      expect(s.min, panel).toBeGreaterThanOrEqual(20);
      // Sub- and superscripts are 72 % of their label, as in TeX.
      if (Number.isFinite(s.minScript)) expect(s.minScript, panel).toBeGreaterThanOrEqual(0.72 * 20 - 0.01);
      if (panel === 'curves') expect(s.min).toBeGreaterThan(before.min * 1.3);
    }
  });

  test('labels never overlap: the de Boor levels, the basis continuity labels, at a phone, a laptop and a projector', async ({ page }) => {
    test.setTimeout(240_000);
    // Each scene opened once on a phone, then the window resized to a laptop and a projector (Presentation last).
    for (const [panel, extra] of [['deboor', 'u=1.4'], ['deboor', 'u=2.5'], ['basis', 'knots=0,0,0,0,1,1.2,1.4,3,3,3,3'], ['curves', ''], ['nurbs', '']] as const) {
      await page.setViewportSize({ width: 390, height: 844 });
      await openPanel(page, panel, extra);
      for (const [width, height, presentation] of [[390, 844, false], [1280, 800, false], [1920, 1080, true]] as const) {
        await page.setViewportSize({ width, height });
        await settleFigures(page);
        if (presentation) await present(page, true);
        expect(await overlappingLabels(page), `${panel} ${extra} at ${width}×${height}`).toEqual([]);
      }
    }
  });
});
