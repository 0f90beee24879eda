/**
 * Every exported gnuplot script runs in the real gnuplot without a single warning (stderr empty) and writes a
 * non-empty PNG and SVG; the data file has the blocks and scan lines the module promises.
 */
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import { createLattice, exportGnuplot, figureFromLattice, gridCounts, type FigureData, type GnuplotTerminal } from '../../src/core';
import { ffd } from '../util/ffd';
import { fig33, fig38, move } from './scenes';
import { describeWithTool, run } from './tools';


// Real programs and CLI child processes: seconds, not milliseconds, on a busy machine.
vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-gnuplot-'));

const SCENES: [string, () => FigureData][] = [
  ['fig. 3.3 (4×4, density 4)', () => figureFromLattice(fig33(), gridCounts(fig33(), 4))],
  ['fig. 3.8 (10×12, two moves, density 2)', () => figureFromLattice(fig38(), gridCounts(fig38(), 2))],
  ['identity 3×3 quadratic (no displacement block)', () => figureFromLattice(createLattice({ size: [3, 3], degree: 2 }), [5, 5])],
  ['NURBS 5×4 with a 1×9 grid', () => {
    const lat = move(createLattice({ size: [5, 4], basis: 'nurbs', weights: Array.from({ length: 20 }, (_, i) => 1 + (i % 3)) }), [2, 1], [0.4, -0.3]);
    return figureFromLattice(lat, [1, 9]);
  }],
  ['3D 3×3×3 (splot)', () => figureFromLattice(move(createLattice({ size: [3, 3, 3], degree: 2 }), [1, 1, 1], [0.3, 0.2, 0.4]), [5, 5, 5])],
];
const TITLE = `Obr. 3.3: [1;1] by (0.3, 0.4) — it's 50% & a_b^c {x} \\n`;

function isPng(path: string): boolean {
  const b = readFileSync(path);
  return b.length > 1000 && b.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
}
function isSvg(path: string): boolean {
  const t = readFileSync(path, 'utf8');
  return statSync(path).size > 1000 && /<svg[\s>]/.test(t) && t.trimEnd().endsWith('</svg>');
}

describeWithTool('gnuplot runs the exported scripts', 'gnuplot', ['--version'], (tool) => {
  const gnuplot = (args: string[], cwd = tmp) => {
    const r = run(tool.command, args, { cwd });
    expect(r.error, String(r.error)).toBeUndefined();
    expect(r.stderr, `gnuplot ${args.join(' ')}`).toBe('');
    expect(r.status).toBe(0);
    return r;
  };
  let n = 0;
  for (const [name, make] of SCENES) {
    it(`${name}: no terminal in the script; -e "set terminal pngcairo|svg; set output …" draws it`, () => {
      const { script } = exportGnuplot(make(), { title: TITLE });
      const file = join(tmp, `s${++n}.gp`);
      writeFileSync(file, script);
      gnuplot(['-e', `set terminal pngcairo size 640,480; set output '${file}.png'`, file]);
      expect(isPng(`${file}.png`)).toBe(true);
      gnuplot(['-e', `set terminal svg size 640,480; set output '${file}.svg'`, file]);
      expect(isSvg(`${file}.svg`)).toBe(true);
    });
    for (const terminal of ['pngcairo', 'svg'] as GnuplotTerminal[])
      it(`${name}: --terminal ${terminal}, data file beside the script`, () => {
        const dir = mkdtempSync(join(tmp, 'out-'));
        const fig = make();
        const { script, data } = exportGnuplot(fig, { inline: false, terminal, title: TITLE });
        writeFileSync(join(dir, 'figure.gp'), script);
        writeFileSync(join(dir, 'figure.dat'), data ?? '');
        gnuplot(['figure.gp'], dir);
        expect(terminal === 'svg' ? isSvg(join(dir, 'figure.svg')) : isPng(join(dir, 'figure.png'))).toBe(true);
        // The blocks gnuplot sees: one index per block; the surface has every point twice (a row and a column).
        const moved = fig.displacements ? Array.from(fig.displacements).some((v) => v !== 0) : false;
        const st = gnuplot(['-e', `set print '-'; stats 'figure.dat' using 1 nooutput; print STATS_blocks; stats 'figure.dat' index 1 using 1 nooutput; print STATS_records`], dir);
        const [blocks, surfaceRecords] = st.stdout.trim().split('\n').map(Number);
        expect(blocks).toBe(moved ? 5 : 4);
        const axes = fig.counts.filter((c) => c > 1).length;
        expect(surfaceRecords).toBe(fig.counts.reduce((a, b) => a * b, 1) * axes);
      });
  }
  it('the wxt script differs only in its terminal line and runs on another terminal (gnuplot-nox has no wxt)', () => {
    const fig = SCENES[0][1]();
    const wxt = exportGnuplot(fig, { terminal: 'wxt', width: 600, height: 400 }).script;
    const plain = exportGnuplot(fig).script;
    const lines = wxt.split('\n');
    const at = lines.indexOf('set terminal wxt size 600,400 persist');
    expect(at).toBeGreaterThan(0);
    expect([...lines.slice(0, at), ...lines.slice(at + 1)].join('\n').replace('# Run: gnuplot FILE.gp', '')).toBe(
      plain.replace(/^# Sets no terminal: .*$/m, ''),
    );
    const terminals = run(tool.command, ['-e', 'set terminal']).stdout + run(tool.command, ['-e', 'set terminal']).stderr;
    console.log(`[exports] gnuplot wxt terminal ${/\bwxt\b/.test(terminals) ? 'is available' : 'is not built in (gnuplot-nox): the wxt script runs with its terminal line set to dumb'}`);
    const file = join(tmp, 'wxt-dumb.gp');
    writeFileSync(file, wxt.replace('set terminal wxt size 600,400 persist', 'set terminal dumb size 100,40'));
    const r = gnuplot([file]);
    expect(r.stdout.length).toBeGreaterThan(1000);
  });
  it('a title with unmatched braces ("}}{") draws without a warning, with and without a terminal in the script', () => {
    // gnuplot 5.4 runs its enhanced-text parser over a `noenhanced` title while laying out the plot.
    const title = '}}{ unmatched } and { braces';
    const fig = SCENES[0][1]();
    const { script } = exportGnuplot(fig, { title });
    expect(script).toMatch(/^set title '\}\}\{ unmatched \} and \{ braces' noenhanced$/m);
    const file = join(tmp, 'braces.gp');
    writeFileSync(file, script);
    gnuplot(['-e', `set terminal svg size 640,480; set output '${file}.svg'`, file]);
    gnuplot(['-e', `set terminal pngcairo size 640,480; set output '${file}.png'`, file]);
    expect(isPng(`${file}.png`)).toBe(true);
    for (const terminal of ['pngcairo', 'svg'] as GnuplotTerminal[]) {
      const dir = mkdtempSync(join(tmp, 'braces-'));
      const g = exportGnuplot(fig, { inline: false, terminal, title });
      writeFileSync(join(dir, 'figure.gp'), g.script);
      writeFileSync(join(dir, 'figure.dat'), g.data ?? '');
      gnuplot(['figure.gp'], dir);
    }
  });
  it('ffd --lang cs: the Czech legend and decimalsign run without a warning (stdout and --out DIR with the data file)', () => {
    const args = ['--lang', 'cs', 'eval', '--size', '3x3', '--move', '1,1=0.3,0.4', '--density', '4', '--format', 'gnuplot'];
    const r = ffd([...args, '--terminal', 'svg']);
    expect(r.err).toBe('');
    expect(r.out).toMatch(/^set decimalsign ','$/m);
    expect(r.out).toContain("title 'nedeformovaná mřížka'");
    const dir = mkdtempSync(join(tmp, 'cs-'));
    writeFileSync(join(dir, 'f.gp'), r.out);
    gnuplot(['f.gp'], dir);
    expect(isSvg(join(dir, 'figure.svg'))).toBe(true);
    const svg = readFileSync(join(dir, 'figure.svg'), 'utf8');
    for (const word of ['nedeformovaná mřížka', 'plocha', 'řídicí polygon', 'řídicí body']) expect(svg).toContain(word);
    expect(svg).toMatch(/>\s*0,5\s*</);
    const out = join(tmp, 'cs-out');
    expect(ffd([...args, '--terminal', 'png', '--out', out]).err).toBe('');
    expect(readFileSync(join(out, 'figure.dat'), 'utf8')).toMatch(/^# index 0: nedeformovaná mřížka \(x y\)\n0\t0\n/);
    gnuplot(['figure.gp'], out);
    expect(isPng(join(out, 'figure.png'))).toBe(true);
  });
  it('ffd eval --format gnuplot: stdout piped into gnuplot -e "set terminal pngcairo; set output …" -', () => {
    const r = ffd(['eval', '--move', '1,1=0.3,0.4', '--density', '4', '--format', 'gnuplot', '--title', TITLE]);
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    expect(r.out).not.toMatch(/^set (terminal|output)/m);
    const png = join(tmp, 'cli.png');
    const g = run(tool.command, ['-e', `set terminal pngcairo; set output '${png}'`, '-'], { input: r.out });
    expect(g.stderr).toBe('');
    expect(g.status).toBe(0);
    expect(isPng(png)).toBe(true);
  });
  it('ffd eval --format gnuplot --terminal svg --out DIR, then gnuplot figure.gp in DIR; --terminal png on stdout', () => {
    const dir = join(tmp, 'cli-out');
    const r = ffd(['eval', '--size', '10x12', '--move', '6,8=0.8,0.6', '--move', '8,9=-0.8,-0.9', '--density', '4', '--format', 'gnuplot', '--terminal', 'svg', '--out', dir]);
    expect(r.err).toBe('');
    expect(r.out.trim().split('\n')).toEqual([join(dir, 'figure.gp'), join(dir, 'figure.dat')]);
    gnuplot(['figure.gp'], dir);
    expect(isSvg(join(dir, 'figure.svg'))).toBe(true);
    const s = ffd(['eval', '--move', '1,1=0.9,0.6', '--format', 'gnuplot', '--terminal', 'png']);
    expect(s.out).toMatch(/^set terminal pngcairo size 800,600 background rgb 'white'\nset output 'figure.png'$/m);
    const sdir = mkdtempSync(join(tmp, 'stdout-'));
    writeFileSync(join(sdir, 'f.gp'), s.out);
    gnuplot(['f.gp'], sdir);
    expect(isPng(join(sdir, 'figure.png'))).toBe(true);
  });
});
