/**
 * Shared helpers of the page specs: opening the page, collecting console errors, the thesis formulas written out
 * independently of src/core (Bernstein polynomials, the table's rounding), and reading the plot's screen mapping.
 */
import type { Locator, Page } from '@playwright/test';
import { expect } from './fixtures';

/** Bernstein polynomial B_i^n(t) = C(n,i) t^i (1−t)^(n−i) (thesis eq. 2.6). */
export function bernstein(n: number, i: number, t: number): number {
  let c = 1;
  for (let k = 1; k <= i; k++) c = (c * (n - k + 1)) / k;
  return c * t ** i * (1 - t) ** (n - i);
}

/** S(u, v) = Σ B_i^3(u) B_j^3(v) (P_ij + ΔP_ij) on the 4×4 lattice (one cubic Bézier patch). */
export function bezier44(base: number[], disp: number[], u: number, v: number, output: 'deformed' | 'displacement' = 'deformed'): [number, number] {
  const p: [number, number] = [0, 0];
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      const w = bernstein(3, i, u) * bernstein(3, j, v);
      const k = (i * 4 + j) * 2;
      p[0] += w * ((output === 'deformed' ? base[k] : 0) + disp[k]);
      p[1] += w * ((output === 'deformed' ? base[k + 1] : 0) + disp[k + 1]);
    }
  return p;
}

/** The table's cell rounding: 2 decimals, half away from zero after snapping to 1e-9, trailing zeros dropped. */
export function cellNumber(x: number): string {
  const scaled = Math.round(Math.abs(x) * 100 * 1e9) / 1e9;
  const r = Math.floor(scaled + 0.5) / 100;
  let s = (x < 0 && r !== 0 ? -r : r).toFixed(2);
  s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

export async function openReady(page: Page, path = '/'): Promise<void> {
  await page.goto(path);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
}

/** Waits until the page has drawn a frame after everything so far. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => window.ffdLab.nextFrame());
}

export function handle(page: Page, i: number, j: number): Locator {
  return page.locator(`[data-testid="overlay-left"] [data-testid="control-point"][data-index="${i},${j}"]`);
}

/** Centre of an element in page pixels. */
export async function centre(loc: Locator): Promise<{ x: number; y: number }> {
  const b = await loc.boundingBox();
  if (!b) throw new Error('element has no box');
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/**
 * The left pane's world → page mapping, read from two undeformed control points of the thesis lattice:
 * [0;0] at world (0, 0) and [3;0] at (3, 0). Returns px per unit and the page position of the world origin.
 */
export async function mapping(page: Page, far: [number, number] = [3, 0]): Promise<{ unit: number; ox: number; oy: number }> {
  const a = await centre(handle(page, 0, 0));
  const b = await centre(handle(page, far[0], far[1]));
  const unit = (b.x - a.x) / far[0];
  return { unit, ox: a.x, oy: a.y };
}

/** Drags with real mouse events in several steps. */
export async function drag(page: Page, from: { x: number; y: number }, dx: number, dy: number, steps = 6): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx, from.y + dy, { steps });
  await page.mouse.up();
}

/**
 * Pixel statistics of a pane's canvas, whichever renderer draws it (read through window.ffdLab.canvasPixels):
 * the share of pixels that differ from the background (the corner pixel) by more than 60 levels summed, the number
 * of distinct colours (5 bits per channel), and the number of red fold-marker pixels.
 */
export async function canvasStats(page: Page, pane: 'left' | 'right' = 'left'): Promise<{ ink: number; colours: number; red: number; w: number; h: number }> {
  return page.evaluate((which) => {
    const { width, height, data } = window.ffdLab.canvasPixels(which);
    const bg = [data[0], data[1], data[2]];
    let ink = 0;
    let red = 0;
    const colours = new Set<number>();
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]);
      if (d > 60) ink++;
      if (data[i] > 180 && data[i + 1] < 90 && data[i + 2] < 90) red++;
      colours.add((data[i] >> 3) * 1024 + (data[i + 1] >> 3) * 32 + (data[i + 2] >> 3));
    }
    return { ink: ink / (data.length / 4), colours: colours.size, red, w: width, h: height };
  }, pane);
}
