/**
 * Fuzzing the scene readers and the strict JSON reader: every input parses to a valid lattice or is refused with
 * an FfdError — never another exception, never a hang.
 */
import { describe, expect } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { controlCount, EDITOR_SCENE_LIMITS, FfdError, parseJson, parseScene, sceneFromObject, serializeScene, type Lattice } from '../../src/core';
import { randomLattice } from '../util/random-lattice';
import { damaged, messyText, readOrRefuse, RUNS } from './arbitraries';

/** The invariants every lattice a reader returns must have; and its scene reads back to the same lattice. */
function expectValid(l: Lattice): void {
  const n = controlCount(l);
  expect(l.size.length).toBe(l.dim);
  expect(l.base.length).toBe(n * l.dim);
  expect(l.displacements.length).toBe(n * l.dim);
  for (const v of l.base) expect(Number.isFinite(v)).toBe(true);
  for (const v of l.displacements) expect(Number.isFinite(v)).toBe(true);
  l.knots.forEach((k, a) => {
    expect(k.length).toBe(l.size[a] + l.degree[a] + 1);
    for (let i = 1; i < k.length; i++) expect(k[i]).toBeGreaterThanOrEqual(k[i - 1]);
  });
  if (l.weights) for (const w of l.weights) expect(w).toBeGreaterThan(0);
  expect(serializeScene(parseScene(serializeScene(l)).lattice)).toBe(serializeScene(l));
}

const number = fc.oneof(
  fc.integer({ min: -3, max: 9 }),
  fc.constantFrom(0, 0.5, -1, 1e9, 4097, 1e308, -1e308, 5e-324, 1e200, Number.NaN, Infinity),
  fc.double(),
);
const value: fc.Arbitrary<unknown> = fc.oneof(
  number,
  fc.constantFrom('clamped', 'uniform', 'bspline', 'nurbs', 'bernstein', 'grid', 'greville', 'ffd-lab-scene', '__proto__', ''),
  fc.array(number, { maxLength: 5 }),
  fc.array(fc.array(number, { maxLength: 4 }), { maxLength: 20 }),
  fc.constantFrom(null, true, {}, [], { origin: [0, 0], axes: [[1, 0], [0, 1]] }),
);
/** Scene-shaped objects: the right keys with wrong, right and extreme values, sometimes an unknown key. */
const sceneObject = fc
  .record(
    {
      format: fc.oneof(fc.constant('ffd-lab-scene'), value),
      version: fc.oneof(fc.constant(1), value),
      dim: fc.oneof(fc.constantFrom(2, 3), value),
      size: fc.oneof(fc.array(fc.integer({ min: 1, max: 7 }), { minLength: 2, maxLength: 3 }), value),
      degree: value,
      basis: value,
      knots: value,
      weights: value,
      frame: value,
      placement: value,
      points: value,
      displacements: value,
      name: fc.oneof(fc.string({ maxLength: 220 }), value),
      extra: value,
    },
    { requiredKeys: ['format', 'version', 'dim', 'size'] },
  )
  .map((d) => {
    const { extra, ...rest } = d as Record<string, unknown>;
    return extra === 0 ? { ...rest, extra } : rest;
  });

describe('fuzz: scenes', () => {
  test.prop([sceneObject], RUNS(2000, 1310))('sceneFromObject: a valid lattice or an FfdError', (doc) => {
    const r = readOrRefuse(() => sceneFromObject(doc));
    if (!(r instanceof FfdError)) expectValid(r.lattice);
    const limited = readOrRefuse(() => sceneFromObject(doc, EDITOR_SCENE_LIMITS));
    if (!(limited instanceof FfdError)) {
      expect(limited.lattice.dim).toBe(2);
      expect(Math.max(...limited.lattice.size)).toBeLessThanOrEqual(64);
      expect(Math.max(...limited.lattice.degree)).toBeLessThanOrEqual(5);
    }
  });
  test.prop([fc.integer({ min: 1, max: 2 ** 31 - 1 }).chain((seed) => damaged(serializeScene(randomLattice(seed, { maxSize: 5 })), 3))], RUNS(1500, 1311))(
    'parseScene of a damaged scene file: a valid lattice or an FfdError',
    (text) => {
      const r = readOrRefuse(() => parseScene(text));
      if (!(r instanceof FfdError)) expectValid(r.lattice);
    },
  );
  test.prop([messyText], RUNS(2000, 1312))('parseScene of any text: an FfdError (or, rarely, a lattice)', (text) => {
    const r = readOrRefuse(() => parseScene(text));
    if (!(r instanceof FfdError)) expectValid(r.lattice);
  });
  test.prop([fc.oneof(messyText, fc.jsonValue().chain((v) => damaged(JSON.stringify(v), 2)))], RUNS(3000, 1313))(
    'parseJson: JSON.parse\'s value, or an FfdError where JSON.parse throws too (or a repeated key, or deep nesting)',
    (text) => {
      const r = readOrRefuse(() => parseJson(text));
      let reference: unknown;
      let refused = false;
      try {
        reference = JSON.parse(text.replace(/^\uFEFF/, ''));
      } catch {
        refused = true;
      }
      if (r instanceof FfdError) expect(refused || /is given twice|nested deeper/.test(r.message), r.message).toBe(true);
      else expect(r).toStrictEqual(reference);
    },
  );
});
