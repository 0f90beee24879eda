/**
 * Every mode and every thesis preset renders: the right lattice, a caption, a canvas that is not blank (pixel
 * statistics), no error in the pane; the optional layers draw; theme and presentation switch; and a few screenshot
 * baselines of the SVG overlay (the canvas hidden) with a tolerance.
 */
import { fileURLToPath } from 'node:url';
import { expect, test } from './fixtures';
import { bezier44, canvasStats, collectErrors, openReady, settle } from './helpers';

test.beforeEach(async ({ page }) => {
  test.slow(); // every test here draws several scenes and reads pixels back; the machine has 2 shared cores
  await openReady(page);
});

test('each mode renders its panes, panel and a non-blank canvas', async ({ page }) => {
  const errors = collectErrors(page);
  for (const mode of ['compare', 'lattice', 'direct'] as const) {
    await page.getByTestId(`mode-${mode}`).click();
    await settle(page);
    await expect(page.getByTestId(`mode-${mode}`)).toHaveAttribute('aria-selected', 'true');
    await expect(page.locator('body')).toHaveAttribute('data-mode', mode);
    await expect(page.locator('.pane')).toHaveCount(mode === 'compare' ? 2 : 1);
    const s = await canvasStats(page);
    expect(s.ink, `${mode}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(s.w).toBeGreaterThan(200);
    if (mode === 'compare') expect((await canvasStats(page, 'right')).ink).toBeGreaterThan(0.01);
    await expect(page.getByTestId('control-point')).toHaveCount(16);
    await expect(page.locator('.pane-message:visible')).toHaveCount(0);
  }
  await expect(page.locator('summary', { hasText: 'Direct manipulation' })).toBeVisible();
  expect(errors).toEqual([]);
});

const PRESETS: { id: string; size: number[]; moves: [number, number, number, number][]; density: number; mode: string; caption: string }[] = [
  { id: 'fig-3-2', size: [4, 4], moves: [], density: 4, mode: 'compare', caption: 'fig. 3.2' },
  { id: 'fig-3-3', size: [4, 4], moves: [[1, 1, 0.3, 0.4]], density: 4, mode: 'compare', caption: 'fig. 3.3' },
  { id: 'fig-3-4', size: [4, 4], moves: [[1, 1, 0.3, 0.4], [2, 2, 0.1, -0.2]], density: 4, mode: 'compare', caption: 'fig. 3.4' },
  { id: 'table-3-1', size: [4, 4], moves: [[1, 1, 0.9, 0.6]], density: 2, mode: 'compare', caption: 'tables 3.1' },
  { id: 'fig-3-6', size: [10, 12], moves: [], density: 4, mode: 'lattice', caption: 'figs. 3.6' },
  { id: 'fig-3-7', size: [10, 12], moves: [[6, 8, 0.8, 0.6]], density: 4, mode: 'lattice', caption: 'fig. 3.7' },
  { id: 'fig-3-8', size: [10, 12], moves: [[6, 8, 0.8, 0.6], [8, 9, -0.8, -0.9]], density: 4, mode: 'lattice', caption: 'fig. 3.8' },
  { id: 'fig-3-11', size: [4, 4], moves: [[1, 1, 0.9, 0.6]], density: 4, mode: 'compare', caption: 'fig. 3.11' },
  { id: 'fig-3-12', size: [4, 4], moves: [[1, 1, 0.9, 0.6]], density: 8, mode: 'compare', caption: 'fig. 3.12' },
];

test('every thesis preset loads its lattice and renders', async ({ page }) => {
  const errors = collectErrors(page);
  for (const p of PRESETS) {
    await page.getByTestId('presets').selectOption(p.id);
    await settle(page);
    const l = await page.evaluate(() => window.ffdLab.lattice());
    expect(l.size, p.id).toEqual(p.size);
    const expected = new Array(p.size[0] * p.size[1] * 2).fill(0);
    for (const [i, j, dx, dy] of p.moves) {
      expected[(i * p.size[1] + j) * 2] += dx;
      expected[(i * p.size[1] + j) * 2 + 1] += dy;
    }
    expect(l.displacements, p.id).toEqual(expected);
    const st = await page.evaluate(() => window.ffdLab.state());
    expect(st.mode, p.id).toBe(p.mode);
    expect(st.density, p.id).toBe(p.density);
    expect(await page.evaluate(() => window.ffdLab.counts())).toEqual(p.size.map((n) => (n - 1) * p.density + 1));
    await expect(page.locator('#caption')).toContainText(`thesis ${p.caption}`);
    await expect(page.getByTestId('control-point')).toHaveCount(p.size[0] * p.size[1]);
    expect((await canvasStats(page)).ink, p.id).toBeGreaterThan(0.01);
    await expect(page.locator('.pane-message:visible')).toHaveCount(0);
  }
  // The comparison presets agree to rounding: de Boor vs Bernstein differ by ~1e-16.
  const max = await page.locator('[data-testid="difference-stats"] dd[data-stat="max"]').textContent();
  expect(Number(max)).toBeLessThan(1e-12);
  expect(errors).toEqual([]);
});

test('layers: heat maps, ghost, vectors, the deformable picture; theme and presentation', async ({ page }) => {
  const errors = collectErrors(page);
  const plain = await canvasStats(page);
  for (const heat of ['displacement', 'difference', 'jacobian'] as const) {
    await page.getByTestId('heat').selectOption(heat);
    await settle(page);
    await expect(page.getByTestId('heat-legend')).toBeVisible();
    // A heat map fills the surface's area: many more pixels differ from the background than lines alone.
    const s = await canvasStats(page);
    expect(s.ink, heat).toBeGreaterThan(plain.ink + 0.05);
  }
  await page.getByTestId('heat').selectOption('none');
  await page.getByTestId('picture').check();
  await settle(page);
  const pic = await canvasStats(page);
  expect(pic.ink).toBeGreaterThan(0.2);
  expect(pic.colours).toBeGreaterThan(plain.colours);

  await page.getByTestId('theme').click();
  await expect(page.locator('body')).toHaveAttribute('data-theme', 'dark');
  await page.getByTestId('theme').click();
  await expect(page.locator('body')).toHaveAttribute('data-theme', 'light');
  await page.getByTestId('presentation').click();
  await expect(page.locator('body')).toHaveClass(/presentation/);
  expect(await page.evaluate(() => getComputedStyle(document.body).getPropertyValue('--line-scale').trim())).toBe('2.2');
  expect(await page.evaluate(() => parseFloat(getComputedStyle(document.body).fontSize))).toBeGreaterThanOrEqual(20);
  await page.getByTestId('presentation').click();
  await expect(page.locator('body')).not.toHaveClass(/presentation/);
  expect(errors).toEqual([]);
});

test('Lattice mode: size, degree, knots with validation naming field, value and rule; Greville placement', async ({ page }) => {
  const errors = collectErrors(page);
  // A field focused and all selected before its panel's first frame stays all selected when its value arrives, so
  // typing replaces it (CI once typed 6 here and got 46).
  const selection = await page.evaluate(async () => {
    window.ffdLab.setMode('lattice');
    const input = document.querySelector<HTMLInputElement>('[data-testid="size-u"]')!;
    input.focus();
    input.select();
    await window.ffdLab.nextFrame();
    return [input.value, input.selectionStart, input.selectionEnd];
  });
  expect(selection).toEqual(['4', 0, 1]);
  await page.getByTestId('size-u').fill('6');
  await page.getByTestId('size-u').press('Enter');
  await expect(page.getByTestId('control-point')).toHaveCount(24);
  await page.getByTestId('degree-v').fill('2');
  await page.getByTestId('degree-v').press('Enter');
  expect((await page.evaluate(() => window.ffdLab.lattice())).degree).toEqual([3, 2]);
  // A refused size or degree is named at its field with the rule; the typed text stays, the lattice is kept.
  const sizeV = page.getByTestId('size-v');
  await sizeV.fill('65');
  await sizeV.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Size v must be a whole number from 2 to 64 (got 65)' })).toBeVisible();
  await expect(sizeV).toHaveAttribute('aria-invalid', 'true');
  await expect(sizeV).toHaveValue('65');
  expect((await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([6, 4]);
  const degreeV = page.getByTestId('degree-v');
  await degreeV.fill('5');
  await degreeV.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'size[v] must be an integer of at least degree + 1 = 6 (got 4)' })).toBeVisible();
  expect((await page.evaluate(() => window.ffdLab.lattice())).degree).toEqual([3, 2]);
  await degreeV.press('Escape');
  await expect(degreeV).toHaveValue('2');
  // Arrow keys step a size within its rule: ArrowDown stops at 2.
  await sizeV.press('Escape');
  await sizeV.fill('3');
  await sizeV.press('Enter');
  await sizeV.press('ArrowDown');
  await sizeV.press('ArrowDown');
  await expect(sizeV).toHaveValue('2');
  expect((await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([6, 2]);
  await sizeV.fill('4');
  await sizeV.press('Enter');
  expect((await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([6, 4]);

  await page.getByTestId('knots').selectOption('explicit');
  const ku = page.getByTestId('knots-u');
  await expect(ku).toHaveValue('0, 0, 0, 0, 1/3, 2/3, 1, 1, 1, 1');
  await ku.fill('0, 0, 0, 0, 0.5, 0.3, 1, 1, 1, 1');
  await expect(page.getByTestId('knot-message')).toContainText('knots[u] must be non-decreasing: 0.5 > 0.3 at index 5');
  await expect(ku).toHaveAttribute('aria-invalid', 'true');
  await ku.fill('0, 0, 0, 0, 0.2, 0.3, 1, 1, 1, 1');
  await ku.press('Enter');
  await expect(page.getByTestId('knot-message')).toBeHidden();
  expect((await page.evaluate(() => window.ffdLab.lattice())).knots[0]).toEqual([0, 0, 0, 0, 0.2, 0.3, 1, 1, 1, 1]);

  await page.getByTestId('knots').selectOption('clamped');
  await page.getByTestId('placement').selectOption('greville');
  await page.getByTestId('degree-v').fill('3');
  await page.getByTestId('degree-v').press('Enter');
  // A resize keeps the displacement of [1;1]: the identity below is the undeformed map's.
  await page.getByTestId('reset-lattice').click();
  await settle(page);
  // Greville placement: the undeformed map is the identity, so every surface sample sits at its parameter point.
  const s = await page.evaluate(() => window.ffdLab.surface());
  const [nu, nv] = await page.evaluate(() => window.ffdLab.counts());
  for (let a = 0; a < nu; a += 5)
    for (let b = 0; b < nv; b += 3) {
      expect(Math.abs(s[(a * nv + b) * 2] - (5 * a) / (nu - 1))).toBeLessThan(1e-9);
      expect(Math.abs(s[(a * nv + b) * 2 + 1] - (3 * b) / (nv - 1))).toBeLessThan(1e-9);
    }

  await page.getByTestId('basis').selectOption('nurbs');
  await page.getByTestId('control-point').nth(7).focus();
  await page.getByTestId('entry-weight').fill('3');
  await page.getByTestId('entry-weight').press('Enter');
  expect((await page.evaluate(() => window.ffdLab.lattice())).weights![7]).toBe(3);
  expect(errors).toEqual([]);
});

test('large grids: Lattice mode evaluates on the backend of the project and matches the formula', async ({ page, webgpu }) => {
  const errors = collectErrors(page);
  await page.getByTestId('mode-lattice').click();
  await page.getByTestId('lattice-density').fill('60');
  await page.getByTestId('lattice-density').press('Enter');
  const n = 3 * 60 + 1;
  // SwiftShader runs the WebGPU shaders on the CPU: a 181² round trip takes seconds on a loaded 2-core machine.
  await expect(page.locator('#status')).toContainText(`grid ${n}×${n}`, { timeout: 30_000 });
  await expect(page.locator('#status')).toContainText(webgpu ? 'on the GPU (f32' : 'on the CPU (f64)', { timeout: 30_000 });
  const s = await page.evaluate(() => window.ffdLab.surface());
  expect(s).toHaveLength(n * n * 2);
  const l = await page.evaluate(() => window.ffdLab.lattice());
  const tol = webgpu ? 2e-5 : 1e-9;
  for (let a = 0; a < n; a += 17)
    for (let b = 0; b < n; b += 13) {
      const [x, y] = bezier44(l.base, l.displacements, a / (n - 1), b / (n - 1));
      expect(Math.abs(s[(a * n + b) * 2] - x)).toBeLessThan(tol);
      expect(Math.abs(s[(a * n + b) * 2 + 1] - y)).toBeLessThan(tol);
    }
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
});

const HIDE_CANVAS = fileURLToPath(new URL('./overlay-only.css', import.meta.url));
/**
 * At most 0.2 % of the pixels may differ (anti-aliasing): a missing handle or label changes more. Both projects
 * draw the same overlay (the canvas under it is hidden), so they share one baseline (playwright.config.ts).
 */
const OVERLAY_DIFF = 0.002;

// The screenshots hide the canvas with a stylesheet Playwright injects (stylePath), an inline <style> the page's
// Content-Security-Policy refuses: this test alone runs with the CSP bypassed (e2e/csp.spec.ts checks the CSP).
test.describe('overlay baselines', () => {
  test.use({ bypassCSP: true });
  test('overlay screenshots: compare (fig. 3.3), lattice (fig. 3.8), direct with a held point', async ({ page }) => {
    await settle(page);
    await expect(page.getByTestId('overlay-left')).toHaveScreenshot('overlay-compare-fig-3-3.png', { maxDiffPixelRatio: OVERLAY_DIFF, stylePath: HIDE_CANVAS });
    await page.getByTestId('presets').selectOption('fig-3-8');
    await settle(page);
    await expect(page.getByTestId('overlay-left')).toHaveScreenshot('overlay-lattice-fig-3-8.png', { maxDiffPixelRatio: OVERLAY_DIFF, stylePath: HIDE_CANVAS });
    await page.getByTestId('presets').selectOption('fig-3-3');
    await page.getByTestId('mode-direct').click();
    await page.evaluate(() => {
      const text = JSON.stringify(window.ffdLab.scene());
      window.ffdLab.setScene(text);
    });
    await settle(page);
    const box = (await page.getByTestId('overlay-left').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await settle(page);
    await expect(page.getByTestId('overlay-left')).toHaveScreenshot('overlay-direct.png', { maxDiffPixelRatio: OVERLAY_DIFF, stylePath: HIDE_CANVAS });
  });
});
