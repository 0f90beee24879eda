/**
 * Direct mode's Solve options with real mouse input (both projects: the drag is drawn by the backend): with the
 * Bending energy the lattice follows by the smoothest ΔP, not the minimum-norm one; with mirror x the control
 * displacements are mirror-symmetric; the choices travel in the link. Checked on the model (window.ffdLab).
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { bernstein, bezier44, collectErrors, mapping, openReady, settle } from './helpers';

async function lattice(page: Page) {
  return page.evaluate(() => window.ffdLab.lattice());
}

/** Σ of squared second differences (along u, v, and mixed ×2) of the 4×4 displacements: the bending energy. */
function bending(d: number[]): number {
  const at = (i: number, j: number, a: number) => d[(i * 4 + j) * 2 + a];
  let e = 0;
  for (let a = 0; a < 2; a++)
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        if (i + 2 < 4) e += (at(i, j, a) - 2 * at(i + 1, j, a) + at(i + 2, j, a)) ** 2;
        if (j + 2 < 4) e += (at(i, j, a) - 2 * at(i, j + 1, a) + at(i, j + 2, a)) ** 2;
        if (i + 1 < 4 && j + 1 < 4) e += 2 * (at(i, j, a) - at(i + 1, j, a) - at(i, j + 1, a) + at(i + 1, j + 1, a)) ** 2;
      }
  return e;
}

/** Drags the surface point at (u, v) by (dx, dy) world units; returns the held handle's parameters. */
async function dragSurface(page: Page, u: number, v: number, dx: number, dy: number): Promise<{ u: number; v: number }> {
  const m = await mapping(page);
  const l = await lattice(page);
  const [qx, qy] = bezier44(l.base, l.displacements, u, v);
  const from = { x: m.ox + qx * m.unit, y: m.oy - qy * m.unit };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx * m.unit, from.y - dy * m.unit, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const st = await page.evaluate(() => window.ffdLab.state());
  return (st.handles as { u: number; v: number }[]).at(-1)!;
}

test.beforeEach(async ({ page }) => {
  test.slow();
  await openReady(page);
  await page.getByTestId('mode-direct').click();
  await settle(page);
});

test('Bending: the point lands where dragged, and ΔP has less bending energy than the minimum-norm ΔP of eq. 3.14', async ({ page }) => {
  const errors = collectErrors(page);
  await page.getByTestId('direct-energy').selectOption('bending');
  await expect(page.getByTestId('direct-solve-summary')).toContainText('bending energy');
  const before = await lattice(page);
  const hd = await dragSurface(page, 0.5, 0.5, 0.3, 0.2);
  const after = await lattice(page);
  const q0 = bezier44(before.base, before.displacements, hd.u, hd.v);
  const q1 = bezier44(after.base, after.displacements, hd.u, hd.v);
  const dq = [q1[0] - q0[0], q1[1] - q0[1]];
  expect(Math.abs(dq[0] - 0.3)).toBeLessThan(0.011);
  expect(Math.abs(dq[1] - 0.2)).toBeLessThan(0.011);
  const delta = after.displacements.map((x, k) => x - before.displacements[k]);
  const b: number[] = [];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) b.push(bernstein(3, i, hd.u) * bernstein(3, j, hd.v));
  const bb = b.reduce((s, x) => s + x * x, 0);
  const minNorm = b.flatMap((bk) => [(bk * dq[0]) / bb, (bk * dq[1]) / bb]);
  expect(bending(delta)).toBeLessThan(0.5 * bending(minNorm));
  // Still a solution of the same constraint (B ΔP = ΔQ), so it is the larger one in the plain norm.
  const norm = (x: number[]) => x.reduce((s, y) => s + y * y, 0);
  expect(norm(delta)).toBeGreaterThan(norm(minNorm));
  expect(errors).toEqual([]);
});

test('mirror x: a drag off the centre line moves the lattice mirror-symmetrically (to 1e-12)', async ({ page }) => {
  const errors = collectErrors(page);
  await page.getByTestId('direct-symmetry').selectOption('x');
  const before = await lattice(page);
  await dragSurface(page, 0.3, 0.5, 0.2, 0.3);
  const after = await lattice(page);
  let moved = 0;
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      const k = i * 4 + j, m = (3 - i) * 4 + j;
      const d = (x: number, a: number) => after.displacements[x * 2 + a] - before.displacements[x * 2 + a];
      expect(Math.abs(d(m, 0) + d(k, 0))).toBeLessThanOrEqual(1e-12);
      expect(Math.abs(d(m, 1) - d(k, 1))).toBeLessThanOrEqual(1e-12);
      moved = Math.max(moved, Math.abs(d(k, 1)));
    }
  expect(moved).toBeGreaterThan(0.05);
  expect(errors).toEqual([]);
});

test('the Solve choices travel in the link and come back selected', async ({ page }) => {
  await page.getByTestId('direct-energy').selectOption('membrane');
  await page.getByTestId('direct-continuity').selectOption('0');
  await page.getByTestId('direct-lock').selectOption('y');
  const hash = await page.evaluate(() => window.ffdLab.url());
  await page.reload();
  await page.evaluate(() => window.ffdLab.ready);
  expect(await page.evaluate(() => window.ffdLab.url())).toBe(hash);
  await expect(page.getByTestId('direct-energy')).toHaveValue('membrane');
  await expect(page.getByTestId('direct-continuity')).toHaveValue('0');
  await expect(page.getByTestId('direct-lock')).toHaveValue('y');
  await expect(page.getByTestId('direct-symmetry')).toHaveValue('none');
});
