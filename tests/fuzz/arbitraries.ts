/**
 * Inputs for the fuzz suite: garbage, and valid documents damaged at random (cut, a span deleted, characters
 * inserted or replaced), so that the readers are driven both far from and close to what they accept.
 */
import { fc } from '@fast-check/vitest';
import { FfdError } from '../../src/core';

/** Characters that matter to the readers: JSON and CSV punctuation, digits, signs, letters, controls, BOM, NUL. */
const PUNCTUATION = '{}[]":,.-+eE0123456789xbo \t\r\n#/\\\uFEFF\u0000\u2212fvnlsuoidpaxyz';
export const messyChar = fc.oneof(fc.constantFrom(...PUNCTUATION.split('')), fc.string({ minLength: 1, maxLength: 1, unit: 'binary' }));
export const messyText = fc.oneof(fc.string({ maxLength: 200 }), fc.string({ unit: messyChar, maxLength: 200 }));

/** One random edit of a text: cut it, delete a span, insert or replace characters. */
export function damage(text: string): fc.Arbitrary<string> {
  const at = fc.nat({ max: Math.max(0, text.length) });
  return fc.oneof(
    at.map((i) => text.slice(0, i)),
    fc.tuple(at, fc.nat({ max: 40 })).map(([i, n]) => text.slice(0, i) + text.slice(i + n)),
    fc.tuple(at, fc.string({ unit: messyChar, minLength: 1, maxLength: 8 })).map(([i, s]) => text.slice(0, i) + s + text.slice(i)),
    fc.tuple(at, fc.string({ unit: messyChar, minLength: 1, maxLength: 4 })).map(([i, s]) => text.slice(0, i) + s + text.slice(i + s.length)),
  );
}

/** Several edits in a row. */
export function damaged(text: string, edits = 3): fc.Arbitrary<string> {
  let arb: fc.Arbitrary<string> = fc.constant(text);
  for (let k = 0; k < edits; k++) arb = arb.chain((t) => fc.oneof(fc.constant(t), damage(t)));
  return arb;
}

/** The reader's outcome: its value, or the FfdError it threw; any other exception fails the property. */
export function readOrRefuse<T>(read: () => T, allowed: (e: unknown) => boolean = (e) => e instanceof FfdError): T | FfdError {
  try {
    return read();
  } catch (e) {
    if (!allowed(e)) throw new Error(`not an FfdError: ${(e as Error)?.constructor?.name}: ${(e as Error)?.message}`);
    return e as FfdError;
  }
}

/** Fixed seeds, bounded runs: each property takes a few seconds at most. */
export const RUNS = (numRuns: number, seed: number) => ({ seed, numRuns, endOnFailure: true });
