/**
 * Editor behaviour the page owes a lecturer: a resize keeps what still exists and says what it dropped, Compare
 * never dead-ends, a guarded Direct drag keeps the cursor's direction, indicators follow the scene, refusals go
 * with the value they refused, messages fit their field; the thesis figures list by keyboard, the URL state
 * surviving a reload and a fresh tab, refused bad scene files, and the LaTeX/CSV downloads of the table. The model
 * (f64 on the CPU), the URL and the files are the same in both projects: this runs in the webgpu project only.
 */
import { readFile } from 'node:fs/promises';
import { expect, test } from './fixtures';
import { bezier44, collectErrors, handle, openReady, settle } from './helpers';

test.beforeEach(async ({ page }) => {
  test.slow(); // the machine has 2 shared cores
  await openReady(page);
});

test('a lattice resize keeps the displacements of the points that still exist and names the dropped ones', async ({ page }) => {
  const errors = collectErrors(page);
  await page.evaluate(() => {
    window.ffdLab.preset('fig-3-4'); // [1;1] moved by (0.3, 0.4), [2;2] by (0.1, -0.2)
    window.ffdLab.setMode('lattice');
  });
  await settle(page);
  const sizeU = page.getByTestId('size-u');
  await sizeU.fill('6');
  await sizeU.press('Enter');
  await expect(page.getByTestId('resize-note')).toHaveText('Size 6×4: kept 2 displacements, dropped none');
  let l = await page.evaluate(() => window.ffdLab.lattice());
  expect(l.size).toEqual([6, 4]);
  const k = (i: number, j: number) => 2 * (i * l.size[1] + j);
  expect([l.displacements[k(1, 1)], l.displacements[k(1, 1) + 1]]).toEqual([0.3, 0.4]);
  await sizeU.fill('2');
  await sizeU.press('Enter');
  await expect(page.getByTestId('resize-note')).toHaveText('Size 2×4: kept 1 displacement, dropped 1 (point [2;2]); Undo brings them back');
  const sizeV = page.getByTestId('size-v');
  await sizeV.fill('2');
  await sizeV.press('Enter');
  await expect(page.getByTestId('resize-note')).toHaveText('Size 2×2: kept 1 displacement, dropped none');
  l = await page.evaluate(() => window.ffdLab.lattice());
  expect(l.displacements).toEqual([0, 0, 0, 0, 0, 0, 0.3, 0.4]);
  // Undo brings the old size back; the note about a resize that is no longer the scene goes.
  await page.keyboard.press('Control+z');
  await settle(page);
  expect((await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([2, 4]);
  await expect(page.getByTestId('resize-note')).toBeHidden();
  expect(errors).toEqual([]);
});

test('Compare after a resize: the Bernstein side reads the lattice as one Bézier patch and says so', async ({ page }) => {
  const errors = collectErrors(page);
  await page.evaluate(() => {
    window.ffdLab.preset('fig-3-4');
    window.ffdLab.setMode('lattice');
  });
  await settle(page);
  await page.getByTestId('size-u').fill('6');
  await page.getByTestId('size-u').press('Enter');
  await page.getByTestId('mode-compare').click();
  await settle(page);
  await expect(page.getByTestId('scheme-right')).toHaveValue('bernstein');
  await expect(page.locator('.pane-message:visible')).toHaveCount(0);
  await expect(page.locator('.pane').nth(1)).toContainText('Bernstein as a Bézier lattice of degree 5×3');
  const surfaces = await page.evaluate(() => window.ffdLab.surfaces());
  expect(surfaces[1]).not.toBeNull();
  expect(surfaces[1]!.every(Number.isFinite)).toBe(true);
  expect(errors).toEqual([]);
});

test("a guarded Direct move that would fold stops at the proven step and keeps the cursor's direction: (2, 1.5) moves the point by s·(2, 1.5)", async ({ page }) => {
  const errors = collectErrors(page);
  await page.getByTestId('mode-direct').click();
  await settle(page);
  await expect(page.getByTestId('guard')).toBeChecked();
  await expect(page.getByTestId('guard-state')).toContainText("shortened as a whole so it keeps the cursor's direction");
  const before = await page.evaluate(() => window.ffdLab.lattice());
  const q = bezier44(before.base, before.displacements, 0.5, 0.5);
  for (const [id, v] of [['direct-x', q[0]], ['direct-y', q[1]], ['direct-dx', 2], ['direct-dy', 1.5]] as const) {
    await page.getByTestId(id).fill(String(v));
    await page.getByTestId(id).press('Tab');
  }
  await page.getByTestId('direct-apply').click();
  await settle(page);
  const hd = ((await page.evaluate(() => window.ffdLab.state())).handles as { u: number; v: number }[])[0];
  const after = await page.evaluate(() => window.ffdLab.lattice());
  const q0 = bezier44(before.base, before.displacements, hd.u, hd.v);
  const q1 = bezier44(after.base, after.displacements, hd.u, hd.v);
  const s = (q1[0] - q0[0]) / 2;
  expect(s).toBeGreaterThan(0.2);
  expect(s).toBeLessThan(1);
  expect(Math.abs(q1[1] - q0[1] - 1.5 * s)).toBeLessThan(1e-9);
  await expect(page.getByTestId('fold-state')).toContainText('No fold');
  expect(errors).toEqual([]);
});

test('a loaded figure reads "(edited)" in the status line, the figure list and the caption after an edit; Undo drops it', async ({ page }) => {
  const errors = collectErrors(page);
  const presets = page.getByTestId('presets');
  await presets.selectOption('fig-3-4');
  await settle(page);
  const status = page.locator('.status-message');
  const option = presets.locator('option[value="fig-3-4"]');
  await expect(status).toHaveText('Loaded Fig. 3.4 — plus [2;2] by (0.1, −0.2).');
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  await page.getByTestId('size-u').fill('5');
  await page.getByTestId('size-u').press('Enter');
  await expect(status).toHaveText('Fig. 3.4 — plus [2;2] by (0.1, −0.2) (edited).');
  await expect(option).toHaveText('Fig. 3.4 — plus [2;2] by (0.1, −0.2) (edited)');
  await expect(page.locator('#caption')).toContainText('Fig. 3.4 — plus [2;2] by (0.1, −0.2) (edited).');
  await page.getByTestId('undo').click();
  await expect(status).toHaveText('Loaded Fig. 3.4 — plus [2;2] by (0.1, −0.2).');
  await expect(option).toHaveText('Fig. 3.4 — plus [2;2] by (0.1, −0.2)');
  expect(errors).toEqual([]);
});

test('a refusal goes with the value it refused: after Undo, and the density field never disagrees with its slider', async ({ page }) => {
  const errors = collectErrors(page);
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  const sizeV = page.getByTestId('size-v');
  await sizeV.fill('5');
  await sizeV.press('Enter');
  await sizeV.fill('65');
  await sizeV.press('Enter');
  const refusal = page.getByRole('alert').filter({ hasText: 'Size v must be a whole number from 2 to 64 (got 65)' });
  await expect(refusal).toBeVisible();
  await expect(sizeV).toHaveValue('65');
  // Undo restores size v = 4: the refusal of 65 (made against 5) is gone with it.
  await page.getByTestId('undo').click();
  await settle(page);
  await expect(sizeV).toHaveValue('4');
  await expect(sizeV).not.toHaveAttribute('aria-invalid', 'true');
  await expect(refusal).toBeHidden();

  await page.getByTestId('mode-compare').click();
  const density = page.getByTestId('density');
  const slider = page.getByRole('slider', { name: 'density h' });
  await density.fill('10');
  await density.press('Enter');
  await density.fill('11');
  await density.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Density h must be a whole number from 1 to 10 (got 11); it stays 10' })).toBeVisible();
  await expect(density).toHaveValue('10');
  await expect(slider).toHaveValue('10');
  // Another value (from the slider) makes the refusal of 11 moot.
  await slider.fill('7');
  await settle(page);
  await expect(density).toHaveValue('7');
  await expect(page.getByRole('alert').filter({ hasText: 'got 11' })).toBeHidden();
  expect(errors).toEqual([]);
});

test('messages give examples that fit the field; custom knots are prefilled short and exact', async ({ page }) => {
  const errors = collectErrors(page);
  await page.evaluate(() => window.ffdLab.setMode('lattice'));
  const sizeU = page.getByTestId('size-u');
  await sizeU.fill('abc');
  await sizeU.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: 'Size u must be' })).toHaveText('Size u must be a whole number such as 4 (got "abc")');
  await sizeU.press('Escape');
  await sizeU.fill('7');
  await sizeU.press('Enter');
  await page.getByTestId('degree-u').fill('2');
  await page.getByTestId('degree-u').press('Enter');
  await settle(page);
  await page.getByTestId('knots').selectOption('explicit');
  const text = await page.getByTestId('knots-u').inputValue();
  expect(text).toBe('0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1');
  await page.getByTestId('knots').selectOption('clamped');
  await sizeU.fill('8');
  await sizeU.press('Enter');
  await settle(page);
  await page.getByTestId('knots').selectOption('explicit');
  expect(await page.getByTestId('knots-u').inputValue()).toBe('0, 0, 0, 1/6, 1/3, 0.5, 2/3, 5/6, 1, 1, 1');
  // Read as fractions, the text is the lattice's knot vector exactly.
  const read = (await page.getByTestId('knots-u').inputValue()).split(', ').map((t) => (t.includes('/') ? Number(t.split('/')[0]) / Number(t.split('/')[1]) : Number(t)));
  expect(read).toEqual((await page.evaluate(() => window.ffdLab.lattice())).knots[0]);
  expect(errors).toEqual([]);
});

test('the thesis figures list steps through the presets with the arrow keys', async ({ page }) => {
  const presets = page.getByTestId('presets');
  await presets.focus();
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('#caption')).toContainText('thesis fig. 3.2');
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('#caption')).toContainText('thesis fig. 3.3');
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('#caption')).toContainText('thesis fig. 3.4');
  expect((await page.evaluate(() => window.ffdLab.lattice())).displacements.slice(20, 22)).toEqual([0.1, -0.2]); // [2;2]
  await expect(presets).toBeFocused();
});

test('the URL holds the scene: a reload and a fresh tab reproduce it exactly', async ({ page, context }) => {
  await handle(page, 0, 3).focus();
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('ArrowDown');
  await page.getByTestId('mode-compare').focus();
  await page.getByTestId('density').fill('7');
  await page.getByTestId('density').press('Enter');
  const hash = await page.evaluate(() => window.ffdLab.url());
  expect(hash).toMatch(/^#s=1\.[A-Za-z0-9_-]+&lang=en$/);
  const scene = await page.evaluate(() => window.ffdLab.scene());

  await page.reload();
  await page.evaluate(() => window.ffdLab.ready);
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(scene);
  expect((await page.evaluate(() => window.ffdLab.state())).density).toBe(7);
  expect(await page.evaluate(() => window.ffdLab.counts())).toEqual([22, 22]);

  const other = await context.newPage();
  await other.goto('/' + hash);
  await other.evaluate(() => window.ffdLab.ready);
  expect(await other.evaluate(() => window.ffdLab.scene())).toEqual(scene);
  const l = await other.evaluate(() => window.ffdLab.lattice());
  expect(l.displacements.slice(6, 8)).toEqual([0.1, -0.01]);
  await other.close();

  // A corrupted link is refused with a message; the page shows the default scene.
  const bad = await context.newPage();
  const errors = collectErrors(bad);
  await bad.goto('/#s=1.AAAA');
  await bad.evaluate(() => window.ffdLab.ready);
  await expect(bad.locator('#status')).toContainText("The link's scene could not be read");
  expect((await bad.evaluate(() => window.ffdLab.lattice())).size).toEqual([4, 4]);
  expect(errors).toEqual([]);
  await bad.close();
});

test('a bad scene file is refused with the field it fails on, and the scene is kept; a good one opens (picker and drop)', async ({ page }) => {
  const errors = collectErrors(page);
  const before = await page.evaluate(() => window.ffdLab.scene());
  const input = page.getByTestId('scene-file');
  await input.setInputFiles({
    name: 'broken.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 1] })),
  });
  const msg = page.getByTestId('file-message');
  await expect(msg).toBeVisible();
  await expect(msg).toContainText('broken.json was not opened');
  await expect(msg).toContainText('scene.size[v]');
  await expect(msg).toContainText('The current scene is kept');
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(before);

  await input.setInputFiles({ name: 'text.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "ffd-lab-scene", ') });
  await expect(msg).toContainText('must be valid JSON');
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(before);

  const good = {
    format: 'ffd-lab-scene',
    version: 1,
    dim: 2,
    size: [5, 4],
    degree: [2, 3],
    basis: 'bspline',
    knots: 'clamped',
    name: 'dropped',
  };
  await page.evaluate(async (text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'dropped.json', { type: 'application/json' }));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, JSON.stringify(good));
  await expect.poll(async () => (await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([5, 4]);
  await expect(msg).toBeHidden();
  expect((await page.evaluate(() => window.ffdLab.lattice())).degree).toEqual([2, 3]);
  await expect(page.getByTestId('control-point')).toHaveCount(20);
  await page.getByTestId('undo').click();
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(before);
  expect(errors).toEqual([]);
});

test('export-latex and export-csv download the table of the thesis (table 3.1/3.2 preset)', async ({ page }) => {
  await page.getByTestId('presets').selectOption('table-3-1');
  await settle(page);
  // Thesis table 3.1 with the tie cell (row 4, column 3) printed 0.08;0.05 for every method (docs/thesis.md#the-tie-cell).
  const thesis = [
    '0;0 0;0 0;0 0;0 0;0 0;0 0;0',
    '0;0 0.11;0.07 0.14;0.09 0.12;0.08 0.07;0.05 0.02;0.01 0;0',
    '0;0 0.14;0.09 0.18;0.12 0.15;0.1 0.09;0.06 0.03;0.02 0;0',
    '0;0 0.12;0.08 0.15;0.1 0.13;0.08 0.08;0.05 0.02;0.02 0;0',
    '0;0 0.07;0.05 0.09;0.06 0.08;0.05 0.04;0.03 0.01;0.01 0;0',
    '0;0 0.02;0.01 0.03;0.02 0.02;0.02 0.01;0.01 0;0 0;0',
    '0;0 0;0 0;0 0;0 0;0 0;0 0;0',
  ];
  expect((await page.evaluate(() => window.ffdLab.table())).map((r) => r.join(' '))).toEqual(thesis);
  await expect(page.locator('.table-tools .hint')).toHaveText('Both methods print the same 49 cells.');

  const [latex] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-latex').click()]);
  expect(latex.suggestedFilename()).toMatch(/\.tex$/);
  const tex = await readFile((await latex.path())!, 'utf8');
  expect(tex).toContain('\\begin{equation*}');
  expect(tex).toContain('\\begin{array}{ccccccc}');
  const rows = tex.split('\n').filter((l) => l.includes(' & '));
  expect(rows.map((r) => r.replace(/ \\\\$/, '').split(' & ').join(' '))).toEqual(thesis);

  await page.getByTestId('decimal').selectOption(',');
  const [latexComma] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-latex').click()]);
  expect(await readFile((await latexComma.path())!, 'utf8')).toContain('0{,}11;0{,}07');

  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
  expect(csv.suggestedFilename()).toMatch(/\.csv$/);
  const lines = (await readFile((await csv.path())!, 'utf8')).trim().split('\n');
  expect(lines[0]).toBe('a,b,u,v,x,y,dx,dy');
  expect(lines).toHaveLength(1 + 49);
  const cell = lines.find((l) => l.startsWith('4,3,'))!.split(',').map(Number);
  // u = 2/3, v = 1/2: ΔS = 0.9·B1(2/3)·B1(1/2) = 0.075 and 0.6·… = 0.05 (B1(t) = 3t(1−t)²).
  expect(Math.abs(cell[6] - 0.075)).toBeLessThan(1e-12);
  expect(Math.abs(cell[7] - 0.05)).toBeLessThan(1e-12);
  expect(Math.abs(cell[4] - (4 / 6) * 3 - 0.075)).toBeLessThan(1e-12);
});
