/**
 * `npm run build:single` (build/single-file.ts): one self-contained dist-single/ffd-lab.html that works opened from
 * a disk (file://) — it starts, draws the default example, evaluates a thesis preset, asks for nothing over the
 * network and breaks nothing of its own Content-Security-Policy (its inline script and stylesheet by hash). Built
 * here, once per project, into a folder of its own (--bypass-lock: the projects' workers build at the same time,
 * each to its own folder).
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from './fixtures';
import { bezier44, canvasStats, cellNumber, collectErrors } from './helpers';

let dir = '';
let file = '';

test.beforeAll(async () => {
  test.setTimeout(180_000);
  dir = mkdtempSync(join(tmpdir(), 'ffd-lab-single-'));
  execFileSync('npm', ['run', '--silent', 'build:single', '--', '--outDir', dir, '--logLevel', 'warn', '--bypass-lock'], { stdio: 'pipe', timeout: 170_000 });
  file = join(dir, 'ffd-lab.html');
});
test.afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the single file is one page with everything inlined, under a policy of hashes only', () => {
  const html = readFileSync(file, 'utf8');
  const policy = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)">/)?.[1] ?? '';
  expect(policy).toMatch(/script-src 'sha256-[A-Za-z0-9+/]+=*';/);
  expect(policy).toMatch(/style-src 'sha256-[A-Za-z0-9+/]+=*';/);
  expect(policy).toContain("default-src 'none'");
  expect(policy).not.toMatch(/'self'|unsafe|https?:/);
  expect(html.match(/<script\b/g)).toHaveLength(1);
  expect(html).not.toMatch(/<script[^>]*\ssrc=|<link[^>]*rel="(stylesheet|modulepreload|manifest)"|url\(\.\/|\.woff2?\)/);
  expect(html).toMatch(/<link rel="icon" href="data:image\/svg\+xml;base64,/);
});

test('opened from file:// it starts, draws the default example and evaluates a thesis preset, offline', async ({ page, webgpu }) => {
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  const asked: string[] = [];
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) asked.push(r.url());
  });
  await page.goto(pathToFileURL(file).href);
  await page.evaluate(() => window.ffdLab.ready);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  // The default example, thesis fig. 3.3, drawn; the status line says what evaluates it.
  expect(await page.locator('svg circle.control-point').count()).toBe(16);
  expect((await canvasStats(page)).ink).toBeGreaterThan(0.01);
  const backend = await page.getByTestId('backend').textContent();
  if (!webgpu) expect(backend).toBe('cpu');
  else expect(['webgpu', 'cpu']).toContain(backend);
  // Table 3.1: [1;1] moved by (0.9, 0.6), density 2 — every cell as the Bernstein formula gives it.
  await page.getByTestId('presets').selectOption('table-3-1');
  await expect.poll(() => page.evaluate(() => window.ffdLab.counts())).toEqual([7, 7]);
  const { base, displacements } = await page.evaluate(() => window.ffdLab.lattice());
  const rows = await page.evaluate(() => window.ffdLab.table());
  for (let a = 0; a < 7; a++)
    for (let b = 0; b < 7; b++) {
      const [dx, dy] = bezier44(base, displacements, a / 6, b / 6, 'displacement');
      expect(rows[a][b], `cell ${a},${b}`).toBe(`${cellNumber(dx)};${cellNumber(dy)}`);
    }
  expect(await page.evaluate(() => 'serviceWorker' in navigator && navigator.serviceWorker.controller)).toBeFalsy();
  expect(asked).toEqual([]);
  expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  expect(errors).toEqual([]);
});
