// Interaction latency benchmark (not a test): pointer-move → frame, measured in the page as the time from the
// pointermove event's timeStamp to the end of the frame that first shows its effect (window.ffdLab.latency()).
//
//   npx vite build && node e2e/latency-bench.mjs [--grid 1024] [--moves 60] [--project webgpu|cpu|both]
//                                                [--renderer auto|canvas2d] [--method fast|deboor|bernstein|pointwise]
//                                                [--cores N]
//
// --method picks Lattice mode's evaluator (default: the page's, fast). --cores N makes navigator.hardwareConcurrency
// say N (the page sizes and enables its grid workers from it), to time the worker path on a machine with fewer cores.
// --renderer canvas2d draws with the Canvas2D fallback even where WebGPU could (window.ffdLab.setRenderer).
// It uses the page at FFD_BENCH_URL (default http://127.0.0.1:4173/, the test server) and starts `vite preview`
// there when nothing answers. Chromium flags
// are the test suite's (SwiftShader WebGPU); on a machine without a GPU the WebGPU numbers say nothing about GPU
// speed, only that the path works end to end. Prints medians and percentiles of one run; no pass/fail.
import { spawn } from 'node:child_process';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './chromium-path.mjs';

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : dflt;
};
const MOVES = Number(opt('moves', '60'));
const projects = opt('project', 'both') === 'both' ? ['webgpu', 'cpu'] : [opt('project')];
const grids = opt('grid', '') ? [Number(opt('grid'))] : null;
// --lattice N: an N×N cubic lattice instead of the thesis's 4×4 (the grid is then (N − 1)·h + 1 per axis).
const latticeSize = Number(opt('lattice', '4'));
const rendererMode = opt('renderer', 'auto');
const method = opt('method', '');
const cores = opt('cores', '');

let server = null;
let url = process.env.FFD_BENCH_URL ?? 'http://127.0.0.1:4173/';
const up = async () => {
  try {
    return (await fetch(url)).ok;
  } catch {
    return false;
  }
};
if (!(await up())) {
  server = spawn('npx', ['vite', 'preview', '--port', new URL(url).port, '--strictPort'], { stdio: ['ignore', 'ignore', 'inherit'], detached: true });
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      await new Promise((r) => setTimeout(r, 200));
    }
  }
}

const pct = (xs, p) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(p * (s.length - 1) + 0.5))] : NaN;
};

const browser = await chromium.launch({ executablePath: findChromium().path ?? undefined, args: [...CHROMIUM_ARGS] });
const results = [];
try {
  for (const project of projects) {
    for (const n of grids ?? (project === 'webgpu' ? [1024, 256] : [256, 1024])) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      if (project === 'cpu') await context.addInitScript(() => delete Navigator.prototype.gpu);
      if (cores) await context.addInitScript((n) => Object.defineProperty(navigator, 'hardwareConcurrency', { get: () => n }), Number(cores));
      const page = await context.newPage();
      await page.goto(url);
      await page.evaluate(() => window.ffdLab.ready);
      await page.evaluate((m) => window.ffdLab.setRenderer(m), rendererMode);
      // Lattice mode; density h gives ((N − 1)h + 1)² samples: 4×4 with h = 341 → 1024², h = 85 → 256².
      const h = Math.max(1, Math.round((n - 1) / (latticeSize - 1)));
      await page.getByTestId('mode-lattice').click();
      if (latticeSize !== 4)
        await page.evaluate((s) => window.ffdLab.setScene(JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [s, s] })), latticeSize);
      if (method) await page.getByTestId('method').selectOption(method);
      await page.getByTestId('lattice-density').fill(String(h));
      await page.getByTestId('lattice-density').press('Enter');
      const samples = (latticeSize - 1) * h + 1;
      await page.waitForFunction((c) => window.ffdLab.counts()[0] === c, samples, { timeout: 60_000 });
      const backend = await page.evaluate(() => window.ffdLab.backend().active);
      const renderer = await page.evaluate(() => window.ffdLab.renderer().active);
      const box = await page.locator('[data-testid="control-point"][data-index="1,1"]').boundingBox();
      const x = box.x + box.width / 2;
      const y = box.y + box.height / 2;
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + 3, y - 2);
      await page.waitForTimeout(500);
      await page.evaluate(() => window.ffdLab.latency(true));
      const frames = [];
      for (let i = 1; i <= MOVES; i++) {
        const count = await page.evaluate(() => window.ffdLab.latency().length);
        await page.mouse.move(x + 3 + i, y - 2 - (i % 7));
        await page.waitForFunction((c) => window.ffdLab.latency().length > c, count, { timeout: 30_000 });
        frames.push(await page.evaluate(() => document.querySelector('[data-testid="frame-time"]').textContent));
      }
      await page.mouse.up();
      const lat = await page.evaluate(() => window.ffdLab.latency());
      const status = await page.locator('#status').textContent();
      const frameMs = frames.map((t) => Number(/frame ([\d.]+) ms/.exec(t ?? '')?.[1])).filter(Number.isFinite);
      results.push({ project, backend, renderer, frame: pct(frameMs, 0.5), grid: `${samples}²${latticeSize !== 4 ? ` (${latticeSize}² lattice)` : ''}`, samples: lat.length, median: pct(lat, 0.5), p90: pct(lat, 0.9), max: Math.max(...lat), lastFrame: frames.at(-1), status });
      await context.close();
    }
  }
} finally {
  await browser.close();
  if (server)
    try {
      process.kill(-server.pid);
    } catch {
      /* the server already exited */
    }
}

console.log('pointer-move → frame latency (ms), one run, medians of', MOVES, 'moves');
console.log('project  backend  renderer  grid     samples  median   p90      max      frame (median JS ms per frame)');
for (const r of results)
  console.log(
    `${r.project.padEnd(8)} ${r.backend.padEnd(8)} ${r.renderer.padEnd(9)} ${r.grid.padEnd(8)} ${String(r.samples).padEnd(8)} ${r.median.toFixed(1).padEnd(8)} ${r.p90.toFixed(1).padEnd(8)} ${r.max.toFixed(1).padEnd(8)} ${r.frame.toFixed(1)}`,
  );
for (const r of results) console.log(`${r.project} ${r.grid}: ${r.lastFrame} | ${r.status}`);
