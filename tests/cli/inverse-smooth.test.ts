/** `ffd inverse` with the smooth-manipulation flags, run as a user runs it (child process, exit status, stderr). */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { controlIndex, createLattice, parseScene, solveDirectManipulation } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-inverse-smooth-'));
const SLOW = { timeout: 60_000 };

describe('ffd inverse: energy, symmetry, continuity, locks, linear constraints', SLOW, () => {
  it('--energy bending --symmetry x --continuity 1: the library solve, mirrored, rings kept; the report says what was used', () => {
    const r = ffd(['inverse', '--size', '7x7', '--basis', 'bspline', '--at', '0.35,0.5', '--by', '0.4,0.3', '--energy', 'bending:0.01', '--symmetry', 'x', '--continuity', '1']);
    expect(r.code).toBe(0);
    const { lattice } = parseScene(r.out);
    const ref = solveDirectManipulation(createLattice({ size: [7, 7], basis: 'bspline' }), [{ at: [0.35, 0.5], by: [0.4, 0.3] }], {
      energy: { kind: 'bending', lambda: 0.01 },
      symmetry: { axis: 'x' },
      continuity: 1,
    });
    expect(Array.from(lattice.displacements)).toEqual(Array.from(ref.displacements));
    const i = controlIndex(lattice, 2, 3), j = controlIndex(lattice, 4, 3);
    expect(lattice.displacements[j * 2]).toBe(-lattice.displacements[i * 2]);
    expect(lattice.displacements[controlIndex(lattice, 1, 3) * 2]).toBe(0);
    expect(r.err).toMatch(/energy bending \(λ = 0\.01\)/);
    expect(r.err).toMatch(/symmetry: mirror x = frame centre/);
    expect(r.err).toMatch(/continuity: C1 on every side/);
  });

  it('--symmetry POINT/NORMAL: an oblique mirror line, the library solve with {point, normal}; bad planes refused in one line', () => {
    // The default 5×5 frame is the square [0, 4]²: the diagonal through (2, 2) with normal (1, −1) mirrors it onto itself.
    const r = ffd(['inverse', '--size', '5x5', '--at', '0.3,0.6', '--by', '0.2,0.1', '--symmetry', '2,2/1,-1']);
    expect(r.code).toBe(0);
    const { lattice } = parseScene(r.out);
    const ref = solveDirectManipulation(createLattice({ size: [5, 5] }), [{ at: [0.3, 0.6], by: [0.2, 0.1] }], { symmetry: { point: [2, 2], normal: [1, -1] } });
    expect(Array.from(lattice.displacements)).toEqual(Array.from(ref.displacements));
    // Control point (i, j) mirrors to (j, i), its displacement (dx, dy) to (dy, dx).
    const a = controlIndex(lattice, 1, 3), b = controlIndex(lattice, 3, 1);
    expect(lattice.displacements[a * 2]).toBeCloseTo(lattice.displacements[b * 2 + 1], 12);
    expect(r.err).toMatch(/symmetry: mirror plane through \(2, 2\) with normal \(1, -1\)/);
    for (const [bad, message] of [
      ['2,2/0,0', /^ffd: --symmetry POINT\/NORMAL: the normal must not be zero \(got "2,2\/0,0"\)\n$/],
      ['2,2,2/1,0', /^ffd: --symmetry POINT\/NORMAL: the point must be 2 comma-separated numbers \(got "2,2,2"\)\n$/],
      ['q', /^ffd: --symmetry must be x\|y\[=C\], .* or POINT\/NORMAL \(e\.g\. 2,2\/1,1\) \(got "q"\)\n$/],
    ] as const) {
      const e = ffd(['inverse', '--size', '5x5', '--at', '0.3,0.6', '--by', '0.2,0.1', '--symmetry', bad]);
      expect(e.code).toBe(2);
      expect(e.err).toMatch(message);
    }
  });

  it('--lock and --continuity per side, --fix-barycentre and --preserve-area files', () => {
    const r = ffd(['inverse', '--size', '6x6', '--at', '0.5,0.5', '--by', '0.2,0.3', '--lock', 'y', '--lock', '2,2=x,y', '--continuity', 'u0=1,v1=0']);
    expect(r.code).toBe(0);
    const { lattice } = parseScene(r.out);
    for (let k = 0; k < 36; k++) if (k !== controlIndex(lattice, 2, 2)) expect(lattice.displacements[k * 2]).toBe(0);
    expect(r.err).toMatch(/locks: every control point along y only; \[2,2\] along x, y/);
    expect(r.err).toMatch(/continuity: u0 C1, v1 C0/);

    const pts = join(tmp, 'pts.csv');
    writeFileSync(pts, 'x,y\n1,1\n4,1\n4,4\n1,4\n');
    const b = ffd(['inverse', '--size', '6x6', '--basis', 'bspline', '--at', '0.2,0.5', '--by', '-0.4,0.1', '--fix-barycentre', pts, '--preserve-area', pts]);
    expect(b.code).toBe(0);
    expect(b.err).toMatch(/barycentre x kept: residual/);
    expect(b.err).toMatch(/area [\d.]+ → [\d.]+: changed by .* %, exact after the step/);
  });

  it('one-line errors (exit 2) name the flag, the value and the rule', () => {
    const cases: [string[], RegExp][] = [
      [['--energy', 'plate'], /--energy must be norm\|membrane\|bending.*got "plate"/],
      [['--energy', 'norm:1'], /--energy norm takes no λ/],
      [['--symmetry', 'z'], /--symmetry must be x\|y\[=C\]/],
      [['--symmetry', 'x=1.2'], /symmetry needs a lattice symmetric about the plane: control point \[0,0\] at \(0, 0\) has no mirror image/],
      [['--continuity', 'u0=3'], /--continuity u0 must be 0, 1 or 2/],
      [['--continuity', 'w0=1'], /--continuity must be 0\|1\|2 or per side/],
      [['--lock', 'q'], /--lock must list the axes a control point may move along, x\|y/],
      [['--lock', '9,0=x'], /--lock 9,0=x: index 1 must be an integer from 0 to 3/],
      [['--preserve-volume', 'a.obj'], /--preserve-volume needs a 3D lattice/],
    ];
    for (const [extra, re] of cases) {
      const r = ffd(['inverse', '--at', '0.5,0.5', '--by', '0.1,0', ...extra]);
      expect(r.code, extra.join(' ')).toBe(2);
      expect(r.err.trim().split('\n')).toHaveLength(1);
      expect(r.err).toMatch(re);
    }
  });
});
