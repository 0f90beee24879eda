/**
 * The built benchmark page in both projects. webgpu: the page's evaluator must be WebGPU (SwiftShader here) and
 * its results must match the f64 CPU reference computed in Node (grids, Jacobians, point mapping); cpu (no
 * navigator.gpu): the page must say it fell back, why, and still match. Then a tiny benchmark run fills the
 * table and the page says what its GPU numbers are worth.
 */
import type { Page } from '@playwright/test';
import { evaluateGrid, jacobianGrid, localToWorld, mapPoints, type Lattice, type LatticeOptions } from '../src/core';
import { jacobianTolerance, POSITION_TOL } from '../tests/gpu/scales';
import { extent, maxAbsDiff, mulberry32, randomLattice } from '../tests/util/random-lattice';
import { expect, test } from './fixtures';
import { collectErrors } from './helpers';

/** Plain options that rebuild the same lattice in the page (explicit knots and points). */
function spec(l: Lattice): LatticeOptions {
  return {
    dim: l.dim,
    size: [...l.size],
    degree: [...l.degree],
    basis: l.basis,
    knots: l.basis === 'bernstein' ? 'clamped' : l.knots.map((k) => Array.from(k)),
    weights: l.weights ? Array.from(l.weights) : undefined,
    frame: {
      origin: Array.from(l.frame.origin),
      axes: Array.from({ length: l.dim }, (_, a) => Array.from(l.frame.axes.subarray(a * l.dim, (a + 1) * l.dim))),
    },
    points: Array.from(l.base),
    displacements: Array.from(l.displacements),
  };
}

async function openBench(page: Page): Promise<void> {
  await page.goto('/bench.html');
  await page.evaluate(() => window.ffdBench.ready);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
}

test('the page evaluates on the backend of its project and matches the f64 CPU reference', async ({ page, webgpu }) => {
  test.setTimeout(120_000);
  const errors = collectErrors(page);
  await openBench(page);
  const info = await page.evaluate(() => window.ffdBench.info());
  if (webgpu) {
    // The GPU path must really run here: an adapter, and the webgpu backend.
    expect(info.backend, `fell back to the CPU: ${info.reason}`).toBe('webgpu');
    expect(info.reason).toBeNull();
    expect(info.adapter).not.toBeNull();
    // playwright.config.ts asks for SwiftShader; a hardware adapter gets the other notice.
    await expect(page.locator('#notice')).toContainText(info.adapter!.software ? 'only a smoke test' : 'Hardware adapter');
    await expect(page.locator('#backend')).toContainText('Backend: WebGPU (');
  } else {
    expect(await page.evaluate(() => 'gpu' in navigator)).toBe(false);
    expect(info.backend).toBe('cpu');
    expect(info.adapter).toBeNull();
    expect(info.reason).toMatch(/navigator\.gpu is missing/);
    await expect(page.locator('#notice')).toContainText('WebGPU is not available here (navigator.gpu is missing');
    await expect(page.locator('#backend')).toContainText('Backend: CPU (navigator.gpu is missing');
  }
  await expect(page.locator('body')).toHaveAttribute('data-backend', info.backend);

  const seeds = [3, 5, 8, 13, 21, 34, 55, 89, 144, 233];
  for (const seed of seeds) {
    const l = randomLattice(seed);
    const counts = l.dim === 2 ? [17, 23] : [5, 7, 9];
    const s = spec(l);
    for (const output of ['deformed', 'displacement'] as const) {
      const got = await page.evaluate(([sp, c, o]) => window.ffdBench.evaluate(sp, c, o), [s, counts, output] as const);
      const ref = evaluateGrid(l, counts, { method: 'deboor', output });
      expect(maxAbsDiff(got, ref), `${output}, seed ${seed}`).toBeLessThan(POSITION_TOL * extent(l));
    }
    const jac = await page.evaluate(([sp, c]) => window.ffdBench.jacobian(sp, c), [s, counts] as const);
    expect(maxAbsDiff(jac, jacobianGrid(l, counts, { respectTo: 'world', summation: 'separable' })), `Jacobian, seed ${seed}`).toBeLessThan(jacobianTolerance(l, counts));

    // Points well inside or well outside the frame (the border band is the Vitest suite's business).
    const rand = mulberry32(seed);
    const pts: number[] = [];
    const local = new Float64Array(3);
    const world = new Float64Array(3);
    while (pts.length < 200 * l.dim) {
      let ok = true;
      for (let a = 0; a < l.dim; a++) {
        local[a] = -0.3 + 1.6 * rand();
        if (Math.abs(local[a]) < 1e-3 || Math.abs(local[a] - 1) < 1e-3) ok = false;
      }
      if (!ok) continue;
      localToWorld(l.frame, local, 0, world, 0);
      for (let c = 0; c < l.dim; c++) pts.push(Math.fround(world[c]));
    }
    const mapped = await page.evaluate(([sp, p]) => window.ffdBench.map(sp, p), [s, pts] as const);
    const ref = mapPoints(l, pts);
    expect(mapped.inside, `inside flags, seed ${seed}`).toEqual(Array.from(ref.inside));
    expect(maxAbsDiff(mapped.points, ref.points), `mapped points, seed ${seed}`).toBeLessThan(2 * POSITION_TOL * extent(l));
  }
  expect(errors).toEqual([]);
});

test('a benchmark run fills the table and says what the GPU numbers are worth', async ({ page, webgpu }, testInfo) => {
  test.setTimeout(120_000);
  const errors = collectErrors(page);
  await openBench(page);
  const rows = await page.evaluate(() => window.ffdBench.run('smoke'));
  await expect(page.locator('body')).toHaveAttribute('data-done', 'true');
  const methods = ['CPU deboor', 'CPU fast', 'GPU kernel', 'GPU end-to-end'];
  expect(rows.map((r) => r.method)).toEqual([...methods, ...methods]);
  expect(rows.map((r) => r.grid.join('×'))).toEqual([...new Array(4).fill('32×32'), ...new Array(4).fill('8×8×8')]);
  for (const r of rows) {
    if (r.method.startsWith('CPU') || webgpu) {
      expect(r.ms, `${r.method} ${r.grid.join('×')}`).toBeGreaterThan(0);
      expect(r.pointsPerSecond).toBeGreaterThan(0);
      expect(r.vsFast).toBeGreaterThan(0);
      expect(r.runs).toBeGreaterThan(0);
    } else {
      expect(r.ms).toBeNull();
      expect(r.note).toMatch(/^no WebGPU: navigator\.gpu is missing/);
    }
  }
  if (webgpu) expect(rows.find((r) => r.method === 'GPU kernel')!.note).toMatch(/^(timestamp-query|submitted-work-done), /);
  await expect(page.locator('#results tbody tr')).toHaveCount(8);
  await expect(page.locator('#results tbody tr').first().locator('td').nth(3)).toHaveText('CPU deboor');
  await expect(page.locator('#progress')).toHaveText('smoke benchmark done: 8 rows');
  const text = await page.evaluate(() => window.ffdBench.text());
  expect(text.split('\n')).toHaveLength(2 + 8);
  await page.screenshot({ path: testInfo.outputPath('bench.png'), fullPage: true });
  expect(errors).toEqual([]);
});
