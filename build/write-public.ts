/**
 * `npm run public`: writes the generated files of public/ (build/public-files.ts) and rasterises the icon's PNGs
 * with rsvg-convert. Run it after changing a preset, a built-in model or the icon, and commit the result.
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ICON_SIZES, ICON_SVG, iconPng, publicTextFiles } from './public-files';

const PUBLIC = fileURLToPath(new URL('../public/', import.meta.url));

for (const [path, text] of publicTextFiles()) {
  mkdirSync(dirname(join(PUBLIC, path)), { recursive: true });
  writeFileSync(join(PUBLIC, path), text);
  console.log(`public/${path}`);
}
for (const size of ICON_SIZES) {
  execFileSync('rsvg-convert', ['-w', String(size), '-h', String(size), join(PUBLIC, ICON_SVG), '-o', join(PUBLIC, iconPng(size))]);
  console.log(`public/${iconPng(size)}`);
}
