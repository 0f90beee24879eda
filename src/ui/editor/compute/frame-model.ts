/**
 * Everything one frame shows, computed from the store: the surface grid of each pane (deformed, undeformed,
 * displacement), the difference between Compare mode's two schemes, and the fold field. Undeformed grids depend
 * only on the lattice's structure and are cached per lattice object.
 */
import { countText } from '../../chrome/count-text';
import type { GridBuffer } from '../../../gpu';
import { evaluateGrid, FfdError, gridCounts, isBezierLattice, type Lattice, type Method } from '../../../core';
import { errorMessage } from '../../../i18n/errors';
import { CATALOGUES, language, num, render, t, type MessageKey } from '../../../i18n';
import type { Store } from '../../state/store';
import { MAX_GRID_AXIS, MAX_GRID_TOTAL } from '../../state/view';
import { FrameBuffers, REUSE_MIN_NUMBERS } from './frame-buffers';
import { foldField, type FoldField } from './folds';
import { schemeById, type Scheme } from './schemes';
import { differenceStats, magnitudes, type DifferenceStats } from './stats';

export interface SideResult {
  readonly key: string;
  /** The side's name in the page's language (pane titles, the legend, the table caption). */
  readonly label: string;
  /** The same in English: the titles of machine files (Matlab) are language-neutral. */
  readonly fileLabel: string;
  readonly detail: string;
  readonly method: Method;
  /** The lattice this side evaluates (Compare mode may re-read the scene's control points with another basis). */
  readonly lattice: Lattice | null;
  /**
   * Deformed samples: f64 from the CPU evaluators, f32 from the GPU. Null also for a grid that lies on the GPU
   * while its CPU copy has not been asked for or is on its way (see `resident`).
   */
  readonly surface: Float64Array | Float32Array | null;
  readonly ghost: Float64Array | Float32Array | null;
  readonly displacement: Float64Array | Float32Array | null;
  /** The same grids on the GPU device, when the GPU computed them (the WebGPU renderer draws these); else null. */
  readonly resident: ResidentGrid | null;
  /** Why this side shows no surface (an FfdError message), else null. */
  readonly error: string | null;
  /** Wall time of the deformed-grid evaluation, ms. */
  readonly evalMs: number;
}

export interface FrameModel {
  readonly counts: number[];
  readonly sides: SideResult[];
  /** Compare mode: |left − right| per sample. Lattice/Direct: |method − de Boor| when the difference layer is on. */
  readonly difference: DifferenceStats | null;
  readonly differenceNote: string | null;
  /** σ·det J of the primary side (analytic Jacobian, sampled), when asked for. */
  readonly folds: FoldField | null;
  /** The same per side (Compare mode draws det J in both panes). */
  readonly sideFolds: (FoldField | null)[];
  /** Total compute time, ms. */
  readonly computeMs: number;
}

/** Largest grid for which the de Boor reference of the difference layer is computed in Lattice/Direct mode. */
export const MAX_REFERENCE_POINTS = 200_000;

/** Grids up to this many samples get their displacements evaluated directly (see evaluateSide). */
export const EXACT_DISPLACEMENT_POINTS = 129 * 129;

const ghostCache = new WeakMap<Lattice, Map<string, Float64Array>>();

/** The evaluator of a side's undeformed grid: the same map whichever evaluator draws it; `fast` unless Bernstein is the only one asked. */
export function ghostMethod(method: Method): Method {
  return method === 'bernstein' ? 'bernstein' : 'fast';
}

function ghostOf(lattice: Lattice, counts: number[], method: Method): Float64Array {
  let m = ghostCache.get(lattice);
  if (!m) ghostCache.set(lattice, (m = new Map()));
  const key = `${counts.join('x')}`;
  let g = m.get(key);
  if (!g) {
    g = evaluateGrid(lattice, counts, { method: ghostMethod(method), output: 'undeformed' }) as Float64Array;
    m.set(key, g);
  }
  return g;
}

/** The grid counts of the view's density on this lattice, refused above MAX_GRID_AXIS / MAX_GRID_TOTAL. */
export function viewCounts(lattice: Lattice, density: number): number[] {
  const counts = gridCounts(lattice, density);
  for (let a = 0; a < counts.length; a++)
    if (counts[a] > MAX_GRID_AXIS)
      throw new FfdError('density', density, `gives ${counts[a]} samples along ${'uv'[a]}; at most ${MAX_GRID_AXIS} per axis are drawn`);
  if (counts[0] * counts[1] > MAX_GRID_TOTAL)
    throw new FfdError('density', density, `gives ${counts[0] * counts[1]} samples; at most ${MAX_GRID_TOTAL} are drawn`);
  return counts;
}

function evaluateSide(
  key: string, label: string, fileLabel: string, detail: string, method: Method, make: () => Lattice, counts: number[], buffers: FrameBuffers | null,
): SideResult {
  let lattice: Lattice | null = null;
  try {
    lattice = make();
    if (method === 'bernstein' && !isBezierLattice(lattice))
      throw new FfdError(
        'method',
        'bernstein',
        `needs a Bézier lattice (size = degree + 1 on every axis, clamped knots); this one is ${lattice.size.join('×')} of degree ${lattice.degree.join(',')}`,
      );
    const sideCounts = counts;
    const ghost = ghostOf(lattice, sideCounts, method);
    const t0 = performance.now();
    const numbers = sideCounts[0] * sideCounts[1] * 2;
    const reuse = buffers !== null && numbers > REUSE_MIN_NUMBERS;
    const surface = evaluateGrid(lattice, sideCounts, { method, out: reuse ? buffers.take(`${key}|surface`, numbers) : undefined }) as Float64Array;
    const evalMs = performance.now() - t0;
    // Up to table size, Σ N ΔP itself (the numbers `ffd eval --output displacements` prints, bit for bit); on
    // larger grids, which only feed the drawing, deformed − undeformed (the same to ~1e-15) saves an evaluation.
    let displacement: Float64Array | Float32Array;
    if (sideCounts[0] * sideCounts[1] <= EXACT_DISPLACEMENT_POINTS)
      displacement = evaluateGrid(lattice, sideCounts, { method, output: 'displacement' }) as Float64Array;
    else {
      displacement = reuse ? buffers.take(`${key}|displacement`, numbers) : new Float64Array(surface.length);
      for (let i = 0; i < surface.length; i++) displacement[i] = surface[i] - ghost[i];
    }
    return { key, label, fileLabel, detail, method, lattice, surface, ghost, displacement, resident: null, error: null, evalMs };
  } catch (e) {
    const error = errorMessage(e);
    return { key, label, fileLabel, detail, method, lattice, surface: null, ghost: null, displacement: null, resident: null, error, evalMs: 0 };
  }
}

/** Each evaluator's short name (the pane title of Lattice and Direct mode); the same words as its Compare scheme. */
export const METHOD_LABEL: Record<Method, MessageKey> = { deboor: 'editor.scheme.deboor', bernstein: 'editor.scheme.bernstein', fast: 'editor.scheme.fast', pointwise: 'editor.scheme.pointwise' };

/** A side's grids as they lie on the GPU device, drawn from there by the WebGPU renderer (no copy). */
export interface ResidentGrid {
  readonly surface: GridBuffer;
  readonly ghost: GridBuffer;
  /** Asks for the CPU copy (surface, ghost, displacement): read back once; the frame is computed again when it is here. */
  requestCopy(): void;
  /**
   * Whether the buffers still live: false once their device was lost (the page then evaluates the grid again and
   * draws it when it is here; the dead buffers must not be drawn).
   */
  live(): boolean;
}

/** A grid's CPU arrays: f32 (the GPU's numbers) or f64 (the page's grid workers). */
export interface GridArrays {
  readonly surface: Float32Array | Float64Array;
  readonly ghost: Float32Array | Float64Array;
  readonly displacement: Float32Array | Float64Array;
}

/** Whether a side has a surface, on the CPU or on the GPU (an evaluated grid, as opposed to an error). */
export function hasSurface(side: SideResult | null | undefined): boolean {
  return !!side && (side.surface !== null || side.resident !== null);
}

/**
 * A grid evaluated elsewhere (the GPU, f32, or the page's grid workers, f64) for the primary side of Lattice/Direct
 * mode. The CPU arrays are there from the start when it was computed on the CPU; for a grid on the GPU, once its
 * copy was asked for and read.
 */
export interface GridOverride {
  readonly surface: Float32Array | Float64Array | null;
  readonly ghost: Float32Array | Float64Array | null;
  readonly displacement: Float32Array | Float64Array | null;
  /** The grids on the GPU device; absent or null when the evaluator computed them on the CPU. */
  readonly resident?: ResidentGrid | null;
  readonly evalMs: number;
  readonly label: string;
  readonly detail: string;
  /** The side's key: 'webgpu' (the default) or 'workers' (the f64 grid of compute/grid-workers.ts). */
  readonly sideKey?: 'webgpu' | 'workers';
  /** The label in English (machine files' titles); default `label`. */
  readonly fileLabel?: string;
}

/**
 * The frame model of the store now. With `buffers` (GridSource's), the dense grids are evaluated into reused arrays
 * (frame-buffers.ts): the model is then valid until the second model after it is computed.
 */
export function computeFrame(store: Store, counts: number[], wantFolds: boolean, override: GridOverride | null = null, buffers: FrameBuffers | null = null): FrameModel {
  const t0 = performance.now();
  const v = store.view;
  const scene = store.lattice;
  const sides: SideResult[] = [];
  let difference: DifferenceStats | null = null;
  let differenceNote: string | null = null;
  if (v.mode === 'compare') {
    for (const id of [v.compare.left, v.compare.right]) {
      const sc: Scheme = schemeById(id);
      const reading = sc.reading?.(scene);
      const fileReading = reading ? sc.reading?.(scene, 'en') : null;
      sides.push(evaluateSide(id, reading ? `${sc.label} ${reading}` : sc.label, fileReading ? `${sc.name('en')} ${fileReading}` : sc.name('en'), sc.detail, sc.method, () => sc.lattice(scene), counts, buffers));
    }
    const [a, b] = sides;
    if (a.surface && b.surface) difference = differenceStats(a.surface, b.surface);
    else differenceNote = t('editor.frame.oneSideNoSurface');
  } else {
    if (override)
      sides.push({
        key: override.sideKey ?? 'webgpu',
        label: override.label,
        fileLabel: override.fileLabel ?? override.label,
        detail: override.detail,
        method: v.method,
        lattice: scene,
        surface: override.surface,
        ghost: override.ghost,
        displacement: override.displacement,
        resident: override.resident ?? null,
        error: null,
        evalMs: override.evalMs,
      });
    else sides.push(evaluateSide(v.method, t(METHOD_LABEL[v.method]), render('en', CATALOGUES.en[METHOD_LABEL[v.method]]), '', v.method, () => scene, counts, buffers));
    const first = sides[0];
    if (v.layers.heat === 'difference' && hasSurface(first)) {
      if (v.method === 'deboor') differenceNote = t('editor.frame.deBoorItself');
      else if (counts[0] * counts[1] > MAX_REFERENCE_POINTS)
        differenceNote = t('editor.frame.referenceLimit', { max: countText(MAX_REFERENCE_POINTS), samples: countText(counts[0] * counts[1]) });
      else if (first.surface) difference = differenceStats(first.surface, evaluateGrid(scene, counts, { method: 'deboor' }));
      // A GPU grid's values are read back for the difference; the frame is computed again when they arrive.
      else first.resident?.requestCopy();
    }
  }
  const sideFolds = sides.map((s) => (wantFolds && hasSurface(s) && s.lattice ? foldField(s.lattice, counts) : null));
  return { counts, sides, difference, differenceNote, folds: sideFolds[0], sideFolds, computeMs: performance.now() - t0 };
}

/** |displacement| per sample of a side, and its maximum. Allocates. */
export function displacementMagnitude(side: SideResult): { values: Float64Array; max: number } | null {
  if (!side.displacement) return null;
  const values = magnitudes(side.displacement);
  let max = 0;
  for (const x of values) if (x > max) max = x;
  return { values, max };
}
