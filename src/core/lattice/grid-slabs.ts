/**
 * A dense grid evaluated slab by slab: whole first-axis samples (2D: rows of the grid, 3D: planes) at a time into
 * one reused buffer, so that a writer streams a grid of any size in bounded memory and workers can split a grid
 * by rows (docs/architecture.md#evaluating-a-grid-in-slabs). The slabs together hold exactly the numbers of one
 * evaluateGrid call over the whole grid, in its layout.
 */
import { FfdError } from '../errors';
import { STREAM_SLAB_POINTS } from '../limits';
import { evaluateGrid, type Method, type RowRange } from './evaluate';
import { evaluationControl, type OutputKind } from './grid';
import type { Lattice } from './lattice';

export interface GridSlab {
  readonly rows: RowRange;
  /** The slab's points, (rows.end − rows.start) · (points per first-axis sample) · dim numbers. */
  readonly values: Float64Array;
}

export interface GridSlabOptions {
  readonly method?: Method;
  readonly output?: OutputKind;
  /** Points per slab, rounded down to whole first-axis samples (at least one). Default STREAM_SLAB_POINTS. */
  readonly slabPoints?: number;
}

/** First-axis samples per slab: as many whole ones as fit in slabPoints, at least one. */
export function slabRowCount(counts: readonly number[], slabPoints: number = STREAM_SLAB_POINTS): number {
  if (!Number.isInteger(slabPoints) || slabPoints < 1) throw new FfdError('slabPoints', slabPoints, 'must be an integer of at least 1');
  let perRow = 1;
  for (let a = 1; a < counts.length; a++) perRow *= counts[a];
  return Math.max(1, Math.min(counts[0], Math.floor(slabPoints / perRow)));
}

/** The slabs' ranges of first-axis samples, in order: slabRowCount samples each, the last one the rest. */
export function slabRanges(counts: readonly number[], slabPoints?: number): RowRange[] {
  const step = slabRowCount(counts, slabPoints);
  const ranges: RowRange[] = [];
  for (let start = 0; start < counts[0]; start += step) ranges.push({ start, end: Math.min(counts[0], start + step) });
  return ranges;
}

/**
 * The first-axis samples [0, count) split into at most `parts` contiguous ranges of sizes that differ by at most
 * one, in order (fewer ranges when count < parts): how workers share one grid, each evaluating its own range of
 * whole rows into its part of the output (docs/architecture.md#evaluating-a-grid-in-slabs).
 */
export function splitRows(count: number, parts: number): RowRange[] {
  if (!Number.isInteger(count) || count < 1) throw new FfdError('count', count, 'must be an integer of at least 1');
  if (!Number.isInteger(parts) || parts < 1) throw new FfdError('parts', parts, 'must be an integer of at least 1');
  const n = Math.min(count, parts);
  const ranges: RowRange[] = [];
  for (let i = 0; i < n; i++) ranges.push({ start: Math.floor((i * count) / n), end: Math.floor(((i + 1) * count) / n) });
  return ranges;
}

/**
 * The grid's slabs in order. Each slab's `values` is a view of one buffer that the next slab overwrites: use (or
 * copy) it before asking for the next. Allocates that buffer, and the control data the evaluators read
 * (evaluationControl), once: the lattice is read when the first slab is asked for, and changes to it after that do
 * not reach the later slabs.
 */
export function* gridSlabs(lattice: Lattice, counts: readonly number[], options: GridSlabOptions = {}): Generator<GridSlab> {
  const rowsPerSlab = slabRowCount(counts, options.slabPoints);
  let perRow = lattice.dim;
  for (let a = 1; a < counts.length; a++) perRow *= counts[a];
  const buffer = new Float64Array(rowsPerSlab * perRow);
  const control = evaluationControl(lattice, options.output ?? 'deformed');
  for (const rows of slabRanges(counts, options.slabPoints)) {
    const values = buffer.subarray(0, (rows.end - rows.start) * perRow);
    evaluateGrid(lattice, counts, { method: options.method, output: options.output, rows, out: values, control });
    yield { rows, values };
  }
}
