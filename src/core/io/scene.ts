/**
 * The scene format: a versioned JSON document carrying a whole lattice (README "Scene format").
 *
 * {"format": "ffd-lab-scene", "version": 1, "dim": 2, "size": [6, 5], "degree": [3, 2], "basis": "bspline",
 *  "knots": "clamped" | "uniform" | [[u knots], [v knots]], "weights": [...] (nurbs only),
 *  "frame": {"origin": [0, 0], "axes": [[5, 0], [0, 4]]}, "placement": "grid" | "greville",
 *  "points": [[x, y], ...] (optional), "displacements": [[dx, dy], ...] (optional), "name": "..." (optional)}
 *
 * Lists of points are row-major with the lattice index (first axis slowest).
 */
import { FfdError } from '../errors';
import { createLattice, type Lattice, type LatticeOptions } from '../lattice/lattice';
import { MAX_CONTROL_POINTS, MAX_INPUT_BYTES, MAX_NAME_CHARS, MAX_SIZE_PER_AXIS, type SceneLimits } from '../limits';
import { parseJson } from './json';
import { formatExact } from './number-format';

export const SCENE_FORMAT = 'ffd-lab-scene';
export const SCENE_VERSION = 1;

const KEYS = [
  'format', 'version', 'dim', 'size', 'degree', 'basis', 'knots', 'weights', 'frame', 'placement', 'points',
  'displacements', 'name',
] as const;
const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);

export interface Scene {
  lattice: Lattice;
  name?: string;
}

/**
 * Parses and validates scene JSON text (the strict reader: a repeated key is refused; a byte order mark is
 * skipped), with the caller's stricter `limits` if any (see sceneFromObject). Throws FfdError naming the field
 * (e.g. "scene.size[u]").
 */
export function parseScene(text: string, limits?: SceneLimits): Scene {
  if (typeof text !== 'string') throw new FfdError('scene', typeof text, 'must be JSON text');
  if (text.length > MAX_INPUT_BYTES) throw new FfdError('scene', `${text.length} characters`, `must be at most ${MAX_INPUT_BYTES} characters`);
  return sceneFromObject(parseJson(text, 'scene'), limits);
}

/**
 * Validates an already-parsed scene object (e.g. from the URL state) and builds the lattice. `limits` (e.g.
 * EDITOR_SCENE_LIMITS) are checked on the raw `dim`, `size` and `degree` fields before anything is allocated:
 * "scene.size[0] must be at most 64 for the page's 2D editor (got 1000)".
 */
export function sceneFromObject(doc: unknown, limits?: SceneLimits): Scene {
  if (limits && isPlainObject(doc)) checkLimits(doc, limits);
  rejectForbiddenKeys(doc, 'scene');
  if (!isPlainObject(doc)) throw new FfdError('scene', doc, 'must be a JSON object');
  for (const key of Object.keys(doc))
    if (!(KEYS as readonly string[]).includes(key))
      throw new FfdError(`scene.${key}`, doc[key], `is not a scene key (allowed: ${KEYS.join(', ')})`);
  if (doc.format !== SCENE_FORMAT) throw new FfdError('scene.format', doc.format, `must be "${SCENE_FORMAT}"`);
  if (doc.version !== SCENE_VERSION) {
    const newer = typeof doc.version === 'number' && doc.version > SCENE_VERSION;
    throw new FfdError('scene.version', doc.version, newer ? `is newer than this FFD Lab reads (${SCENE_VERSION}); update FFD Lab` : `must be ${SCENE_VERSION}`);
  }
  const dim = doc.dim;
  if (dim !== 2 && dim !== 3) throw new FfdError('scene.dim', dim, 'must be 2 or 3');
  const size = numberList(doc.size, 'scene.size', dim, dim);
  const count = size.reduce((a, b) => a * (Number.isInteger(b) && b > 0 && b <= MAX_SIZE_PER_AXIS ? b : 1), 1);
  const options: LatticeOptions = { dim, size };
  if (doc.degree !== undefined)
    options.degree = typeof doc.degree === 'number' ? doc.degree : numberList(doc.degree, 'scene.degree', 1, dim);
  if (doc.basis !== undefined) {
    if (typeof doc.basis !== 'string') throw new FfdError('scene.basis', doc.basis, 'must be a string');
    options.basis = doc.basis as LatticeOptions['basis'];
  }
  if (doc.knots !== undefined) {
    if (typeof doc.knots === 'string') {
      if (doc.knots !== 'clamped' && doc.knots !== 'uniform')
        throw new FfdError('scene.knots', doc.knots, 'must be "clamped", "uniform" or a list of knot vectors');
      options.knots = doc.knots;
    } else {
      if (!Array.isArray(doc.knots) || doc.knots.length !== dim)
        throw new FfdError('scene.knots', doc.knots, `must be "clamped", "uniform" or a list of ${dim} knot vectors`);
      options.knots = doc.knots.map((v, a) => numberList(v, `scene.knots[${a}]`, 2, MAX_SIZE_PER_AXIS + 12));
    }
  }
  if (doc.weights !== undefined) options.weights = numberList(doc.weights, 'scene.weights', 1, MAX_CONTROL_POINTS);
  if (doc.frame !== undefined) {
    const f = doc.frame;
    if (!isPlainObject(f)) throw new FfdError('scene.frame', f, 'must be an object {"origin": [...], "axes": [[...], ...]}');
    for (const key of Object.keys(f))
      if (key !== 'origin' && key !== 'axes') throw new FfdError(`scene.frame.${key}`, f[key], 'is not a frame key (allowed: origin, axes)');
    if (!Array.isArray(f.axes)) throw new FfdError('scene.frame.axes', f.axes, `must list ${dim} axis vectors`);
    options.frame = {
      origin: numberList(f.origin, 'scene.frame.origin', dim, dim),
      axes: f.axes.map((v, a) => numberList(v, `scene.frame.axes[${a}]`, dim, dim)),
    };
  }
  if (doc.placement !== undefined) {
    if (typeof doc.placement !== 'string') throw new FfdError('scene.placement', doc.placement, 'must be a string');
    options.placement = doc.placement as LatticeOptions['placement'];
  }
  if (doc.points !== undefined) options.points = pointList(doc.points, 'scene.points', dim, count);
  if (doc.displacements !== undefined) options.displacements = pointList(doc.displacements, 'scene.displacements', dim, count);
  let name: string | undefined;
  if (doc.name !== undefined) {
    if (typeof doc.name !== 'string' || doc.name.length > MAX_NAME_CHARS) throw new FfdError('scene.name', doc.name, `must be a string of at most ${MAX_NAME_CHARS} characters`);
    name = doc.name;
  }
  try {
    return name === undefined ? { lattice: createLattice(options) } : { lattice: createLattice(options), name };
  } catch (e) {
    if (e instanceof FfdError && !e.field.startsWith('scene.')) throw new FfdError(`scene.${e.field}`, e.value, e.rule);
    throw e;
  }
}

/** The scene object of a lattice (what serializeScene writes). Allocates plain arrays. */
export function sceneToObject(lattice: Lattice, name?: string): Record<string, unknown> {
  const dim = lattice.dim;
  const n = lattice.base.length / dim;
  const rows = (flat: Float64Array) => Array.from({ length: n }, (_, i) => Array.from(flat.subarray(i * dim, (i + 1) * dim)));
  const doc: Record<string, unknown> = {
    format: SCENE_FORMAT,
    version: SCENE_VERSION,
    dim,
    size: [...lattice.size],
    degree: [...lattice.degree],
    basis: lattice.basis,
    knots: lattice.knotKind === 'explicit' ? lattice.knots.map((k) => Array.from(k)) : lattice.knotKind,
  };
  if (lattice.weights) doc.weights = Array.from(lattice.weights);
  doc.frame = {
    origin: Array.from(lattice.frame.origin),
    axes: Array.from({ length: dim }, (_, a) => Array.from(lattice.frame.axes.subarray(a * dim, (a + 1) * dim))),
  };
  doc.placement = lattice.placement;
  if (lattice.explicitPoints) doc.points = rows(lattice.base);
  if (lattice.displacements.some((d) => d !== 0)) doc.displacements = rows(lattice.displacements);
  if (name !== undefined) doc.name = name;
  return doc;
}

/**
 * Scene JSON text: one key per line, each point on its own line, numbers in shortest round-trip form, so that
 * parseScene(serializeScene(l)) reproduces l exactly and files diff well.
 */
export function serializeScene(lattice: Lattice, name?: string): string {
  const doc = sceneToObject(lattice, name);
  const lines = Object.entries(doc).map(([k, v]) => `  ${JSON.stringify(k)}: ${formatJson(v, '  ')}`);
  return `{\n${lines.join(',\n')}\n}\n`;
}

function formatJson(v: unknown, indent: string): string {
  if (typeof v === 'number') return formatExact(v);
  if (Array.isArray(v)) {
    if (v.every((x) => typeof x === 'number')) return `[${v.map((x) => formatExact(x as number)).join(', ')}]`;
    const inner = indent + '  ';
    return `[\n${v.map((x) => inner + formatJson(x, inner)).join(',\n')}\n${indent}]`;
  }
  if (isPlainObject(v))
    return `{${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${formatJson(x, indent)}`).join(', ')}}`;
  return JSON.stringify(v);
}

/**
 * The caller's stricter limits on the raw dim, size and degree (and the degree a missing field implies), read
 * before anything else of the document; what they do not cover is validated afterwards as always.
 */
function checkLimits(doc: Record<string, unknown>, limits: SceneLimits): void {
  const owner = limits.owner;
  if (limits.dim !== undefined && doc.dim !== limits.dim)
    throw new FfdError('scene.dim', doc.dim, owner ? `must be ${limits.dim} for ${owner}` : `must be ${limits.dim}`);
  const size = Array.isArray(doc.size) ? (doc.size.slice(0, 3) as unknown[]) : [];
  const maxSize = limits.maxSizePerAxis;
  if (maxSize !== undefined)
    size.forEach((n, a) => {
      if (typeof n === 'number' && n > maxSize) throw new FfdError(`scene.size[${a}]`, n, owner ? `must be at most ${maxSize} for ${owner}` : `must be at most ${maxSize}`);
    });
  const maxDegree = limits.maxDegree;
  // A Bernstein lattice's degree is its size − 1, bounded by the size limit: the degree limit is for B-splines.
  if (maxDegree === undefined || doc.basis === 'bernstein') return;
  const given = doc.degree;
  size.forEach((n, a) => {
    let p: unknown;
    let field = `scene.degree[${a}]`;
    if (typeof given === 'number') p = given;
    else if (Array.isArray(given)) p = given.length === 1 ? given[0] : given[a];
    else if (typeof n === 'number') {
      p = Math.min(3, n - 1);
      field = `scene.degree[${a}] (implied by scene.size[${a}])`;
    }
    if (typeof p === 'number' && p > maxDegree) throw new FfdError(field, p, owner ? `must be at most ${maxDegree} for ${owner}` : `must be at most ${maxDegree}`);
  });
}

function isPlainObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function rejectForbiddenKeys(v: unknown, path: string, depth = 0): void {
  if (depth > 8) throw new FfdError(path, '…', 'is nested too deeply for a scene');
  if (Array.isArray(v)) {
    // Arrays of numbers are the bulk of a scene; only nested containers can hide keys.
    for (let i = 0; i < v.length; i++) if (typeof v[i] === 'object' && v[i] !== null) rejectForbiddenKeys(v[i], `${path}[${i}]`, depth + 1);
    return;
  }
  if (isPlainObject(v))
    for (const key of Object.keys(v)) {
      if (FORBIDDEN.has(key)) throw new FfdError(`${path}.${key}`, key, 'is a forbidden key (prototype pollution)');
      rejectForbiddenKeys(v[key], `${path}.${key}`, depth + 1);
    }
}

function numberList(v: unknown, field: string, min: number, max: number): number[] {
  if (!Array.isArray(v)) throw new FfdError(field, v, 'must be a list of numbers');
  if (v.length < min || v.length > max)
    throw new FfdError(field, `${v.length} entries`, min === max ? `must have ${min} entries` : `must have ${min} to ${max} entries`);
  for (let i = 0; i < v.length; i++)
    if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) throw new FfdError(`${field}[${i}]`, v[i], 'must be a finite number');
  return v as number[];
}

function pointList(v: unknown, field: string, dim: number, count: number): number[][] {
  if (!Array.isArray(v)) throw new FfdError(field, v, `must be a list of [${dim === 2 ? 'x, y' : 'x, y, z'}] points`);
  if (v.length !== count) throw new FfdError(field, `${v.length} points`, `must have one point per control point (${count})`);
  return v.map((p, i) => numberList(p, `${field}[${i}]`, dim, dim));
}
