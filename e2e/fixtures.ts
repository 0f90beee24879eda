/**
 * The test object every spec imports. Option `webgpu` (set per project in playwright.config.ts): false deletes
 * Navigator.prototype.gpu before any page script runs, so the page sees exactly what a browser without WebGPU
 * shows ('gpu' in navigator is false). Option `firstRun` (default false): whether the page opens as on a first
 * visit, with its first-run hint; other tests open it as a returning user, who dismissed the hint.
 */
import { test as base, expect } from '@playwright/test';

export interface FfdLabTestOptions {
  webgpu: boolean;
  firstRun: boolean;
}

export const test = base.extend<FfdLabTestOptions>({
  webgpu: [true, { option: true }],
  firstRun: [false, { option: true }],
  context: async ({ context, webgpu, firstRun }, use) => {
    if (!webgpu)
      await context.addInitScript(() => {
        delete (Navigator.prototype as { gpu?: unknown }).gpu;
      });
    if (!firstRun)
      await context.addInitScript(() => {
        try {
          localStorage.setItem('ffd-lab-hint-dismissed', '1');
        } catch {
          /* a page without storage shows the hint */
        }
      });
    await use(context);
  },
});

export { expect };
