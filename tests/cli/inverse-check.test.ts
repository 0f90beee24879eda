/** `ffd inverse` and `ffd check` as a user runs them: a child process, stdout, stderr and the exit status. */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { bernstein, CHOI_LEE_3D_BOUND, evaluateAtNormalised, parseScene } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-inverse-'));
let scenes = 0;
function writeScene(text: string): string {
  const file = join(tmp, `scene-${scenes++}.json`);
  writeFileSync(file, text);
  return file;
}

/** Each case spawns tsx (≈ 0.5–1 s); a loaded machine needs more than the 5 s default per test. */
const SLOW = { timeout: 60_000 };

describe('ffd inverse', SLOW, () => {
  it('one point on the thesis 4×4 lattice: the scene carries eq. 3.14 and the point lands where asked', () => {
    const r = ffd(['inverse', '--basis', 'bernstein', '--at', '0.3,0.6', '--by', '0.2,-0.1']);
    expect(r.code).toBe(0);
    const { lattice } = parseScene(r.out);
    let s = 0;
    for (let k = 0; k < 4; k++) for (let l = 0; l < 4; l++) s += (bernstein(3, k, 0.3) * bernstein(3, l, 0.6)) ** 2;
    const b12 = bernstein(3, 1, 0.3) * bernstein(3, 2, 0.6);
    expect(lattice.displacements[(1 * 4 + 2) * 2]).toBeCloseTo((b12 * 0.2) / s, 14);
    expect(lattice.displacements[(1 * 4 + 2) * 2 + 1]).toBeCloseTo((b12 * -0.1) / s, 14);
    const p = evaluateAtNormalised(lattice, [0.3, 0.6]);
    expect(p[0]).toBeCloseTo(0.9 + 0.2, 12);
    expect(p[1]).toBeCloseTo(1.8 - 0.1, 12);
    expect(r.err).toMatch(/1 constraint, 16 free control points in reach \(0 pinned\), rank 1/);
    expect(r.err).toMatch(/every constraint met/);
  });
  it('several pairs in order, a pinned border, and --point/--to on a scene file', () => {
    const r = ffd(['inverse', '--size', '6x5', '--at', '0.4,0.5', '--by', '0.1,0', '--at', '0.7,0.3', '--by', '0,-0.1', '--pin', 'border']);
    expect(r.code).toBe(0);
    const { lattice } = parseScene(r.out);
    expect(lattice.displacements[0]).toBe(0);
    expect(r.err).toMatch(/2 constraints, .* \(18 pinned\), rank 2/);
    const file = join(tmp, 'moved.json');
    writeFileSync(file, r.out);
    const target = evaluateAtNormalised(lattice, [0.4, 0.5]);
    const r2 = ffd(['inverse', '--scene', file, '--point', `${target[0]},${target[1]}`, '--to', `${target[0] + 0.05},${target[1]}`]);
    expect(r2.code).toBe(0);
    const moved = parseScene(r2.out).lattice;
    const p = evaluateAtNormalised(moved, [0.4, 0.5]);
    expect(p[0]).toBeCloseTo(target[0] + 0.05, 10);
    expect(p[1]).toBeCloseTo(target[1], 10);
    expect(r2.err).toMatch(/--point .*parameters \(0\.4, 0\.5\)/);
  });
  it('keeps the name of a --scene file in the scene it prints', () => {
    const file = join(tmp, 'named.json');
    writeFileSync(file, JSON.stringify({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], name: 'thesis fig. 3.8' }));
    const r = ffd(['inverse', '--scene', file, '--at', '0.5,0.5', '--by', '0.1,0']);
    expect(r.code).toBe(0);
    const scene = parseScene(r.out);
    expect(scene.name).toBe('thesis fig. 3.8');
    expect(evaluateAtNormalised(scene.lattice, [0.5, 0.5])[0]).toBeCloseTo(1.5 + 0.1, 12);
    const unnamed = ffd(['inverse', '--at', '0.5,0.5', '--by', '0.1,0']);
    expect(parseScene(unnamed.out).name).toBeUndefined();
  });
  it('--limit reports the violation and the infeasibility proof; --scale-to-limit fits; --strict refuses', () => {
    const args = ['inverse', '--at', '0.5,0.5', '--by', '0.3,0.2', '--pin', 'border', '--limit', '0.48'];
    const r = ffd(args);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/max \|ΔP\| = 0\.533333 spacing at control point \[1,1\]/);
    expect(r.err).toMatch(/limit 0\.48: EXCEEDED at 4 control points/);
    expect(r.err).toMatch(/infeasible: constraint \[0\] needs 0\.3 spacing along u, .* \[-0\.27, 0\.27\]/);
    const s = ffd([...args, '--scale-to-limit']);
    expect(s.code).toBe(0);
    expect(s.err).toMatch(/scaled by 0\.9 /);
    const moved = parseScene(s.out).lattice;
    expect(Math.max(...Array.from(moved.displacements).map(Math.abs))).toBeCloseTo(0.48, 12);
    const t = ffd([...args, '--strict']);
    expect(t.code).toBe(2);
    expect(t.out).toBe('');
    expect(t.err.trim().split('\n').pop()).toMatch(/^ffd: --strict: the min-norm solution exceeds --limit 0\.48/);
  });
  it('--no-fold applies the largest step proven fold-free: the fraction, the residual and the test on stderr; --strict refuses', () => {
    const args = ['inverse', '--size', '6x6', '--basis', 'bspline', '--knots', 'uniform', '--at', '0.5,0.5', '--by', '1.5,0', '--no-fold'];
    const r = ffd(args);
    expect(r.code).toBe(0);
    const m = /no-fold: ([\d.]+) % of the step applied, proven fold-free by the certified Bernstein-form det J test/.exec(r.err);
    expect(m).not.toBeNull();
    const s = Number(m![1]) / 100;
    expect(s).toBeGreaterThan(0.5);
    expect(s).toBeLessThan(1);
    expect(r.err).toMatch(/no-fold: folded at [\d.]+ %: (σ·det J < 0|det J = 0) at parameters/);
    expect(r.err).toMatch(/residual ‖BΔP − ΔQ‖ = [\d.]+\n/);
    const { lattice } = parseScene(r.out);
    const check = ffd(['check', '--scene', writeScene(r.out)]);
    expect(JSON.parse(check.out).certified.verdict).toBe('proven-injective-locally');
    expect(lattice.displacements.some((d) => d !== 0)).toBe(true);
    const strict = ffd([...args, '--strict']);
    expect(strict.code).toBe(2);
    expect(strict.err).toMatch(/--strict: --no-fold stopped at [\d.]+ % of the step \(a larger step folds\)/);
    const small = ffd(['inverse', '--at', '0.5,0.5', '--by', '0.1,0', '--no-fold', '--strict']);
    expect(small.code).toBe(0);
    expect(small.err).toMatch(/no-fold: the whole step \(100 %\) is proven fold-free by the certified Bernstein-form det J test/);
  });
  it('conflicting constraints are reported; with --strict they are an error', () => {
    const args = ['inverse', '--at', '0.5,0.5', '--by', '0.1,0', '--at', '0.5,0.5', '--by', '0,0.1'];
    const r = ffd(args);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/warning: constraints \[0\], \[1\]: the same point \(0\.5, 0\.5\) is asked to move by different displacements/);
    const s = ffd([...args, '--strict']);
    expect(s.code).toBe(2);
    expect(s.err).toMatch(/ffd: --strict: constraints \[0\], \[1\]/);
  });
  it('bad input: one line "ffd: …", exit 2, no stack trace', () => {
    const cases: [string[], RegExp][] = [
      [['inverse', '--at', '0.5,1.5', '--by', '0,0'], /^ffd: --at 0\.5,1\.5: parameters must lie in \[0, 1\] \(got 1\.5\)$/],
      [['inverse', '--at', '0.5,NaN', '--by', '0,0'], /^ffd: --at U,V must be 2 comma-separated numbers/],
      [['inverse', '--at', '0.5,0.5'], /^ffd: give one --by for each --at, in order \(got 1 --at and 0 --by\)$/],
      [['inverse'], /^ffd: give at least one constraint/],
      [['inverse', '--point', '10,10', '--to', '1,1'], /^ffd: --point 10,10: is not in the deformed domain/],
      [['inverse', '--at', '0.5,0.5', '--by', '0,0', '--pin', '0,0;9,9'], /^ffd: --pin 9,9: index 1 must be an integer from 0 to 3 \(got 9\)$/],
      [['inverse', '--size', '2x2', '--degree', '1', '--at', '0.5,0.5', '--by', '0.1,0', '--pin', 'border'], /^ffd: pin leaves no free control point to move/],
      [['inverse', '--at', '0.5,0.5', '--by', '0,0', '--limit', '-1'], /^ffd: --limit must be a positive number/],
      [['inverse', '--at', '0.5,0.5', '--by', '0,0', '--scale-to-limit'], /^ffd: --scale-to-limit needs --limit$/],
    ];
    for (const [args, msg] of cases) {
      const r = ffd(args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.out).toBe('');
      expect(r.err.trim()).toMatch(msg);
      expect(r.err).not.toMatch(/\n\s+at /);
    }
  });
});

describe('ffd check', SLOW, () => {
  it('uniform cubic 2D within the bound: applicable, holds, det J > 0, proven', () => {
    const r = ffd(['check', '--size', '6x6', '--knots', 'uniform', '--move', '2,2=0.4,0.1', '--density', '4']);
    expect(r.code).toBe(0);
    const doc = JSON.parse(r.out);
    expect(doc.format).toBe('ffd-lab-check');
    expect(doc.bound).toMatchObject({ applicable: true, value: 0.48, comparison: '<=', holds: true, maxAt: [2, 2], maxAxis: 'u', spacing: 'lattice' });
    // grid placement on a 0..5 frame: spacing 1, so 0.4 spacing
    expect(doc.bound.maxDisplacement).toBeCloseTo(0.4, 14);
    expect(doc.jacobian.counts).toEqual([21, 21]);
    expect(doc.jacobian.min).toBeGreaterThan(0);
    expect(doc.jacobian.foldedFraction).toBe(0);
    expect(doc.certified.verdict).toBe('proven-injective-locally');
  });
  it('3D uses Choi & Lee 1/K₃; the default clamped lattice says "not applicable" and why', () => {
    const r3 = ffd(['check', '--size', '4x4x4', '--knots', 'uniform', '--density', '2']);
    const d3 = JSON.parse(r3.out);
    expect(d3.bound.value).toBeCloseTo(CHOI_LEE_3D_BOUND, 15);
    expect(d3.bound.comparison).toBe('<');
    expect(d3.bound.source).toMatch(/Choi, Lee, Graphical Models 62 \(2000\)/);
    const r = ffd(['check']);
    const d = JSON.parse(r.out);
    expect(d.bound).toMatchObject({ applicable: false, value: null, holds: null });
    expect(d.bound.reason).toMatch(/uniform B-splines/);
    expect(d.certified).toMatchObject({ verdict: 'proven-injective-locally', globallyInjective: true });
  });
  it('a folded lattice: negative det J, folded fraction and the certified location', () => {
    const r = ffd(['check', '--size', '3x3', '--degree', '1', '--move', '1,1=1.5,0']);
    const d = JSON.parse(r.out);
    expect(d.jacobian.min).toBeLessThan(0);
    expect(d.jacobian.foldedFraction).toBeGreaterThan(0);
    expect(d.jacobian.folded.length).toBeGreaterThan(0);
    expect(d.certified.verdict).toBe('folded');
    expect(d.certified.location.length).toBe(2);
    expect(d.certified.value).toBeLessThanOrEqual(0);
  });
  it('bad flags are one-line errors', () => {
    const r = ffd(['check', '--density', '0']);
    expect(r.code).toBe(2);
    expect(r.err.trim()).toBe('ffd: --density must be an integer from 1 to 1024 (got "0")');
  });
});
