/**
 * The `ffd` command against careless or malicious input: endless inputs, work that cannot fit, extreme weights,
 * links and existing files as outputs, odd numbers. Every refusal is one line "ffd: …", exit 2, nothing written.
 * Child processes on a busy 2-core machine: the time limits are generous; the peak memory (VmHWM, sampled from
 * /proc) and the exit status are what is asserted, the time is printed.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, lstatSync, mkdirSync, mkdtempSync, openSync, readFileSync, readdirSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { serializeBinaryStl, subdividedBox } from '../../src/core';
import { ffd, ROOT } from '../util/ffd';

vi.setConfig({ testTimeout: 180_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-hostile-'));
const NUL = process.platform === 'linux' ? '/dev/zero' : '';

interface Measured {
  code: number | null;
  out: string;
  err: string;
  /** Peak resident memory in MB (the last VmHWM read before the process ended). */
  peakMB: number;
  seconds: number;
}

/** Runs ffd with stdin from `stdin` ('zero': /dev/zero itself; 'pipe': a pipe fed from /dev/zero), sampling VmHWM. */
function measure(args: readonly string[], stdin?: 'zero' | 'pipe'): Promise<Measured> {
  return new Promise((done) => {
    let feeder: ChildProcess | undefined;
    let input: 'ignore' | number | NodeJS.ReadableStream = 'ignore';
    if (stdin === 'zero') input = openSync(NUL, 'r');
    if (stdin === 'pipe') {
      feeder = spawn('cat', [NUL], { stdio: ['ignore', 'pipe', 'ignore'] });
      input = feeder.stdout!;
    }
    const start = process.hrtime.bigint();
    const child = spawn(process.execPath, ['--import', 'tsx', join(ROOT, 'src/cli/main.ts'), ...args], {
      cwd: ROOT,
      env: { ...process.env, FFD_DEBUG: '' },
      stdio: [typeof input === 'object' ? 'pipe' : input, 'pipe', 'pipe'],
    });
    if (typeof input === 'object') {
      input.pipe(child.stdin!);
      child.stdin!.on('error', () => {});
    }
    let out = '', err = '', peak = 0;
    child.stdout!.on('data', (d) => (out += d));
    child.stderr!.on('data', (d) => (err += d));
    const sample = setInterval(() => {
      try {
        const m = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${child.pid}/status`, 'utf8'));
        if (m) peak = Math.max(peak, Number(m[1]) / 1024);
      } catch {
        // the process has just ended
      }
    }, 5);
    const killer = setTimeout(() => child.kill('SIGKILL'), 120_000);
    child.on('exit', (code) => {
      clearInterval(sample);
      clearTimeout(killer);
      feeder?.kill();
      const seconds = Number(process.hrtime.bigint() - start) / 1e9;
      child.on('close', () => done({ code, out, err, peakMB: peak, seconds }));
    });
  });
}

/** One line "ffd: …" on stderr, exit 2, no stack trace. */
function refused(r: { code: number | null; err: string; out?: string }, message: RegExp): void {
  expect(r.code, r.err).toBe(2);
  expect(r.err.trimEnd().split('\n'), r.err).toHaveLength(1);
  expect(r.err).toMatch(/^ffd: /);
  expect(r.err).toMatch(message);
  expect(r.err).not.toMatch(/\n\s+at |heap out of memory|internal error/);
}

describe.runIf(NUL)('endless inputs stop at the limit', () => {
  const zeroObj = join(tmp, 'zero.obj');
  symlinkSync(NUL, zeroObj);
  const cases: [string, string[], 'zero' | 'pipe' | undefined, RegExp][] = [
    ['eval --scene /dev/zero', ['eval', '--scene', NUL], undefined, /cannot read scene file "\/dev\/zero" \(it is a device, not a file or a pipe\)/],
    ['eval --scene - < /dev/zero', ['eval', '--scene', '-'], 'zero', /cannot read scene file "-" \(it is a device/],
    ['eval --scene - from a pipe of zeros', ['eval', '--scene', '-'], 'pipe', /scene file "-" is larger than 64 MiB \(more than 67108864 bytes arrived\), the most FFD Lab reads \(MAX_INPUT_BYTES\)/],
    ['map --points /dev/zero', ['map', '--points', NUL], undefined, /cannot read points file "\/dev\/zero" \(it is a device/],
    ['map --mesh through a link to /dev/zero', ['map', '--size', '3x3x3', '--mesh', zeroObj], undefined, /cannot read mesh file ".*zero\.obj" \(it is a device/],
  ];
  for (const [name, args, stdin, message] of cases)
    it(`${name}: exit 2 with one line, under 200 MB`, async () => {
      const r = await measure(args, stdin);
      console.log(`[hostile] ffd ${name}: exit ${r.code} after ${r.seconds.toFixed(2)} s, peak ${r.peakMB.toFixed(0)} MB`);
      refused(r, message);
      expect(r.peakMB).toBeGreaterThan(0);
      expect(r.peakMB).toBeLessThan(200);
    });
});

describe('work that cannot fit is refused before it starts', () => {
  const cases: [string[], RegExp][] = [
    [['eval', '--grid', '8192x8192', '--format', 'json'], /^ffd: grid gives 67108864 samples for --format json, more than the 33554432 samples one streamed export writes \(MAX_STREAM_POINTS\)/],
    [['eval', '--density', '4096'], /^ffd: grid gives 151019521 samples for --format csv, more than the 33554432 samples/],
    [['eval', '--grid', '4096', '--format', 'latex'], /characters for --format latex, more than the 268435456 characters of one document FFD Lab builds \(MAX_DOCUMENT_CHARS\)/],
    [['export', 'all', '--out', join(tmp, 'never'), '--density', '2048'], /for "ffd export all", more than the 268435456 characters/],
    [['check', '--size', '64x64', '--density', '1024'], /^ffd: density gives 64513×64513 = 4161927169 det J samples, more than the 16777216 the sampled test computes \(MAX_JACOBIAN_SAMPLES\)/],
    [['check', '--size', '64x64', '--density', '256'], /16129×16129 = 260144641 det J samples/],
  ];
  for (const [args, message] of cases)
    it(`ffd ${args.join(' ')}`, async () => {
      const r = await measure(args);
      console.log(`[hostile] ffd ${args.join(' ')}: exit ${r.code} after ${r.seconds.toFixed(2)} s, peak ${r.peakMB.toFixed(0)} MB`);
      refused(r, message);
      expect(r.peakMB).toBeLessThan(200);
    });
  it('nothing was written for the refused bundle', () => expect(existsSync(join(tmp, 'never'))).toBe(false));
  it('a JSON grid is streamed: the same document as before, in pieces', () => {
    const r = ffd(['eval', '--grid', '3x2', '--format', 'json', '--move', '1,1=0.5,0.25']);
    expect(r.code).toBe(0);
    const doc = JSON.parse(r.out);
    expect(r.out).toBe(JSON.stringify(doc) + '\n');
    expect(doc.counts).toEqual([3, 2]);
  });
});

describe('extreme NURBS weights', () => {
  const scene = (w: number) => {
    const file = join(tmp, `w${w}.json`);
    writeFileSync(file, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], basis: 'nurbs', weights: new Array(16).fill(w), displacements: Array.from({ length: 16 }, (_, i) => (i === 5 ? [0.3, 0.2] : [0, 0])) }));
    return file;
  };
  const reference = JSON.parse(ffd(['check', '--move', '1,1=0.3,0.2', '--density', '4']).out);
  for (const w of [1e-110, 1e308])
    it(`weights all ${w}: check gives the B-spline scene's verdict, eval prints finite numbers`, () => {
      const c = ffd(['check', '--scene', scene(w), '--density', '4']);
      expect(c.code, c.err).toBe(0);
      const doc = JSON.parse(c.out);
      expect(doc.certified.verdict).toBe('proven-injective-locally');
      expect(doc.certified.verdict).toBe(reference.certified.verdict);
      expect(doc.jacobian.min).toBeCloseTo(reference.jacobian.min, 10);
      const e = ffd(['eval', '--scene', scene(w), '--density', '1']);
      expect(e.err).toBe('');
      expect(e.code).toBe(0);
      expect(e.out).not.toMatch(/NaN|Infinity/);
      const cells = (text: string) => text.trim().split('\n').slice(1).flatMap((l) => l.split(',').map(Number));
      const want = cells(ffd(['eval', '--move', '1,1=0.3,0.2', '--density', '1']).out);
      const got = cells(e.out);
      expect(got.length).toBe(want.length);
      got.forEach((v, i) => expect(Math.abs(v - want[i])).toBeLessThan(1e-14));
    });
  it('a mirrored explicit-points scene is injective, with the orientation reported apart', () => {
    const file = join(tmp, 'mirrored.json');
    const points = Array.from({ length: 16 }, (_, k) => [3 - Math.floor(k / 4), k % 4]);
    writeFileSync(file, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], points }));
    const doc = JSON.parse(ffd(['check', '--scene', file]).out);
    expect(doc.jacobian).toMatchObject({ orientation: -1, frameOrientation: 1, mirrorsFrame: true, foldedSamples: 0, foldedFraction: 0 });
    expect(doc.certified.verdict).toBe('proven-injective-locally');
  });
});

describe('outputs never follow links, never overwrite without --force, never go to special paths', () => {
  const fresh = () => {
    const root = mkdtempSync(join(tmp, 'out-'));
    mkdirSync(join(root, 'd'));
    writeFileSync(join(root, 'target.txt'), 'KEEP\n');
    return root;
  };
  it('d/table.tex → ../target.txt: refused, target.txt kept, nothing written', () => {
    const root = fresh();
    symlinkSync('../target.txt', join(root, 'd', 'table.tex'));
    refused(ffd(['export', 'all', '--out', join(root, 'd')]), /table\.tex" \(it is a symbolic link; FFD Lab writes no file through or over a link\)/);
    refused(ffd(['export', 'all', '--out', join(root, 'd'), '--force']), /it is a symbolic link/);
    expect(readFileSync(join(root, 'target.txt'), 'utf8')).toBe('KEEP\n');
    expect(readdirSync(join(root, 'd'))).toEqual(['table.tex']);
  });
  it('a dangling link creates no file outside d', () => {
    const root = fresh();
    symlinkSync('../outside.csv', join(root, 'd', 'surface.csv'));
    refused(ffd(['export', 'all', '--out', join(root, 'd')]), /surface\.csv" \(it is a symbolic link/);
    expect(existsSync(join(root, 'outside.csv'))).toBe(false);
    expect(lstatSync(join(root, 'd', 'surface.csv')).isSymbolicLink()).toBe(true);
  });
  it('an existing file is kept byte for byte without --force and replaced with it (export all, eval --out, map --out)', () => {
    const root = fresh();
    const d = join(root, 'd');
    const old = 'my own notes\n';
    writeFileSync(join(d, 'figure.gp'), old);
    refused(ffd(['export', 'all', '--out', d]), /figure\.gp" \(it exists; give --force to replace it\)/);
    refused(ffd(['eval', '--format', 'gnuplot', '--out', d]), /figure\.gp" \(it exists; give --force to replace it\)/);
    expect(readFileSync(join(d, 'figure.gp'), 'utf8')).toBe(old);
    expect(readdirSync(d)).toEqual(['figure.gp']);
    const r = ffd(['export', 'all', '--out', d, '--force']);
    expect(r.code, r.err).toBe(0);
    expect(readFileSync(join(d, 'figure.gp'), 'utf8')).toMatch(/^# FFD Lab figure/);
    expect(readdirSync(d).filter((n) => n.startsWith('.'))).toEqual([]);
    const mesh = join(root, 'bar.obj');
    writeFileSync(mesh, 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    const out = join(root, 'bent.obj');
    writeFileSync(out, old);
    refused(ffd(['map', '--size', '3x3x3', '--mesh', mesh, '--fit', '0.1', '--out', out]), /bent\.obj" \(it exists; give --force to replace it\)/);
    expect(readFileSync(out, 'utf8')).toBe(old);
    expect(ffd(['map', '--size', '3x3x3', '--mesh', mesh, '--fit', '0.1', '--out', out, '--force']).code).toBe(0);
    expect(readFileSync(out, 'utf8')).toMatch(/^# deformed by FFD Lab/);
    refused(ffd(['eval', '--force']), /--force applies to --format gnuplot only/);
  });
  it('/proc, /sys, /dev and non-directories are refused at once', async () => {
    for (const [args, message] of [
      [['export', 'all', '--out', '/proc/x'], /cannot write "\/proc\/x" \(it is under \/proc, which holds no files of yours\)/],
      [['eval', '--format', 'gnuplot', '--out', '/sys/kernel/x'], /it is under \/sys/],
      [['export', 'all', '--out', join(tmp, 'w1e-110.json')], /it is not a directory/],
    ] as [string[], RegExp][]) {
      const r = await measure(args);
      console.log(`[hostile] ffd ${args.join(' ')}: exit ${r.code} after ${r.seconds.toFixed(2)} s`);
      refused(r, message);
    }
  });
});

describe('numbers are decimal, files may start with a BOM, messages are precise', () => {
  it('0x10, 0b11, Infinity and empty numbers are refused with the reason', () => {
    refused(ffd(['eval', '--move', '1,1=0x10,0']), /--move value must be 2 comma-separated numbers \(got "0x10,0"\): "0x10" must be a decimal number: hex, binary and octal literals are not read/);
    refused(ffd(['eval', '--basis', 'nurbs', '--weight', '1,1=0b11']), /"0b11" must be a decimal number: hex/);
    refused(ffd(['inverse', '--at', '0.5,Infinity', '--by', '0,0']), /"Infinity" must be a decimal number such as 0\.25/);
    refused(ffd(['eval', '--move', '0x1,1=0,0']), /--move index must be 2 comma-separated numbers/);
    const pts = join(tmp, 'hex.csv');
    writeFileSync(pts, 'x,y\n0.5,0.5\n0x10,0\n');
    refused(ffd(['map', '--points', pts]), /hex\.csv line 3: "0x10" is not a finite number \(it must be a decimal number: hex/);
    const obj = join(tmp, 'hex.obj');
    writeFileSync(obj, 'v 0x10 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    refused(ffd(['map', '--size', '3x3x3', '--mesh', obj]), /hex\.obj line 1 must give finite vertex coordinates in decimal notation \(got "0x10"\)/);
  });
  it('a scene and a points CSV that start with a byte order mark are read', () => {
    const scene = join(tmp, 'bom.json');
    writeFileSync(scene, '\uFEFF' + JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4] }));
    expect(ffd(['eval', '--scene', scene, '--density', '1']).out).toBe(ffd(['eval', '--density', '1']).out);
    const pts = join(tmp, 'bom.csv');
    writeFileSync(pts, '\uFEFFx,y\n1,0.5\n');
    const plain = join(tmp, 'plain.csv');
    writeFileSync(plain, 'x,y\n1,0.5\n');
    const r = ffd(['map', '--points', pts]);
    expect(r.out.split('\n')).toHaveLength(3);
    expect(r.out).toBe(ffd(['map', '--points', plain]).out);
  });
  it('a repeated scene key, axes of length 1e200, a truncated "solid" STL and an empty binary STL', () => {
    const dup = join(tmp, 'dup.json');
    writeFileSync(dup, '{"format": "ffd-lab-scene", "version": 1, "dim": 2, "size": [4, 4], "size": [5, 5]}');
    refused(ffd(['eval', '--scene', dup]), /^ffd: scene\.size is given twice \(a JSON object names each key once; line 1, column \d+\)/);
    const big = join(tmp, 'big.json');
    writeFileSync(big, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], frame: { origin: [0, 0], axes: [[1e200, 0], [0, 1e200]] } }));
    refused(ffd(['eval', '--scene', big]), /^ffd: scene\.frame\.axes must span a volume a double holds: the axes are independent/);
    const stl = serializeBinaryStl(subdividedBox([1, 1, 1], 1), 'solid box');
    const cut = join(tmp, 'cut.stl');
    writeFileSync(cut, stl.subarray(0, stl.length - 10));
    refused(ffd(['map', '--size', '3x3x3', '--mesh', cut]), /cut\.stl is a truncated or padded binary STL \(its header starts with "solid"\)/);
    const empty = join(tmp, 'empty.stl');
    writeFileSync(empty, stl.subarray(0, 84).map((b, i) => (i >= 80 ? 0 : b)));
    refused(ffd(['map', '--size', '3x3x3', '--mesh', empty]), /empty\.stl must contain at least one triangle/);
  });
});
