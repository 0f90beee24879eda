/**
 * The grid and Jacobian passes (shaders/ffd_grid.wgsl, shaders/ffd_jacobian.wgsl): the basis tables of the grid and
 * the control points uploaded, one uniform struct per chunk of output rows (a row: the samples along the fastest
 * axis), tiles of wx × wy samples per workgroup.
 */
import { frameDeterminant, OUTPUT_KINDS, validateCounts, type Lattice, type OutputKind } from '../core';
import type { GrowableBuffer } from './buffers';
import { GRID_PARAMS } from './layout';
import { planPasses, type PassSequence } from './pass-sequence';
import type { Resources } from './resources';
import { axes3, frameCentre, gridTables, type AxisTable, type Axes3 } from './tables';

export type GridPass = 'grid' | 'jacobian';

export interface GridOptions {
  /** Default 'deformed'. */
  output?: OutputKind;
}

/** Where gridToBuffer leaves its result. */
export interface BufferOptions extends GridOptions {
  /**
   * A named output buffer of the evaluator (one per name and device generation), written only by calls that name
   * it; default the shared grid output.
   */
  slot?: string;
}

/**
 * A result left on the GPU. The buffer belongs to the evaluator: the next *ToBuffer call of the same kind (grid or
 * Jacobian, or the same slot) writes it again, and replaces it when it needs a larger one; a device loss ends it (compare
 * `generation` with the evaluator's). Read-back calls (evaluateGrid, jacobianGrid, timeGrid) never touch it.
 */
export interface GridBuffer {
  /** Usage STORAGE | VERTEX | COPY_SRC. Packed f32: point i's coordinates at floats [i·floatsPerPoint, …). */
  readonly buffer: GPUBuffer;
  readonly byteLength: number;
  readonly points: number;
  /** dim for positions/displacements (vertex format float32x2 / float32x3), 1 for Jacobians (float32). */
  readonly floatsPerPoint: number;
  readonly counts: readonly number[];
  readonly generation: number;
}

/** A planned grid pass: what to dispatch and where its output lies. */
interface PlannedGrid {
  readonly seq: PassSequence;
  readonly out: GPUBuffer;
  readonly bytes: number;
}

const GRID_OUTPUT_CODE: Record<OutputKind, number> = { deformed: 0, displacement: 1, undeformed: 2 };

/** The core's grid validation plus the output kind; throws before any GPU work. */
export function checkGrid(lattice: Lattice, counts: readonly number[], output: OutputKind | undefined): void {
  validateCounts(lattice, counts);
  if (output !== undefined && !OUTPUT_KINDS.includes(output))
    throw new RangeError(`output must be one of ${OUTPUT_KINDS.join(', ')} (got ${String(output)})`);
}

/** The three axes' spans and basis values (then the derivatives, for the Jacobian) in one array each. Allocates. */
function packTables(tables: Axes3<AxisTable>, withDerivs: boolean) {
  let spanCount = 0;
  let basisCount = 0;
  for (const t of tables) {
    spanCount += t.count;
    basisCount += t.values.length * (withDerivs ? 2 : 1);
  }
  const spans = new Uint32Array(spanCount);
  const basis = new Float32Array(basisCount);
  const spanOffset: [number, number, number] = [0, 0, 0];
  const basisOffset: [number, number, number] = [0, 0, 0];
  const derivOffset: [number, number, number] = [0, 0, 0];
  let so = 0;
  let bo = 0;
  tables.forEach((t, a) => {
    spanOffset[a] = so;
    spans.set(t.spans, so);
    so += t.count;
    basisOffset[a] = bo;
    basis.set(t.values, bo);
    bo += t.values.length;
  });
  tables.forEach((t, a) => {
    if (!t.derivs) return;
    derivOffset[a] = bo;
    basis.set(t.derivs, bo);
    bo += t.derivs.length;
  });
  return { spans, basis, spanOffset, basisOffset, derivOffset };
}

/** Uploads the tables, control points and per-chunk parameters of one grid pass into `target`. */
export async function planGrid(
  r: Resources,
  lattice: Lattice,
  counts: readonly number[],
  pass: GridPass,
  output: OutputKind,
  target: GrowableBuffer,
): Promise<PlannedGrid> {
  const dim = lattice.dim;
  const pipeline = await r.pipeline(pass);
  const q = r.device.queue;
  const wg = r.wg;
  const [wx, wy] = pass === 'grid' ? [wg.gridX, wg.gridY] : [wg.jacobianX, wg.jacobianY];

  const tables = gridTables(lattice, counts, pass === 'jacobian');
  const n3: [number, number, number] = [tables[0].count, tables[1].count, tables[2].count];
  const t = packTables(tables, pass === 'jacobian');
  const centre = frameCentre(lattice);
  const cBuf = r.uploadControls(lattice, centre);
  const sBuf = r.spans.ensure(t.spans.byteLength);
  const bBuf = r.basis.ensure(t.basis.byteLength);
  q.writeBuffer(sBuf, 0, t.spans.buffer, 0, t.spans.byteLength);
  q.writeBuffer(bBuf, 0, t.basis.buffer, 0, t.basis.byteLength);

  const floatsPerPoint = pass === 'grid' ? dim : 1;
  const rows = n3[0] * n3[1];
  const rowBytes = n3[2] * floatsPerPoint * 4;
  const bytes = rows * rowBytes;
  const outBuf = target.ensure(bytes);
  const tilesX = Math.ceil(n3[2] / wx);
  const maxWg = r.device.limits.maxComputeWorkgroupsPerDimension;
  const { size, degree } = axes3(lattice);
  const rational = lattice.weights ? 1 : 0;
  const invFrameDet = 1 / frameDeterminant(lattice.frame);

  const seq = planPasses(r, {
    name: pass,
    unit: 'rows',
    slot: `${pass} → ${target.label}`,
    pipeline,
    layout: r.gridLayout,
    params: GRID_PARAMS,
    items: rows,
    bytesPerItem: [rowBytes],
    maxPerChunk: Math.max(1, Math.floor((maxWg * maxWg) / tilesX)) * wy,
    buffers: [r.ctrl, r.spans, r.basis, target],
    groups: (c) => tilesX * Math.ceil(c.count / wy),
    values: (c, dispatchX) => ({
      counts: n3,
      row_start: c.start,
      degree,
      row_count: c.count,
      size,
      tiles_x: tilesX,
      span_offset: t.spanOffset,
      dispatch_x: dispatchX,
      basis_offset: t.basisOffset,
      output_kind: GRID_OUTPUT_CODE[output],
      deriv_offset: t.derivOffset,
      rational,
      centre,
      inv_frame_det: invFrameDet,
      dim,
    }),
    entries: (c) => [
      { binding: 1, resource: { buffer: cBuf } },
      { binding: 2, resource: { buffer: sBuf } },
      { binding: 3, resource: { buffer: bBuf } },
      { binding: 4, resource: { buffer: outBuf, offset: c.start * rowBytes, size: c.count * rowBytes } },
    ],
  });
  return { seq, out: outBuf, bytes };
}
