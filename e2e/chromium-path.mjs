// The one place that decides which Chromium the end-to-end tests and the headless benchmark run, and with which
// flags: playwright.config.ts, e2e/check-browser.mjs and src/bench/headless.ts ask here. Order: $CHROMIUM_PATH,
// /usr/bin/chromium (Debian/Ubuntu package), then the build that `npx playwright install chromium` downloads.
import { accessSync, constants, statSync } from 'node:fs';
import { createRequire } from 'node:module';

export const SYSTEM_CHROMIUM = '/usr/bin/chromium';

/**
 * Headless Chromium with WebGPU (compute and <canvas>) on SwiftShader, no GPU needed: the flag set of
 * docs/architecture.md#headless-chromium-and-webgpu. With only --enable-unsafe-webgpu, compute works but canvas rendering throws. Frozen:
 * pass a copy (`[...CHROMIUM_ARGS]`) where a mutable list is wanted.
 */
export const CHROMIUM_ARGS = Object.freeze([
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-angle=swiftshader',
  '--use-vulkan=swiftshader',
  '--use-webgpu-adapter=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
]);

/** How to get a browser, printed when none is found. */
export const INSTALL_HELP = [
  'No Chromium for the end-to-end tests. Any one of these fixes it:',
  '  Debian/Ubuntu:                 sudo apt-get install -y chromium',
  '  where downloads are allowed:   npx playwright install chromium',
  '  a Chromium you already have:   CHROMIUM_PATH=/path/to/chromium npm run test:e2e',
].join('\n');

/**
 * @returns {{ path: string | null, source: 'CHROMIUM_PATH' | 'system' | 'playwright' | null, problem: string | null }}
 *   `path` is an existing executable, or null with `problem` saying why.
 */
export function findChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) {
    if (isExecutable(fromEnv)) return { path: fromEnv, source: 'CHROMIUM_PATH', problem: null };
    return { path: null, source: 'CHROMIUM_PATH', problem: `CHROMIUM_PATH=${fromEnv} is not an executable file` };
  }
  if (isExecutable(SYSTEM_CHROMIUM)) return { path: SYSTEM_CHROMIUM, source: 'system', problem: null };
  const bundled = playwrightChromium();
  if (bundled && isExecutable(bundled)) return { path: bundled, source: 'playwright', problem: null };
  return {
    path: null,
    source: null,
    problem: `none of CHROMIUM_PATH (unset), ${SYSTEM_CHROMIUM}${bundled ? `, ${bundled} (Playwright's build)` : ''} exists`,
  };
}

/** Where Playwright keeps its own Chromium build (the file may not exist); null if Playwright cannot say. */
export function playwrightChromium() {
  try {
    const require = createRequire(import.meta.url);
    return require('@playwright/test').chromium.executablePath() || null;
  } catch {
    return null;
  }
}

function isExecutable(path) {
  try {
    accessSync(path, constants.X_OK);
    return statSync(path).isFile();
  } catch {
    return false;
  }
}
