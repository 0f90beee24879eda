import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vitest/config';
import { offline } from './build/offline.ts';
import { SINGLE_FILE_MODE, singleFile } from './build/single-file.ts';

/**
 * The Content-Security-Policy of the built page: scripts, styles, fonts, workers (the service worker sw.js,
 * build/offline.ts) and the web app manifest from the page's own origin only (no inline script or style, no eval),
 * images also from data: and blob: URLs (downloads, pictures), no plugins, no <base>, no form posts. `vite preview`
 * sends it as a header too; the dev server (`npm start`) sends the same policy with the two allowances its hot
 * reload needs (injected <style> elements, its WebSocket). The single file has a policy of its own
 * (build/single-file.ts).
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'none'",
  "script-src 'self'",
  "style-src 'self'",
  "font-src 'self'",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "worker-src 'self'",
  "manifest-src 'self'",
  "base-uri 'none'",
  "form-action 'none'",
  "object-src 'none'",
].join('; ');
const DEV_POLICY = CONTENT_SECURITY_POLICY.replace("style-src 'self'", "style-src 'self' 'unsafe-inline'").replace("connect-src 'self'", "connect-src 'self' ws: wss:");

/** Puts the policy into every built page as <meta http-equiv="Content-Security-Policy">. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'ffd-lab-csp',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }],
  };
}

const page = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

// base './' makes the built site work from any sub-path (GitHub Pages, a lecture server, file share).
// `vite build` writes the site to dist/ with its service worker (build/offline.ts); `vite build --mode single`
// (npm run build:single) writes the page as one file to dist-single/ (build/single-file.ts), with its own policy.
export default defineConfig(({ mode }) => {
  const single = mode === SINGLE_FILE_MODE;
  return {
    base: './',
    plugins: single ? [singleFile(page('./public/'))] : [contentSecurityPolicy(), offline()],
    publicDir: single ? false : 'public',
    build: {
      outDir: single ? 'dist-single' : 'dist',
      target: 'es2022',
      sourcemap: !single,
      // The single file inlines one script and one stylesheet: no preload links, no split CSS.
      ...(single ? { modulePreload: false, cssCodeSplit: false } : {}),
      // Two pages: the lab and the benchmark (bench.html, src/bench); the single file is the lab only.
      rolldownOptions: {
        input: { main: page('./index.html'), ...(single ? {} : { bench: page('./bench.html') }) },
      },
    },
    server: { host: '127.0.0.1', port: 5173, headers: { 'Content-Security-Policy': DEV_POLICY } },
    preview: { host: '127.0.0.1', port: 4173, strictPort: true, headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY } },
    test: {
      include: ['tests/**/*.test.ts'],
      // The CLI, export and GPU suites spawn processes and compile shaders on a 2-core machine: allow them time
      // (a timeout is not an assertion; speed is measured by the benchmarks, not by tests).
      testTimeout: 120_000,
      hookTimeout: 120_000,
      // Vitest's default of one worker less than the cores is one worker on a 2-core machine, and the CLI, export
      // and GPU suites spend most of their time waiting for child processes (tsx, gnuplot, pdflatex, Octave): two
      // test files at a time keep both cores busy.
      maxWorkers: Math.max(2, availableParallelism() - 1),
      environment: 'node',
    },
  };
});
