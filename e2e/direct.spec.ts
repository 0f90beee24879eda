/**
 * Direct mode (thesis FFD3) with real mouse and keyboard input: a dragged surface point moves by the drag vector
 * and the lattice follows by the minimum-norm solution ΔP_ij = B_i(u)B_j(v) ΔQ / Σ (B_k(u)B_l(v))² (eq. 3.14);
 * the fold-free guard holds a long drag at the proven step; pinned points stay; arrows move a held point by 0.01; folds
 * are reported.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { bernstein, bezier44, canvasStats, collectErrors, mapping, openReady, settle } from './helpers';

async function lattice(page: Page) {
  return page.evaluate(() => window.ffdLab.lattice());
}

test.beforeEach(async ({ page }) => {
  test.slow(); // real mouse input in many steps; a loaded 2-core machine processes each one slowly
  await openReady(page);
  await page.getByTestId('mode-direct').click();
  await settle(page);
});

test('dragging a surface point: it follows the mouse, the lattice follows by eq. 3.14, one undo step', async ({ page }) => {
  const errors = collectErrors(page);
  const before = await lattice(page);
  const m = await mapping(page);
  const [qx, qy] = bezier44(before.base, before.displacements, 0.5, 0.5);
  const from = { x: m.ox + qx * m.unit, y: m.oy - qy * m.unit };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 0.3 * m.unit, from.y - 0.2 * m.unit, { steps: 6 });
  await expect(page.getByTestId('guard-state')).toContainText('the whole drag: certified fold-free (Bernstein det J)');
  await page.mouse.up();
  await settle(page);

  const st = await page.evaluate(() => window.ffdLab.state());
  const hd = (st.handles as { u: number; v: number; pinned: boolean }[])[0];
  expect(Math.abs(hd.u - 0.5)).toBeLessThan(0.02);
  expect(Math.abs(hd.v - 0.5)).toBeLessThan(0.02);
  const after = await lattice(page);
  const q0 = bezier44(before.base, before.displacements, hd.u, hd.v);
  const q1 = bezier44(after.base, after.displacements, hd.u, hd.v);
  const dq = [q1[0] - q0[0], q1[1] - q0[1]];
  // The surface point moved by the (0.01-snapped) drag vector …
  expect(Math.abs(dq[0] - 0.3)).toBeLessThan(0.011);
  expect(Math.abs(dq[1] - 0.2)).toBeLessThan(0.011);
  expect(Math.abs(dq[0] * 100 - Math.round(dq[0] * 100))).toBeLessThan(1e-9);
  // … and each control point by B_ij ΔQ / Σ B² (the thesis's FFD3 solution).
  const b: number[] = [];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) b.push(bernstein(3, i, hd.u) * bernstein(3, j, hd.v));
  const bb = b.reduce((s, x) => s + x * x, 0);
  for (let k = 0; k < 16; k++) {
    expect(Math.abs(after.displacements[2 * k] - before.displacements[2 * k] - (b[k] * dq[0]) / bb)).toBeLessThan(1e-9);
    expect(Math.abs(after.displacements[2 * k + 1] - before.displacements[2 * k + 1] - (b[k] * dq[1]) / bb)).toBeLessThan(1e-9);
  }
  await expect(page.getByTestId('handle-list').locator('tbody tr')).toHaveCount(1);
  await page.getByTestId('undo').click();
  expect((await lattice(page)).displacements).toEqual(before.displacements);
  expect(errors).toEqual([]);
});

test('the fold-free guard holds a long drag at the proven step; pinned points stay; arrows move a held point by 0.01', async ({ page }) => {
  const errors = collectErrors(page);
  const m = await mapping(page);
  const l0 = await lattice(page);
  const at = (l: { base: number[]; displacements: number[] }, u: number, v: number) => bezier44(l.base, l.displacements, u, v);
  const scr = (p: [number, number]) => ({ x: m.ox + p[0] * m.unit, y: m.oy - p[1] * m.unit });

  // Hold a point near a corner and pin it (click, then P).
  const pin = scr(at(l0, 0.2, 0.8));
  await page.mouse.click(pin.x, pin.y);
  await page.keyboard.press('p');
  let st = await page.evaluate(() => window.ffdLab.state());
  const pinned = (st.handles as { u: number; v: number; pinned: boolean }[])[0];
  expect(pinned.pinned).toBe(true);

  // Drag the centre 2 lattice units to the right: the map would fold, the guard stops at the proven step.
  const l1 = await lattice(page);
  const from = scr(at(l1, 0.5, 0.5));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 2 * m.unit, from.y, { steps: 8 });
  await expect(page.getByTestId('guard-state')).toContainText('of the drag: certified fold-free (Bernstein det J)');
  await page.mouse.up();
  st = await page.evaluate(() => window.ffdLab.state());
  const moved = (st.handles as { u: number; v: number }[])[1];
  const l2 = await lattice(page);
  const d = [at(l2, moved.u, moved.v)[0] - at(l1, moved.u, moved.v)[0], at(l2, moved.u, moved.v)[1] - at(l1, moved.u, moved.v)[1]];
  expect(d[0]).toBeGreaterThan(0.2);
  expect(d[0]).toBeLessThan(2);
  expect(Math.abs(d[1])).toBeLessThan(1e-9);
  await expect(page.getByTestId('fold-state')).toContainText('No fold');
  // The pinned point did not move.
  const p1 = at(l1, pinned.u, pinned.v);
  const p2 = at(l2, pinned.u, pinned.v);
  expect(Math.hypot(p2[0] - p1[0], p2[1] - p1[1])).toBeLessThan(1e-9);

  // Keyboard: the held point is focused; ArrowUp moves it by 0.01, Shift+ArrowLeft by 0.1.
  await expect(page.locator('[data-testid="surface-handle"][data-index="1"]')).toBeFocused();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowLeft');
  const l3 = await lattice(page);
  const e = [at(l3, moved.u, moved.v)[0] - at(l2, moved.u, moved.v)[0], at(l3, moved.u, moved.v)[1] - at(l2, moved.u, moved.v)[1]];
  expect(Math.abs(e[0] + 0.1)).toBeLessThan(1e-9);
  expect(Math.abs(e[1] - 0.01)).toBeLessThan(1e-9);
  await expect(page.locator('#announcer')).toContainText('surface point 2');

  // Delete on the last surface point: the focus moves on to the one before it, which becomes the selection.
  const sh = (k: number) => page.locator(`[data-testid="surface-handle"][data-index="${k}"]`);
  await page.keyboard.press('Delete');
  await settle(page);
  await expect(sh(0)).toBeFocused();
  expect((await page.evaluate(() => window.ffdLab.state())).selectedHandles).toEqual([0]);
  await expect(page.locator('#announcer')).toContainText('removed surface point; surface point 1');
  // Surface points belong to Direct mode: in Lattice mode they are neither drawn nor reachable by Tab.
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  await settle(page);
  await expect(page.getByTestId('surface-handle')).toHaveCount(0);
  await page.evaluate(() => window.ffdLab.setMode('direct'));
  await settle(page);
  await expect(page.getByTestId('surface-handle')).toHaveCount(1);
  // Escape on a surface point leaves it for the plot; deleting the only one also lands on the plot.
  await sh(0).focus();
  await page.keyboard.press('Escape');
  await expect(page.locator('#plot')).toBeFocused();
  await sh(0).focus();
  await page.keyboard.press('Delete');
  await expect(page.locator('#plot')).toBeFocused();
  await expect(page.locator('#announcer')).toHaveText('removed surface point; no surface points left');
  expect(errors).toEqual([]);
});

test('folds are reported (det J ≤ 0) and drawn red in the det J layer', async ({ page }) => {
  const scene = await page.evaluate(() => window.ffdLab.scene());
  await expect(page.getByTestId('fold-state')).toContainText('No fold');
  const disp = Array.from({ length: 16 }, () => [0, 0]);
  disp[5] = [8, 0]; // [1;1] pulled far across the patch: the map folds over (det J < 0 at 9 of 169 samples)
  await page.evaluate((s) => window.ffdLab.setScene(s), JSON.stringify({ ...scene, displacements: disp }));
  await expect(page.getByTestId('fold-state')).toContainText('Fold: det J ≤ 0');
  await page.getByRole('button', { name: 'Show det J' }).click();
  await expect(page.getByTestId('heat-legend')).toContainText('det J');
  await settle(page);
  const { red } = await canvasStats(page);
  // Folded samples are dotted red on top (the folded sheet lies under the rest of the surface).
  expect(red).toBeGreaterThan(20);
});

test('without a mouse: the thesis FFD3 input (a surface point and its ΔQ) moves the surface exactly', async ({ page }) => {
  const errors = collectErrors(page);
  const before = await lattice(page);
  await page.getByTestId('direct-x').fill('1.5');
  await page.getByTestId('direct-y').fill('1.5');
  await page.getByTestId('direct-dx').fill('0.3');
  await page.getByTestId('direct-dy').fill('-0.2');
  await page.getByTestId('direct-apply').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('handle-list').locator('tbody tr')).toHaveCount(1);
  const hd = ((await page.evaluate(() => window.ffdLab.state())).handles as { u: number; v: number }[])[0];
  const q0 = bezier44(before.base, before.displacements, hd.u, hd.v);
  expect(Math.hypot(q0[0] - 1.5, q0[1] - 1.5)).toBeLessThan(1e-9);
  const after = await lattice(page);
  const q1 = bezier44(after.base, after.displacements, hd.u, hd.v);
  expect(Math.abs(q1[0] - 1.8)).toBeLessThan(1e-9);
  expect(Math.abs(q1[1] - 1.3)).toBeLessThan(1e-9);
  await expect(page.locator('[data-testid="surface-handle"][data-index="0"]')).toBeFocused();
  await expect(page.locator('[data-testid="surface-handle"][data-index="0"]')).toHaveAttribute('aria-label', /^surface point 1 \(u [\d.]+, v [\d.]+\) at x 1\.80, y 1\.30$/);
  await page.keyboard.press('Control+z');
  expect((await lattice(page)).displacements).toEqual(before.displacements);

  // A point off the surface is refused with a message.
  await page.getByTestId('direct-x').fill('9');
  await page.getByTestId('direct-apply').click();
  await expect(page.getByTestId('direct-form-message')).toContainText('is not on the deformed surface');
  expect(errors).toEqual([]);
});
