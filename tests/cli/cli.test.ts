/** The `ffd` command as a user runs it: a child process, stdout, stderr and the exit status. */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { bernstein, cylinder, parseScene, serializeObj } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-cli-'));

describe('ffd eval', () => {
  it('reproduces thesis table 3.1 (ties rounded half away from zero, docs/thesis.md#the-tie-cell)', () => {
    const r = ffd(['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'table']);
    expect(r.code).toBe(0);
    const rows = r.out.trim().split('\n').map((l) => l.split('\t'));
    expect(rows.length).toBe(7);
    expect(rows[1]).toEqual(['0;0', '0.11;0.07', '0.14;0.09', '0.12;0.08', '0.07;0.05', '0.02;0.01', '0;0']);
    expect(rows[2]).toEqual(['0;0', '0.14;0.09', '0.18;0.12', '0.15;0.1', '0.09;0.06', '0.03;0.02', '0;0']);
    expect(rows[3]).toEqual(['0;0', '0.12;0.08', '0.15;0.1', '0.13;0.08', '0.08;0.05', '0.02;0.02', '0;0']);
    expect(rows[4]).toEqual(['0;0', '0.07;0.05', '0.09;0.06', '0.08;0.05', '0.04;0.03', '0.01;0.01', '0;0']);
    expect(rows[5]).toEqual(['0;0', '0.02;0.01', '0.03;0.02', '0.02;0.02', '0.01;0.01', '0;0', '0;0']);
    for (const i of [0, 6]) expect(rows[i]).toEqual(new Array(7).fill('0;0'));
  });
  it('de Boor and Bernstein print identical tables, with decimal comma on request', () => {
    const a = ffd(['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'table', '--method', 'deboor', '--decimal', 'comma']);
    const b = ffd(['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'table', '--method', 'bernstein', '--decimal', 'comma']);
    expect(a.code).toBe(0);
    expect(a.out).toBe(b.out);
    expect(a.out.split('\n')[1].split('\t')[1]).toBe('0,11;0,07');
  });
  it('CSV: header, parameters, positions and displacements in full precision', () => {
    const r = ffd(['eval', '--move', '1,1=0.3,0.4', '--density', '4']);
    expect(r.code).toBe(0);
    const lines = r.out.trim().split('\n');
    expect(lines[0]).toBe('a,b,u,v,x,y,dx,dy');
    expect(lines.length).toBe(1 + 13 * 13);
    const row = lines[1 + 4 * 13 + 4].split(',').map(Number); // a = b = 4: u = v = 1/3
    expect(row.slice(0, 4)).toEqual([4, 4, 1 / 3, 1 / 3]);
    const w = bernstein(3, 1, 1 / 3) ** 2;
    expect(row[6]).toBeCloseTo(0.3 * w, 15);
    expect(row[7]).toBeCloseTo(0.4 * w, 15);
    expect(row[4]).toBeCloseTo(1 + 0.3 * w, 14);
    expect(row[5]).toBeCloseTo(1 + 0.4 * w, 14);
  });
  it('3D CSV header and JSON output', () => {
    const r = ffd(['eval', '--size', '3x3x3', '--degree', '2', '--grid', '2', '--move', '1,1,1=0,0,1']);
    expect(r.out.split('\n')[0]).toBe('a,b,c,u,v,w,x,y,z,dx,dy,dz');
    expect(r.out.trim().split('\n').length).toBe(9);
    const j = ffd(['eval', '--grid', '3x2', '--format', 'json', '--output', 'displacements', '--move', '0,0=1,2']);
    const doc = JSON.parse(j.out);
    expect(doc.counts).toEqual([3, 2]);
    expect(doc.values[0]).toEqual([1, 2]);
    expect(doc.values.length).toBe(6);
  });
  it('text format: one point per line, tab-separated (the thesis format)', () => {
    const r = ffd(['eval', '--density', '1', '--format', 'text']);
    const lines = r.out.trim().split('\n');
    expect(lines.length).toBe(16);
    const cells = lines[5].split('\t').map(Number);
    expect(cells.length).toBe(2);
    expect(cells[0]).toBeCloseTo(1, 14);
    expect(cells[1]).toBeCloseTo(1, 14);
    const rounded = ffd(['eval', '--density', '1', '--format', 'text', '--digits', '3']);
    expect(rounded.out.trim().split('\n')[5]).toBe('1.000\t1.000');
  });
});

describe('ffd map and ffd scene', () => {
  it('maps points: inside deformed, outside unchanged, header and comments skipped', () => {
    const file = join(tmp, 'pts.csv');
    writeFileSync(file, 'x,y\n# a comment\n1,1\n\n5,5\n1.5,0.75\n');
    const r = ffd(['map', '--points', file, '--move', '1,1=0.3,0.4']);
    expect(r.code).toBe(0);
    const lines = r.out.trim().split('\n');
    expect(lines[0]).toBe('x,y,X,Y');
    const p = lines[1].split(',').map(Number);
    const w = bernstein(3, 1, 1 / 3) ** 2;
    expect(p[2]).toBeCloseTo(1 + 0.3 * w, 14);
    expect(lines[2]).toBe('5,5,5,5');
    expect(lines.length).toBe(4);
  });
  it('reads points from standard input', () => {
    const r = ffd(['map', '--points', '-'], '0,0\n3,3\n');
    expect(r.out.trim().split('\n').slice(1)).toEqual(['0,0,0,0', '3,3,3,3']);
  });
  it('scene prints a scene that --scene reads back to the same evaluation', () => {
    const s = ffd(['scene', '--size', '6x5', '--degree', '3,2', '--basis', 'nurbs', '--weight', '2,2=3', '--move', '2,2=0.5,-0.5']);
    expect(s.code).toBe(0);
    const lat = parseScene(s.out).lattice;
    expect(lat.weights![12]).toBe(3);
    const file = join(tmp, 'scene.json');
    writeFileSync(file, s.out);
    const a = ffd(['eval', '--scene', file, '--density', '2']);
    const b = ffd(['eval', '--size', '6x5', '--degree', '3,2', '--basis', 'nurbs', '--weight', '2,2=3', '--move', '2,2=0.5,-0.5', '--density', '2']);
    expect(a.code).toBe(0);
    expect(a.out).toBe(b.out);
  });
  it('scene --scene keeps the file\'s name, with the edits on top', () => {
    const file = join(tmp, 'named.json');
    writeFileSync(file, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], name: 'bump' }));
    const s = ffd(['scene', '--scene', file, '--move', '1,1=0.5,0']);
    expect(s.code).toBe(0);
    const scene = parseScene(s.out);
    expect(scene.name).toBe('bump');
    expect(scene.lattice.displacements[(1 * 4 + 1) * 2]).toBe(0.5);
  });
});

describe('ffd bench', () => {
  it('reports every method with medians, throughput and ratios (values, not speed, are asserted)', () => {
    const r = ffd(['bench', '--lattice', '4x4', '--grid', '64', '--runs', '3', '--json']);
    expect(r.code).toBe(0);
    const doc = JSON.parse(r.out);
    expect(doc.rows.map((x: { method: string }) => x.method)).toEqual(['deboor', 'pointwise', 'bernstein', 'fast', 'fast (f32 out)']);
    for (const row of doc.rows) {
      expect(row.runs).toBe(3);
      expect(row.medianMs).toBeGreaterThan(0);
      expect(row.minMs).toBeLessThanOrEqual(row.medianMs);
      expect(row.maxMs).toBeGreaterThanOrEqual(row.medianMs);
      expect(row.mptsPerS).toBeCloseTo(row.points / row.medianMs / 1e3, 9);
      expect(row.vsDeboor).toBeCloseTo(row.mptsPerS / doc.rows[0].mptsPerS, 9);
    }
    const text = ffd(['bench', '--lattice', '5x5', '--grid', '32', '--runs', '1']);
    expect(text.out).toMatch(/^FFD Lab benchmark — lattice 5×5/);
    expect(text.out).not.toMatch(/bernstein/);
  });
});

describe('errors: one line on stderr, non-zero exit, no stack trace', () => {
  const cases: [string[], RegExp][] = [
    [['eval', '--size', '6x6', '--method', 'bernstein'], /method needs a Bézier lattice .*axis u has size 6 and degree 3/],
    [['eval', '--size', '4y4'], /--size must look like NxM or NxMxK with whole numbers \(got "4y4"\)/],
    [['eval', '--frobnicate'], /unknown option --frobnicate for "ffd eval"/],
    [['eval', '--density'], /option --density needs a value/],
    [['eval', '--density', '0'], /--density must be an integer from 1 to 4096 \(got "0"\)/],
    [["eval", "--format", "xml"], /--format must be one of csv, json, text, table, latex, .* \(got "xml"\)/],
    [['eval', '--move', '4,1=0.1,0.1'], /--move 4,1=0.1,0.1: index 1 must be an integer from 0 to 3 \(got 4\)/],
    [['eval', '--move', '1,1=0.1'], /--move value must be 2 comma-separated numbers \(got "0.1"\)/],
    [['eval', '--degree', '7'], /degree\[u\] must be an integer from 1 to 10|size\[u\] must be an integer of at least degree \+ 1 = 8 \(got 4\)/],
    [['eval', '--scene', '/nonexistent/s.json'], /cannot read scene file "\/nonexistent\/s.json" \(no such file\)/],
    [['eval', '--scene', 'x.json', '--size', '4x4'], /--size cannot be combined with --scene/],
    [['map'], /ffd map needs either --points FILE.csv .* or --mesh FILE.obj\|FILE.stl/],
    [['frob'], /unknown command "frob"/],
    [['eval', '--weight', '1,1=2'], /--weight needs --basis nurbs/],
  ];
  for (const [args, message] of cases)
    it(args.join(' '), () => {
      const r = ffd(args);
      expect(r.code).toBe(2);
      expect(r.out).toBe('');
      const lines = r.err.trim().split('\n');
      expect(lines.length).toBe(1);
      expect(lines[0]).toMatch(/^ffd: /);
      expect(lines[0]).toMatch(message);
      expect(r.err).not.toMatch(/\n\s+at /);
    });
  it('a bad points file names the line', () => {
    const file = join(tmp, 'bad.csv');
    writeFileSync(file, '1,1\n2,abc\n');
    const r = ffd(['map', '--points', file]);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/line 2: "abc" is not a finite number/);
  });
  it('a bad scene file names the field', () => {
    const file = join(tmp, 'bad.json');
    writeFileSync(file, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], basis: 'nurbs', weights: [1] }));
    const r = ffd(['eval', '--scene', file]);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/^ffd: scene\.weights must have one weight per control point \(16\) \(got 1\)/);
  });
});

describe('ffd map --mesh', () => {
  it('deforms an OBJ bar through a fitted Bernstein lattice and writes STL and OBJ', async () => {
    const { cylinder, serializeObj, parseStl, parseObj, meshBounds } = await import('../../src/core');
    const src = join(tmp, 'bar.obj');
    writeFileSync(src, serializeObj(cylinder(0.25, 2, 16, 8)));
    const stl = join(tmp, 'bar.stl');
    const moves = [0, 1, 2].flatMap((i) => [0, 1, 2].flatMap((j) => ['--move', `${i},${j},3=0,0,0.5`]));
    const r = ffd(['map', '--mesh', src, '--size', '3x3x4', '--basis', 'bernstein', '--fit', '0.05', ...moves, '--out', stl]);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/^ffd map: 146 vertices, 288 triangles → /);
    const { readFileSync } = await import('node:fs');
    const b = meshBounds(parseStl(new Uint8Array(readFileSync(stl))).positions);
    expect(b[5]).toBeCloseTo(1 + 0.5 * (2.1 / 2.2) ** 3, 6); // float32 STL
    const obj = ffd(['map', '--mesh', src, '--size', '3x3x4', '--basis', 'bernstein', '--fit', '0.05', ...moves]);
    const m = parseObj(obj.out);
    expect(meshBounds(m.positions)[5]).toBeCloseTo(1 + 0.5 * (2.1 / 2.2) ** 3, 12);
  });
  it('refuses a 2D lattice, binary STL on stdout and unknown extensions', () => {
    const src = join(tmp, 'bar-refused.obj');
    writeFileSync(src, serializeObj(cylinder(0.25, 2, 16, 8)));
    expect(ffd(['map', '--mesh', src]).err).toMatch(/--mesh needs a 3D lattice/);
    expect(ffd(['map', '--mesh', src, '--size', '3x3x3', '--mesh-format', 'stl']).err).toMatch(/binary STL is not written to standard output/);
    expect(ffd(['map', '--mesh', join(tmp, 'bar.ply'), '--size', '3x3x3']).err).toMatch(/--mesh must name an .obj or .stl file/);
  });
});

describe('ffd bench --thesis', () => {
  it('re-runs tables 3.3–3.5 with the 2017 numbers beside ours', () => {
    const r = ffd(['bench', '--thesis', '--runs', '2', '--json']);
    expect(r.code).toBe(0);
    const doc = JSON.parse(r.out);
    expect(doc.thesis.map((t: { deboorMs: number }) => t.deboorMs)).toEqual([5.64, 14.7, 40.3, 275]);
    expect(doc.rows.length).toBe(4);
    for (const row of doc.rows) for (const t of row) expect(t.times.length).toBe(2);
    const text = ffd(['bench', '--thesis', '--runs', '1']);
    expect(text.out.split('\n')[2]).toMatch(/^\s+1\s+16 \|\s+5\.64\s+0\.56\s+10\.1 \|/);
    expect(ffd(['bench', '--thesis', '--grid', '64']).err).toMatch(/--grid cannot be combined with --thesis/);
  });
});

describe('ffd bench --manip', () => {
  it('times each option variant per drag: plain and noFold, the fraction noFold applied (not a timed test)', { timeout: 60_000 }, () => {
    const r = ffd(['bench', '--manip', '--lattice', '8x8', '--runs', '2', '--json']);
    expect(r.code).toBe(0);
    const doc = JSON.parse(r.out);
    expect(doc.lattice).toEqual([8, 8]);
    const rows = doc.rows as { variant: string; drag: string; runs: number; medianMs: number; fraction: number | null }[];
    const variants = ['plain (min-norm)', 'noFold', 'membrane', 'bending', 'bending + noFold', 'mirror y', 'C¹ at side u0', 'lock: x only'];
    const drags = ['small (0.2 spacing)', 'folding (1.5 spacings)'];
    expect(rows.map((x) => `${x.variant} / ${x.drag}`)).toEqual(drags.flatMap((d) => variants.map((v) => `${v} / ${d}`)));
    for (const x of rows) expect([x.runs, x.medianMs >= 0]).toEqual([2, true]);
    const row = (v: string, d: number) => rows.find((x) => x.variant === v && x.drag === drags[d])!;
    expect(row('noFold', 0).fraction).toBe(1);
    expect(row('noFold', 1).fraction).toBeGreaterThan(0.5);
    expect(row('noFold', 1).fraction).toBeLessThan(1);
    // Options without noFold apply the whole step and report no fraction.
    expect(row('bending', 1).fraction).toBeNull();
    const text = ffd(['bench', '--manip', '--lattice', '6x6', '--runs', '1']);
    expect(text.out).toMatch(/^FFD Lab direct-manipulation benchmark — uniform cubic 6×6 lattice/);
    expect(text.out).toMatch(/load average/);
    expect(ffd(['bench', '--manip', '--grid', '64']).err).toMatch(/--grid cannot be combined with --manip/);
  });
});
