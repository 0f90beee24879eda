/**
 * Other FFD tools' lattice files on the page (issue 17): a PyGeM .prm opened by the Files panel's picker shows its
 * lattice in the 3D tab; an SU2 mesh with two boxes dropped on the page lists them and opens the chosen one; a 2D
 * SU2 box opens in the editor; a bad file is refused with its line. Backend-independent: runs in one project.
 */
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { readPrm, readSu2, sceneToObject } from '../src/core';
import { expect, test } from './fixtures';
import { collectErrors, openReady } from './helpers';

const FIXTURES = 'tests/fixtures/lattice-files/';
const fixture = (name: string) => readFileSync(FIXTURES + name, 'utf8');
type Section = { id: string | null; size?: number[]; basis?: string; scene?: () => string };

async function section(page: Page): Promise<{ id: string | null; size: number[]; basis: string; scene: Record<string, unknown> }> {
  await page.waitForFunction(() => (window.ffdLab as unknown as { section(): Section }).section().id === '3d');
  return page.evaluate(() => {
    const s = (window.ffdLab as unknown as { section(): Section & { scene(): string } }).section();
    return { id: s.id, size: s.size!, basis: s.basis!, scene: JSON.parse(s.scene()) };
  });
}

async function drop(page: Page, name: string, text: string): Promise<void> {
  await page.evaluate(
    async ([n, t]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([t], n, { type: '' }));
      document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    [name, text],
  );
}

test.beforeEach(async ({ page }) => openReady(page));

test('a PyGeM .prm from the file picker opens in the 3D tab with its rotated box and displacements', async ({ page }) => {
  const errors = collectErrors(page);
  await page.getByTestId('scene-file').setInputFiles({ name: 'rotated.prm', mimeType: 'text/plain', buffer: Buffer.from(fixture('rotated.prm')) });
  const s = await section(page);
  expect([s.size, s.basis]).toEqual([[3, 2, 2], 'bernstein']);
  const want = sceneToObject(readPrm(fixture('rotated.prm'), 'rotated.prm')[0].lattice);
  expect(s.scene.frame).toEqual(want.frame);
  expect(s.scene.displacements).toEqual(want.displacements);
  await expect(page.getByTestId('section-3d')).toBeVisible();
  expect(errors).toEqual([]);
});

test('an SU2 mesh with two boxes dropped on the page lists them and opens the chosen one; a 2D box opens in the editor', async ({ page }) => {
  const errors = collectErrors(page);
  await drop(page, 'two-boxes.su2', fixture('two-boxes.su2'));
  const wing = await section(page);
  expect([wing.size, wing.basis]).toEqual([[3, 2, 2], 'bernstein']);
  expect(wing.scene.points).toEqual(sceneToObject(readSu2(fixture('two-boxes.su2'), 'x')[0].lattice).points);

  await page.getByTestId('mode-lattice').click();
  const blocks = page.getByTestId('lattice-block');
  await expect(blocks).toBeVisible();
  await expect(blocks.locator('option')).toHaveText(['1: WING — 3D 3×2×2 bernstein', '2: TAIL — 3D 4×3×2 bspline']);
  await blocks.selectOption('1');
  const tail = await section(page);
  expect([tail.size, tail.basis]).toEqual([[4, 3, 2], 'bspline']);

  await page.getByTestId('mode-lattice').click();
  await page.getByTestId('scene-file').setInputFiles({ name: 'airfoil-2d.su2', mimeType: 'text/plain', buffer: Buffer.from(fixture('airfoil-2d.su2')) });
  await expect.poll(async () => (await page.evaluate(() => window.ffdLab.lattice())).size).toEqual([3, 2]);
  expect((await page.evaluate(() => window.ffdLab.scene())).name).toBe('MAIN_BOX');
  await expect(page.getByTestId('lattice-blocks')).toBeHidden();
  expect(errors).toEqual([]);
});

test('a bad lattice file is refused with its file, line and rule, and the scene is kept', async ({ page }) => {
  const errors = collectErrors(page);
  const before = await page.evaluate(() => window.ffdLab.scene());
  await page.getByTestId('scene-file').setInputFiles({ name: 'bad-index.prm', mimeType: 'text/plain', buffer: Buffer.from(fixture('bad-index.prm')) });
  const msg = page.getByTestId('file-message');
  await expect(msg).toContainText('bad-index.prm was not opened: bad-index.prm line 17 ("5   0   0   0.1") index i must be from 0 to 2');
  await expect(msg).toContainText('The current scene is kept');
  await drop(page, 'missing-corner.su2', fixture('missing-corner.su2'));
  await expect(msg).toContainText('missing-corner.su2 line 19 ("FFD_CONTROL_POINTS= 0") must be corner 8 of 8 of box "BOX"');
  expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(before);
  expect(await page.evaluate(() => (window.ffdLab as unknown as { section(): Section }).section().id)).toBeNull();
  expect(errors).toEqual([]);
});
