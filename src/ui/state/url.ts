/**
 * The page state in the URL fragment, versioned and compact:
 *
 *   #s=1.<base64url of the deflate-raw compressed JSON {"scene": <scene object>, "view": <view object>}>
 *   #s=1j.<base64url of the same JSON, uncompressed>   (written where CompressionStream is missing)
 *
 * The scene object is the scene file format (README "Scene format") with numbers in shortest round-trip form, so a
 * shared link reproduces the lattice bit for bit. A fragment is never sent to a server. Beside `s=`, plain parameters
 * say how the page shows it: `view=<section>&t=<section state>` (chrome/url-sync.ts) and `embed=1` (only the figure).
 */
import { EDITOR_SCENE_LIMITS, FfdError, LINK_MAX_CHARS, LINK_MAX_STATE_BYTES, sceneFromObject, sceneToObject, type Lattice } from '../../core';
import { viewFromObject, viewToObject, type ViewState } from './view';

export const URL_STATE_VERSION = 1;
const KEY = 's';

/** The fragment parameter of the embedded page: `embed=1` shows only the figure (README "Embed in slides"). */
export const EMBED_PARAM = 'embed';

/** Whether a fragment ("#…" or "…") asks for the embedded page: `embed=1` exactly. */
export function embedRequested(hash: string): boolean {
  return new URLSearchParams(hash.replace(/^#/, '')).get(EMBED_PARAM) === '1';
}

/** The same address without `embed=1` (the full page an embedded figure links to); every other parameter is kept. */
export function withoutEmbed(href: string): string {
  const url = new URL(href);
  const params = new URLSearchParams(url.hash.replace(/^#/, ''));
  params.delete(EMBED_PARAM);
  url.hash = params.toString();
  return url.href;
}

export interface UrlState {
  lattice: Lattice;
  name?: string;
  view: ViewState;
}

function toBase64Url(bytes: Uint8Array): string {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new FfdError('url.state', text.slice(0, 20), 'must be base64url text');
  // 4k + 1 characters cannot be base64 (the last one would carry 6 of a byte's 8 bits): atob would throw a DOMException.
  if (text.length % 4 === 1) throw new FfdError('url.state', text.slice(0, 20), 'must be base64url text (its length cannot be 4k + 1; the link is cut)');
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4);
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

async function compress(bytes: Uint8Array): Promise<Uint8Array> {
  const out = new Response(new Blob([bytes as BlobPart]).stream().pipeThrough(new CompressionStream('deflate-raw')));
  return new Uint8Array(await out.arrayBuffer());
}

/** Inflates deflate-raw data, refusing it as soon as the output passes `limit` bytes (the rest is never inflated). */
async function inflateLimited(bytes: Uint8Array, limit: number): Promise<Uint8Array> {
  const reader = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const parts: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    let chunk: ReadableStreamReadResult<Uint8Array>;
    try {
      chunk = await reader.read();
    } catch {
      throw new FfdError('url.state', 'compressed data', 'must be valid deflate data (the link is cut or corrupted)');
    }
    if (chunk.done) break;
    total += chunk.value.length;
    if (total > limit) {
      void reader.cancel();
      throw new FfdError('url.state', `more than ${limit} bytes once inflated`, `must be at most ${limit} bytes of JSON`);
    }
    parts.push(chunk.value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** The fragment (without '#') for this state. */
export async function encodeState(lattice: Lattice, name: string | undefined, view: ViewState): Promise<string> {
  const json = JSON.stringify({ scene: sceneToObject(lattice, name), view: viewToObject(view) });
  const bytes = new TextEncoder().encode(json);
  if (typeof CompressionStream === 'function')
    return `${KEY}=${URL_STATE_VERSION}.${toBase64Url(await compress(bytes))}`;
  return `${KEY}=${URL_STATE_VERSION}j.${toBase64Url(bytes)}`;
}

/**
 * Reads the state from a fragment ("#s=…" or "s=…"). Returns null when the fragment has no state; throws FfdError
 * naming the field when it has a bad one.
 */
export async function decodeState(hash: string): Promise<UrlState | null> {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const raw = params.get(KEY);
  if (raw === null || raw === '') return null;
  const dot = raw.indexOf('.');
  if (dot < 0) throw new FfdError('url.state', raw.slice(0, 20), 'must look like "1.<data>"');
  const tag = raw.slice(0, dot);
  if (raw.length - dot - 1 > LINK_MAX_CHARS)
    throw new FfdError('url.state', `${raw.length - dot - 1} characters`, `must be at most ${LINK_MAX_CHARS} characters of link data`);
  const data = fromBase64Url(raw.slice(dot + 1));
  const version = Number.parseInt(tag, 10);
  if (!Number.isFinite(version)) throw new FfdError('url.state', tag, 'must start with a version number');
  if (version > URL_STATE_VERSION)
    throw new FfdError('url.state.version', version, `is newer than this FFD Lab reads (${URL_STATE_VERSION}); update FFD Lab`);
  if (version !== URL_STATE_VERSION || (tag !== '1' && tag !== '1j'))
    throw new FfdError('url.state.version', tag, 'must be 1 (compressed) or 1j (plain)');
  let bytes: Uint8Array;
  if (tag === '1') {
    if (typeof DecompressionStream !== 'function')
      throw new FfdError('url.state', 'compressed', 'needs DecompressionStream, which this browser lacks');
    bytes = await inflateLimited(data, LINK_MAX_STATE_BYTES);
  } else bytes = data;
  if (bytes.length > LINK_MAX_STATE_BYTES) throw new FfdError('url.state', `${bytes.length} bytes`, `must be at most ${LINK_MAX_STATE_BYTES} bytes of JSON`);
  let doc: unknown;
  try {
    doc = JSON.parse(new TextDecoder().decode(bytes));
  } catch (e) {
    throw new FfdError('url.state', 'JSON', `must be valid JSON (${(e as Error).message})`);
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc)) throw new FfdError('url.state', doc, 'must be an object');
  const obj = doc as Record<string, unknown>;
  for (const k of Object.keys(obj))
    if (k !== 'scene' && k !== 'view') throw new FfdError(`url.state.${k}`, obj[k], 'is not a state key (allowed: scene, view)');
  // The editor's limits (dim 2, 64 per axis, degree 5) on the raw fields, before a lattice is allocated.
  let scene;
  try {
    scene = sceneFromObject(obj.scene, EDITOR_SCENE_LIMITS);
  } catch (e) {
    // The field as the link holds it: url.state.scene.size[0], not scene.size[0].
    if (e instanceof FfdError) throw new FfdError(`url.state.${e.field}`, e.value, e.rule);
    throw e;
  }
  const view = viewFromObject(obj.view);
  return scene.name === undefined ? { lattice: scene.lattice, view } : { lattice: scene.lattice, name: scene.name, view };
}
