/**
 * `npm run bench:gpu [-- --mode smoke|quick|full] [--gpu-all] [--screenshot file.png] [--json file.json]`: serves the
 * built dist/ from 127.0.0.1 (a secure origin for WebGPU; a small static server in this process, so it neither
 * collides with a running `vite preview` nor leaves one behind), opens bench.html in headless Chromium with
 * WebGPU (on SwiftShader without a GPU: the end-to-end tests' CHROMIUM_ARGS, e2e/chromium-path.mjs), runs the
 * benchmark and prints the table. Without a GPU the GPU rows are only a smoke test, and the page says so.
 */
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize, resolve } from 'node:path';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../../e2e/chromium-path.mjs';
import { formatRows, type BenchRow } from './bench';

const PORT = 4179;
function arg(name: string): string | undefined {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : undefined;
}

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.map': 'application/json',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/** Serves dir on 127.0.0.1:port (GET only, no directory listings). */
function serve(dir: string, port: number): Promise<Server> {
  const root = resolve(dir);
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const file = normalize(join(root, path === '/' ? 'index.html' : path));
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, '127.0.0.1', () => ok(server));
  });
}

async function main(): Promise<void> {
  const mode = arg('mode') ?? 'full';
  if (mode !== 'smoke' && mode !== 'quick' && mode !== 'full') throw new Error(`--mode must be smoke, quick or full (got ${mode})`);
  const browserPath = findChromium();
  if (!browserPath.path) throw new Error(`no Chromium: ${browserPath.problem}`);

  if (!existsSync('dist/bench.html')) throw new Error('dist/bench.html is missing: run `vite build` first (npm run bench:gpu does)');
  const server = await serve('dist', PORT);
  const base = `http://127.0.0.1:${PORT}`;
  const browser = await chromium.launch({ executablePath: browserPath.path, args: [...CHROMIUM_ARGS], headless: true });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
    const query = `run=${mode}${process.argv.includes('--gpu-all') ? '&gpu=all' : ''}`;
    await page.goto(`${base}/bench.html?${query}`);
    await page.evaluate(() => window.ffdBench.ready);
    const info = await page.evaluate(() => window.ffdBench.info());
    const a = info.adapter;
    const about = a ? [a.vendor, a.architecture, a.device, a.description].filter(Boolean).join(', ') : info.reason;
    console.log(`backend: ${info.backend} (${about})`);
    console.log(info.notice);
    await page.waitForFunction(() => document.body.dataset.done === 'true', undefined, { timeout: 30 * 60_000, polling: 500 });
    const rows: BenchRow[] = await page.evaluate(() => window.ffdBench.rows());
    console.log(`\n${formatRows(rows)}\n`);
    const shot = arg('screenshot');
    if (shot) await page.screenshot({ path: shot, fullPage: true });
    const json = arg('json');
    if (json) writeFileSync(json, JSON.stringify({ info, rows }, null, 2));
    if (rows.length === 0) throw new Error('the benchmark produced no rows');
  } finally {
    await browser.close();
    server.close();
  }
}

main().then(
  () => process.exit(0),
  (e: unknown) => {
    console.error(e instanceof Error ? e.message : e);
    process.exit(1);
  },
);
