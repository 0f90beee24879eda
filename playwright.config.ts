import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './e2e/chromium-path.mjs';
import type { FfdLabTestOptions } from './e2e/fixtures';

// FFD_E2E_PORT lets a second checkout run its suite while another one holds the default port.
const PORT = Number(process.env.FFD_E2E_PORT ?? 4173);
const BASE_URL = `http://127.0.0.1:${PORT}`;

export default defineConfig<FfdLabTestOptions>({
  testDir: 'e2e',
  outputDir: 'test-results',
  reporter: 'list',
  fullyParallel: false,
  workers: 2,
  retries: 0,
  forbidOnly: !!process.env.CI,
  // A hang guard, not a speed check (speed is measured by the benchmarks): 30 s failed a multi-step test once when the
  // 2-core CI machine ran a second suite beside this one.
  timeout: 60_000,
  // One baseline per screenshot for both projects and every machine: the page ships its own fonts (src/ui/fonts.ts),
  // so nothing in a screenshot depends on the project or on the fonts a machine happens to have.
  snapshotPathTemplate: '{testDir}/{testFileName}-snapshots/{arg}{ext}',
  use: {
    baseURL: BASE_URL,
    browserName: 'chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    launchOptions: { executablePath: findChromium().path ?? undefined, args: [...CHROMIUM_ARGS] },
    trace: 'retain-on-failure',
  },
  projects: [
    // grid-workers.spec checks the CPU path's Web Workers, which only a page without WebGPU uses.
    { name: 'webgpu', use: { webgpu: true }, testIgnore: ['**/grid-workers.spec.ts'] },
    // WebGPU hidden by an init script (see e2e/fixtures.ts): the page must take its no-WebGPU path.
    // *.webgpu.spec.ts compare WebGPU with Canvas2D and lose the device: nothing to do without WebGPU. What does not
    // depend on the backend runs once, in the webgpu project: the layout and accessibility scans, the Theory
    // section's SVG figures (theory.spec; its Timing panel runs on the backend: theory-timing.spec, in both), the
    // CSP visit, hostile links and files, embed, print (whose Canvas2D switch only exists with WebGPU), offline, the
    // editor's model-level behaviour, the lecture tools (their PNG capture of a WebGPU canvas is the hard case; a
    // Canvas2D canvas copies the same way), the Czech page and export parity (the page's files are made from the f64
    // CPU frame model in both projects: a GPU grid only above 129² samples, table 3.1 has 7×7). The cpu project
    // keeps what draws or evaluates: modes, render, editor, direct, 3D, the Timing panel, GPU parity, smoke,
    // screens, base path and the single file.
    {
      name: 'cpu',
      use: { webgpu: false },
      testIgnore: [
        '**/*.webgpu.spec.ts',
        ...['layout', 'a11y', 'theory-layout', 'theory-teaching', 'theory-png', 'csp', 'hostile', 'embed', 'print', 'offline', 'editor-behaviour', 'lecture-tools', 'lattice-files', 'languages', 'theory', 'export-parity'].map((n) => `**/${n}.spec.ts`),
      ],
    },
  ],
  webServer: {
    // `npm run test:e2e` builds dist/ first; this serves it from the secure 127.0.0.1 origin WebGPU needs.
    command: `npx vite preview --port ${PORT} --strictPort`,
    url: BASE_URL,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
