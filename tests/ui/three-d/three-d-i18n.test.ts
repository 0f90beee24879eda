/**
 * The 3D tab in both languages: its English copies of the core's words read exactly as the core writes them (the
 * export formats' names, the displacement bound's reasons), and in Czech every one of them has its own text.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { createLattice, displacementBound, EXPORT_FORMATS, LATTICE_FILE_FORMATS, type Lattice } from '../../../src/core';
import { setLanguage } from '../../../src/i18n';
import { boundText } from '../../../src/i18n/errors';
import { latticeFileName } from '../../../src/i18n/lattice-file-names';
import { exportText } from '../../../src/ui/three-d/export-names';
import { THREE_D_EXPORTS } from '../../../src/ui/three-d/panel';
import { decodeState } from '../../../src/ui/three-d/state';

afterEach(() => setLanguage('en'));

/** Lattices for which the bound does not apply, one per reason the core gives. */
function unboundLattices(): Lattice[] {
  const nurbs = createLattice({ dim: 3, size: [4, 4, 4], degree: [3, 3, 3], basis: 'nurbs', knots: 'uniform' });
  nurbs.weights![5] = 2;
  return [
    createLattice({ dim: 3, size: [4, 4, 4], degree: [3, 3, 3], basis: 'bernstein' }),
    nurbs,
    createLattice({ dim: 3, size: [4, 4, 4], degree: [3, 2, 3], basis: 'bspline', knots: 'uniform' }),
    createLattice({ dim: 3, size: [5, 5, 5], degree: [3, 3, 3], basis: 'bspline', knots: 'clamped' }),
  ];
}

describe('the 3D tab in both languages', () => {
  it('names the exports in English exactly as the core does', () => {
    for (const f of THREE_D_EXPORTS) {
      const text = exportText(f.id as 'obj');
      expect(text.description).toBe(f.description);
      if (f.kind !== 'scene') expect(text.label).toBe(f.label);
    }
    for (const f of LATTICE_FILE_FORMATS.filter((x) => x.dims.includes(3))) expect(latticeFileName(f.id)).toBe(f.label);
  });

  it('names every export in Czech', () => {
    setLanguage('cs');
    expect(THREE_D_EXPORTS.map((f) => exportText(f.id as 'obj').description)).not.toContain(EXPORT_FORMATS.find((f) => f.id === 'obj')!.description);
    for (const f of LATTICE_FILE_FORMATS.filter((x) => x.dims.includes(3))) expect(latticeFileName(f.id)).not.toBe(f.label);
  });

  it("says each of the core's reasons for an inapplicable bound: in English as the core wrote it, in Czech in its own words", () => {
    const reasons = unboundLattices().map((l) => displacementBound(l));
    for (const r of reasons) expect(r.applicable).toBe(false);
    for (const r of reasons) expect(boundText(r.reason)).toBe(r.reason);
    setLanguage('cs');
    const cs = reasons.map((r) => boundText(r.reason));
    cs.forEach((text, i) => expect(text).not.toBe(reasons[i].reason));
    expect(cs[2]).toBe('mez platí pro kubické B-spline; osa v má stupeň 2');
    expect(cs[3]).toBe('mez platí pro uniformní B-spline (všechny uzlové intervaly stejné); otevřený uzlový vektor osy u takový není');
  });

  it('refuses a bad link state in Czech', () => {
    setLanguage('cs');
    expect(() => decodeState('m=teapot')).toThrow('3D stav: model „teapot“ není vestavěný model ani „file“');
  });
});
