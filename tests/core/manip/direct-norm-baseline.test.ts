import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createLattice, solveDirectManipulation } from '../../../src/core';
import { NORM_CASES } from './direct-norm-cases';

const saved = JSON.parse(readFileSync(new URL('./fixtures/direct-norm-baseline.json', import.meta.url), 'utf8')) as Record<
  string,
  { delta: string; rank: number; singularValues: string; residual: number }
>;
const hex = (a: Float64Array) => Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString('hex');

describe("energy 'norm' is the min-norm solve of before the energies, bit for bit", () => {
  for (const c of NORM_CASES)
    it(c.name, () => {
      for (const energy of [undefined, { kind: 'norm' as const }]) {
        const r = solveDirectManipulation(createLattice(c.lattice), c.constraints, { ...c.options, energy });
        expect(hex(r.delta)).toBe(saved[c.name].delta);
        expect(hex(r.singularValues)).toBe(saved[c.name].singularValues);
        expect(r.rank).toBe(saved[c.name].rank);
        expect(r.residual).toBe(saved[c.name].residual);
      }
    });
});
