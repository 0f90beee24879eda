/**
 * The theory section (#view=theory): each panel's numbers as shown, state in the URL, keyboard use, exports.
 * Values are checked against formulas written out here, independently of src/core. The figures are SVG drawn from
 * the core, so this runs in the webgpu project only; the Timing panel, which runs on the backend, is
 * e2e/theory-timing.spec.ts (both projects).
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

/** Page path of the theory section (THEORY_PAGE lets a scratch harness stand in for index.html). */
const PAGE = process.env.THEORY_PAGE ?? '/';

type Auto = Record<string, unknown>;

async function openPanel(page: Page, panel: string, extra = ''): Promise<void> {
  const t = encodeURIComponent(`p=${panel}${extra ? '&' + extra : ''}`);
  await page.goto(`${PAGE}#view=theory&t=${t}`);
  await page.evaluate(() => (window as unknown as { ffdLab?: { ready?: Promise<unknown> } }).ffdLab?.ready);
  await expect(page.locator('.tp-root')).toBeVisible();
  await expect(page.locator('.tp-tabs [role=tab][aria-selected=true]')).toHaveAttribute('data-panel', panel);
}

async function auto(page: Page): Promise<Auto> {
  return page.evaluate(() => (window as unknown as { ffdLab: { section(): Record<string, unknown> } }).ffdLab.section());
}

/** The section's URL state (t=…) as parameters. */
async function urlState(page: Page): Promise<URLSearchParams> {
  await page.waitForTimeout(400); // the host debounces writeState
  const hash = new URLSearchParams(new URL(page.url()).hash.slice(1));
  return new URLSearchParams(hash.get('t') ?? '');
}

test.describe('theory panels', () => {
  test('tabs switch panels and the panel id goes to the URL', async ({ page }) => {
    await openPanel(page, 'curves');
    await page.locator('.tp-tabs [data-panel=nurbs]').click();
    // The section's state follows the click asynchronously: read it once it has settled (a single read raced it).
    await expect.poll(async () => (await auto(page)).panel).toBe('nurbs');
    await expect.poll(async () => (await urlState(page)).get('p')).toBe('nurbs');
    await page.locator('.tp-tabs [data-panel=nurbs]').press('ArrowRight');
    await expect.poll(async () => (await auto(page)).panel).toBe('pinv');
  });

  test('1 curves: anti-centroid start, Ferguson end points, the straight-segment paradox', async ({ page }) => {
    await openPanel(page, 'curves');
    let a = await auto(page);
    const P = a.points as number[][];
    const starts = a.starts as Record<string, number[]>;
    expect(starts.ferguson).toEqual(P[0]);
    expect(starts.bezier).toEqual(P[0]);
    for (const k of ['coons', 'bspline']) {
      expect(starts[k][0]).toBeCloseTo((P[0][0] + 4 * P[1][0] + P[2][0]) / 6, 12);
      expect(starts[k][1]).toBeCloseTo((P[0][1] + 4 * P[1][1] + P[2][1]) / 6, 12);
    }
    await page.locator('[data-preset="2.12"]').click();
    await expect(page.locator('[data-value=spans]')).toHaveText('none');
    await expect(page.locator('[data-value=triples]')).toContainText('P2 P3 P4');
    await page.locator('[data-preset="2.13"]').click();
    await expect(page.locator('[data-value=spans]')).toHaveText('span 3 (P3…P6)');
    await expect(page.locator('[data-value=triples]')).not.toContainText('P2 P3 P4');
    // keyboard: P0 of the first figure one step right (0.05)
    const h = page.locator('.tp-figure').first().locator('[aria-roledescription="draggable point"]').first();
    await h.focus();
    await h.press('ArrowRight');
    a = await auto(page);
    expect((a.points as number[][])[0][0]).toBeCloseTo(P[0][0] + 0.05, 12);
    expect((await urlState(page)).get('pts')?.startsWith('0.05,0,')).toBe(true);
    await expect(h).toHaveAttribute('aria-label', /P0 at \(0\.05, 0\)/);
  });

  test('2 basis: tripling a knot of a cubic reads C^0 there; partition of unity domain', async ({ page }) => {
    // The knots 0 … 5 of the panel's first default, given in the URL (the panel now opens on a clamped cubic).
    await openPanel(page, 'basis', 'knots=0,1,2,3,4,5');
    await expect(page.locator('[data-table=continuity] td[data-label]')).toHaveText(Array(6).fill('C^2'));
    await page.locator('.tp-knot').nth(3).focus();
    await page.locator('[data-action=mult-up]').click();
    await page.locator('[data-action=mult-up]').click();
    const a = await auto(page);
    expect(a.knots).toEqual([0, 1, 2, 3, 3, 3, 4, 5]);
    expect((a.continuity as { knot: number; label: string }[]).find((c) => c.knot === 3)?.label).toBe('C^0');
    await expect(page.locator('[data-table=continuity] tr', { hasText: /^3/ }).locator('td[data-label]')).toHaveText('C^0');
    expect((await urlState(page)).get('knots')).toBe('0,1,2,3,3,3,4,5');
    // degree 1: the tripled knot is a jump, C^-1
    await page.locator('select[aria-label="degree k"]').selectOption('1');
    expect(((await auto(page)).continuity as { knot: number; label: string }[]).find((c) => c.knot === 3)?.label).toBe('C^-1');
    // reload from the URL keeps the state
    await page.reload();
    await expect(page.locator('input[data-role=knots]')).toHaveValue('0, 1, 2, 3, 3, 3, 4, 5');
  });

  test('3 de Boor: the levels at u = 2.5 equal an independent de Boor computation', async ({ page }) => {
    await openPanel(page, 'deboor', 'u=2.5');
    const a = await auto(page);
    const P = [[0, 0], [1, 2], [2.5, 2.6], [4, 0.4], [5, 2.2], [6.5, 1]];
    const U = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3];
    const p = 3, u = 2.5, k = 5; // U[5] = 2 ≤ 2.5 < 3 = U[6]
    let level = P.slice(k - p, k + 1);
    const expected = [level];
    for (let r = 1; r <= p; r++) {
      const next: number[][] = [];
      for (let j = 0; j + 1 < level.length; j++) {
        const i = k - p + r + j;
        const al = (u - U[i]) / (U[i + p - r + 1] - U[i]);
        next.push([(1 - al) * level[j][0] + al * level[j + 1][0], (1 - al) * level[j][1] + al * level[j + 1][1]]);
      }
      expected.push(next);
      level = next;
    }
    expect(a.span).toBe(5);
    const levels = a.levels as number[][][];
    expect(levels.length).toBe(4);
    levels.forEach((lv, r) => lv.forEach((q, j) => {
      expect(q[0]).toBeCloseTo(expected[r][j][0], 12);
      expect(q[1]).toBeCloseTo(expected[r][j][1], 12);
    }));
    const last = expected[3][0];
    await expect(page.locator('[data-table=deboor] tr[data-level="3"]')).toContainText(`P5^3 = (${+last[0].toFixed(4)}, ${+last[1].toFixed(4)})`);
    expect(a.insertionGap as number).toBeLessThan(1e-12);
    const s = a.surface as { rows: number[][]; point: number[] };
    expect(s.rows.length).toBe(4);
  });

  test('4 NURBS: the quarter circle at t = 0.5 is (√2/2, √2/2)', async ({ page }) => {
    await openPanel(page, 'nurbs');
    await expect(page.locator('[data-value=half]')).toHaveText('(0.707107, 0.707107)');
    await expect(page.locator('[data-value=circle]')).toContainText('yes');
    const a = await auto(page);
    const h = a.quarterCircleAtHalf as number[];
    expect(h[0]).toBeCloseTo(Math.SQRT1_2, 14);
    expect(h[1]).toBeCloseTo(Math.SQRT1_2, 14);
    expect(a.radiusError as number).toBeLessThan(1e-12);
    await page.locator('[data-preset=unit]').click();
    await expect(page.locator('[data-value=circle]')).toHaveText('no');
    // C(0.5) with unit weights: the quadratic Bézier midpoint (P0 + 2P1 + P2)/4 = (0.75, 0.75)
    await expect(page.locator('[data-value=half]')).toHaveText('(0.750000, 0.750000)');
    await page.locator('[data-preset=quarter]').click();
    expect(((await auto(page)).quarterCircleAtHalf as number[])[0]).toBeCloseTo(Math.SQRT1_2, 14);
  });

  test('5 pseudoinverse: the cells of A⁺ are the thesis’s (1/231)[…], Penrose conditions hold', async ({ page }) => {
    await openPanel(page, 'pinv');
    const thesis = [[3, -43, -54], [27, -2, -24], [24, 41, 30]];
    await expect(page.locator('[data-matrix=Aplus] .tp-mname')).toHaveText('A⁺ = C⁺B⁺ = (1/231) ·');
    await expect(page.locator('[data-matrix=Aplus] td')).toHaveText(thesis.flat().map(String));
    await expect(page.locator('[data-matrix=B] td')).toHaveText(['1', '3', '-1', '2', '-2', '0']);
    await expect(page.locator('[data-matrix=C] td')).toHaveText(['1', '1', '0', '0', '1', '1']);
    await expect(page.locator('[data-matrix=BtBInv] .tp-mname')).toHaveText('(BᵀB)⁻¹ = (1/77) ·');
    await expect(page.locator('[data-table=penrose] td.tp-ok')).toHaveCount(5);
    const a = await auto(page);
    expect(a.pinvTimes231).toEqual(thesis);
    const d = a.direct as { row: number[]; dQ: number[]; dP: number[][]; normMin: number; normOther: number };
    const got = d.row.reduce((s, b, i) => [s[0] + b * d.dP[i][0], s[1] + b * d.dP[i][1]], [0, 0]);
    expect(got[0]).toBeCloseTo(d.dQ[0], 12);
    expect(got[1]).toBeCloseTo(d.dQ[1], 12);
    expect(d.normOther).toBeGreaterThan(d.normMin);
    // a rank-1 matrix: the page still satisfies Penrose
    for (const [k, v] of [[0, 1], [1, 2], [2, 3], [3, 2], [4, 4], [5, 6], [6, 3], [7, 6], [8, 9]] as const) await page.locator(`[data-cell="${k}"]`).fill(String(v));
    await page.locator('[data-cell="8"]').press('Tab');
    await expect(page.locator('[data-table=penrose] td.tp-ok')).toHaveCount(5);
  });

  test('6 one-to-one: a drag past 0.48 of the spacing is allowed and flagged; a fold is found only when real', async ({ page }) => {
    await openPanel(page, 'onetoone');
    expect((await auto(page)).flagged).toBe(false);
    const h = page.locator('[aria-roledescription="draggable point"][aria-label^="P[2;2]"]');
    await h.focus();
    await h.press('Shift+ArrowRight'); // 10 steps of h/20 = 0.5 h
    let a = await auto(page);
    expect(a.maxDisplacement as number).toBeCloseTo(0.5, 9);
    expect(a.flagged).toBe(true);
    expect(a.folded).toBe(false);
    await expect(page.locator('[data-value=flag]')).toContainText('exceeded');
    await expect(page.locator('[data-value=verdict]')).toContainText('not necessary');
    expect((await urlState(page)).get('d')).toBe('14,0.5,0');
    // the same with the pointer: P[3;3] dragged 40 px to the right, i.e. 40 px / (px per spacing) spacings; the
    // figure scales with its column, so one spacing in px is measured between two rest positions.
    const g = page.locator('[aria-roledescription="draggable point"][aria-label^="P[3;3]"]');
    const box = (await g.boundingBox())!;
    const left = (await page.locator('[aria-roledescription="draggable point"][aria-label^="P[2;3]"]').boundingBox())!;
    const spacingPx = box.x - left.x;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 20, box.y + box.height / 2, { steps: 4 });
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    a = await auto(page);
    const moved = a.moved as number[];
    expect(moved.slice(3, 4)).toEqual([21]);
    expect(moved[4]).toBeCloseTo(40 / spacingPx, 1);
    expect(Math.abs(moved[5])).toBeLessThan(0.02);
    await page.locator('[data-preset=fold]').click();
    a = await auto(page);
    expect(a.folded).toBe(true);
    expect(a.detMin as number).toBeLessThan(0);
    await page.locator('[data-preset=within]').click();
    a = await auto(page);
    expect(a.flagged).toBe(false);
    expect(a.folded).toBe(false);
  });

  test('presentation mode: thicker lines and larger points in the figures', async ({ page }) => {
    await openPanel(page, 'curves');
    const curve = page.locator('.tp-figure path.tp-c1').first();
    const handle = page.locator('.tp-handle').first();
    const width = async (): Promise<number> => parseFloat(await curve.evaluate((e) => getComputedStyle(e).strokeWidth));
    const radius = async (): Promise<number> => parseFloat(await handle.evaluate((e) => getComputedStyle(e).r));
    const [w0, r0] = [await width(), await radius()];
    // The Present button switches the store's page.presentation; the section follows it (host.onPresentationChange).
    await page.getByTestId('presentation').click();
    await expect(page.locator('body')).toHaveClass(/presentation/);
    await expect(page.locator('.tp-root')).toHaveClass(/tp-present/);
    expect(await width()).toBeCloseTo(2 * w0, 5);
    expect(await radius()).toBeGreaterThan(r0);
    await page.getByTestId('presentation').click();
    await expect(page.locator('.tp-root')).not.toHaveClass(/tp-present/);
  });

  test('figures export as SVG and TikZ', async ({ page }) => {
    await openPanel(page, 'nurbs');
    const svgDl = page.waitForEvent('download');
    await page.locator('.tp-exports button', { hasText: 'Export SVG' }).first().click();
    const svg = await svgDl;
    expect(svg.suggestedFilename()).toBe('ffd-nurbs.svg');
    let svgText = '';
    for await (const c of await svg.createReadStream()) svgText += c;
    expect(svgText).toMatch(/^<\?xml/);
    expect(svgText).toContain('<svg');
    expect(svgText).not.toContain('class="tp-');
    expect(svgText).toMatch(/stroke-width:\s*2px/);
    const tikzDl = page.waitForEvent('download');
    await page.locator('.tp-exports button', { hasText: 'Export TikZ' }).first().click();
    let text = '';
    for await (const c of await (await tikzDl).createReadStream()) text += c;
    expect(text).toMatch(/^\\begin\{tikzpicture\}/);
    expect(text).toContain('\\draw[dashed] (1,0) -- (1,1) -- (0,1);');
  });
});
