import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vitest/config';

/**
 * The Content-Security-Policy of the built page: scripts, styles, fonts and workers from the page's own origin only
 * (no inline script or style, no eval), images also from data: and blob: URLs (the favicon, downloads), no plugins,
 * no <base>, no form posts. `vite preview` sends it as a header too; the dev server (`npm start`) sends the same
 * policy with the two allowances its hot reload needs (injected <style> elements, its WebSocket).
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

// base './' makes the built site work from any sub-path (GitHub Pages, a lecture server, file share).
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    // Two pages: the lab and the benchmark (bench.html, src/bench).
    rolldownOptions: {
      input: {
        main: fileURLToPath(new URL('./index.html', import.meta.url)),
        bench: fileURLToPath(new URL('./bench.html', import.meta.url)),
      },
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
    environment: 'node',
  },
});
