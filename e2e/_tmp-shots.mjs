import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './chromium-path.mjs';
const browser = await chromium.launch({ executablePath: findChromium().path ?? undefined, args: [...CHROMIUM_ARGS] });
const out = '/tmp/exp/shots';
async function shot(name, w, h, fn, cpu = true) {
  const ctx = await browser.newContext({ viewport: { width: w, height: h } });
  if (cpu) await ctx.addInitScript(() => delete Navigator.prototype.gpu);
  const page = await ctx.newPage();
  await page.goto('http://127.0.0.1:4191/');
  await page.evaluate(() => window.ffdLab.ready);
  await fn(page);
  await page.waitForTimeout(600);
  await page.screenshot({ path: `${out}/${name}.png` });
  console.log(name, await page.locator('#status').textContent());
  await ctx.close();
}
const dense = async (page) => {
  await page.getByTestId('mode-lattice').click();
  await page.getByTestId('lattice-density').fill('341');
  await page.getByTestId('lattice-density').press('Enter');
  await page.waitForFunction(() => window.ffdLab.counts()[0] === 1024, null, { timeout: 60000 });
  const box = await page.locator('[data-testid="control-point"][data-index="1,1"]').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 0; i < 10; i++) await page.mouse.move(box.x + box.width / 2 + 6 * i, box.y + box.height / 2 - 4 * i);
  await page.mouse.up();
};
await shot('lattice-1024-cpu-laptop', 1280, 800, dense);
await shot('lattice-1024-cpu-phone', 390, 844, dense);
await shot('lattice-1024-pointwise-cpu', 1280, 800, async (page) => { await dense(page); await page.getByTestId('method').selectOption('pointwise'); await page.waitForTimeout(2500); });
await browser.close();
