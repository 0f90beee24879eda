/**
 * The page in Czech and English (issue 18): the language follows the browser, switches in the toolbar keeping the
 * scene, travels in the link; the Czech page — every mode, the 3D tab, every Theory panel, help and Presentation —
 * shows no English and nothing cut at 1280×800 (each view's screenshot is attached to the report); refusals and
 * announcements speak Czech; the Czech table prints the thesis's table 3.1 with decimal commas.
 */
import { spawnSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import type { Page, TestInfo } from '@playwright/test';
import { expect, test } from './fixtures';
import { handle, openReady, settle } from './helpers';
import { PANELS, settleFigures } from './theory-page';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

/**
 * English words that are no Czech word (Czech has "a", "to", "on", "by", so those are not listed): one of them on the
 * Czech page is English left behind. Unicode-aware word edges, so "ať" is not "at"; a word inside a hyphenated name
 * (a file name such as ffd-deboor-surface) does not count.
 */
const ENGLISH = /(?<![\p{L}-])(the|and|of|with|from|is|are|this|that|for|each|every|at|drag|click|point|points|lattice|surface|shown|none|show|hide|play|scale|morph|energy|symmetry|continuity|lock|solve|size|grid|weight|weights|knots|degree)(?![\p{L}-])/giu;
/** English that belongs on the Czech page: the product, a language's own name in the switch, a book's title. */
const KEPT = [/FFD Lab/g, /English/g, /The NURBS Book/g];

function englishIn(text: string): string[] {
  let t = text;
  for (const k of KEPT) t = t.replace(k, '');
  const found: string[] = [];
  for (const m of t.matchAll(ENGLISH)) found.push(t.slice(Math.max(0, m.index - 30), m.index + m[0].length + 30).replace(/\s+/g, ' '));
  return found;
}

/** Everything the page shows or speaks: visible text, and the names and descriptions of visible elements. */
async function shownText(page: Page): Promise<string> {
  return page.evaluate(() => {
    const parts = [document.body.innerText];
    for (const e of document.querySelectorAll<HTMLElement>('[aria-label], [title], [placeholder], [alt]')) {
      if (e.closest('[hidden]') || (e.offsetParent === null && getComputedStyle(e).position !== 'fixed')) continue;
      for (const a of ['aria-label', 'title', 'placeholder', 'alt']) {
        const v = e.getAttribute(a);
        if (v) parts.push(v);
      }
    }
    parts.push(document.getElementById('announcer')?.textContent ?? '');
    return parts.join('\n');
  });
}

/** Visible controls whose text is cut (wider than their box), and whether the page scrolls sideways. */
async function cut(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    if (document.documentElement.scrollWidth > document.documentElement.clientWidth) out.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${document.documentElement.clientWidth}`);
    for (const e of document.querySelectorAll<HTMLElement>('button, [role=tab], label, select, th, legend, summary, .tab-name')) {
      if (e.offsetParent === null || e.closest('[hidden]')) continue;
      const style = getComputedStyle(e);
      if (style.visibility === 'hidden') continue;
      if (e.scrollWidth > e.clientWidth + 1 && e.clientWidth > 0) out.push(`${e.tagName.toLowerCase()} "${(e.textContent ?? '').trim().slice(0, 40)}" ${e.scrollWidth} > ${e.clientWidth}`);
    }
    return out;
  });
}

async function look(page: Page, info: TestInfo, name: string): Promise<void> {
  await settle(page).catch(() => undefined);
  await page.screenshot({ path: info.outputPath(`cs-${name}.png`) });
  expect(englishIn(await shownText(page)), `${name}: English on the Czech page`).toEqual([]);
  expect(await cut(page), `${name}: cut or overflowing`).toEqual([]);
}

test.describe('a browser that prefers Czech', () => {
  test.use({ locale: 'cs-CZ' });

  test('opens in Czech; the switch reopens in English at the same scene, remembers it, and a link with lang= wins', async ({ page }) => {
    test.slow();
    await openReady(page);
    await expect(page.locator('html')).toHaveAttribute('lang', 'cs');
    await expect(page.getByTestId('lang')).toHaveValue('cs');
    await page.getByTestId('presets').selectOption('table-3-1');
    await settle(page);
    const scene = await page.evaluate(() => window.ffdLab.scene());
    expect(await page.evaluate(() => window.ffdLab.url())).toMatch(/&lang=cs$/);

    await Promise.all([page.waitForEvent('load'), page.getByTestId('lang').selectOption('en')]);
    await page.evaluate(() => window.ffdLab.ready);
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.getByTestId('mode-compare')).toContainText('Compare');
    expect(await page.evaluate(() => window.ffdLab.scene())).toEqual(scene);
    expect(await page.evaluate(() => window.ffdLab.url())).toMatch(/&lang=en$/);

    await page.goto('about:blank');
    await openReady(page, '/');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await page.goto('about:blank');
    await openReady(page, '/#lang=cs');
    await expect(page.locator('html')).toHaveAttribute('lang', 'cs');
    await expect(page.getByTestId('mode-compare')).not.toContainText('Compare');
  });
});

test('an English browser opens in English; a Czech link opens in Czech', async ({ page }) => {
  test.slow();
  await openReady(page);
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.getByTestId('lang')).toHaveValue('en');
  await page.goto('about:blank');
  await openReady(page, '/#lang=cs');
  await expect(page.locator('html')).toHaveAttribute('lang', 'cs');
});

test('the Czech page: every mode, help and Presentation show no English and nothing cut at 1280×800', async ({ page }, info) => {
  test.slow();
  await openReady(page, '/#lang=cs');
  for (const mode of ['compare', 'lattice', 'direct'] as const) {
    await page.getByTestId(`mode-${mode}`).click();
    await look(page, info, mode);
  }
  await page.getByTestId('help').click();
  await expect(page.getByTestId('help-dialog')).toBeVisible();
  await look(page, info, 'help');
  await page.getByTestId('help-close').click();
  await page.getByTestId('mode-compare').click();
  await page.getByTestId('presentation').click();
  await expect(page.locator('body')).toHaveClass(/\bpresentation\b/);
  await look(page, info, 'presentation');
  await page.getByTestId('controls').click();
  await look(page, info, 'presentation-controls');
});

test('the Czech 3D tab and every Theory panel show no English and nothing cut at 1280×800', async ({ page }, info) => {
  test.slow();
  await openReady(page, '/#lang=cs&view=3d');
  await look(page, info, '3d');
  // One Czech page: the Theory tab, then each panel by its own tab (what a reader does).
  await page.getByTestId('tab-theory').click();
  for (const panel of PANELS) {
    await page.locator(`.tp-tabs [data-panel=${panel}]`).click();
    await expect(page.locator('.tp-tabs [role=tab][aria-selected=true]')).toHaveAttribute('data-panel', panel);
    await page.evaluate(() => document.fonts.ready);
    await settleFigures(page);
    await look(page, info, `theory-${panel}`);
  }
});

test('Czech refusals and announcements: a refused density names the field in Czech, a nudge is spoken in Czech', async ({ page }) => {
  await openReady(page, '/#lang=cs');
  await page.getByTestId('density').fill('0');
  await page.getByTestId('density').press('Enter');
  const message = page.locator('.field-message:visible').first();
  await expect(message).toBeVisible();
  const refusal = (await message.textContent()) ?? '';
  expect(refusal).toMatch(/[áčďéěíňóřšťúůýž]/);
  expect(refusal).toContain('0');
  expect(englishIn(refusal)).toEqual([]);

  await handle(page, 1, 1).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => page.evaluate(() => document.getElementById('announcer')?.textContent ?? '')).toMatch(/[áčďéěíňóřšťúůýž]/);
  const spoken = await page.evaluate(() => document.getElementById('announcer')?.textContent ?? '');
  expect(englishIn(spoken)).toEqual([]);
});

test("the Czech page's table is the thesis's table 3.1 with decimal commas, and its text export equals `ffd eval --decimal comma`", async ({ page }) => {
  test.slow();
  await openReady(page, '/#lang=cs');
  await page.getByTestId('presets').selectOption('table-3-1');
  await settle(page);
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/main.ts', 'eval', '--move', '1,1=0.9,0.6', '--density', '2', '--method', 'deboor', '--output', 'displacements', '--format', 'table', '--decimal', 'comma'], { cwd: ROOT, encoding: 'utf8' });
  expect(r.status, r.stderr).toBe(0);
  const rows = r.stdout.trimEnd().split('\n').map((l) => l.split('\t'));
  expect(rows[1].slice(1, 3)).toEqual(['0,11;0,07', '0,14;0,09']);
  expect(await page.evaluate(() => window.ffdLab.table())).toEqual(rows);
  await page.getByTestId('table-format').selectOption('table');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-table').click()]);
  expect(await readFile((await dl.path())!, 'utf8')).toBe(r.stdout);
});
