// Makes this machine ready for the tests before they run (`npm run test:unit` and `npm run test:e2e` call it;
// `npm test` runs both). Each tool the tests need is looked for; what is missing is installed from Debian's
// packages when this user is root and apt-get is there (as in CI and in containers), saying what it does;
// otherwise it stops with the one command that installs it. Usage: node e2e/setup-machine.mjs unit|e2e|all
import { spawnSync } from 'node:child_process';
import { findChromium } from './chromium-path.mjs';

/**
 * What the tests need, with the Debian packages that provide it. `groups`: the suites that need it (unit: Vitest,
 * whose GPU suite uses Chromium's Vulkan SwiftShader and whose export suites run the real consumers of the
 * exports; e2e: Playwright). `present()` says whether the machine has it now.
 */
const NEEDS = [
  { what: 'Chromium (Playwright, and the Vulkan SwiftShader of the GPU tests)', groups: ['unit', 'e2e'], packages: ['chromium'], present: () => findChromium().path !== null },
  { what: 'a system font (Chromium does not start without one)', groups: ['unit', 'e2e'], packages: ['fonts-dejavu-core'], present: () => lines('fc-list', [':']) > 0 },
  { what: 'gnuplot (runs the exported .gp scripts)', groups: ['unit'], packages: ['gnuplot-nox'], present: () => runs('gnuplot', ['--version']) },
  { what: 'pdflatex (compiles the exported LaTeX)', groups: ['unit'], packages: ['texlive-latex-base'], present: () => runs('pdflatex', ['--version']) },
  { what: 'booktabs (the booktabs table export)', groups: ['unit'], packages: ['texlive-latex-recommended'], present: () => kpse('booktabs.sty') },
  { what: 'TikZ (the TikZ figure exports)', groups: ['unit'], packages: ['texlive-pictures'], present: () => kpse('tikz.sty') },
  { what: 'Octave (loads the exported .m files)', groups: ['unit'], packages: ['octave'], present: () => runs('octave-cli', ['--version']) },
  { what: 'rsvg-convert (renders the exported SVG)', groups: ['unit'], packages: ['librsvg2-bin'], present: () => runs('rsvg-convert', ['--version']) },
  { what: "VTK for Debian's /usr/bin/python3 (reads the exported .vts/.vtu/.vtp/.vtk files)", groups: ['unit'], packages: ['python3-vtk9'], present: () => runs('/usr/bin/python3', ['-c', 'import vtk']) },
  { what: "numpy for Debian's /usr/bin/python3 (runs pyGeo's PLOT3D reading lines on the exported .xyz files)", groups: ['unit'], packages: ['python3-numpy'], present: () => runs('/usr/bin/python3', ['-c', 'import numpy']) },
];

function runs(command, args) {
  const r = spawnSync(command, args, { stdio: 'ignore', timeout: 60_000 });
  return !r.error && r.status === 0;
}
function lines(command, args) {
  const r = spawnSync(command, args, { encoding: 'utf8', timeout: 60_000 });
  return r.error || r.status !== 0 ? 0 : r.stdout.split('\n').filter((l) => l.trim() !== '').length;
}
function kpse(file) {
  const r = spawnSync('kpsewhich', [file], { encoding: 'utf8', timeout: 60_000 });
  return !r.error && r.status === 0 && r.stdout.trim() !== '';
}

const group = process.argv[2] ?? 'all';
if (!['unit', 'e2e', 'all'].includes(group)) {
  console.error(`setup-machine: the group must be unit, e2e or all (got "${group}")`);
  process.exit(2);
}
const wanted = NEEDS.filter((n) => group === 'all' || n.groups.includes(group));
const missing = wanted.filter((n) => !n.present());
if (missing.length === 0) {
  console.log(`setup-machine: everything the ${group === 'all' ? '' : `${group} `}tests need is installed`);
  process.exit(0);
}

const packages = [...new Set(missing.flatMap((n) => n.packages))];
const command = `apt-get install -y --no-install-recommends ${packages.join(' ')}`;
const root = typeof process.getuid === 'function' && process.getuid() === 0;
for (const n of missing) console.log(`setup-machine: missing ${n.what}`);
if (!root || !runs('apt-get', ['--version'])) {
  console.error(
    `setup-machine: the tests need what is listed above. Install it with:\n  sudo apt-get update && sudo ${command}\n` +
      `(or point CHROMIUM_PATH at a Chromium of your own), then run the tests again.`,
  );
  process.exit(1);
}
console.log(`setup-machine: installing as root: apt-get update && ${command}`);
const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
for (const args of [['update'], ['install', '-y', '--no-install-recommends', ...packages]]) {
  const r = spawnSync('apt-get', args, { stdio: 'inherit', env });
  if (r.error || r.status !== 0) {
    console.error(`setup-machine: apt-get ${args.join(' ')} failed (status ${r.status ?? r.error?.message})`);
    process.exit(1);
  }
}
const still = missing.filter((n) => !n.present());
if (still.length > 0) {
  console.error(`setup-machine: still missing after the install: ${still.map((n) => n.what).join('; ')}`);
  process.exit(1);
}
console.log('setup-machine: installed; the tests can run');
