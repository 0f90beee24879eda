/**
 * What exporting a dense grid costs in memory, estimated before anything is evaluated, so that a grid, a density
 * or a format that cannot fit is refused with one line naming the limit (MAX_WORK_BYTES, MAX_DOCUMENT_CHARS)
 * instead of ending in an out-of-memory crash: the evaluated arrays (dim doubles per sample; the value formats
 * evaluate positions and displacements, the figures and JSON one grid; the streamed formats one slab of it at a
 * time) plus, for the formats whose text is built in one piece, that text (at most 25 characters per full-precision number, counted twice: the lines and the
 * joined document).
 */
import { FfdError } from '../errors';
import { slabRowCount } from '../lattice/grid-slabs';
import { MAX_DOCUMENT_CHARS, MAX_STREAM_POINTS, MAX_WORK_BYTES } from '../limits';
import type { ExportFormatId, MeshFormat, VtkMeshFormat } from './formats';

/** The formats written from a dense grid (png is drawn by the page from what it shows, never from a grid). */
export type GridExportFormat = Exclude<ExportFormatId, MeshFormat | VtkMeshFormat | 'scene' | 'png'>;

interface FormatCost {
  /** Numbers written per sample, per coordinate. */
  readonly numbers: number;
  /** The writer evaluates and yields the grid slab by slab (nothing built whole). */
  readonly streamed: boolean;
  /** Evaluated grids the writer reads: 2 (positions and displacements) or 1. */
  readonly grids: 1 | 2;
}

const COSTS: Record<GridExportFormat, FormatCost> = {
  csv: { numbers: 4, streamed: true, grids: 2 },
  text: { numbers: 1, streamed: true, grids: 2 },
  table: { numbers: 1, streamed: true, grids: 2 },
  matlab: { numbers: 1, streamed: true, grids: 2 },
  latex: { numbers: 1, streamed: false, grids: 2 },
  'latex-tabular': { numbers: 1, streamed: false, grids: 2 },
  'latex-booktabs': { numbers: 1, streamed: false, grids: 2 },
  pmatrix: { numbers: 1, streamed: false, grids: 2 },
  bmatrix: { numbers: 1, streamed: false, grids: 2 },
  json: { numbers: 1, streamed: true, grids: 1 },
  // Per sample 3 point coordinates, 3 displacement components, |d| and det J (2D: z = 0 written too): 5 per coordinate.
  vts: { numbers: 5, streamed: false, grids: 2 },
  vtk: { numbers: 5, streamed: false, grids: 2 },
  gnuplot: { numbers: 2, streamed: false, grids: 1 },
  'gnuplot-data': { numbers: 2, streamed: false, grids: 1 },
  tikz: { numbers: 2, streamed: false, grids: 1 },
  svg: { numbers: 2, streamed: false, grids: 1 },
};

/** Characters allowed per full-precision number with its separator ("-1.2345678901234567e-300,"). */
export const CHARS_PER_NUMBER = 25;

export interface ExportWorkEstimate {
  readonly points: number;
  /** Bytes of working memory: the arrays plus twice the characters of the documents built whole. */
  readonly bytes: number;
  /** Characters of the largest document built whole (0 when every format streams). */
  readonly largestDocument: number;
  /** Samples written slab by slab (the points when a streamed format is asked for one at a time, else 0). */
  readonly streamedPoints: number;
}

/**
 * The estimate for writing a grid of `counts` in `formats`: one at a time (the CLI's eval), or all held at once
 * (`together`: the export bundle, whose files are all built whole). Allocates nothing.
 */
export function exportWorkEstimate(dim: number, counts: readonly number[], formats: readonly GridExportFormat[], together = false): ExportWorkEstimate {
  let points = 1;
  for (const c of counts) points *= c;
  // A streamed format holds one slab of whole first-axis samples at a time (lattice/grid-slabs.ts).
  const slab = Math.min(points, slabRowCount(counts) * (points / counts[0]));
  let grids = 0, documents = 0, largest = 0, streamedGrids = 0;
  for (const f of formats) {
    const cost = COSTS[f];
    if (cost.streamed && !together) {
      streamedGrids = Math.max(streamedGrids, cost.grids);
      continue;
    }
    grids = together ? Math.min(3, grids + cost.grids) : Math.max(grids, cost.grids);
    const chars = points * dim * cost.numbers * CHARS_PER_NUMBER;
    documents = together ? documents + chars : Math.max(documents, chars);
    largest = Math.max(largest, chars);
  }
  const arrays = Math.max(grids * points, streamedGrids * slab) * dim * 8;
  return { points, bytes: arrays + 2 * documents, largestDocument: largest, streamedPoints: streamedGrids > 0 ? points : 0 };
}

function size(bytes: number): string {
  return bytes >= 2 ** 30 ? `${+(bytes / 2 ** 30).toFixed(1)} GiB` : `${+(bytes / 2 ** 20).toFixed(1)} MiB`;
}

/**
 * Throws FfdError('grid', …) when the estimate passes MAX_STREAM_POINTS, MAX_WORK_BYTES or MAX_DOCUMENT_CHARS;
 * `what` names the work in the message ("--format json").
 */
export function assertExportFits(counts: readonly number[], estimate: ExportWorkEstimate, what: string): void {
  const grid = counts.join('x');
  if (estimate.streamedPoints > MAX_STREAM_POINTS)
    throw new FfdError(
      'grid',
      grid,
      `gives ${estimate.streamedPoints} samples for ${what}, more than the ${MAX_STREAM_POINTS} samples one streamed export writes (MAX_STREAM_POINTS): sample fewer points`,
    );
  if (estimate.largestDocument > MAX_DOCUMENT_CHARS)
    throw new FfdError(
      'grid',
      grid,
      `gives ${estimate.points} samples, about ${estimate.largestDocument} characters for ${what}, more than the ${MAX_DOCUMENT_CHARS} characters of one document FFD Lab builds (MAX_DOCUMENT_CHARS): sample fewer points`,
    );
  if (estimate.bytes > MAX_WORK_BYTES)
    throw new FfdError(
      'grid',
      grid,
      `gives ${estimate.points} samples, needing about ${size(estimate.bytes)} of memory for ${what}, more than the ${size(MAX_WORK_BYTES)} FFD Lab allows (MAX_WORK_BYTES): sample fewer points`,
    );
}
