/**
 * Per-axis locks of direct manipulation (as SU2's fixed index planes, OpenFOAM's per-direction confinement):
 * control points move only along the chosen world axes. A lock is a string of the allowed axis letters ('z',
 * 'xy'), for every control point or per point; a point listed on its own takes its own axes.
 */
import { FfdError } from '../errors';
import { controlCount, type Lattice } from '../lattice/lattice';
import { pinMask } from './pins';

export interface PointLock {
  /** Flat control index or multi-index (i, j[, k]). */
  point: number | readonly number[];
  /** The axes it may move along, e.g. 'z' or 'xy'. */
  axes: string;
}

/** 'z' (every control point moves along z only) or {axes?, points?}: a global lock and per-point ones. */
export type LockSpec = string | { axes?: string; points?: readonly PointLock[] };

const LETTERS = 'xyz';

function axesMask(lattice: Lattice, text: unknown, field: string): number[] {
  const dim = lattice.dim;
  const allowed = LETTERS.slice(0, dim);
  if (typeof text !== 'string' || text.length === 0 || text.length > dim)
    throw new FfdError(field, text, `must name the axes a control point may move along: distinct letters of "${allowed}", e.g. "${allowed[dim - 1]}"`);
  const on = new Array<number>(dim).fill(0);
  for (const ch of text) {
    const a = allowed.indexOf(ch);
    if (a < 0 || on[a]) throw new FfdError(field, text, `must name the axes a control point may move along: distinct letters of "${allowed}", e.g. "${allowed[dim - 1]}"`);
    on[a] = 1;
  }
  return on;
}

/**
 * Which coordinates may move: N·dim flags (1 = free), or null when nothing is locked. Throws FfdError naming
 * the field. Allocates.
 */
export function lockMask(lattice: Lattice, spec: LockSpec | undefined): Uint8Array | null {
  if (spec === undefined) return null;
  const dim = lattice.dim;
  const N = controlCount(lattice);
  const mask = new Uint8Array(N * dim).fill(1);
  const global = typeof spec === 'string' ? spec : spec && typeof spec === 'object' ? spec.axes : undefined;
  if (typeof spec !== 'string' && (!spec || typeof spec !== 'object'))
    throw new FfdError('lock', spec, 'must be the allowed axes ("z") or {axes?, points?: [{point, axes}]}');
  if (global !== undefined) {
    const on = axesMask(lattice, global, typeof spec === 'string' ? 'lock' : 'lock.axes');
    for (let i = 0; i < N; i++) for (let a = 0; a < dim; a++) mask[i * dim + a] = on[a];
  }
  const points = typeof spec === 'string' ? undefined : spec.points;
  if (points !== undefined) {
    if (!Array.isArray(points)) throw new FfdError('lock.points', points, 'must be a list of {point, axes}');
    points.forEach((p, e) => {
      if (!p || typeof p !== 'object') throw new FfdError(`lock.points[${e}]`, p, 'must be {point, axes}');
      const one = pinMask(lattice, [p.point] as readonly number[] | readonly (readonly number[])[], `lock.points[${e}].point`);
      const on = axesMask(lattice, p.axes, `lock.points[${e}].axes`);
      const i = one.indexOf(1);
      for (let a = 0; a < dim; a++) mask[i * dim + a] = on[a];
    });
  }
  return mask;
}

/** "x" / "xy" / per-point summary of a spec, for reports. */
export function describeLock(spec: LockSpec): string {
  if (typeof spec === 'string') return `every control point moves along ${spec.split('').join(', ')} only`;
  const parts: string[] = [];
  if (spec.axes) parts.push(`every control point along ${spec.axes.split('').join(', ')} only`);
  for (const p of spec.points ?? []) parts.push(`[${typeof p.point === 'number' ? p.point : p.point.join(',')}] along ${p.axes.split('').join(', ')}`);
  return parts.join('; ');
}
