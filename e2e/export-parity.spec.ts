/** The page's downloads equal the `ffd` CLI's output for the same scene (issue 6: one export code path). */
import { spawnSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { expect, test } from './fixtures';
import { openReady, settle } from './helpers';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
function ffd(args: string[]): string {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/main.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  expect(r.status, r.stderr).toBe(0);
  return r.stdout;
}

test('export-csv of the table 3.1 preset is byte for byte `ffd eval` CSV of the same scene', async ({ page }) => {
  test.slow();
  await openReady(page);
  await page.getByTestId('presets').selectOption('table-3-1');
  await settle(page);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
  const fromPage = await readFile((await csv.path())!, 'utf8');
  const fromCli = ffd(['eval', '--move', '1,1=0.9,0.6', '--density', '2', '--method', 'deboor']);
  expect(fromPage).toBe(fromCli);
});

test('export-latex of the table 3.1 preset equals `ffd eval --format latex` line for line (the page adds the scene title to the % comment)', async ({ page }) => {
  test.slow();
  await openReady(page);
  await page.getByTestId('presets').selectOption('table-3-1');
  await settle(page);
  const [tex] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-latex').click()]);
  const fromPage = await readFile((await tex.path())!, 'utf8');
  const fromCli = ffd(['eval', '--move', '1,1=0.9,0.6', '--density', '2', '--method', 'deboor', '--output', 'displacements', '--format', 'latex']);
  const body = (t: string) => t.split('\n').filter((l) => !l.startsWith('%'));
  expect(body(fromPage)).toEqual(body(fromCli));
  expect(body(fromPage).filter((l) => l.includes(' & ')).length).toBe(7);
});

test('every table format of the Files menu equals `ffd eval --output displacements --format <id>` (titles aside), and the figure formats download', async ({ page }) => {
  test.slow();
  await openReady(page);
  await page.getByTestId('presets').selectOption('table-3-1');
  await settle(page);
  const ids = await page.getByTestId('table-format').locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
  expect(ids).toEqual(['csv', 'text', 'table', 'latex', 'latex-tabular', 'latex-booktabs', 'pmatrix', 'bmatrix', 'matlab']);
  const body = (t: string) => t.split('\n').filter((l) => !l.startsWith('%') && !/caption|\\(begin|end)\{table\}|\\centering/.test(l));
  for (const id of ids) {
    await page.getByTestId('table-format').selectOption(id);
    const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-table').click()]);
    const fromPage = await readFile((await dl.path())!, 'utf8');
    const args = ['eval', '--move', '1,1=0.9,0.6', '--density', '2', '--method', 'deboor', '--output', 'displacements', '--format', id];
    if (['pmatrix', 'bmatrix', 'matlab'].includes(id)) args.push('--name', 'Posuny');
    expect(body(fromPage), id).toEqual(body(ffd(args)));
  }
  for (const [id, ext] of [['gnuplot', '.gp'], ['tikz', '.tex'], ['svg', '.svg']]) {
    await page.getByTestId('figure-format').selectOption(id);
    const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-figure').click()]);
    expect(dl.suggestedFilename()).toBe(`table-3.1-3.2-1-1-by-0.9-0.6-density-2-figure${ext}`);
  }
});
