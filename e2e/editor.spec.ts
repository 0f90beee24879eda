/**
 * The editor with real input, in both projects (each drag and nudge is drawn by the backend, and no error may
 * appear): a mouse drag of a control point (the model, the handle and the table follow the Bernstein formula),
 * keyboard nudges of 0.01 and 0.1, undo/redo (buttons and keys, one drag = one step), numeric fields, Escape during
 * a drag. The model-level parts (the presets list, the URL state, scene files, the table downloads) are in
 * e2e/editor-behaviour.spec.ts.
 */
import { expect, test } from './fixtures';
import { bezier44, cellNumber, centre, collectErrors, drag, handle, mapping, openReady, settle } from './helpers';

const N = 13; // (4 − 1)·4 + 1 samples per axis at the default density 4

test.beforeEach(async ({ page }) => {
  test.slow(); // real mouse input in many steps; a loaded 2-core machine processes each one slowly
  await openReady(page);
});

test('dragging a control point with the mouse moves the model, the handle and the table as the Bernstein formula says', async ({ page }) => {
  const errors = collectErrors(page);
  const before = await page.evaluate(() => window.ffdLab.lattice());
  const m = await mapping(page);
  expect(m.unit).toBeGreaterThan(30);
  const start = await centre(handle(page, 2, 1));
  expect(Math.abs(start.x - (m.ox + 2 * m.unit))).toBeLessThan(1);
  expect(Math.abs(start.y - (m.oy - 1 * m.unit))).toBeLessThan(1);

  await drag(page, start, 0.5 * m.unit, -0.35 * m.unit, 8);
  await settle(page);

  const after = await page.evaluate(() => window.ffdLab.lattice());
  const k = (2 * 4 + 1) * 2;
  const [dx, dy] = after.displacements.slice(k, k + 2);
  // The drag snaps to the thesis's step 0.01; the pointer moved 0.5 and 0.35 lattice units.
  expect(Math.abs(dx - 0.5)).toBeLessThan(0.011);
  expect(Math.abs(dy - 0.35)).toBeLessThan(0.011);
  expect(Math.abs(dx * 100 - Math.round(dx * 100))).toBeLessThan(1e-9);
  expect(Math.abs(dy * 100 - Math.round(dy * 100))).toBeLessThan(1e-9);
  for (let i = 0; i < after.displacements.length; i++) if (i !== k && i !== k + 1) expect(after.displacements[i]).toBe(before.displacements[i]);

  // The handle sits at base + displacement on screen.
  const moved = await centre(handle(page, 2, 1));
  expect(Math.abs(moved.x - (m.ox + (2 + dx) * m.unit))).toBeLessThan(1);
  expect(Math.abs(moved.y - (m.oy - (1 + dy) * m.unit))).toBeLessThan(1);
  await expect(handle(page, 2, 1)).toHaveAttribute('aria-label', `control point 2,1 at x ${(2 + dx).toFixed(2)}, y ${(1 + dy).toFixed(2)}`);

  // Both sides' surfaces and every table cell follow S(u,v) = Σ B_i(u) B_j(v) (P_ij + ΔP_ij).
  const surfaces = await page.evaluate(() => window.ffdLab.surfaces());
  for (const s of surfaces)
    for (let a = 0; a < N; a++)
      for (let b = 0; b < N; b++) {
        const [x, y] = bezier44(after.base, after.displacements, a / (N - 1), b / (N - 1));
        expect(Math.abs(s![(a * N + b) * 2] - x)).toBeLessThan(1e-9);
        expect(Math.abs(s![(a * N + b) * 2 + 1] - y)).toBeLessThan(1e-9);
      }
  const table = await page.evaluate(() => window.ffdLab.table());
  expect(table).toHaveLength(N);
  for (let a = 0; a < N; a++)
    for (let b = 0; b < N; b++) {
      const [ex, ey] = bezier44(after.base, after.displacements, a / (N - 1), b / (N - 1), 'displacement');
      expect(table[a][b], `cell ${a},${b}`).toBe(`${cellNumber(ex)};${cellNumber(ey)}`);
    }
  // Spot check in the page itself: the cell at u = v = 1/2 (grid 6,6) shows the new displacement.
  const [cx, cy] = bezier44(after.base, after.displacements, 0.5, 0.5, 'displacement');
  await expect(page.getByTestId('displacement-table').locator('tbody tr').nth(6).locator('td').nth(6)).toHaveText(`${cellNumber(cx)};${cellNumber(cy)}`);

  // One drag is one undo step.
  await page.getByTestId('undo').click();
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements).toEqual(before.displacements);
  await page.getByTestId('redo').click();
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements).toEqual(after.displacements);
  expect(errors).toEqual([]);
});

test('keyboard: Tab reaches the points, arrows nudge by 0.01, Shift by 0.1, undo/redo by buttons and keys', async ({ page }) => {
  const errors = collectErrors(page);
  const disp = async () => {
    const l = await page.evaluate(() => window.ffdLab.lattice());
    return l.displacements.slice(10, 12); // [1;1]
  };
  await handle(page, 1, 0).focus();
  await page.keyboard.press('Tab');
  await expect(handle(page, 1, 1)).toBeFocused();
  await expect(page.locator('.point-title')).toHaveText('Control point [1;1]');

  await page.keyboard.press('ArrowRight');
  expect(await disp()).toEqual([0.31, 0.4]);
  await page.keyboard.press('Shift+ArrowUp');
  expect(await disp()).toEqual([0.31, 0.5]);
  await page.keyboard.press('ArrowDown');
  expect(await disp()).toEqual([0.31, 0.49]);
  await expect(handle(page, 1, 1)).toHaveAttribute('aria-label', 'control point 1,1 at x 1.31, y 1.49');
  await expect(page.locator('#announcer')).toHaveText('control point 1,1 at x 1.31, y 1.49');

  await page.getByTestId('undo').click();
  expect(await disp()).toEqual([0.31, 0.5]);
  await handle(page, 1, 1).focus();
  await page.keyboard.press('Control+z');
  expect(await disp()).toEqual([0.31, 0.4]);
  await page.keyboard.press('Control+z');
  expect(await disp()).toEqual([0.3, 0.4]);
  // An undo replaces the lattice object; the drawn frame keeps the circles, so the focus stays on the point.
  await settle(page);
  await expect(handle(page, 1, 1)).toBeFocused();
  await expect(page.getByTestId('undo')).toBeDisabled();
  await page.getByTestId('redo').click();
  expect(await disp()).toEqual([0.31, 0.4]);
  await page.keyboard.press('Control+Shift+z');
  expect(await disp()).toEqual([0.31, 0.5]);

  // Enter opens the numeric entry; a typed displacement is one undo step; Escape returns to the point.
  await handle(page, 1, 1).focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('entry-dx')).toBeFocused();
  await page.keyboard.type('0.9');
  await page.keyboard.press('Enter');
  expect(await disp()).toEqual([0.9, 0.5]);
  await page.getByTestId('entry-y').fill('1.6');
  await page.getByTestId('entry-y').press('Enter');
  expect(await disp()).toEqual([0.9, 0.6]);
  await page.getByTestId('entry-y').press('Escape');
  await expect(handle(page, 1, 1)).toBeFocused();
  await page.keyboard.press('Delete');
  expect(await disp()).toEqual([0, 0]);
  await page.getByTestId('undo').click();
  expect(await disp()).toEqual([0.9, 0.6]);

  // Enter in the same task as the focus that selects the point, before any frame has drawn, still opens the
  // entry of that point (the fields were enabled only on the next frame, so a fast Enter left focus on the point).
  await handle(page, 1, 1).focus();
  await page.keyboard.press('Escape');
  await expect(page.locator('.point-title')).toHaveText('No point selected: click one, or Tab to it.');
  // Escape leaves the point for the plot itself, so the next Tab enters the lattice again (not <body>).
  await expect(page.locator('#plot')).toBeFocused();
  const focused = await page.evaluate(() => {
    const c = document.querySelector<SVGCircleElement>('[data-testid="control-point"][data-index="2,2"]')!;
    c.focus();
    c.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true, cancelable: true }));
    return (document.activeElement as HTMLElement | null)?.dataset.testid ?? null;
  });
  expect(focused).toBe('entry-dx');
  await expect(page.locator('.point-title')).toHaveText('Control point [2;2]');
  expect(errors).toEqual([]);
});

test('numeric fields: refused text is named with the rule and kept; Escape restores; arrows step; undo updates the field', async ({ page }) => {
  const errors = collectErrors(page);
  const disp = async () => (await page.evaluate(() => window.ffdLab.lattice())).displacements.slice(10, 12); // [1;1]
  await handle(page, 1, 1).focus();
  await page.keyboard.press('Enter');
  const dx = page.getByTestId('entry-dx');
  await expect(dx).toBeFocused();
  for (const [typed, rule] of [
    ['abc', 'Δx must be a number such as 0.25, -1.5 or 2e-3 (got "abc")'],
    ['1e999', 'Δx must be a finite number, within ±1.8e308 (got "1e999")'],
    ['2e6', 'Δx must be a number from -1000000 to 1000000 (got 2000000)'],
  ]) {
    await dx.fill(typed);
    await dx.press('Enter');
    await expect(dx).toHaveValue(typed); // the user's text is kept to fix
    await expect(dx).toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByRole('alert').filter({ hasText: rule })).toBeVisible();
    expect(await disp()).toEqual([0.3, 0.4]);
  }
  await dx.press('Escape'); // gives the text up and returns to the point
  await expect(dx).toHaveValue('0.3');
  await expect(dx).not.toHaveAttribute('aria-invalid', 'true');
  await expect(handle(page, 1, 1)).toBeFocused();

  // A decimal comma and the page's own minus sign are read; arrows step by 0.01 (Shift 0.1), each one undo step.
  await page.keyboard.press('Enter');
  await dx.fill('−0,25');
  await dx.press('Enter');
  expect(await disp()).toEqual([-0.25, 0.4]);
  await dx.press('ArrowUp');
  expect(await disp()).toEqual([-0.24, 0.4]);
  await dx.press('Shift+ArrowDown');
  expect(await disp()).toEqual([-0.34, 0.4]);
  // Ctrl+Z in a committed field undoes the model, and the field follows.
  await dx.press('Control+z');
  expect(await disp()).toEqual([-0.24, 0.4]);
  await settle(page);
  await expect(dx).toHaveValue('-0.24');
  await expect(dx).toBeFocused();
  // Refused text belongs to its point: selecting another point drops it (it can never be applied there).
  await dx.fill('abc');
  await dx.press('Enter');
  await expect(dx).toHaveAttribute('aria-invalid', 'true');
  await handle(page, 2, 2).focus();
  await settle(page);
  await expect(dx).toHaveValue('0');
  await expect(dx).not.toHaveAttribute('aria-invalid', 'true');
  await expect(page.getByRole('alert').filter({ hasText: 'Δx must' })).toHaveCount(0);

  // Density: the rule is the field's (Compare mode: a whole number from 1 to 10); the view is kept.
  const density = page.getByTestId('density');
  await density.fill('11');
  await density.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Density h must be a whole number from 1 to 10 (got 11)' })).toBeVisible();
  expect((await page.evaluate(() => window.ffdLab.state())).density).toBe(4);
  await density.fill('3');
  await density.press('Enter');
  expect((await page.evaluate(() => window.ffdLab.state())).density).toBe(3);
  await expect(page.getByRole('alert').filter({ hasText: 'Density h' })).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('Escape during a drag puts the point back; overlapping handles are reachable by pressing again', async ({ page }) => {
  const m = await mapping(page);
  const p = await centre(handle(page, 2, 2));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 40, p.y - 30, { steps: 4 });
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements.slice(20, 22)).not.toEqual([0, 0]);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements.slice(20, 22)).toEqual([0, 0]);
  await expect(page.getByTestId('undo')).toBeDisabled();

  // Put [2;2] exactly onto [2;1]: a second press on the same spot picks the point underneath.
  await handle(page, 2, 2).focus();
  await page.getByTestId('entry-y').fill('1');
  await page.getByTestId('entry-y').press('Enter');
  await settle(page);
  const spot = { x: m.ox + 2 * m.unit, y: m.oy - 1 * m.unit };
  await page.mouse.click(spot.x, spot.y);
  const first = await page.evaluate(() => window.ffdLab.state().selected);
  await page.mouse.click(spot.x, spot.y);
  const second = await page.evaluate(() => window.ffdLab.state().selected);
  expect(new Set([first, second])).toEqual(new Set([2 * 4 + 1, 2 * 4 + 2]));
});
