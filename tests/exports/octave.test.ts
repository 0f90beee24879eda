/**
 * The exported .m files give back exactly the numbers that were written: read by the real Octave when it is
 * installed (`octave-cli`, printing every element with %.17g), and always by a strict parser of the thesis's
 * Matlab form. The test log says which of the two ran.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { controlValues, evaluateGrid, exportBundle, exportMatlab, gridCounts, surfaceValues, type Lattice } from '../../src/core';
import { randomLattice } from '../util/random-lattice';
import { ffd } from '../util/ffd';
import { fig38 } from './scenes';
import { describeWithTool, findTool, installHint, run } from './tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-octave-'));

/** Doubles that are easy to get wrong in text: extremes, subnormals, long fractions, exponents. */
const AWKWARD = [0, -0, 0.1 + 0.2, 1 / 3, -2 / 3, 1e-300, 5e-324, -1.7976931348623157e308, 1e21, 123456789012345680000, -1e-7, 2 ** 53 + 2, 0.075];

interface Matrix {
  name: string;
  cols: number;
  values: number[];
}

function cases(): { file: string; matrices: Matrix[] }[] {
  const out: { file: string; matrices: Matrix[] }[] = [];
  const add = (file: string, matrices: Matrix[]) => {
    writeFileSync(join(tmp, file), matrices.map((m) => exportMatlab(m.name, m.values, m.cols, { comment: `${m.name}: test\nsecond line` })).join(''));
    out.push({ file, matrices });
  };
  add('awkward.m', [{ name: 'A', cols: 1, values: AWKWARD }, { name: 'E', cols: 3, values: [] }]);
  for (const seed of [1, 2, 3, 4, 5, 6]) {
    const lat: Lattice = randomLattice(seed * 7919, { maxSize: 5 });
    const counts = gridCounts(lat, 2);
    add(`random${seed}.m`, [
      { name: 'S', cols: lat.dim, values: Array.from(evaluateGrid(lat, counts)) },
      { name: 'dS', cols: lat.dim, values: Array.from(evaluateGrid(lat, counts, { output: 'displacement' })) },
      { name: 'dP', cols: lat.dim, values: Array.from(lat.displacements) },
    ]);
  }
  return out;
}

/**
 * Strict reader of the exported form: "% …" comments, "name = [a b" … "y z];" with single spaces, or
 * "name = zeros(0, n);". Returns the matrices by name; throws on anything else.
 */
function parseM(text: string): Map<string, { cols: number; values: number[] }> {
  const num = /^-?(\d+(\.\d+)?|\.\d+)(e[+-]?\d+)?$/;
  const result = new Map<string, { cols: number; values: number[] }>();
  const lines = text.split('\n');
  if (lines.pop() !== '') throw new Error('must end with a newline');
  let current: { name: string; cols: number; values: number[] } | null = null;
  for (const [k, raw] of lines.entries()) {
    let line = raw;
    if (current === null) {
      if (line.startsWith('%')) continue;
      const empty = /^([A-Za-z]\w*) = zeros\(0, (\d+)\);$/.exec(line);
      if (empty) {
        result.set(empty[1], { cols: Number(empty[2]), values: [] });
        continue;
      }
      const start = /^([A-Za-z]\w*) = \[(.*)$/.exec(line);
      if (!start) throw new Error(`line ${k + 1}: expected "name = [" (got ${JSON.stringify(line)})`);
      current = { name: start[1], cols: -1, values: [] };
      line = start[2];
    }
    const end = line.endsWith('];');
    const cells = (end ? line.slice(0, -2) : line).split(' ');
    for (const c of cells) if (!num.test(c)) throw new Error(`line ${k + 1}: ${JSON.stringify(c)} is not a number`);
    if (current.cols < 0) current.cols = cells.length;
    else if (cells.length !== current.cols) throw new Error(`line ${k + 1}: ${cells.length} cells, expected ${current.cols}`);
    current.values.push(...cells.map(Number));
    if (end) {
      result.set(current.name, { cols: current.cols, values: current.values });
      current = null;
    }
  }
  if (current !== null) throw new Error(`matrix ${current.name} has no closing "];"`);
  return result;
}

const same = (got: number[], want: number[]) => {
  expect(got.length).toBe(want.length);
  got.forEach((v, i) => expect(v === want[i], `element ${i}: ${v} vs ${want[i]}`).toBe(true));
};

describe('.m files read back by a strict parser of the thesis form', () => {
  const octave = findTool('octave-cli', ['--version']);
  console.log(
    `[exports] .m check: strict parser (always)${octave ? `; and ${octave.version} (see the Octave suite)` : `; Octave not installed (${installHint('octave-cli')}), so only the parser ran`}`,
  );
  it('every matrix gives back the same doubles', () => {
    for (const { file, matrices } of cases()) {
      const parsed = parseM(readFileSync(join(tmp, file), 'utf8'));
      for (const m of matrices) {
        const p = parsed.get(m.name);
        expect(p, `${file}: ${m.name}`).toBeDefined();
        expect(p?.cols).toBe(m.cols);
        same(p?.values ?? [], m.values);
      }
    }
  });
  it('the .m files of exportBundle (what ffd export all writes)', () => {
    const lat = fig38();
    const files = new Map(exportBundle(lat, gridCounts(lat, 2)).map((f) => [f.name, f.content]));
    const s = surfaceValues(lat, gridCounts(lat, 2));
    const surface = parseM(files.get('surface.m') ?? '');
    same(surface.get('S')?.values ?? [], Array.from(s.positions));
    same(surface.get('dS')?.values ?? [], Array.from(s.displacements));
    const control = parseM(files.get('control.m') ?? '');
    same(control.get('P0')?.values ?? [], Array.from(lat.base));
    same(control.get('P')?.values ?? [], Array.from(controlValues(lat).positions));
    same(control.get('dP')?.values ?? [], Array.from(lat.displacements));
  });
});

describeWithTool('Octave loads the exported .m', 'octave-cli', ['--version'], (tool) => {
  type Loaded = Map<string, { rows: number; cols: number; values: number[] }>;
  /** One Octave run: sources each file (after clearing), prints rows, cols and every element row by row (printf of an empty matrix would print one empty line). */
  const loadAll = (entries: { file: string; names: string[] }[]): Loaded[] => {
    const code = entries
      .map(({ file, names }) => [`clear all; source('${file}');`, ...names.map((n) => `printf('%d %d\\n', size(${n})); if numel(${n}) > 0, printf('%.17g\\n', ${n}.'); end;`)].join(' '))
      .join(' ');
    // --no-history: Octave 7.3 otherwise may print "error: ignoring const execution_exception& while preparing to exit".
    const r = run(tool.command, ['--no-gui', '--norc', '--no-history', '--quiet', '--eval', code]);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const lines = r.stdout.trim().split('\n');
    let k = 0;
    return entries.map(({ names }) => {
      const out: Loaded = new Map();
      for (const n of names) {
        const [rows, cols] = lines[k++].split(' ').map(Number);
        out.set(n, { rows, cols, values: lines.slice(k, k + rows * cols).map(Number) });
        k += rows * cols;
      }
      return out;
    });
  };
  const load = (file: string, names: string[]) => loadAll([{ file, names }])[0];
  it('every matrix of the test files, element for element', () => {
    const all = cases();
    const loaded = loadAll(all.map(({ file, matrices }) => ({ file: join(tmp, file), names: matrices.map((m) => m.name) })));
    for (const [n, { file, matrices }] of all.entries()) {
      const got = loaded[n];
      for (const m of matrices) {
        const g = got.get(m.name);
        expect(g?.cols, `${file}: ${m.name}`).toBe(m.cols);
        expect(g?.rows).toBe(m.values.length / m.cols);
        same(g?.values ?? [], m.values);
      }
    }
  });
  it('the files of ffd export all --out DIR and ffd eval --format matlab', () => {
    const dir = join(tmp, 'all');
    const r = ffd(['export', 'all', '--out', dir, '--size', '10x12', '--move', '6,8=0.8,0.6', '--move', '8,9=-0.8,-0.9']);
    expect(r.err).toBe('');
    const lat = fig38();
    const s = surfaceValues(lat, gridCounts(lat, 2));
    const surface = load(join(dir, 'surface.m'), ['S', 'dS']);
    same(surface.get('S')?.values ?? [], Array.from(s.positions));
    same(surface.get('dS')?.values ?? [], Array.from(s.displacements));
    const control = load(join(dir, 'control.m'), ['P0', 'P', 'dP']);
    same(control.get('P0')?.values ?? [], Array.from(lat.base));
    same(control.get('P')?.values ?? [], Array.from(controlValues(lat).positions));
    same(control.get('dP')?.values ?? [], Array.from(lat.displacements));
    const e = ffd(['eval', '--size', '3x3x3', '--degree', '2', '--move', '1,1,1=0.1,0.2,0.3', '--format', 'matlab', '--output', 'displacements', '--name', 'D3']);
    expect(e.err).toBe('');
    writeFileSync(join(tmp, 'd3.m'), e.out);
    const d3 = load(join(tmp, 'd3.m'), ['D3']).get('D3');
    expect(d3?.cols).toBe(3);
    expect(d3?.rows).toBe(125);
    expect(d3?.values.reduce((m, v) => Math.max(m, v), 0)).toBeGreaterThan(0);
  });
});
