/**
 * The lattice file formats' names (src/i18n/lattice-file-names.ts), the one home the 3D tab, the editor and the CLI
 * share: in English each is the registry's label, in Czech each reads in Czech.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { LATTICE_FILE_FORMATS } from '../../src/core';
import { setLanguage } from '../../src/i18n';
import { latticeFileName } from '../../src/i18n/lattice-file-names';
import { englishIn } from './english-words';

afterEach(() => setLanguage('en'));

describe("the lattice file formats' names", () => {
  it("in English: the registry's labels", () => {
    for (const f of LATTICE_FILE_FORMATS) expect(latticeFileName(f.id)).toBe(f.label);
  });

  it('in Czech: Czech words around the formats\' and tools\' names', () => {
    setLanguage('cs');
    for (const f of LATTICE_FILE_FORMATS) {
      expect(latticeFileName(f.id)).not.toBe(f.label);
      expect(englishIn(latticeFileName(f.id)), f.id).toEqual([]);
    }
  });
});
