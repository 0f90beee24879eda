/**
 * Smoke test of the built page in both projects (webgpu, cpu): it loads from the local secure origin, reports the
 * backend of its project, and shows the thesis's fig. 3.3 example with the model values the core computes.
 */
import { expect, test } from './fixtures';
import { collectErrors, openReady } from './helpers';

/** Bernstein polynomial B_i^n(t) = C(n,i) t^i (1−t)^(n−i) (thesis eq. 2.6), written out independently of src/core. */
function bernstein(n: number, i: number, t: number): number {
  let c = 1;
  for (let k = 1; k <= i; k++) c = (c * (n - k + 1)) / k;
  return c * t ** i * (1 - t) ** (n - i);
}

const SIZE = 4;
const COUNTS = 13; // (4 − 1)·4 + 1 at density 4
const MOVED = 1 * SIZE + 1; // control point [1;1]
const DELTA = [0.3, 0.4];

test('loads, reports its backend and shows the fig. 3.3 lattice and surface', async ({ page, webgpu, baseURL }, testInfo) => {
  const errors = collectErrors(page);
  await openReady(page);

  expect(new URL(page.url()).origin).toBe(new URL(baseURL!).origin);
  expect(new URL(page.url()).hostname).toBe('127.0.0.1');
  expect(await page.evaluate(() => window.isSecureContext)).toBe(true);
  await expect(page).toHaveTitle('FFD Lab');
  await expect(page.locator('h1')).toHaveText('FFD Lab');

  const backend = await page.evaluate(() => window.ffdLab.backend());
  const backendText = page.getByTestId('backend');
  if (webgpu) {
    expect(backend.webgpu).toBe(true);
    expect(backend.active).toBe('webgpu');
    expect(typeof backend.adapter).toBe('string');
    expect(backend.adapter!.length).toBeGreaterThan(0);
    await expect(backendText).toHaveText('webgpu');
    await expect(page.locator('#status')).toContainText(backend.adapter!);
    await expect(page.locator('body')).toHaveAttribute('data-backend', 'webgpu');
  } else {
    expect(await page.evaluate(() => 'gpu' in navigator)).toBe(false);
    expect(backend).toMatchObject({ webgpu: false, adapter: null, active: 'cpu' });
    expect(backend.reason).toContain('navigator.gpu is missing');
    await expect(backendText).toHaveText('cpu');
    await expect(page.locator('#status')).toContainText('navigator.gpu is missing');
    await expect(page.locator('body')).toHaveAttribute('data-backend', 'cpu');
  }

  const lattice = await page.evaluate(() => window.ffdLab.lattice());
  expect(lattice.size).toEqual([SIZE, SIZE]);
  expect(lattice.base).toHaveLength(SIZE * SIZE * 2);
  expect(lattice.displacements).toHaveLength(SIZE * SIZE * 2);
  for (let i = 0; i < SIZE; i++)
    for (let j = 0; j < SIZE; j++) {
      const k = i * SIZE + j;
      expect(lattice.base.slice(k * 2, k * 2 + 2), `base of [${i};${j}]`).toEqual([i, j]);
      expect(lattice.displacements.slice(k * 2, k * 2 + 2), `displacement of [${i};${j}]`).toEqual(k === MOVED ? DELTA : [0, 0]);
    }

  // The 4×4 clamped cubic lattice is one Bézier patch: S(u,v) = Σ_i Σ_j B_i^3(u) B_j^3(v) (P_ij + ΔP_ij).
  const surface = await page.evaluate(() => window.ffdLab.surface());
  expect(surface).toHaveLength(COUNTS * COUNTS * 2);
  const expected = (a: number, b: number): [number, number] => {
    const u = a / (COUNTS - 1);
    const v = b / (COUNTS - 1);
    const p: [number, number] = [0, 0];
    for (let i = 0; i < SIZE; i++)
      for (let j = 0; j < SIZE; j++) {
        const w = bernstein(3, i, u) * bernstein(3, j, v);
        const k = (i * SIZE + j) * 2;
        p[0] += w * (lattice.base[k] + lattice.displacements[k]);
        p[1] += w * (lattice.base[k + 1] + lattice.displacements[k + 1]);
      }
    return p;
  };
  // Grid (4,4), u = v = 1/3: undeformed (1, 1) plus Δ · B_1^3(1/3)², B_1^3(1/3) = 3t(1−t)² = 4/9.
  const at44 = surface.slice((4 * COUNTS + 4) * 2, (4 * COUNTS + 4) * 2 + 2);
  const b1 = 3 * (1 / 3) * (2 / 3) ** 2;
  expect(Math.abs(at44[0] - (1 + DELTA[0] * b1 * b1))).toBeLessThan(1e-9);
  expect(Math.abs(at44[1] - (1 + DELTA[1] * b1 * b1))).toBeLessThan(1e-9);
  for (let a = 0; a < COUNTS; a++)
    for (let b = 0; b < COUNTS; b++) {
      const [x, y] = expected(a, b);
      const o = (a * COUNTS + b) * 2;
      expect(Math.abs(surface[o] - x), `x at grid (${a},${b})`).toBeLessThan(1e-9);
      expect(Math.abs(surface[o + 1] - y), `y at grid (${a},${b})`).toBeLessThan(1e-9);
    }

  const svg = page.locator('svg#plot');
  await expect(svg.locator('circle.control-point')).toHaveCount(SIZE * SIZE);
  await expect(svg.getByTestId('control-point')).toHaveCount(SIZE * SIZE);
  await expect(page.locator('[data-pane="left"] path.control-polygon')).toHaveCount(1);
  await expect(svg.locator('[data-testid="control-point"][data-index="1,1"]')).toHaveAttribute('aria-label', 'control point 1,1 at x 1.30, y 1.40');
  await expect(page.locator('#caption')).toContainText('13×13 surface points');

  await page.screenshot({ path: testInfo.outputPath('page.png'), fullPage: true });
  expect(errors).toEqual([]);
});

test('the figure keeps equal axis scale, fits with margins and follows resizes', async ({ page }) => {
  const errors = collectErrors(page);
  await openReady(page);
  const svg = page.locator('svg#plot');

  const layout = () =>
    svg.evaluate((el) => {
      const box = el.getBoundingClientRect();
      const pts = [...el.querySelectorAll('circle.control-point')].map((c) => {
        const r = c.getBoundingClientRect();
        return { x: r.x + r.width / 2 - box.x, y: r.y + r.height / 2 - box.y, i: Number((c as SVGElement).dataset.i), j: Number((c as SVGElement).dataset.j) };
      });
      const grid = el.parentElement!.querySelector('path.control-polygon')!.getBoundingClientRect();
      return {
        width: box.width,
        height: box.height,
        pts,
        grid: { left: grid.left - box.x, top: grid.top - box.y, right: grid.right - box.x, bottom: grid.bottom - box.y },
      };
    });

  const check = (l: Awaited<ReturnType<typeof layout>>) => {
    for (const p of l.pts) {
      expect(p.x).toBeGreaterThan(10);
      expect(p.y).toBeGreaterThan(10);
      expect(p.x).toBeLessThan(l.width - 10);
      expect(p.y).toBeLessThan(l.height - 10);
    }
    expect(l.grid.left).toBeGreaterThan(10);
    expect(l.grid.top).toBeGreaterThan(10);
    expect(l.grid.right).toBeLessThan(l.width - 10);
    expect(l.grid.bottom).toBeLessThan(l.height - 10);
    // Unmoved corners [0;0], [3;0], [0;3]: one lattice unit is the same number of pixels along x and y, y up.
    const at = (i: number, j: number) => l.pts.find((p) => p.i === i && p.j === j)!;
    const unitX = (at(3, 0).x - at(0, 0).x) / 3;
    const unitY = (at(0, 0).y - at(0, 3).y) / 3;
    expect(unitX).toBeGreaterThan(20);
    expect(Math.abs(unitX - unitY)).toBeLessThan(0.5);
    return unitX;
  };

  const wide = check(await layout());
  await page.setViewportSize({ width: 560, height: 640 });
  await expect.poll(async () => (await layout()).width).toBeLessThan(560);
  const narrow = check(await layout());
  expect(narrow).toBeLessThan(wide);
  expect(errors).toEqual([]);
});
