/**
 * Teaching in the Theory section: meaningful defaults, numbered axes and a colour legend in every figure, formulas
 * typeset (MathML in the shipped math font) and linked to the figure, step-through with play/pause (de Boor's
 * levels, Boehm's insertions). Values are checked against formulas written out here, independently of src/core.
 */
import { expect, test } from './fixtures';
import { auto, openPanel, PANELS, settleFigures } from './theory-page';

test.describe('Theory teaching', () => {
  test.describe.configure({ timeout: 120_000 });
  test('Basis opens on a clamped cubic: seven functions, domain [0, 4], the partition of unity drawn', async ({ page }) => {
    await openPanel(page, 'basis');
    const a = await auto(page);
    expect(a.degree).toBe(3);
    expect(a.knots).toEqual([0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]);
    expect(a.functions).toBeGreaterThanOrEqual(6);
    expect(a.domain).toEqual([0, 4]);
    const fig = page.locator('.tp-figure').first();
    await expect(fig.locator('path.tp-sum:not(.tp-key)')).toHaveCount(1);
    await expect(fig.locator('rect.tp-domain')).toHaveCount(1);
    await expect(page.locator('[data-value=functions]')).toContainText('domain');
    await expect(page.locator('[data-value=functions]')).not.toContainText('empty');
    // Σ N_i^3 = 1 inside the domain: the dashed line's middle vertex sits on the y = 1 grid line.
    const ys = async (sel: string): Promise<number[]> => (await fig.locator(sel).first().getAttribute('d'))!.split(/[ML]/).filter(Boolean).map((p) => Number(p.split(',')[1]));
    const sum = await ys('path.tp-sum:not(.tp-key)');
    const [one] = await ys('path.tp-grid');
    expect(Math.abs(sum[Math.floor(sum.length / 2)] - one)).toBeLessThan(0.5);
  });

  test('every figure of every panel has numbered axes and a colour legend', async ({ page }) => {
    test.setTimeout(120_000);
    await openPanel(page, 'curves');
    for (const panel of PANELS) {
      await page.locator(`.tp-tabs [data-panel=${panel}]`).click();
      await settleFigures(page);
      const figs = page.locator('.tp-figure');
      const n = await figs.count();
      expect(n, panel).toBeGreaterThan(0);
      for (let i = 0; i < n; i++) {
        const ticks = await figs.nth(i).locator('text.tp-tick').allTextContents();
        expect(ticks.filter((t) => /^(-?\d+(\.\d+)?|10-?\d+|H = \d+)$/.test(t)).length, `${panel} figure ${i} ticks ${ticks}`).toBeGreaterThanOrEqual(4);
        expect(await figs.nth(i).locator('text.tp-legend').count(), `${panel} figure ${i}`).toBeGreaterThanOrEqual(2);
      }
    }
  });

  test('Curves: the Ferguson tangents are not the curve’s blue; NURBS: no duplicate C(0.5) row', async ({ page }) => {
    await openPanel(page, 'curves');
    const colour = (sel: string): Promise<string> => page.locator('.tp-figure').first().locator(sel).first().evaluate((e) => getComputedStyle(e).stroke);
    const curve = await colour('path.tp-c0[data-sym=ferguson]');
    const tangent = await colour('path[data-sym=tangent]');
    expect(tangent).not.toBe(curve);
    const legend = await page.locator('.tp-figure').first().locator('text.tp-legend').allTextContents();
    expect(legend).toEqual(expect.arrayContaining(['Ferguson', 'Ferguson tangents', 'Bézier', 'Coons', 'uniform B-spline']));
    await openPanel(page, 'nurbs');
    const rows = await page.locator('.tp-readout dt').allTextContents();
    expect(new Set(rows).size).toBe(rows.length);
    expect(rows.filter((r) => r === 'C(0.5)')).toHaveLength(1);
    await page.locator('[data-role=t]').fill('0.25');
    await expect(page.locator('[data-value=at]')).toBeVisible();
  });

  test('knots in short exact form: −2/3 is typed, shown and kept as -2/3; the Timing table has one number format', async ({ page }) => {
    await openPanel(page, 'basis');
    const input = page.locator('input[data-role=knots]');
    await input.fill('-2/3, -2/3, -2/3, -2/3, 0, 1/3, 1, 1, 1, 1');
    await input.press('Enter');
    await expect(input).toHaveValue('-2/3, -2/3, -2/3, -2/3, 0, 1/3, 1, 1, 1, 1');
    const knots = (await auto(page)).knots as number[];
    expect(knots[0]).toBe(-2 / 3);
    expect(knots[5]).toBe(1 / 3);
    await page.waitForTimeout(600); // the section's URL state is written debounced
    await page.reload();
    await expect(input).toHaveValue('-2/3, -2/3, -2/3, -2/3, 0, 1/3, 1, 1, 1, 1');
    await openPanel(page, 'timing');
    const cells = await page.locator('[data-table=timing] td.tp-num').allTextContents();
    for (const c of cells.filter((x) => x !== '—')) expect(c).toMatch(/^\d+(\.\d+)?$/);
  });

  test('formulas are MathML in the shipped math font; a symbol highlights its marks on hover and on focus', async ({ page }) => {
    await openPanel(page, 'deboor');
    await expect(page.locator('.tp-root math').first()).toBeVisible();
    expect(await page.evaluate(() => document.fonts.check('16px "FFD Math"'))).toBe(true);
    expect(await page.locator('.tp-root math').first().evaluate((m) => getComputedStyle(m).fontFamily)).toContain('FFD Math');
    const sym = page.locator('.tp-side [data-sym=level]').first();
    const fig = page.locator('.tp-figure').first();
    await sym.hover();
    await expect(fig).toHaveClass(/tp-linking/);
    expect(await fig.locator('.tp-hot').count()).toBeGreaterThan(3);
    expect(await fig.locator('.tp-hot').evaluateAll((es) => es.every((e) => (e.getAttribute('data-sym') ?? '').split(' ').includes('level')))).toBe(true);
    await page.mouse.move(0, 0);
    await expect(fig).not.toHaveClass(/tp-linking/);
    // Keyboard: Tab reaches the symbol; it shows a focus ring and highlights the same marks.
    await page.locator('.tp-side [data-sym=P]').first().evaluate((e) => (e as HTMLElement).focus());
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Tab');
    const focused = page.locator('.tp-side [data-sym=P]').first();
    await expect(focused).toBeFocused();
    expect(await focused.evaluate((e) => getComputedStyle(e).outlineStyle)).toBe('solid');
    await expect(fig).toHaveClass(/tp-linking/);
    expect(await fig.locator('.tp-hot[data-sym~=P]').count()).toBeGreaterThan(3);
  });

  test('de Boor step-through: one level at a time by button, slider and keyboard; play runs to C(u) and stops', async ({ page }) => {
    await openPanel(page, 'deboor', 'u=2.5');
    const fig = page.locator('.tp-figure').first();
    const stepText = page.locator('[data-role=step-text]').first();
    expect((await auto(page)).step).toBe(3);
    await expect(stepText).toHaveText('Level 3 of 3: the curve point C(u)');
    await expect(stepText).toHaveAttribute('aria-live', 'polite');
    await page.locator('[data-role=back]').first().click();
    expect((await auto(page)).step).toBe(2);
    await expect(fig.locator('text.tp-label[data-sym~=level3]')).toHaveCount(0);
    await expect(fig.locator('text.tp-label[data-sym~=level2]')).toHaveCount(2);
    await expect(page.locator('[data-table=deboor] tr.tp-current')).toHaveAttribute('data-level', '2');
    await expect(stepText).toHaveText('Level 2 of 3: the points P_i^2');
    const slider = page.locator('[data-role=step]').first();
    await slider.focus();
    await slider.press('Home');
    expect((await auto(page)).step).toBe(0);
    await expect(fig.locator('text.tp-label[data-sym~=level]')).toHaveCount(0);
    await slider.press('ArrowRight');
    expect((await auto(page)).step).toBe(1);
    await expect(fig.locator('text.tp-label[data-sym~=level1]')).toHaveCount(3);
    // Space on the slider plays; playing advances to the last level and stops there.
    await slider.press(' ');
    await expect(page.locator('[data-role=play]').first()).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(async () => (await auto(page)).step, { timeout: 8000 }).toBe(3);
    await expect(page.locator('[data-role=play]').first()).toHaveAttribute('aria-pressed', 'false');
    expect((await auto(page)).playing).toBe(false);
    // Play at the end starts again from level 0; pause stops where it is.
    await page.locator('[data-role=play]').first().click();
    expect((await auto(page)).step).toBe(0);
    await page.locator('[data-role=play]').first().click();
    expect((await auto(page)).playing).toBe(false);
  });

  test('Boehm knot insertion step by step: the knot vector and α_i of each insertion, the curve unchanged', async ({ page }) => {
    await openPanel(page, 'deboor', 'bu=1.4&bs=0');
    const U = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3];
    const p = 3, ubar = 1.4;
    let b = (await auto(page)).boehm as { step: number; steps: number; knots: number[]; points: number[][]; alphas: number[]; gap: number };
    expect(b.step).toBe(0);
    expect(b.steps).toBe(3);
    expect(b.knots).toEqual(U);
    const forward = page.locator('[data-role=boehm-forward]');
    let knots = U;
    for (let j = 1; j <= 3; j++) {
      await forward.click();
      b = (await auto(page)).boehm as typeof b;
      // Boehm: span k with t_k ≤ ū < t_(k+1), s copies of ū so far; α_i = (ū − t_i)/(t_(i+p) − t_i), i = k−p+1 … k−s.
      let k = p;
      while (knots[k + 1] <= ubar) k++;
      const s = knots.filter((t) => t === ubar).length;
      const alphas: number[] = [];
      for (let i = k - p + 1; i <= k - s; i++) alphas.push((ubar - knots[i]) / (knots[i + p] - knots[i]));
      expect(b.alphas.length).toBe(alphas.length);
      b.alphas.forEach((x, i) => expect(x).toBeCloseTo(alphas[i], 12));
      knots = [...knots.slice(0, k + 1), ubar, ...knots.slice(k + 1)];
      expect(b.knots).toEqual(knots);
      expect(b.points.length).toBe(6 + j);
      expect(b.gap).toBeLessThan(1e-12);
      await expect(page.locator('[data-value=boehm-knots] strong')).toHaveCount(j);
    }
    // The third copy: t_4 = 1 ≤ ū, t_(4+3) = 2 in the knots 0,0,0,0,1,1.4,1.4,2,…: α_4 = 0.4/1.
    expect(b.alphas.map((x) => +x.toFixed(12))).toEqual([0.4]);
    await expect(page.locator('[data-role=boehm-step-text]')).toContainText('C(ū) is a control point');
    // After p insertions C(ū) is a control point: the de Boor panel's own curve point at u = 1.4.
    const point = ((await auto(page)).point as number[]);
    expect(Math.min(...b.points.map((q) => Math.hypot(q[0] - point[0], q[1] - point[1])))).toBeLessThan(1e-12);
  });
});
