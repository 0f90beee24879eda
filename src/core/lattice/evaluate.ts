/**
 * One entry point for dense-grid evaluation with any of the four evaluators. All of them return the same numbers
 * (to ~1e-12 of the lattice extent) on the same lattice; they differ in speed and in what they demonstrate.
 */
import { FfdError } from '../errors';
import { evaluateGridBernstein } from './eval-bernstein';
import { evaluateGridDeBoor } from './eval-deboor';
import { evaluateGridFast } from './eval-fast';
import { evaluateGridPointwise } from './eval-pointwise';
import { evaluationControl, OUTPUT_KINDS, validateCounts, type EvaluationControl, type OutputKind } from './grid';
import type { Lattice } from './lattice';

export type Method = 'deboor' | 'bernstein' | 'fast' | 'pointwise';
export const METHODS: readonly Method[] = ['deboor', 'bernstein', 'fast', 'pointwise'];

export interface EvaluateOptions {
  method?: Method;
  output?: OutputKind;
  /** Caller's buffer of counts-product · dim entries (with `rows`: the range's points); allocated when omitted. */
  out?: Float64Array | Float32Array;
  /**
   * Only the first-axis samples a ∈ [start, end) of the grid (a slab of whole rows; 3D: whole planes), written
   * from out[0] in the grid's layout. Streaming writers evaluate a large grid slab by slab in bounded memory, and
   * workers split a grid by rows (docs/architecture.md#evaluating-a-grid-in-slabs). Default: every sample.
   */
  rows?: RowRange;
  /**
   * evaluationControl(lattice, output), made once by a caller that evaluates many row ranges of one lattice left
   * unchanged between them (gridSlabs, the CLI's worker threads): otherwise every call makes it again, a pass over
   * every control point per slab. Its length is checked against the lattice; its numbers are the caller's word.
   */
  control?: EvaluationControl;
}

/** First-axis sample range [start, end) of a grid. */
export interface RowRange {
  readonly start: number;
  readonly end: number;
}

/** Throws FfdError unless rows is a non-empty range of whole first-axis samples within counts[0]. */
export function validateRows(rows: RowRange, counts: readonly number[]): void {
  const { start, end } = rows;
  if (!Number.isInteger(start) || start < 0 || start >= counts[0])
    throw new FfdError('rows.start', start, `must be an integer from 0 to ${counts[0] - 1} (the grid has ${counts[0]} first-axis samples)`);
  if (!Number.isInteger(end) || end <= start || end > counts[0])
    throw new FfdError('rows.end', end, `must be an integer from ${start + 1} to ${counts[0]}`);
}

/**
 * Evaluates the lattice on a counts[0] × counts[1] (× counts[2]) grid of normalised parameters (see grid.ts for
 * the layout). Default method `fast`, output `deformed`, every row. Returns `out`.
 */
export function evaluateGrid(
  lattice: Lattice,
  counts: readonly number[],
  options: EvaluateOptions = {},
): Float64Array | Float32Array {
  const method = options.method ?? 'fast';
  const output = options.output ?? 'deformed';
  if (!METHODS.includes(method)) throw new FfdError('method', method, `must be one of ${METHODS.join(', ')}`);
  if (!OUTPUT_KINDS.includes(output)) throw new FfdError('output', output, `must be one of ${OUTPUT_KINDS.join(', ')}`);
  validateCounts(lattice, counts);
  const rows = options.rows ?? { start: 0, end: counts[0] };
  if (options.rows) validateRows(rows, counts);
  const total = (rows.end - rows.start) * counts.slice(1).reduce((x, y) => x * y, 1) * lattice.dim;
  const out = options.out ?? new Float64Array(total);
  if (out.length < total) throw new FfdError('out', out.length, `must have room for ${total} numbers`);
  if (options.control) validateControl(lattice, options.control);
  const { ctrl, comps } = options.control ?? evaluationControl(lattice, output);
  switch (method) {
    case 'deboor':
      evaluateGridDeBoor(lattice, ctrl, comps, counts, out, rows.start, rows.end);
      break;
    case 'bernstein':
      evaluateGridBernstein(lattice, ctrl, comps, counts, out, rows.start, rows.end);
      break;
    case 'pointwise':
      evaluateGridPointwise(lattice, ctrl, comps, counts, out, rows.start, rows.end);
      break;
    default:
      evaluateGridFast(lattice, ctrl, comps, counts, out, rows.start, rows.end);
  }
  return out;
}

/** Throws FfdError unless `control` has the shape of evaluationControl's for this lattice. */
function validateControl(lattice: Lattice, control: EvaluationControl): void {
  const comps = lattice.weights ? lattice.dim + 1 : lattice.dim;
  const numbers = (lattice.base.length / lattice.dim) * comps;
  if (control.comps !== comps || control.ctrl.length !== numbers)
    throw new FfdError('control', `${control.ctrl.length} numbers, ${control.comps} per control point`, `must be evaluationControl of this lattice: ${numbers} numbers, ${comps} per control point`);
}
