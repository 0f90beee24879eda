/**
 * Fuzzing the page's URL state reader (src/ui/state/url.ts, pure enough for Node): every fragment gives a state or
 * is refused with an FfdError — never another exception, never a hang.
 */
import { deflateRawSync } from 'node:zlib';
import { describe, expect } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import { FfdError, sceneToObject, controlCount } from '../../src/core';
import { decodeState } from '../../src/ui/state/url';
import { randomLattice } from '../util/random-lattice';
import { damaged, messyText, RUNS } from './arbitraries';

async function decodeOrRefuse(hash: string): Promise<void> {
  try {
    const s = await decodeState(hash);
    if (s) {
      expect(s.lattice.dim).toBe(2);
      expect(s.lattice.base.length).toBe(controlCount(s.lattice) * 2);
    }
  } catch (e) {
    if (!(e instanceof FfdError)) throw new Error(`${JSON.stringify(hash.slice(0, 60))}: not an FfdError: ${(e as Error)?.constructor?.name}: ${(e as Error)?.message}`);
  }
}

const stateJson = fc
  .integer({ min: 1, max: 2 ** 31 - 1 })
  .map((seed) => JSON.stringify({ scene: sceneToObject(randomLattice(seed, { dim: 2, maxSize: 5 })), view: { mode: 'lattice', density: 3 } }));
const b64 = (bytes: Uint8Array | string) => Buffer.from(bytes).toString('base64url');

describe('fuzz: URL state', () => {
  test.prop([fc.oneof(messyText.map((t) => `#s=${t}`), messyText.map((t) => `#s=1j.${t}`), messyText.map((t) => `#s=1.${t}`))], RUNS(1500, 1340))(
    'any fragment text',
    async (hash) => decodeOrRefuse(hash),
  );
  test.prop([stateJson.chain((j) => damaged(j, 3))], RUNS(800, 1341))('a damaged state, plain (1j) and compressed (1)', async (json) => {
    await decodeOrRefuse(`#s=1j.${b64(json)}`);
    await decodeOrRefuse(`#s=1.${b64(deflateRawSync(Buffer.from(json)))}`);
  });
  test.prop([stateJson.map((j) => b64(deflateRawSync(Buffer.from(j)))).chain((t) => damaged(t, 2))], RUNS(800, 1342))(
    'a damaged compressed link',
    async (data) => decodeOrRefuse(`#s=1.${data}`),
  );
});
