/**
 * The view state: everything about the page that is not the lattice (mode, density, evaluator, layers, the
 * direct-manipulation handles). It travels in the URL with the scene, so a shared link reproduces the exact page.
 */
import { defaultDirectOptions, directOptionsFromObject, directOptionsToObject, type DirectSolveOptions } from './direct-options';
import { COMPARE_MAX_DENSITY, EDITOR_MAX_DENSITY, EDITOR_MAX_GRID_AXIS, EDITOR_MAX_GRID_POINTS, FfdError, METHODS, type Method } from '../../core';
import { SCHEME_IDS, type SchemeId } from '../editor/compute/schemes';
import { num } from '../../i18n';

export type Mode = 'compare' | 'lattice' | 'direct';
export const MODES: readonly Mode[] = ['compare', 'lattice', 'direct'];

export type HeatKind = 'none' | 'displacement' | 'difference' | 'jacobian';
export const HEAT_KINDS: readonly HeatKind[] = ['none', 'displacement', 'difference', 'jacobian'];

export type SurfaceStyle = 'lines' | 'points' | 'both';
export const SURFACE_STYLES: readonly SurfaceStyle[] = ['lines', 'points', 'both'];

/** Density bounds: Compare is the thesis's FFD1 (1..10); Lattice/Direct go to ~2k samples per axis. */
export const COMPARE_DENSITY_MAX = COMPARE_MAX_DENSITY;
export const DENSITY_MAX = EDITOR_MAX_DENSITY;
/** Samples per axis the page evaluates and draws at most (and at most MAX_GRID_TOTAL in all): core/limits.ts. */
export const MAX_GRID_AXIS = EDITOR_MAX_GRID_AXIS;
export const MAX_GRID_TOTAL = EDITOR_MAX_GRID_POINTS;

/** A point of the deformed surface held by Direct mode, at normalised parameters (u, v). */
export interface DirectHandle {
  u: number;
  v: number;
  /** Pinned handles stay where they are while others move. */
  pinned: boolean;
}

export interface Layers {
  surface: SurfaceStyle;
  /** The undeformed surface grid, faint. */
  ghost: boolean;
  /** Displacement vectors of the surface points (subsampled). */
  vectors: boolean;
  /** Control displacement arrows (undeformed → deformed control point). */
  arrows: boolean;
  heat: HeatKind;
  /** The deformable picture (image registration use of FFD). */
  picture: boolean;
  /** The control points' labels [i;j]; absent: the mode's default (pointLabelsShown). */
  labels?: boolean;
}

/** Whether the control points' labels are drawn: the user's choice, else on in Compare (as the thesis's figures). */
export function pointLabelsShown(v: Readonly<ViewState>): boolean {
  return v.layers.labels ?? v.mode === 'compare';
}

export interface ViewState {
  mode: Mode;
  /** The thesis's density h: (size − 1)·h + 1 surface samples per axis. */
  density: number;
  /** Evaluator of Lattice and Direct mode. */
  method: Method;
  compare: { left: SchemeId; right: SchemeId; table: 'left' | 'right' };
  layers: Layers;
  /**
   * Decimal separator of the displacement table and the LaTeX export (the thesis prints commas): by default the page
   * language's own, the comma in Czech (the thesis's table 3.1 reads "0,11;0,07"), the point in English.
   */
  decimal: '.' | ',';
  direct: { handles: DirectHandle[]; guard: boolean; solve: DirectSolveOptions };
}

export function defaultView(): ViewState {
  return {
    mode: 'compare',
    density: 4,
    method: 'fast',
    compare: { left: 'deboor', right: 'bernstein', table: 'left' },
    layers: { surface: 'both', ghost: true, vectors: false, arrows: true, heat: 'none', picture: false },
    decimal: num(0.5) === '0,5' ? ',' : '.',
    direct: { handles: [], guard: true, solve: defaultDirectOptions() },
  };
}

export function cloneView(v: ViewState): ViewState {
  return {
    ...v,
    compare: { ...v.compare },
    layers: { ...v.layers },
    direct: { guard: v.direct.guard, handles: v.direct.handles.map((hd) => ({ ...hd })), solve: { ...v.direct.solve } },
  };
}

function pick<T extends string>(field: string, value: unknown, allowed: readonly T[]): T {
  if (typeof value !== 'string' || !(allowed as readonly string[]).includes(value))
    throw new FfdError(field, value, `must be one of ${allowed.join(', ')}`);
  return value as T;
}

function bool(field: string, value: unknown): boolean {
  if (typeof value !== 'boolean') throw new FfdError(field, value, 'must be true or false');
  return value;
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** Refuses keys of `obj` that are not in `allowed` (as the scene refuses unknown keys), naming the first one. */
function onlyKeys(field: string, obj: Record<string, unknown>, allowed: readonly string[]): void {
  for (const k of Object.keys(obj))
    if (!allowed.includes(k)) throw new FfdError(`${field}.${k}`, obj[k], `is not a view key (allowed: ${allowed.join(', ')})`);
}

/**
 * Reads a view object (from the URL) over the defaults: missing keys keep their default, present keys must be
 * valid and known (FfdError naming the field otherwise).
 */
export function viewFromObject(doc: unknown): ViewState {
  const v = defaultView();
  if (doc === undefined) return v;
  if (!isObject(doc)) throw new FfdError('view', doc, 'must be an object');
  onlyKeys('view', doc, ['mode', 'density', 'method', 'compare', 'layers', 'decimal', 'direct']);
  if (doc.mode !== undefined) v.mode = pick('view.mode', doc.mode, MODES);
  if (doc.density !== undefined) {
    const d = doc.density;
    if (typeof d !== 'number' || !Number.isInteger(d) || d < 1 || d > DENSITY_MAX)
      throw new FfdError('view.density', d, `must be an integer from 1 to ${DENSITY_MAX}`);
    v.density = d;
  }
  if (doc.method !== undefined) v.method = pick('view.method', doc.method, METHODS);
  if (doc.compare !== undefined) {
    const c = doc.compare;
    if (!isObject(c)) throw new FfdError('view.compare', c, 'must be an object');
    onlyKeys('view.compare', c, ['left', 'right', 'table']);
    if (c.left !== undefined) v.compare.left = pick('view.compare.left', c.left, SCHEME_IDS);
    if (c.right !== undefined) v.compare.right = pick('view.compare.right', c.right, SCHEME_IDS);
    if (c.table !== undefined) v.compare.table = pick('view.compare.table', c.table, ['left', 'right'] as const);
  }
  if (doc.layers !== undefined) {
    const l = doc.layers;
    if (!isObject(l)) throw new FfdError('view.layers', l, 'must be an object');
    onlyKeys('view.layers', l, ['surface', 'heat', 'ghost', 'vectors', 'arrows', 'picture', 'labels']);
    if (l.surface !== undefined) v.layers.surface = pick('view.layers.surface', l.surface, SURFACE_STYLES);
    if (l.heat !== undefined) v.layers.heat = pick('view.layers.heat', l.heat, HEAT_KINDS);
    for (const key of ['ghost', 'vectors', 'arrows', 'picture', 'labels'] as const)
      if (l[key] !== undefined) v.layers[key] = bool(`view.layers.${key}`, l[key]);
  }
  if (doc.decimal !== undefined) v.decimal = pick('view.decimal', doc.decimal, ['.', ','] as const);
  if (doc.direct !== undefined) {
    const d = doc.direct;
    if (!isObject(d)) throw new FfdError('view.direct', d, 'must be an object');
    onlyKeys('view.direct', d, ['guard', 'handles', 'energy', 'symmetry', 'continuity', 'lock']);
    v.direct.solve = directOptionsFromObject(d, 'view.direct', 2);
    if (d.guard !== undefined) v.direct.guard = bool('view.direct.guard', d.guard);
    if (d.handles !== undefined) {
      if (!Array.isArray(d.handles) || d.handles.length > 64)
        throw new FfdError('view.direct.handles', d.handles, 'must be a list of at most 64 handles');
      v.direct.handles = d.handles.map((hd, i) => {
        if (!Array.isArray(hd) || hd.length !== 3) throw new FfdError(`view.direct.handles[${i}]`, hd, 'must be [u, v, pinned]');
        const [u, w, pinned] = hd as unknown[];
        for (const [k, x] of [['u', u], ['v', w]] as const)
          if (typeof x !== 'number' || !(x >= 0 && x <= 1)) throw new FfdError(`view.direct.handles[${i}].${k}`, x, 'must be a number in [0, 1]');
        return { u: u as number, v: w as number, pinned: bool(`view.direct.handles[${i}].pinned`, pinned) };
      });
    }
  }
  return v;
}

/** The compact object written to the URL (handles as [u, v, pinned] triples). */
export function viewToObject(v: ViewState): Record<string, unknown> {
  return {
    mode: v.mode,
    density: v.density,
    method: v.method,
    compare: { ...v.compare },
    layers: { ...v.layers },
    decimal: v.decimal,
    direct: { guard: v.direct.guard, handles: v.direct.handles.map((hd) => [hd.u, hd.v, hd.pinned]), ...directOptionsToObject(v.direct.solve) },
  };
}
