/**
 * The 3D mode (issue 8) in both projects: WebGPU (mesh mapped by the point-mapping shader, drawn by WebGPU) and the
 * CPU fallback (Canvas2D). Real mouse drags of a lattice handle and of the surface; the page's deformed mesh is
 * compared with the core's deformMesh in Node; exports are parsed back; the URL state restores the scene.
 */
import type { Page } from '@playwright/test';
import { deformMesh, formatFixed, meshBounds, parseObj, parseScene, parseStl, serializeObj, type Mesh } from '../src/core';
import { builtinMesh, type BuiltinModel } from '../src/ui/three-d/models';
import { expect, test } from './fixtures';

// Each test drags, deforms and reads back several meshes on SwiftShader: give it more than the default 30 s.
test.describe.configure({ timeout: 90_000 });

/** The page with the 3D section open; FFD_3D_PAGE overrides it (a development harness). */
const PAGE = process.env.FFD_3D_PAGE ?? '/';

type Auto = {
  model: string; vertices: number; triangles: number; bounds: number[]; size: number[]; selected: number[];
  backend: string; renderer: string; bound: { applicable: boolean; bound: number | null; max: number; holds: boolean | null };
  detJ: { min: number; folded: number };
};

function errorsOf(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' && !/favicon|Failed to load resource/.test(m.text())) errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

async function open(page: Page, state?: string): Promise<void> {
  await page.goto(`${PAGE}#view=3d${state ? `&t=${encodeURIComponent(state)}` : ''}`);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.getByTestId('section-3d')).toBeVisible();
  await settled(page);
}

async function settled(page: Page): Promise<Auto> {
  await page.waitForFunction(() => {
    const s = (window.ffdLab as unknown as { section(): Record<string, unknown> | null }).section();
    return !!s && s.backend !== 'pending';
  });
  await page.evaluate(() => (window.ffdLab as unknown as { section(): { settled(): Promise<void> } }).section().settled());
  return page.evaluate(() => {
    const s = (window.ffdLab as unknown as { section(): Record<string, unknown> }).section();
    return Object.fromEntries(Object.entries(s).filter(([, v]) => typeof v !== 'function')) as unknown as Auto;
  });
}

const call = <T>(page: Page, name: string, ...args: unknown[]): Promise<T> =>
  page.evaluate(([n, a]) => ((window.ffdLab as unknown as { section(): Record<string, (...x: unknown[]) => unknown> }).section()[n as string](...(a as unknown[])) as T), [name, args] as const);

function extent(b: ArrayLike<number>): number {
  return Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let e = 0;
  for (let i = 0; i < a.length; i++) e = Math.max(e, Math.abs(a[i] - b[i]));
  return e;
}

/** Page positions vs the core's f64 deformMesh of the page's own scene: within 1e-5 of the extent. */
async function expectCoreParity(page: Page, model: BuiltinModel | Mesh): Promise<void> {
  const mesh = typeof model === 'string' ? builtinMesh(model) : model;
  await settled(page);
  const lattice = parseScene(await call<string>(page, 'scene')).lattice;
  const ref = deformMesh(lattice, mesh).mesh.positions;
  const got = await call<number[]>(page, 'positions');
  expect(maxDiff(got, ref)).toBeLessThanOrEqual(1e-5 * extent(meshBounds(ref)));
}

async function dragHandle(page: Page, index: number, dx: number, dy: number, key?: string): Promise<void> {
  const [x, y] = await call<[number, number]>(page, 'handle', index);
  await page.mouse.move(x, y);
  if (key) await page.keyboard.down(key);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
  if (key) await page.keyboard.up(key);
}

test('3D mode: backend, undeformed identity, a real drag of a lattice point changes the mesh like the core', async ({ page, webgpu }, info) => {
  const errors = errorsOf(page);
  await open(page);
  let a = await settled(page);
  expect(a.model).toBe('sphere');
  expect(a.size).toEqual([4, 4, 4]);
  expect(a.backend).toBe(webgpu ? 'webgpu' : 'cpu');
  expect(a.renderer).toBe(webgpu ? 'webgpu' : 'canvas2d');
  expect(await page.getByTestId('control-point-3d').count()).toBe(64);
  // The status line keeps the backend but not the 2D editor's frame time and grid, which are not on screen.
  await expect(page.getByTestId('backend')).toHaveText(webgpu ? 'webgpu' : 'cpu');
  await expect(page.getByTestId('frame-time')).toBeHidden();

  const sphere = builtinMesh('sphere');
  expect(maxDiff(await call<number[]>(page, 'positions'), sphere.positions)).toBeLessThanOrEqual(1e-5 * 2);
  const before = a.bounds;
  await page.screenshot({ path: info.outputPath('3d-start.png') });

  // Corner (3,3,3) is handle 63; the drag moves it in the view plane.
  await dragHandle(page, 63, 70, -50);
  a = await settled(page);
  expect(a.selected).toEqual([63]);
  expect(maxDiff(a.bounds, before)).toBeGreaterThan(1e-3);
  const scene = parseScene(await call<string>(page, 'scene')).lattice;
  expect(Math.hypot(...scene.displacements.subarray(189, 192))).toBeGreaterThan(0.1);
  await expectCoreParity(page, 'sphere');
  await page.getByTestId('3d-wireframe').check();
  await settled(page);
  await page.screenshot({ path: info.outputPath('3d-dragged.png') });
  expect(errors).toEqual([]);
});

test('3D mode: Z held constrains the drag to z; several points move together; undo, redo, numbers, nudge', async ({ page }) => {
  await open(page);
  await dragHandle(page, 21, 40, -60, 'z');
  let l = parseScene(await call<string>(page, 'scene')).lattice;
  const d = Array.from(l.displacements.subarray(63, 66));
  expect(d[0]).toBe(0);
  expect(d[1]).toBe(0);
  expect(Math.abs(d[2])).toBeGreaterThan(0.05);

  const [x, y] = await call<[number, number]>(page, 'handle', 42);
  await page.keyboard.down('Shift');
  await page.mouse.click(x, y);
  await page.keyboard.up('Shift');
  expect((await settled(page)).selected).toEqual([21, 42]);
  await dragHandle(page, 42, -40, 30);
  l = parseScene(await call<string>(page, 'scene')).lattice;
  const a21 = Array.from(l.displacements.subarray(63, 66)).map((v, c) => v - d[c]);
  const a42 = Array.from(l.displacements.subarray(126, 129));
  for (let c = 0; c < 3; c++) expect(a21[c]).toBeCloseTo(a42[c], 12);
  expect(Math.hypot(...a42)).toBeGreaterThan(0.05);

  await page.getByTestId('3d-undo').click();
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(Array.from(l.displacements.subarray(126, 129))).toEqual([0, 0, 0]);
  await page.getByTestId('3d-redo').click();
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(Math.hypot(...l.displacements.subarray(126, 129))).toBeGreaterThan(0.05);

  await page.mouse.click(...(await call<[number, number]>(page, 'handle', 0)));
  await page.getByTestId('3d-coord-x').fill('-2');
  await page.getByTestId('3d-coord-x').press('Enter');
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.base[0] + l.displacements[0]).toBe(-2);
  await page.getByTestId('3d-view').focus();
  await page.keyboard.press('PageUp');
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.displacements[2]).toBeCloseTo(0.024, 12);
  await expectCoreParity(page, 'sphere');
});

test('3D mode without a mouse: Tab walks the control points i,j,k with spoken labels; arrows nudge; Enter and Escape', async ({ page }) => {
  const errors = errorsOf(page);
  await open(page);
  const point = (i: number, j: number, k: number) => page.locator(`[data-testid="control-point-3d"][data-index="${i},${j},${k}"]`);
  /** The label the page must give point a (4×4×4: a = (i·4 + j)·4 + k), from its scene. */
  const label = async (a: number, name: string) => {
    const l = parseScene(await call<string>(page, 'scene')).lattice;
    const c = [0, 1, 2].map((d) => formatFixed(l.base[3 * a + d] + l.displacements[3 * a + d], 3));
    return `control point ${name} at x ${c[0]}, y ${c[1]}, z ${c[2]}`;
  };
  await page.getByTestId('3d-view').focus();
  await page.keyboard.press('Tab');
  await expect(point(0, 0, 0)).toBeFocused();
  await expect(point(0, 0, 0)).toHaveAttribute('role', 'button');
  await expect(point(0, 0, 0)).toHaveAttribute('aria-label', await label(0, '0,0,0'));
  expect((await settled(page)).selected).toEqual([0]);
  await page.keyboard.press('Tab');
  await expect(point(0, 0, 1)).toBeFocused();
  expect((await settled(page)).selected).toEqual([1]);

  // ArrowRight moves x by 1 % of the frame's largest axis (0.024 for the sphere's frame), PageUp moves z.
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('PageUp');
  let l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.displacements[3]).toBeCloseTo(0.024, 12);
  expect(l.displacements[4]).toBe(0);
  expect(l.displacements[5]).toBeCloseTo(0.024, 12);
  const moved = await label(1, '0,0,1');
  await expect(point(0, 0, 1)).toHaveAttribute('aria-label', moved);
  await expect(page.locator('#announcer')).toHaveText(moved);
  // The dots are re-sorted by depth every frame; the handle keeps the focus, also through an undo.
  await settled(page);
  await expect(point(0, 0, 1)).toBeFocused();
  await page.keyboard.press('Control+z');
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.displacements[5]).toBe(0);
  await settled(page);
  await expect(point(0, 0, 1)).toBeFocused();

  // Enter opens the numeric entry of the point; Escape returns to it; Escape on the point leaves it.
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('3d-coord-x')).toBeFocused();
  await page.keyboard.type('1.5');
  await page.keyboard.press('Enter');
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.base[3] + l.displacements[3]).toBeCloseTo(1.5, 12);
  await page.keyboard.press('Escape');
  await expect(point(0, 0, 1)).toBeFocused();
  // Escape gives typed text up: leaving the field commits nothing.
  await page.keyboard.press('Enter');
  await page.keyboard.type('9');
  await page.keyboard.press('Escape');
  await expect(point(0, 0, 1)).toBeFocused();
  l = parseScene(await call<string>(page, 'scene')).lattice;
  expect(l.base[3] + l.displacements[3]).toBeCloseTo(1.5, 12);
  await expect(page.getByTestId('3d-coord-x')).toHaveValue('1.5');
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('3d-view')).toBeFocused();
  expect((await settled(page)).selected).toEqual([]);
  expect(errors).toEqual([]);
});

test('3D mode: direct manipulation drags a point of the surface; the URL state restores the scene', async ({ page }) => {
  await open(page);
  await page.getByTestId('3d-tool-direct').check();
  const box = (await page.getByTestId('3d-view').boundingBox())!;
  const before = (await settled(page)).bounds;
  // The sphere is at the centre of the view; a point a little left of the centre is on its surface.
  const x = box.x + box.width / 2 - 20, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 80, y - 30, { steps: 8 });
  await page.mouse.up();
  const a = await settled(page);
  expect(maxDiff(a.bounds, before)).toBeGreaterThan(0.05);
  await expectCoreParity(page, 'sphere');

  const state = await call<string>(page, 'state');
  const scene = await call<string>(page, 'scene');
  await open(page, state);
  expect(await call<string>(page, 'scene')).toBe(scene);
  await expectCoreParity(page, 'sphere');
});

test('3D mode: lattice shape, the 3D bound and det J warnings, other models', async ({ page }) => {
  await open(page);
  // Refused text is named with its rule and the lattice is kept; ArrowUp steps the size like a spinner.
  await page.getByTestId('3d-size-u').fill('abc');
  await page.getByTestId('3d-size-u').press('Enter');
  await expect(page.getByTestId('3d-shape-error')).toHaveText('size along u must be a whole number such as 4 (got "abc")');
  expect((await settled(page)).size).toEqual([4, 4, 4]);
  await page.getByTestId('3d-size-u').fill('4');
  await page.getByTestId('3d-size-u').press('ArrowUp');
  await expect(page.getByTestId('3d-size-u')).toHaveValue('5');
  await expect(page.getByTestId('3d-shape-error')).toHaveText('');
  await page.getByTestId('3d-knots').selectOption('uniform');
  let a = await settled(page);
  expect(a.size).toEqual([5, 4, 4]);
  expect(a.bound.applicable).toBe(true);
  expect(a.bound.bound).toBeCloseTo(0.4033, 4);
  await expect(page.getByTestId('3d-bound')).toContainText('0.403312');
  await page.mouse.click(...(await call<[number, number]>(page, 'handle', 37)));
  await page.getByTestId('3d-coord-z').fill('9');
  await page.getByTestId('3d-coord-z').press('Enter');
  a = await settled(page);
  expect(a.bound.holds).toBe(false);
  await expect(page.getByTestId('3d-bound')).toContainText('Warning');

  await page.getByTestId('3d-basis').selectOption('nurbs');
  await page.mouse.click(...(await call<[number, number]>(page, 'handle', 37)));
  await page.getByTestId('3d-weight').fill('4');
  await page.getByTestId('3d-weight').press('Enter');
  expect(parseScene(await call<string>(page, 'scene')).lattice.weights![37]).toBe(4);

  for (const m of ['torus', 'box', 'bar'] as const) {
    await page.getByTestId('3d-model').selectOption(m);
    a = await settled(page);
    expect(a.model).toBe(m);
    expect(a.vertices).toBe(builtinMesh(m).positions.length / 3);
    await expectCoreParity(page, m);
  }

  // 5×4×4 → 4×4×5 before the next frame: the same count of points, but the handles must carry the new indices.
  await page.evaluate(() => {
    for (const [axis, n] of [['u', '4'], ['w', '5']] as const) {
      const input = document.querySelector<HTMLInputElement>(`[data-testid="3d-size-${axis}"]`)!;
      input.value = n;
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }
  });
  a = await settled(page);
  expect(a.size).toEqual([4, 4, 5]);
  const indices = await page.getByTestId('control-point-3d').evaluateAll((els) => els.map((e) => e.getAttribute('data-index')));
  expect(new Set(indices)).toEqual(new Set(Array.from({ length: 80 }, (_, f) => `${Math.floor(f / 20)},${Math.floor(f / 5) % 4},${f % 5}`)));
});

test('3D mode: the user\'s OBJ and STL files, clear errors, and OBJ/STL/scene exports that read back', async ({ page }, info) => {
  await open(page);
  await dragHandle(page, 63, 60, -40);
  await settled(page);
  const positions = await call<number[]>(page, 'positions');

  const grab = async (id: string) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId(id).click()]);
    const path = info.outputPath(dl.suggestedFilename());
    await dl.saveAs(path);
    const { readFileSync } = await import('node:fs');
    return { name: dl.suggestedFilename(), bytes: new Uint8Array(readFileSync(path)) };
  };
  const obj = await grab('3d-export-obj');
  expect(obj.name).toBe('sphere-deformed.obj');
  const objMesh = parseObj(new TextDecoder().decode(obj.bytes));
  expect(Array.from(objMesh.positions)).toEqual(positions);
  const stl = await grab('3d-export-stl');
  const stlMesh = parseStl(stl.bytes);
  expect(stlMesh.indices.length).toBe(builtinMesh('sphere').indices.length);
  expect(maxDiff(meshBounds(stlMesh.positions), meshBounds(positions))).toBeLessThan(1e-6);
  const stlA = await grab('3d-export-stl-ascii');
  expect(parseStl(stlA.bytes).indices.length).toBe(stlMesh.indices.length);
  const json = await grab('3d-export-scene');
  expect(parseScene(new TextDecoder().decode(json.bytes)).lattice.size).toEqual([4, 4, 4]);

  // The exported OBJ imported as the user's own file: a new fitted, undeformed lattice leaves it in place.
  await page.getByTestId('3d-file').setInputFiles({ name: 'bent.obj', mimeType: 'text/plain', buffer: Buffer.from(obj.bytes) });
  let a = await settled(page);
  expect(a.model).toBe('file:bent.obj');
  expect(a.vertices).toBe(objMesh.positions.length / 3);
  expect(maxDiff(await call<number[]>(page, 'positions'), objMesh.positions)).toBeLessThanOrEqual(1e-5 * extent(meshBounds(objMesh.positions)));
  await page.getByTestId('3d-file').setInputFiles({ name: 'bent.stl', mimeType: 'model/stl', buffer: Buffer.from(stl.bytes) });
  a = await settled(page);
  expect(a.model).toBe('file:bent.stl');
  await dragHandle(page, 0, -30, 30);
  await settled(page);
  await expectCoreParity(page, parseStl(stl.bytes));

  await page.getByTestId('3d-file').setInputFiles({ name: 'broken.obj', mimeType: 'text/plain', buffer: Buffer.from('v 1 2\nf 1 2 3\n') });
  await expect(page.getByTestId('3d-file-error')).toContainText('broken.obj line 1 must give a vertex');
  await page.getByTestId('3d-file').setInputFiles({ name: 'cube.ply', mimeType: 'text/plain', buffer: Buffer.from(serializeObj(builtinMesh('box'))) });
  await expect(page.getByTestId('3d-file-error')).toContainText('cube.ply: not an .obj or .stl file');
  expect((await settled(page)).model).toBe('file:bent.stl');
});
