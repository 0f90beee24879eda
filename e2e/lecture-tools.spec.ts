/**
 * The lecture tools of the editor and the 3D view (issue 14): PNG export of the plot panes and of the 3D view
 * (decoded: IHDR = CSS size × scale, not blank, no CSP violation), the morph from undeformed to deformed, the
 * control-point labels [i;j], and the 3D view's reset and axis indicator.
 */
import type { Download, Page } from '@playwright/test';
import { evaluateGrid, parseScene } from '../src/core';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';
import { decodePng, pixelsOffBackground, type DecodedPng } from './png';

test.describe.configure({ timeout: 120_000 });

async function bytes(d: Download): Promise<Uint8Array> {
  const chunks: Buffer[] = [];
  for await (const c of await d.createReadStream()) chunks.push(c as Buffer);
  return new Uint8Array(Buffer.concat(chunks));
}

/** Chooses the scale, clicks the export button and decodes the download. */
async function exportPng(page: Page, testid: string, scale: number): Promise<{ name: string; png: DecodedPng }> {
  await page.getByTestId(`${testid}-scale`).selectOption(String(scale));
  const dl = page.waitForEvent('download');
  await page.getByTestId(testid).click();
  const d = await dl;
  return { name: d.suggestedFilename(), png: decodePng(await bytes(d)) };
}

async function open3d(page: Page): Promise<void> {
  await page.goto('/#view=3d');
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.getByTestId('section-3d')).toBeVisible();
  await page.waitForFunction(() => {
    const s = (window.ffdLab as unknown as { section(): Record<string, unknown> | null }).section();
    return !!s && s.backend !== 'pending';
  });
  await page.evaluate(() => (window.ffdLab as unknown as { section(): { settled(): Promise<void> } }).section().settled());
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI || 'inline'}`));
  });
});

test.describe('PNG export', () => {
  test('the editor panes (Compare: both) at 1×, 2× and 4×: IHDR = the plots\' CSS size × scale, not blank', async ({ page }) => {
    await openReady(page);
    await settle(page);
    const css = (await page.locator('#plots').boundingBox())!;
    for (const scale of [1, 2, 4]) {
      const { name, png } = await exportPng(page, 'export-png', scale);
      expect(name).toMatch(/\.png$/);
      expect(png.width, `${scale}×`).toBe(Math.round(css.width * scale));
      expect(png.height, `${scale}×`).toBe(Math.round(css.height * scale));
      const off = pixelsOffBackground(png) / (png.width * png.height);
      expect(off, `${scale}×`).toBeGreaterThan(0.01);
      expect(off, `${scale}×`).toBeLessThan(0.7);
      // Both panes are in it: each half of the picture has ink of its own.
      let left = 0, right = 0;
      const bg = png.rgba.subarray(0, 4);
      for (let y = 0; y < png.height; y++)
        for (let x = 0; x < png.width; x++) {
          const o = (y * png.width + x) * 4;
          if (Math.abs(png.rgba[o] - bg[0]) + Math.abs(png.rgba[o + 1] - bg[1]) + Math.abs(png.rgba[o + 2] - bg[2]) > 72) x < png.width / 2 ? left++ : right++;
        }
      expect(left, `${scale}× left half`).toBeGreaterThan(0.005 * png.width * png.height);
      expect(right, `${scale}× right half`).toBeGreaterThan(0.005 * png.width * png.height);
    }
    await expect(page.getByTestId('export-png-message')).toContainText('.png');
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });

  test('the 3D view at 1× and 2×: IHDR = the view\'s CSS size × scale, the mesh and the lattice drawn', async ({ page }) => {
    await open3d(page);
    const css = (await page.getByTestId('3d-view').boundingBox())!;
    for (const scale of [1, 2]) {
      const { name, png } = await exportPng(page, '3d-export-png', scale);
      expect(name).toBe('sphere-view.png');
      expect(png.width, `${scale}×`).toBe(Math.round(css.width * scale));
      expect(png.height, `${scale}×`).toBe(Math.round(css.height * scale));
      const off = pixelsOffBackground(png) / (png.width * png.height);
      expect(off, `${scale}×`).toBeGreaterThan(0.03);
      expect(off, `${scale}×`).toBeLessThan(0.9);
    }
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });
});

/** The undeformed grid of the page's scene at its counts, from the core in Node. */
async function undeformed(page: Page): Promise<Float64Array> {
  const [scene, counts] = await page.evaluate(() => [window.ffdLab.scene(), window.ffdLab.counts()] as const);
  return evaluateGrid(parseScene(JSON.stringify(scene)).lattice, counts, { method: 'fast', output: 'undeformed' }) as Float64Array;
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

test.describe('morph', () => {
  test('editor: t = 0 draws the undeformed grid, t = 0.5 the midpoint (linear in ΔP), play runs to 1; the lattice never changes', async ({ page }) => {
    await openReady(page);
    await page.evaluate(() => {
      window.ffdLab.preset('fig-3-4');
      window.ffdLab.setMode('lattice');
    });
    const lattice = await page.evaluate(() => window.ffdLab.lattice().displacements);
    const deformed = await page.evaluate(() => window.ffdLab.surface());
    const flat = await undeformed(page);
    expect(maxDiff(deformed, flat)).toBeGreaterThan(0.05);
    const slider = page.getByTestId('morph');
    await slider.fill('0');
    expect(await page.evaluate(() => window.ffdLab.morph())).toBe(0);
    const at0 = (await page.evaluate(() => window.ffdLab.shownSurfaces()))[0]!;
    expect(maxDiff(at0, flat)).toBeLessThan(1e-12);
    await slider.fill('0.5');
    const at5 = (await page.evaluate(() => window.ffdLab.shownSurfaces()))[0]!;
    expect(maxDiff(at5, Array.from(flat, (g, k) => 0.5 * (g + deformed[k])))).toBeLessThan(1e-12);
    // A sample value: the middle sample's x is halfway between its undeformed and deformed x.
    const mid = 2 * Math.floor(at5.length / 4);
    expect(at5[mid]).toBeCloseTo(0.5 * (flat[mid] + deformed[mid]), 12);
    // The canvas follows: the drawing at t = 0.5 differs from the one at t = 1.
    const px5 = await page.evaluate(() => Array.from(window.ffdLab.canvasPixels().data.filter((_, i) => i % 97 === 0)));
    await slider.fill('0');
    const play = page.getByTestId('play');
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(() => page.evaluate(() => window.ffdLab.morph())).toBeGreaterThan(0);
    await expect.poll(() => page.evaluate(() => window.ffdLab.morph()), { timeout: 10_000 }).toBe(1);
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    const px1 = await page.evaluate(() => Array.from(window.ffdLab.canvasPixels().data.filter((_, i) => i % 97 === 0)));
    expect(px1).not.toEqual(px5);
    expect(await page.evaluate(() => window.ffdLab.lattice().displacements)).toEqual(lattice);
    expect(maxDiff((await page.evaluate(() => window.ffdLab.shownSurfaces()))[0]!, deformed)).toBe(0);
  });

  test('editor, prefers-reduced-motion: play does not animate, each press steps t by 0.25', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openReady(page);
    const play = page.getByTestId('play');
    const t = () => page.evaluate(() => window.ffdLab.morph());
    await play.click();
    expect(await t()).toBe(0);
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await play.click();
    expect(await t()).toBe(0.25);
    await page.getByTestId('morph').fill('0.6');
    await play.click();
    expect(await t()).toBe(0.75);
  });

  test('3D: t = 0 draws the undeformed model, t = 0.5 the midpoint, play advances t', async ({ page }) => {
    await open3d(page);
    type S = { positions(): number[]; undeformed(): number[]; shownPositions(): number[]; morph(): number; setMorph(t: number): void };
    // Deform: move a control point by typed coordinates (an edit: the morph is at t = 1).
    await page.getByTestId('control-point-3d').first().focus();
    await page.keyboard.press('Shift+ArrowRight');
    await page.evaluate(() => (window.ffdLab as unknown as { section(): { settled(): Promise<void> } }).section().settled());
    const full = await page.evaluate(() => (window.ffdLab.section() as unknown as S).positions());
    const flat = await page.evaluate(() => (window.ffdLab.section() as unknown as S).undeformed());
    expect(maxDiff(full, flat)).toBeGreaterThan(1e-3);
    await page.getByTestId('3d-morph').fill('0');
    expect(maxDiff(await page.evaluate(() => (window.ffdLab.section() as unknown as S).shownPositions()), flat)).toBeLessThan(1e-12);
    await page.getByTestId('3d-morph').fill('0.5');
    const mid = await page.evaluate(() => (window.ffdLab.section() as unknown as S).shownPositions());
    expect(maxDiff(mid, flat.map((g, k) => 0.5 * (g + full[k])))).toBeLessThan(1e-12);
    await page.getByTestId('3d-morph').fill('0');
    await page.getByTestId('3d-play').click();
    await expect(page.getByTestId('3d-play')).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(() => page.evaluate(() => (window.ffdLab.section() as unknown as S).morph())).toBeGreaterThan(0);
    await expect.poll(() => page.evaluate(() => (window.ffdLab.section() as unknown as S).morph()), { timeout: 10_000 }).toBe(1);
    expect(maxDiff(await page.evaluate(() => (window.ffdLab.section() as unknown as S).shownPositions()), full)).toBe(0);
  });
});

test.describe('control-point labels', () => {
  test('on by default in Compare (both panes, figure text size, never over a point), off in Lattice; the toggle wins', async ({ page }) => {
    await openReady(page);
    await settle(page);
    const toggle = page.getByTestId('labels');
    await expect(toggle).toBeChecked();
    const left = page.locator('[data-pane=left] .point-label');
    await expect(left).toHaveCount(16);
    await expect(left.first()).toBeVisible();
    await expect(page.locator('[data-pane=right] .point-label')).toHaveCount(16);
    const texts = await left.allTextContents();
    expect(texts.slice(0, 5)).toEqual(['[0;0]', '[0;1]', '[0;2]', '[0;3]', '[1;0]']);
    // The labels' size is the figure text's (the tick labels').
    const sizes = await page.evaluate(() => {
      const pane = document.querySelector('[data-pane=left]')!;
      const label = pane.querySelector('.point-label')!;
      const tick = pane.querySelector('.axes text')!;
      return [getComputedStyle(label).fontSize, getComputedStyle(tick).fontSize];
    });
    expect(sizes[0]).toBe(sizes[1]);
    // No label covers its point.
    const overlaps = await page.evaluate(() => {
      const pane = document.querySelector('[data-pane=left]')!;
      const labels = Array.from(pane.querySelectorAll('.point-label'));
      const points = Array.from(pane.querySelectorAll('[data-testid=control-point]'));
      let n = 0;
      labels.forEach((l, k) => {
        const a = l.getBoundingClientRect(), b = points[k].getBoundingClientRect();
        if (a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom) n++;
      });
      return n;
    });
    expect(overlaps).toBe(0);
    await toggle.uncheck();
    await expect(left.first()).toBeHidden();
    await toggle.check();
    await expect(left.first()).toBeVisible();
    await page.evaluate(() => window.ffdLab.setMode('lattice'));
    await settle(page);
    // The user's choice (on) holds in Lattice mode too; a fresh page starts Lattice without labels.
    await expect(left.first()).toBeVisible();
    await page.goto('about:blank');
    await openReady(page);
    await page.evaluate(() => window.ffdLab.setMode('lattice'));
    await settle(page);
    await expect(page.getByTestId('labels')).not.toBeChecked();
    await expect(page.locator('[data-pane=left] .point-label').first()).toBeHidden();
  });
});

test.describe('3D view: reset and axis indicator', () => {
  type Cam = { target: number[]; distance: number; yaw: number; pitch: number };
  type S = { camera(): Cam; triad(): { axis: string; dx: number; dy: number }[] };
  const camera = (page: Page) => page.evaluate(() => (window.ffdLab.section() as unknown as S).camera());

  /** Orbits by a mouse drag from a corner of the view (away from the model and its lattice). */
  async function orbit(page: Page): Promise<void> {
    const box = (await page.getByTestId('3d-view').boundingBox())!;
    await page.mouse.move(box.x + 12, box.y + box.height - 40);
    await page.mouse.down();
    await page.mouse.move(box.x + 90, box.y + box.height - 70, { steps: 5 });
    await page.mouse.up();
  }

  function expectSameCamera(a: Cam, b: Cam): void {
    expect(a.yaw).toBeCloseTo(b.yaw, 12);
    expect(a.pitch).toBeCloseTo(b.pitch, 12);
    expect(a.distance).toBeCloseTo(b.distance, 9);
    a.target.forEach((x, i) => expect(x).toBeCloseTo(b.target[i], 9));
  }

  test('the Reset view button and the keys 0 and Home restore the initial camera', async ({ page }) => {
    await open3d(page);
    const initial = await camera(page);
    await orbit(page);
    const moved = await camera(page);
    expect(Math.abs(moved.yaw - initial.yaw)).toBeGreaterThan(0.3);
    await page.getByTestId('3d-reset-view').click();
    expectSameCamera(await camera(page), initial);
    for (const key of ['0', 'Home']) {
      await orbit(page);
      expect(Math.abs((await camera(page)).yaw - initial.yaw)).toBeGreaterThan(0.3);
      await page.getByTestId('3d-view').focus();
      await page.keyboard.press(key);
      expectSameCamera(await camera(page), initial);
    }
    // The Help dialog lists the key.
    await page.getByTestId('help').click();
    await expect(page.getByTestId('help-dialog')).toContainText('0 or Home');
  });

  test('the axis indicator: x, y, z labelled, coloured apart, turned with the camera', async ({ page }) => {
    await open3d(page);
    const triad = page.getByTestId('3d-axes');
    await expect(triad).toBeVisible();
    // Drawn far to near: the order follows the camera; the set is what matters.
    expect((await triad.locator('text').allTextContents()).sort()).toEqual(['x', 'y', 'z']);
    const drawn = () =>
      page.evaluate(() =>
        Array.from(document.querySelectorAll('[data-testid="3d-axes"] g')).map((g) => {
          const l = g.querySelector('line')!;
          const n = (k: string) => Number(l.getAttribute(k));
          return { axis: g.getAttribute('data-axis')!, dx: n('x2') - n('x1'), dy: n('y2') - n('y1'), colour: getComputedStyle(l).stroke };
        }),
      );
    const before = await drawn();
    expect(new Set(before.map((d) => d.colour)).size).toBe(3);
    // The lines point where the camera sees the world axes.
    const want = await page.evaluate(() => (window.ffdLab.section() as unknown as S).triad());
    for (const w of want) {
      const d = before.find((b) => b.axis === w.axis)!;
      const len = Math.hypot(d.dx, d.dy);
      if (Math.hypot(w.dx, w.dy) > 0.2) expect((d.dx * w.dx + d.dy * w.dy) / (len * Math.hypot(w.dx, w.dy))).toBeGreaterThan(0.99);
    }
    await orbit(page);
    await expect.poll(async () => JSON.stringify((await drawn()).map((d) => [d.dx, d.dy]))).not.toBe(JSON.stringify(before.map((d) => [d.dx, d.dy])));
  });
});
