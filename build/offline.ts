/**
 * The built site works offline: this Vite plugin writes the service worker (build/service-worker.js) to the
 * output's root as sw.js, with the list of files it precaches — every file the build writes and every file of
 * public/, but source maps (read by developer tools only) and WOFF fonts (every browser with service workers reads
 * the WOFF2 file the CSS lists first) — and a cache version hashed from their names and bytes, so that any change
 * of the site is a new cache and the old one is deleted. src/ui/offline.ts registers it from the page.
 */
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import type { Plugin } from 'vite';

/** The service worker's file name at the site's root (its scope is the site's folder, whatever the base path). */
export const SERVICE_WORKER_FILE = 'sw.js';
const TEMPLATE = new URL('./service-worker.js', import.meta.url);

/** Whether the service worker precaches an output file (path relative to the site's root, '/'-separated). */
export function precached(path: string): boolean {
  return !/\.(map|woff)$/.test(path) && path !== SERVICE_WORKER_FILE;
}

/** The files under a folder, as '/'-separated paths relative to it. */
function filesUnder(dir: string, root = dir): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? filesUnder(p, root) : [relative(root, p).split(sep).join('/')];
  });
}

/** The service worker's text for these files (path → bytes): the version and list, then the template. */
export function serviceWorker(files: ReadonlyMap<string, string | Uint8Array>): string {
  const paths = [...files.keys()].filter(precached).sort();
  const hash = createHash('sha256');
  for (const p of paths) hash.update(p).update('\0').update(files.get(p)!).update('\0');
  const version = hash.digest('hex').slice(0, 16);
  return [
    `const CACHE_VERSION = ${JSON.stringify(version)};`,
    `const PRECACHE = ${JSON.stringify(paths, null, 1)};`,
    readFileSync(TEMPLATE, 'utf8'),
  ].join('\n');
}

export function offline(): Plugin {
  let publicDir = '';
  return {
    name: 'ffd-lab-offline',
    apply: 'build',
    configResolved(config) {
      publicDir = config.publicDir;
    },
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const files = new Map<string, string | Uint8Array>();
        if (publicDir && existsSync(publicDir)) for (const p of filesUnder(publicDir)) files.set(p, readFileSync(join(publicDir, p)));
        for (const out of Object.values(bundle)) files.set(out.fileName, out.type === 'chunk' ? out.code : out.source);
        this.emitFile({ type: 'asset', fileName: SERVICE_WORKER_FILE, source: serviceWorker(files) });
      },
    },
  };
}
