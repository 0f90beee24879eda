/**
 * The CSV that `ffd eval` and `ffd export control` print re-imports into the library (parseGridCsv) with exactly
 * the doubles the library computes; text cells cannot start a spreadsheet formula.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { deformedControlPoints, evaluateGrid, exportCsv, gridCounts, parseCsv, parseGridCsv, serializeScene } from '../../src/core';
import { randomLattice } from '../util/random-lattice';
import { ffd } from '../util/ffd';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-csv-'));

describe('CSV re-import', () => {
  for (const seed of [11, 12, 13])
    it(`random ${seed}: ffd eval CSV → parseGridCsv equals evaluateGrid, bit for bit; control points too`, () => {
      const lat = randomLattice(seed * 104729, { maxSize: 6 });
      const file = join(tmp, `scene${seed}.json`);
      writeFileSync(file, serializeScene(lat));
      const r = ffd(['eval', '--scene', file, '--density', '3', '--method', 'deboor']);
      expect(r.err).toBe('');
      const back = parseGridCsv(r.out);
      const counts = gridCounts(lat, 3);
      expect(back.counts).toEqual(counts);
      expect(Array.from(back.positions)).toEqual(Array.from(evaluateGrid(lat, counts, { method: 'deboor' })));
      expect(Array.from(back.displacements)).toEqual(Array.from(evaluateGrid(lat, counts, { method: 'deboor', output: 'displacement' })));
      const c = ffd(['export', 'control', '--scene', file, '--format', 'csv']);
      expect(c.err).toBe('');
      expect(c.out.split('\n')[0]).toBe(lat.dim === 2 ? 'i,j,x,y,dx,dy' : 'i,j,k,x,y,z,dx,dy,dz');
      const ctl = parseGridCsv(c.out);
      expect(ctl.counts).toEqual(Array.from(lat.size));
      expect(Array.from(ctl.positions)).toEqual(Array.from(deformedControlPoints(lat)));
      expect(Array.from(ctl.displacements)).toEqual(Array.from(lat.displacements));
    });
  it('text cells that a spreadsheet would run as formulas come back as text', () => {
    const cells = ['=1+1', '+A1', '-2+3', '@SUM(A1:A2)', '\t=x', '\r=x', '=HYPERLINK("http://evil","x")'];
    const back = parseCsv(exportCsv(['label'], cells.map((c) => [c])));
    expect(back.slice(1).map((r) => r[0])).toEqual(cells.map((c) => `'${c}`));
    for (const r of back.slice(1)) expect(r[0]).not.toMatch(/^[=+\-@\t\r]/);
  });
});
