/** The page's URL state (src/ui/state/url.ts): exact round trips, both encodings, and every refusal named. */
import { createDeflateRaw } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { createLattice, FfdError, sceneToObject } from '../../src/core';
import { presetById } from '../../src/ui/state/presets';
import { LINK_MAX_CHARS, LINK_MAX_STATE_BYTES } from '../../src/core';
import { decodeState, embedRequested, encodeState, withoutEmbed } from '../../src/ui/state/url';
import { defaultView } from '../../src/ui/state/view';

const toB64Url = (text: string): string => Buffer.from(text, 'utf8').toString('base64url');
const plain = (doc: unknown): string => `#s=1j.${toB64Url(JSON.stringify(doc))}`;
const refusal = async (hash: string): Promise<FfdError> => {
  const e = await decodeState(hash).then(
    () => null,
    (x: unknown) => x,
  );
  expect(e).toBeInstanceOf(FfdError);
  return e as FfdError;
};

describe('encodeState / decodeState', () => {
  it('round-trips a thesis preset bit for bit, with its view (deflate-compressed form)', async () => {
    const { lattice, name, view } = presetById('fig-3-8')!.build();
    lattice.displacements[5] = 0.1 + 0.2; // a value without a short decimal form
    view.direct.handles = [{ u: 0.25, v: 1 / 3, pinned: true }];
    view.layers.heat = 'jacobian';
    const frag = await encodeState(lattice, name, view);
    expect(frag).toMatch(/^s=1\.[A-Za-z0-9_-]+$/);
    const back = (await decodeState('#' + frag))!;
    expect(back.name).toBe(name);
    expect(sceneToObject(back.lattice, back.name)).toEqual(sceneToObject(lattice, name));
    expect(Array.from(back.lattice.displacements)).toEqual(Array.from(lattice.displacements));
    expect(back.view).toEqual(view);
  });

  it('reads the uncompressed 1j form, and a scene without a name', async () => {
    const lattice = createLattice({ size: [3, 5], degree: [2, 2] });
    lattice.displacements[2] = -0.75;
    const s = (await decodeState(plain({ scene: sceneToObject(lattice) })))!;
    expect(s.name).toBeUndefined();
    expect(s.lattice.size).toEqual([3, 5]);
    expect(s.lattice.displacements[2]).toBe(-0.75);
    expect(s.view).toEqual(defaultView());
  });

  it('is null for a fragment without state', async () => {
    expect(await decodeState('')).toBeNull();
    expect(await decodeState('#view=theory&t=p%3Dbasis')).toBeNull();
    expect(await decodeState('#s=')).toBeNull();
  });

  it('refuses bad fragments, naming the field and the rule', async () => {
    expect((await refusal('#s=12345')).message).toMatch(/url\.state.*must look like "1\.<data>"/);
    expect((await refusal('#s=1.ab$cd')).message).toMatch(/must be base64url text/);
    expect((await refusal('#s=x.abcd')).message).toMatch(/must start with a version number/);
    expect((await refusal('#s=2.abcd')).message).toMatch(/url\.state\.version.*newer than this FFD Lab reads \(1\)/);
    expect((await refusal('#s=1z.abcd')).message).toMatch(/must be 1 \(compressed\) or 1j \(plain\)/);
    expect((await refusal(`#s=1.${toB64Url('not deflate at all')}`)).message).toMatch(/must be valid deflate data/);
    expect((await refusal(`#s=1j.${toB64Url('{"scene":')}`)).message).toMatch(/must be valid JSON/);
    expect((await refusal(plain([1, 2]))).message).toMatch(/url\.state.*must be an object/);
    expect((await refusal(plain({ scene: sceneToObject(createLattice({ size: [4, 4] })), extra: 1 }))).message).toMatch(
      /url\.state\.extra.*is not a state key \(allowed: scene, view\)/,
    );
  });

  it('refuses a 3D scene (the page draws the plane) and a bad view value', async () => {
    const three = sceneToObject(createLattice({ size: [3, 3, 3] }));
    expect((await refusal(plain({ scene: three }))).message).toMatch(/url\.state\.scene\.dim.*must be 2 for the page/);
    const two = sceneToObject(createLattice({ size: [4, 4] }));
    expect((await refusal(plain({ scene: two, view: { mode: 'sideways' } }))).message).toMatch(/view\.mode.*must be one of compare, lattice, direct/);
    expect((await refusal(plain({ scene: two, view: { density: 0 } }))).message).toMatch(/view\.density.*must be an integer from 1 to 1024/);
  });
});

/** deflate-raw of `mib` MiB of spaces (valid JSON whitespace), streamed so the test itself stays small. */
async function bomb(mib: number): Promise<Buffer> {
  const z = createDeflateRaw({ level: 9 });
  const out: Buffer[] = [];
  z.on('data', (c: Buffer) => out.push(c));
  const done = new Promise((res) => z.on('end', res));
  const chunk = Buffer.alloc(1 << 20, 0x20);
  for (let i = 0; i < mib; i++) if (!z.write(chunk)) await new Promise((res) => z.once('drain', res));
  z.end();
  await done;
  return Buffer.concat(out);
}

describe('limits of a link', () => {
  it('a zip bomb (1 GiB inflated from about 1 MB) is refused once LINK_MAX_STATE_BYTES are inflated', async () => {
    const data = await bomb(1024);
    expect(data.length).toBeLessThan(1.1e6);
    const before = process.memoryUsage().rss;
    const e = await refusal(`#s=1.${data.toString('base64url')}`);
    expect(e.message).toBe(`url.state must be at most ${LINK_MAX_STATE_BYTES} bytes of JSON (got "more than ${LINK_MAX_STATE_BYTES} bytes once inflated")`);
    // Only the first LINK_MAX_STATE_BYTES (4 MiB) were ever inflated: nothing near the gigabyte the link holds.
    expect(process.memoryUsage().rss - before).toBeLessThan(256 * 2 ** 20);
  });

  it('link data longer than LINK_MAX_CHARS is refused before it is decoded', async () => {
    const e = await refusal(`#s=1.${'A'.repeat(LINK_MAX_CHARS + 1)}`);
    expect(e.message).toMatch(new RegExp(`must be at most ${LINK_MAX_CHARS} characters of link data`));
  });

  it('unknown view keys are refused like unknown scene keys, at every level', async () => {
    const scene = sceneToObject(createLattice({ size: [4, 4] }));
    expect((await refusal(plain({ scene, view: { mood: 'happy' } }))).message).toMatch(/view\.mood.*is not a view key \(allowed: mode, density/);
    expect((await refusal(plain({ scene, view: { layers: { sparkle: true } } }))).message).toMatch(/view\.layers\.sparkle.*is not a view key/);
    expect((await refusal(plain({ scene, view: { compare: { middle: 'deboor' } } }))).message).toMatch(/view\.compare\.middle/);
    expect((await refusal(plain({ scene, view: { direct: { handle: [] } } }))).message).toMatch(/view\.direct\.handle\b/);
  });
});

describe('embed=1 beside the state', () => {
  it('asks for the embedded page only as embed=1, with or without the state and a section', () => {
    expect(embedRequested('#embed=1')).toBe(true);
    expect(embedRequested('#s=1.abc&view=theory&t=p%3Dbasis&embed=1')).toBe(true);
    expect(embedRequested('embed=1&s=1.abc')).toBe(true);
    for (const hash of ['', '#', '#s=1.abc', '#embed=0', '#embed=true', '#embed', '#xembed=1']) expect(embedRequested(hash), hash).toBe(false);
  });

  it('the full page of an embedded one is the same address without embed=1, every other parameter as it was', async () => {
    const { lattice, name, view } = presetById('fig-3-4')!.build();
    const frag = await encodeState(lattice, name, view);
    const base = 'https://example.org/courses/ffd-lab/index.html';
    expect(withoutEmbed(`${base}#${frag}&view=theory&t=p%3Dbasis%26k%3D0%252C1&embed=1`)).toBe(`${base}#${frag}&view=theory&t=p%3Dbasis%26k%3D0%252C1`);
    expect(withoutEmbed(`${base}#embed=1&${frag}`)).toBe(`${base}#${frag}`);
    expect(withoutEmbed(`${base}#embed=1`)).toBe(base);
    expect(withoutEmbed(`${base}?x=1#${frag}`)).toBe(`${base}?x=1#${frag}`);
    // The state survives: the link opens the scene bit for bit.
    expect(sceneToObject((await decodeState(new URL(withoutEmbed(`${base}#${frag}&embed=1`)).hash))!.lattice)).toEqual(sceneToObject(lattice));
  });
});
