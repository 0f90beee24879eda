/**
 * The fold-free Direct guard (issue 16; docs/mathematics.md#fold-free-direct-manipulation) with real mouse input in
 * both projects: a drag that would fold stops at the proven step, the panel says which test proved it and how much
 * of the drag was applied, the drawn surface never folds, and the page's model is certified injective by the core.
 */
import type { Page } from '@playwright/test';
import { certifyJacobian, parseScene } from '../src/core';
import { expect, test } from './fixtures';
import { bezier44, collectErrors, mapping, openReady, settle } from './helpers';

/** Every triangle of the drawn surface grid (both triangles of each cell) keeps the orientation of the frame. */
async function expectDrawnUnfolded(page: Page): Promise<void> {
  const [s, counts] = await page.evaluate(() => [window.ffdLab.shownSurfaces()[0] ?? window.ffdLab.surface(), window.ffdLab.counts()] as const);
  const [nu, nv] = counts;
  const p = (a: number, b: number) => [s[(a * nv + b) * 2], s[(a * nv + b) * 2 + 1]];
  const area = (o: number[], x: number[], y: number[]) => (x[0] - o[0]) * (y[1] - o[1]) - (x[1] - o[1]) * (y[0] - o[0]);
  let flipped = 0;
  for (let a = 0; a + 1 < nu; a++)
    for (let b = 0; b + 1 < nv; b++) {
      if (!(area(p(a, b), p(a + 1, b), p(a, b + 1)) > 0)) flipped++;
      if (!(area(p(a + 1, b + 1), p(a, b + 1), p(a + 1, b)) > 0)) flipped++;
    }
  expect(nu * nv).toBeGreaterThan(100);
  expect(flipped).toBe(0);
}

async function certifiedVerdict(page: Page): Promise<string> {
  const scene = await page.evaluate(() => JSON.stringify(window.ffdLab.scene()));
  return certifyJacobian(parseScene(scene).lattice).verdict;
}

test('2D: a Direct drag that would fold stops at the proven step, shows the fraction, draws no fold; the model is certified', async ({ page }) => {
  test.slow(); // real mouse input in many steps on a loaded machine
  const errors = collectErrors(page);
  await openReady(page);
  await page.getByTestId('mode-direct').click();
  await settle(page);
  await expect(page.getByTestId('guard')).toBeChecked();
  const before = await page.evaluate(() => window.ffdLab.lattice());
  const m = await mapping(page);
  const [qx, qy] = bezier44(before.base, before.displacements, 0.5, 0.5);
  const from = { x: m.ox + qx * m.unit, y: m.oy - qy * m.unit };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  // 2 lattice units to the right: the minimum-norm step would push the inner control points past the outer ones.
  await page.mouse.move(from.x + 2 * m.unit, from.y, { steps: 10 });
  const state = page.getByTestId('guard-state');
  await expect(state).toContainText(/stopped at [\d.]+ % of the drag: certified fold-free \(Bernstein det J\); beyond it the surface folds/);
  await expect(state).toHaveAttribute('data-state', 'clipped');
  await settle(page);
  await expectDrawnUnfolded(page);
  await expect(page.getByTestId('fold-state')).toContainText('No fold');
  const pct = Number(/stopped at ([\d.]+) %/.exec((await state.textContent()) ?? '')![1]);
  await page.mouse.up();
  await settle(page);

  const hd = ((await page.evaluate(() => window.ffdLab.state())).handles as { u: number; v: number }[])[0];
  const after = await page.evaluate(() => window.ffdLab.lattice());
  const q0 = bezier44(before.base, before.displacements, hd.u, hd.v);
  const q1 = bezier44(after.base, after.displacements, hd.u, hd.v);
  // The point moved by the shown fraction of the (0.01-snapped) drag, straight towards the cursor.
  expect(Math.abs(q1[1] - q0[1])).toBeLessThan(1e-9);
  const fraction = (q1[0] - q0[0]) / 2;
  expect(pct).toBeGreaterThan(40);
  expect(pct).toBeLessThan(100);
  expect(Math.abs(100 * fraction - pct)).toBeLessThan(1.2);
  expect(await certifiedVerdict(page)).toBe('proven-injective-locally');
  await expectDrawnUnfolded(page);
  await expect(state).toContainText('Last drag: stopped at');
  expect(errors).toEqual([]);
});

test('2D: on a uniform cubic lattice a small drag is proven by the 0.48 bound, a long one by the certified test', async ({ page }) => {
  test.slow();
  const errors = collectErrors(page);
  await openReady(page);
  const scene = await page.evaluate(() => window.ffdLab.scene());
  // Handle [i;j] at world (i, j): spacing 1, so mapping() reads the screen scale from [5;0].
  const cubic = { ...scene, size: [6, 6], knots: 'uniform', frame: { origin: [0, 0], axes: [[5, 0], [0, 5]] }, displacements: undefined };
  await page.evaluate((t) => window.ffdLab.setScene(t), JSON.stringify(cubic));
  await page.getByTestId('mode-direct').click();
  await settle(page);
  await expect(page.getByTestId('guard-state')).toContainText('proven by the 0.48 bound on the control displacements ΔP below where it holds');
  const m = await mapping(page, [5, 0]);
  const from = { x: m.ox + 2.5 * m.unit, y: m.oy - 2.5 * m.unit };
  const step = 1;
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 0.2 * step * m.unit, from.y, { steps: 3 });
  await expect(page.getByTestId('guard-state')).toContainText('the whole drag: fold-free by the 0.48 bound (Theorem 17)');
  await page.mouse.move(from.x + 2 * step * m.unit, from.y, { steps: 6 });
  await expect(page.getByTestId('guard-state')).toContainText(/stopped at [\d.]+ % of the drag: certified fold-free \(Bernstein det J\)/);
  await settle(page);
  await expectDrawnUnfolded(page);
  await page.mouse.up();
  await settle(page);
  expect(await certifiedVerdict(page)).toBe('proven-injective-locally');
  expect(errors).toEqual([]);
});

test('3D: a Direct drag of the surface far across the lattice stops at the proven step; the volume shows no fold', async ({ page }) => {
  test.slow();
  const errors = collectErrors(page);
  await page.goto('/#view=3d');
  await page.evaluate(() => window.ffdLab.ready);
  const section = () => page.evaluate(async () => {
    const s = window.ffdLab.section() as unknown as { settled(): Promise<void> } & Record<string, unknown>;
    await s.settled();
    return { fold: s.fold as { fraction: number; status: string; test: string } | null, detJ: s.detJ as { folded: number }, scene: (s.scene as () => string)() };
  });
  await page.waitForFunction(() => {
    const s = window.ffdLab.section() as unknown as Record<string, unknown> | null;
    return !!s && s.backend !== 'pending';
  });
  await section();
  await page.getByTestId('3d-tool-direct').check();
  const box = (await page.getByTestId('3d-view').boundingBox())!;
  const x = box.x + box.width / 2 - 20, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + box.width * 0.6, y - box.height * 0.1, { steps: 6 });
  await page.mouse.up();
  const s = await section();
  expect(s.fold).not.toBeNull();
  expect(s.fold!.status).toBe('stopped');
  expect(s.fold!.test).toBe('certified-det-j');
  expect(s.fold!.fraction).toBeGreaterThan(0);
  expect(s.fold!.fraction).toBeLessThan(1);
  expect(s.detJ.folded).toBe(0);
  await expect(page.getByTestId('3d-fold')).toContainText(/Direct drag: stopped at [\d.]+ % of the drag: certified fold-free \(Bernstein det J\)/);
  expect(certifyJacobian(parseScene(s.scene).lattice).verdict).toBe('proven-injective-locally');
  expect(errors).toEqual([]);
});
