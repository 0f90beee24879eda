/** `ffd import` and `ffd export lattice` as a user runs them. */
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseScene, readSu2 } from '../../src/core';
import { ffd } from '../util/ffd';

const tmp = mkdtempSync(join(tmpdir(), 'ffd-lattice-files-'));
const F = 'tests/fixtures/lattice-files/';

describe('ffd import', () => {
  it('prints the scene of a .prm: a 3D Bernstein lattice with the displacements', () => {
    const r = ffd(['import', F + 'rotated.prm']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const { lattice } = parseScene(r.out);
    expect([lattice.dim, lattice.size, lattice.basis]).toEqual([3, [3, 2, 2], 'bernstein']);
    expect(lattice.displacements.some((d) => d !== 0)).toBe(true);
  });

  it('lists the blocks of a file with several on stderr and prints the one --block names (number from 1, or name)', () => {
    const first = ffd(['import', F + 'two-boxes.su2']);
    expect(first.code).toBe(0);
    expect(first.err).toContain('holds 2 blocks:\n  1: WING — 3D, 3×2×2 control points, bernstein of degree 2,1,1\n  2: TAIL');
    expect(first.err).toContain('printing block 1; choose another with --block K');
    expect(parseScene(first.out).name).toBe('WING');
    expect(parseScene(ffd(['import', F + 'two-boxes.su2', '--block', '2']).out).name).toBe('TAIL');
    expect(parseScene(ffd(['import', F + 'two-boxes.su2', '--block', 'TAIL']).out).name).toBe('TAIL');
    const out = ffd(['import', F + 'two-boxes.su2', '--block', '3']);
    expect(out.code).toBe(2);
    expect(out.out).toBe('');
    expect(out.err).toContain('ffd: --block 3 is out of range: "tests/fixtures/lattice-files/two-boxes.su2" has 2 blocks (1 to 2, or a name: WING, TAIL)');
  });

  it('refuses bad files in one line naming the file, the line and the rule, exit 2, nothing printed', () => {
    const prm = ffd(['import', F + 'bad-index.prm']);
    expect([prm.code, prm.out]).toEqual([2, '']);
    expect(prm.err).toBe('ffd: tests/fixtures/lattice-files/bad-index.prm line 17 ("5   0   0   0.1") index i must be from 0 to 2 (the lattice\'s 3 points along x) (got 5)\n');
    const su2 = ffd(['import', F + 'missing-corner.su2']);
    expect([su2.code, su2.out]).toEqual([2, '']);
    expect(su2.err).toMatch(/^ffd: tests\/fixtures\/lattice-files\/missing-corner.su2 line 19 \("FFD_CONTROL_POINTS= 0"\) must be corner 8 of 8 of box "BOX"[^\n]*\n$/);
    const unknown = ffd(['import', F + '../lattice-files']);
    expect(unknown.code).toBe(2);
    expect(unknown.err).toMatch(/the format is not known from its name; give --from prm\|su2/);
    const asPrm = ffd(['import', F + 'two-boxes.su2', '--from', 'prm']);
    expect(asPrm.code).toBe(2);
    expect(asPrm.err).toMatch(/two-boxes.su2 line 1 \("%"\) must be a \[section\]/);
  });
});

describe('ffd export lattice', () => {
  it('writes a box back into its mesh byte for byte, and refuses to replace a file without --force', () => {
    const scene = join(tmp, 'wing.json');
    writeFileSync(scene, ffd(['import', F + 'two-boxes.su2', '--block', 'WING']).out);
    const out = join(tmp, 'same.su2');
    const r = ffd(['export', 'lattice', '--scene', scene, '--format', 'su2', '--into', F + 'two-boxes.su2', '--out', out]);
    expect([r.code, r.err]).toEqual([0, '']);
    expect(readFileSync(out, 'utf8')).toBe(readFileSync(F + 'two-boxes.su2', 'utf8'));
    const again = ffd(['export', 'lattice', '--scene', scene, '--format', 'su2', '--into', F + 'two-boxes.su2', '--out', out]);
    expect(again.code).toBe(2);
    expect(again.err).toContain('it exists; give --force to replace it');
  });

  it('writes the deformed lattice (--deformed) that reads back as the deformed control points', () => {
    const r = ffd(['export', 'lattice', '--size', '3x2x2', '--basis', 'bernstein', '--move', '1,1,1=0.1,0.2,0.3', '--format', 'su2', '--deformed', '--name', 'MOVED']);
    expect(r.code).toBe(0);
    const [{ name, lattice }] = readSu2(r.out, 'out');
    expect(name).toBe('MOVED');
    expect(Array.from(lattice.base.subarray(21, 24))).toEqual([1.1, 1.2, 1.3]);
    const prm = ffd(['export', 'lattice', '--size', '3x2x2', '--basis', 'bernstein', '--move', '1,1,1=0.1,0.2,0.3', '--format', 'prm', '--deformed']);
    expect(prm.out).toContain('parameter z: 0   0   0   0\n');
    expect(prm.out).toContain(' 1   1   1   0.3\n');
  });

  it('refuses what the format cannot hold, with nothing written', () => {
    const out = join(tmp, 'never.prm');
    const r = ffd(['export', 'lattice', '--size', '3x3', '--format', 'prm', '--out', out]);
    expect(r.code).toBe(2);
    expect(r.err).toBe("ffd: --format prm holds 3D lattices (the scene's lattice is 2D)\n");
    expect(existsSync(out)).toBe(false);
    const b = ffd(['export', 'lattice', '--size', '5x3x3', '--format', 'prm', '--out', out]);
    expect(b.code).toBe(2);
    expect(b.err).toMatch(/lattice.basis must be Bernstein/);
    expect(existsSync(out)).toBe(false);
    expect(ffd(['export', 'lattice', '--size', '3x3', '--format', 'obj']).err).toMatch(/--format must be one of prm, su2, plot3d, vts, vtk for "ffd export lattice"/);
    expect(ffd(['export', 'control', '--deformed']).err).toMatch(/--deformed applies to "ffd export lattice" only/);
    expect(ffd(['export', 'lattice', '--size', '3x3x3', '--basis', 'bernstein', '--format', 'prm', '--into', F + 'two-boxes.su2']).err).toMatch(/--into applies to --format su2 only/);
  });
});
