/**
 * The library's errors in Czech (src/i18n/errors.ts): real FfdErrors thrown by core functions with bad input read in
 * Czech through errorMessage, their field kept and their rule translated by its rule.* pattern; in English the
 * message is the error's own, unchanged. A rule no pattern matches comes back as it is.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { createLattice, FfdError, parseScene, readPlot3d, readPrm, readSu2, validateKnots, writePrm } from '../../src/core';
import { setLanguage, THIN_SPACE } from '../../src/i18n';
import { errorMessage, gpuReasonText, translateRule } from '../../src/i18n/errors';

/** The error `f` throws. */
function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error('expected an error');
}

/** The error's message in English (errorMessage and e.message, which must agree) and in Czech. */
function messages(f: () => unknown): { en: string; message: string; cs: string } {
  const e = thrown(f);
  expect(e).toBeInstanceOf(FfdError);
  setLanguage('en');
  const en = errorMessage(e);
  setLanguage('cs');
  const cs = errorMessage(e);
  setLanguage('en');
  return { en, message: (e as Error).message, cs };
}

function expectMessages(f: () => unknown, en: string, cs: string): void {
  const m = messages(f);
  expect(m.en).toBe(en);
  expect(m.message).toBe(en);
  expect(m.cs).toBe(cs);
}

afterEach(() => setLanguage('en'));

describe('FfdError messages in Czech', () => {
  it('createLattice: a size out of range', () => {
    expectMessages(
      () => createLattice({ dim: 2, size: [1, 4] }),
      'size[u] must be an integer from 2 to 4096 (got 1)',
      'size[u] musí být celé číslo od 2 do 4096 (zadáno 1)',
    );
  });

  it('createLattice: one size for two axes (a counted noun in its plural form)', () => {
    expectMessages(
      () => createLattice({ dim: 2, size: [3] as unknown as [number, number] }),
      'size must have 2 entries (one per axis) (got [3])',
      'size musí mít 2 položky (jednu na osu) (zadáno [3])',
    );
  });

  it('createLattice: a dimension that is neither 2 nor 3 (the literal pattern wins over "must be {value}")', () => {
    expectMessages(() => createLattice({ dim: 4 as 2, size: [3, 3] }), 'dim must be 2 or 3 (got 4)', 'dim musí být 2 nebo 3 (zadáno 4)');
  });

  it('createLattice: a Bézier lattice whose degree is not size − 1', () => {
    expectMessages(
      () => createLattice({ dim: 2, size: [3, 3], basis: 'bernstein', degree: [1, 2] }),
      'degree[u] must equal size − 1 = 2 for the bernstein basis (a Bézier lattice) (got 1)',
      'degree[u] se musí pro bázi bernstein rovnat size − 1 = 2 (Bézierova mřížka) (zadáno 1)',
    );
  });

  it('knot validation: a decreasing knot vector, its numbers with the decimal comma', () => {
    expectMessages(
      () => validateKnots([0, 0, 0, 1, 0.5, 1, 1], 4, 2, 'knots[u]'),
      'knots[u] must be non-decreasing: 1 > 0.5 at index 4 (got [0,0,0,1,0.5,1,1])',
      'knots[u] musí být neklesající: 1 > 0,5 na indexu 4 (zadáno [0,0,0,1,0.5,1,1])',
    );
  });

  it('knot validation: an end knot repeated beyond degree + 1', () => {
    expectMessages(
      () => validateKnots([0, 0, 0, 0, 1, 1, 1], 4, 2, 'knots[u]'),
      'knots[u] may repeat an end knot at most 3 times (degree 2 + 1): 0 appears 4 times (got [0,0,0,0,1,1,1])',
      'knots[u] smí mít krajní uzel s násobností nejvýše 3 (stupeň 2 + 1): uzel 0 má násobnost 4 (zadáno [0,0,0,0,1,1,1])',
    );
  });

  it('knot validation: the wrong number of knots', () => {
    expectMessages(
      () => validateKnots([0, 0, 1, 1], 3, 2, 'knots[u]'),
      'knots[u] must have size + degree + 1 = 3 + 2 + 1 = 6 entries (got 4)',
      'knots[u] musí mít size + degree + 1 = 3 + 2 + 1 = 6 položek (zadáno 4)',
    );
  });

  it('parseScene: invalid JSON, the reader\'s reason translated as a rule inside the rule', () => {
    expectMessages(
      () => parseScene('{"format": "ffd-lab-scene",\n "version": 1,}'),
      'scene must be valid JSON (a key in double quotes expected at line 2, column 15) (got "}")',
      'scene musí být platný JSON (čeká se klíč ve dvojitých uvozovkách; řádek 2, sloupec 15) (zadáno "}")',
    );
  });

  it('parseScene: a key given twice', () => {
    expectMessages(
      () => parseScene('{"format": "ffd-lab-scene", "version": 1,\n "version": 1}'),
      'scene.version is given twice (a JSON object names each key once; line 2, column 2) (got "version")',
      'scene.version je uveden dvakrát (objekt JSON uvádí každý klíč jen jednou; řádek 2, sloupec 2) (zadáno "version")',
    );
  });

  it('parseScene: an unknown key and a size that is no integer', () => {
    expectMessages(
      () => parseScene('{"format": "ffd-lab-scene", "version": 1, "dim": 2, "size": [4, 4], "colour": 1}'),
      'scene.colour is not a scene key (allowed: format, version, dim, size, degree, basis, knots, weights, frame, placement, points, displacements, name) (got 1)',
      'scene.colour není klíč scény (povoleno: format, version, dim, size, degree, basis, knots, weights, frame, placement, points, displacements, name) (zadáno 1)',
    );
    expectMessages(
      () => parseScene('{"format": "ffd-lab-scene", "version": 1, "dim": 2, "size": [4, 0.5]}'),
      'scene.size[v] must be an integer from 2 to 4096 (got 0.5)',
      'scene.size[v] musí být celé číslo od 2 do 4096 (zadáno 0,5)',
    );
  });

  it('PyGeM .prm: writing a 2D lattice, a line that is no whole number, a key left out', () => {
    expectMessages(
      () => writePrm(createLattice({ dim: 2, size: [3, 3], basis: 'bernstein' })),
      'lattice.dim must be 3: a PyGeM parameter file holds a 3D box (got 2)',
      'lattice.dim musí být 3: soubor parametrů PyGeM popisuje 3D kvádr (zadáno 2)',
    );
    expectMessages(
      () => readPrm('[Box info]\nn control points x: two\n', 'box.prm'),
      'box.prm line 2 ("n control points x: two") n control points x must be a whole number (got "two")',
      'box.prm line 2 ("n control points x: two") n control points x musí být celé číslo (zadáno "two")',
    );
    expectMessages(
      () => readPrm('[Box info]\nn control points x: 2\n', 'box.prm'),
      'box.prm [Box info] "box length x" must be set: PyGeM reads it (got nothing)',
      'box.prm [Box info] "box length x" musí být zadán: PyGeM jej čte (zadáno nic)',
    );
  });

  it('SU2 and PLOT3D files: no FFD box, a file that ends inside a block', () => {
    expectMessages(
      () => readSu2('NDIME= 2\n', 'mesh.su2'),
      'mesh.su2 must hold at least one SU2 FFD box (got "no FFD_NBOX= line")',
      'mesh.su2 musí obsahovat alespoň jednu oblast FFD pro SU2 (zadáno "no FFD_NBOX= line")',
    );
    expectMessages(
      () => readPlot3d('1\n4 4 1\n0 0', 'grid.xyz'),
      'grid.xyz line 3 block 1 (4×4×1 = 16 points) must have 16 x, y, z values each; the file ends after 2 of its x values (got "the end of the file")',
      'grid.xyz line 3 blok 1 (4×4×1, bodů: 16) musí mít po 16 hodnotách x, y, z; soubor skončil, když hodnot x bylo přečteno jen 2 (zadáno "the end of the file")',
    );
  });

  it('a rule no pattern matches comes back unchanged', () => {
    const rule = 'is a rule FFD Lab never writes';
    setLanguage('cs');
    expect(translateRule(rule)).toBe(rule);
    expect(errorMessage(new FfdError('x', 1, rule))).toBe('x is a rule FFD Lab never writes (zadáno 1)');
    expect(errorMessage(new Error('not an FfdError'))).toBe('not an FfdError');
  });
});

describe("the GPU host's reasons in Czech", () => {
  it('the reasons of src/gpu read in Czech, the browser message inside kept, nested reasons translated too; English unchanged', () => {
    const reason = 'requestDevice() failed: requestDevice() gave no answer in 10000 ms';
    expect(gpuReasonText(reason)).toBe(reason);
    setLanguage('cs');
    try {
      expect(gpuReasonText('navigator.gpu is missing: this browser has no WebGPU, or it is switched off')).toBe('navigator.gpu chybí: tento prohlížeč WebGPU nemá, nebo je vypnuté');
      expect(gpuReasonText(reason)).toBe(`requestDevice() selhalo: requestDevice() neodpovědělo do 10${THIN_SPACE}000 ms`);
      expect(gpuReasonText('requestAdapter() failed: OperationError: blocked')).toBe('requestAdapter() selhalo: OperationError: blocked');
    } finally {
      setLanguage('en');
    }
  });
});
