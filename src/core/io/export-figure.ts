/**
 * The data of the lattice figure that the figure exports (Gnuplot, TikZ, SVG) draw, the same figure the page
 * shows: the undeformed control lattice (faint), the deformed surface grid, the control polygon (deformed
 * control points joined along each axis), the control displacements (dashed) and the control points.
 *
 * Layouts are the library's: control point (i, j[, k]) at `(i * size[1] + j) * dim` (3D
 * `((i * size[1] + j) * size[2] + k) * dim`), surface point (a, b[, c]) likewise with `counts`.
 */
import { FfdError } from '../errors';
import { evaluateGrid, type Method } from '../lattice/evaluate';
import { deformedControlPoints, type Lattice } from '../lattice/lattice';
import { validateDecimal, type DecimalSeparator } from './export-text';

/**
 * The figure exports' palette (SVG, TikZ, gnuplot), the page's light-theme colours: the undeformed lattice, the
 * deformed surface, the control net and points, and axis text.
 */
export const FIGURE_COLOURS = { reference: '#c9ced6', surface: '#1f6fb2', control: '#c0392b', muted: '#5c6675' } as const;

/**
 * The words the figure exports write into a figure: the gnuplot legend (and the data blocks' comments) and the SVG
 * control points' tooltips. The defaults are English (FIGURE_LABELS); a caller showing another language passes its
 * own words (the CLI and the page take them from their message catalogue, docs/architecture.md#languages).
 */
export interface FigureLabels {
  /** The undeformed control lattice. */
  readonly undeformed: string;
  /** The deformed surface grid. */
  readonly surface: string;
  /** The control polygon (the deformed control points joined along each axis). */
  readonly control: string;
  /** The control points. */
  readonly points: string;
  /** The control displacements (the dashed segments). */
  readonly moves: string;
  /** SVG: a control point's tooltip, with `{index}` (its "[i;j]"), `{x}` and `{y}` (its coordinates) filled in. */
  readonly pointAt: string;
}

export const FIGURE_LABELS: FigureLabels = {
  undeformed: 'undeformed lattice',
  surface: 'surface',
  control: 'control polygon',
  points: 'control points',
  moves: 'control displacements',
  pointAt: '{index} at ({x}, {y})',
};

/**
 * What a figure export writes in the reader's language: `labels`, its words (any omitted keep FIGURE_LABELS'), and
 * `decimal`, the separator of the numbers it prints as text (tick labels, tooltips; default '.'). The coordinates a
 * program reads (TikZ paths, SVG geometry, gnuplot data) always keep '.'.
 */
export interface FigureTextOptions {
  readonly labels?: Partial<FigureLabels>;
  readonly decimal?: DecimalSeparator;
}

/** The labels and the decimal separator of `options`, the defaults filled in. Throws FfdError for a bad separator. */
export function figureText(options: FigureTextOptions): { labels: FigureLabels; decimal: DecimalSeparator } {
  validateDecimal(options.decimal);
  const labels: Record<keyof FigureLabels, string> = { ...FIGURE_LABELS };
  for (const key of Object.keys(FIGURE_LABELS) as (keyof FigureLabels)[]) {
    const word = options.labels?.[key];
    if (word !== undefined) labels[key] = word;
  }
  return { labels, decimal: options.decimal ?? '.' };
}

export interface FigureData {
  /** Control points per axis (2 or 3 entries; the figure's dimension is size.length). */
  readonly size: readonly number[];
  /** Undeformed control points, flat, size-product · dim. */
  readonly base: ArrayLike<number>;
  /** Deformed control points (base + ΔP), same layout. */
  readonly control: ArrayLike<number>;
  /** Surface grid counts per axis. */
  readonly counts: readonly number[];
  /** Deformed surface points, flat, counts-product · dim. */
  readonly surface: ArrayLike<number>;
  /** Control displacements ΔP (the exact values for the exports); omitted: control − base. */
  readonly displacements?: ArrayLike<number>;
}

/** Axis-aligned box of all the figure's points: min and max per coordinate. */
export interface FigureBounds {
  readonly min: number[];
  readonly max: number[];
}

/** The figure of a lattice evaluated on a grid of `counts` with `method` (default `fast`). Allocates. */
export function figureFromLattice(lattice: Lattice, counts: readonly number[], method: Method = 'fast'): FigureData {
  return {
    size: Array.from(lattice.size),
    base: Float64Array.from(lattice.base),
    control: deformedControlPoints(lattice),
    counts: Array.from(counts),
    surface: evaluateGrid(lattice, counts, { method, output: 'deformed' }),
    displacements: Float64Array.from(lattice.displacements),
  };
}

/** Checks the figure's shapes and finiteness; returns its dimension. Throws FfdError naming the field. */
export function validateFigure(fig: FigureData, maxDim: 2 | 3 = 3): 2 | 3 {
  const dim = fig.size.length;
  if (dim !== 2 && dim !== 3) throw new FfdError('figure.size', Array.from(fig.size), 'must have 2 or 3 entries');
  if (dim > maxDim) throw new FfdError('figure.size', Array.from(fig.size), `must have ${maxDim} entries for this export (2D figures only)`);
  if (fig.counts.length !== dim) throw new FfdError('figure.counts', Array.from(fig.counts), `must have ${dim} entries, like size`);
  const shapeOf = (name: string, shape: readonly number[]) => {
    shape.forEach((n, a) => {
      if (!Number.isInteger(n) || n < 1) throw new FfdError(`figure.${name}[${a}]`, n, 'must be an integer of at least 1');
    });
    return shape.reduce((x, y) => x * y, 1) * dim;
  };
  const points = (name: string, data: ArrayLike<number>, want: number) => {
    if (data.length !== want) throw new FfdError(`figure.${name}`, data.length, `must have ${want} numbers`);
    for (let i = 0; i < want; i++)
      if (!Number.isFinite(data[i])) throw new FfdError(`figure.${name}[${i}]`, data[i], 'must be finite');
  };
  const nControl = shapeOf('size', fig.size);
  points('base', fig.base, nControl);
  points('control', fig.control, nControl);
  points('surface', fig.surface, shapeOf('counts', fig.counts));
  if (fig.displacements !== undefined) points('displacements', fig.displacements, nControl);
  return dim;
}

/**
 * The grid lines of a point grid of the given counts: for every axis with more than one sample, one polyline per
 * combination of the other indices, as lists of flat point indices (multiply by dim for the offset). Allocates.
 */
export function gridLines(counts: readonly number[]): number[][] {
  const dim = counts.length;
  const strides = new Array<number>(dim);
  let s = 1;
  for (let a = dim - 1; a >= 0; a--) {
    strides[a] = s;
    s *= counts[a];
  }
  const total = s;
  const lines: number[][] = [];
  // Lines along the last axis first (the rows of the thesis's tables), then the earlier axes.
  for (let axis = dim - 1; axis >= 0; axis--) {
    const n = counts[axis];
    if (n < 2) continue;
    for (let start = 0; start < total; start++) {
      if (Math.floor(start / strides[axis]) % n !== 0) continue;
      const line: number[] = [];
      for (let t = 0; t < n; t++) line.push(start + t * strides[axis]);
      lines.push(line);
    }
  }
  return lines;
}

/** Control displacement component c of control point i: the given ΔP, else control − base. */
export function controlDisplacement(fig: FigureData, i: number, c: number): number {
  const o = i * fig.size.length + c;
  return fig.displacements !== undefined ? fig.displacements[o] : fig.control[o] - fig.base[o];
}

/** Flat indices of the control points that are displaced (control ≠ base). Allocates. */
export function movedControlPoints(fig: FigureData): number[] {
  const dim = fig.size.length;
  const n = fig.base.length / dim;
  const moved: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < dim; c++)
      if (fig.base[i * dim + c] !== fig.control[i * dim + c]) {
        moved.push(i);
        break;
      }
  }
  return moved;
}

/** Bounds of base, control and surface points together; a zero extent is widened to 1. Allocates. */
export function figureBounds(fig: FigureData): FigureBounds {
  const dim = fig.size.length;
  const min = new Array<number>(dim).fill(Infinity);
  const max = new Array<number>(dim).fill(-Infinity);
  for (const p of [fig.base, fig.control, fig.surface])
    for (let o = 0; o + dim <= p.length; o += dim)
      for (let c = 0; c < dim; c++) {
        if (p[o + c] < min[c]) min[c] = p[o + c];
        if (p[o + c] > max[c]) max[c] = p[o + c];
      }
  for (let c = 0; c < dim; c++) {
    if (!Number.isFinite(min[c])) {
      min[c] = 0;
      max[c] = 1;
    } else if (max[c] - min[c] === 0) {
      min[c] -= 0.5;
      max[c] += 0.5;
    }
  }
  return { min, max };
}

/** The smallest "nice" step 1, 2 or 5 × 10^k that is at least raw (> 0). */
export function niceStep(raw: number): number {
  const mag = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * mag).find((st) => st >= raw) ?? 10 * mag;
}

/** Tick positions 1, 2 or 5 × 10^k apart covering [lo, hi], about `target` of them. Allocates. */
export function niceTicks(lo: number, hi: number, target = 6): number[] {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const step = niceStep(span / Math.max(1, target));
  const ticks: number[] = [];
  const first = Math.ceil(lo / step - 1e-9);
  const last = Math.floor(hi / step + 1e-9);
  for (let k = first; k <= last; k++) ticks.push(Number((k * step).toPrecision(12)));
  return ticks;
}
