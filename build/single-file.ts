/**
 * `npm run build:single` (vite build --mode single): the whole page in one file, dist-single/ffd-lab.html, that
 * works opened from a USB stick (file://). The script, the stylesheet, the fonts (WOFF2, as data: URLs; the WOFF
 * fallbacks are dropped, every browser that runs the page reads WOFF2) and the favicon are inlined; the manifest
 * is left out and no service worker is registered (src/ui/offline.ts). Its Content-Security-Policy allows its own
 * inline script and stylesheet by their SHA-256 hashes — 'self' names no origin for a file:// page — and fonts and
 * images from data: (and blob:, for downloads and pictures), nothing else.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { extname, join, posix } from 'node:path';
import type { Plugin, Rolldown } from 'vite';

type OutputAsset = Rolldown.OutputAsset;
type OutputChunk = Rolldown.OutputChunk;

export const SINGLE_FILE_MODE = 'single';
export const SINGLE_FILE_NAME = 'ffd-lab.html';

const MIME: Record<string, string> = {
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

const sha256 = (text: string): string => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
const dataUrl = (name: string, bytes: Uint8Array | string): string =>
  `data:${MIME[extname(name)] ?? 'application/octet-stream'};base64,${Buffer.from(bytes).toString('base64')}`;

/** The single file's policy: only the inline script and stylesheet with these hashes, fonts and images from data:. */
export function singleFilePolicy(scriptHash: string, styleHash: string): string {
  return [
    "default-src 'none'",
    `script-src ${scriptHash}`,
    `style-src ${styleHash}`,
    'font-src data:',
    'img-src data: blob:',
    "base-uri 'none'",
    "form-action 'none'",
    "object-src 'none'",
  ].join('; ');
}

function fail(what: string): never {
  throw new Error(`build:single: ${what}`);
}

/** The stylesheet with every url(./asset) replaced by its data: URL (WOFF fallbacks dropped from the src lists). */
function inlineCss(css: OutputAsset, bundle: Rolldown.OutputBundle): string {
  const dir = posix.dirname(css.fileName);
  return String(css.source)
    .replace(/,\s*url\([^)]*\.woff\)\s*format\(["']woff["']\)/g, '')
    .replace(/url\(\s*["']?(\.\/[^)"']+)["']?\s*\)/g, (_m, ref: string) => {
      const asset = bundle[posix.join(dir, ref)];
      if (asset?.type !== 'asset') fail(`${css.fileName} refers to ${ref}, which the build did not write`);
      return `url(${dataUrl(asset.fileName, asset.source)})`;
    });
}

export function singleFile(publicDir: string): Plugin {
  return {
    name: 'ffd-lab-single-file',
    apply: 'build',
    transformIndexHtml: {
      order: 'pre',
      // The manifest makes no sense for a file; the favicon (public/) becomes a data: URL.
      handler: (html) =>
        html
          .replace(/\s*<link rel="manifest"[^>]*>/, '')
          .replace(/(<link rel="icon"[^>]*href=")\/([^"]+)"/, (_m, head: string, path: string) => `${head}${dataUrl(path, readFileSync(join(publicDir, path)))}"`),
    },
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const page = bundle['index.html'];
        if (page?.type !== 'asset') fail('the build wrote no index.html');
        const chunks = Object.values(bundle).filter((o): o is OutputChunk => o.type === 'chunk');
        if (chunks.length !== 1) fail(`the script must be one chunk to inline, got ${chunks.map((c) => c.fileName).join(', ')}`);
        const code = chunks[0].code.replace(/<\/(script)/gi, '<\\/$1');
        if (/<!--/.test(code)) fail('the script holds "<!--", which an inline <script> cannot carry');
        const css = Object.values(bundle).filter((o): o is OutputAsset => o.type === 'asset' && o.fileName.endsWith('.css'));
        const style = css.map((c) => inlineCss(c, bundle)).join('\n');
        const meta = `<meta http-equiv="Content-Security-Policy" content="${singleFilePolicy(sha256(code), sha256(style))}">`;
        // The script last: its text may hold "<head>" or "</head>".
        const html = String(page.source)
          .replace('<head>', () => `<head>\n    ${meta}`)
          .replace(/\s*<link rel="modulepreload"[^>]*>/g, '')
          .replace(/\s*<link rel="stylesheet"[^>]*>/g, '')
          .replace('</head>', () => `  <style>${style}</style>\n  </head>`)
          .replace(/<script type="module"[^>]*src="[^"]*"[^>]*><\/script>/, () => `<script type="module">${code}</script>`);
        for (const name of Object.keys(bundle)) {
          if (name !== 'index.html' && html.includes(name.split('/').pop()!)) fail(`the page still refers to ${name}`);
          delete bundle[name];
        }
        this.emitFile({ type: 'asset', fileName: SINGLE_FILE_NAME, source: html });
      },
    },
  };
}
