/**
 * The point-mapping pass (shaders/ffd_map.wgsl): world points in, deformed points and inside flags out, one
 * invocation per point, one uniform struct per chunk of points. Points outside the frame are copied unchanged.
 */
import { MAX_DEGREE, type Lattice } from '../core';
import { MAP_PARAMS } from './layout';
import { encodePasses, planPasses, readMapped, submitScoped } from './pass-sequence';
import type { Resources } from './resources';
import { axes3, frameCentre, inverseFrameRows, normalisedKnots } from './tables';

/** Mapped points left on the GPU (see mapPointsToBuffer); the same ownership rules as GridBuffer. */
export interface MapBuffer {
  /** Usage STORAGE | VERTEX | COPY_SRC: point i at floats [i·floatsPerPoint, …). */
  readonly buffer: GPUBuffer;
  /** One u32 per point: 1 inside the frame (deformed), 0 outside (copied). */
  readonly inside: GPUBuffer;
  readonly byteLength: number;
  readonly points: number;
  readonly floatsPerPoint: number;
  readonly generation: number;
}

export interface MapResult32 {
  readonly points: Float32Array;
  /** 1 where the point was inside the frame and deformed, 0 where it was copied unchanged. */
  readonly inside: Uint8Array;
}

/**
 * Inside tolerance of the point-mapping pass, in local units. The CPU's 1e-12 is below f32 resolution: a point
 * on the frame's border gets a local coordinate a few f32 ulps (6e-8 each at 1) off 0 or 1; 4e-6 keeps such
 * points inside for frames within a few hundred frame sizes of the world origin.
 */
export const MAP_INSIDE_TOLERANCE_F32 = 4e-6;

/** Whole points and degrees the pass supports; throws RangeError before any GPU work. */
export function checkMap(lattice: Lattice, points: ArrayLike<number>): void {
  const dim = lattice.dim;
  if (points.length % dim !== 0) throw new RangeError(`points must hold whole points of ${dim} coordinates (got ${points.length} numbers)`);
  for (const p of lattice.degree)
    if (p > MAX_DEGREE) throw new RangeError(`degree ${p} exceeds the point-mapping pass's maximum ${MAX_DEGREE}`);
}

/**
 * Uploads the pass's inputs, encodes and submits it; the results stay in mapOut / mapInside and, with `read`, are
 * copied to the read-back buffers too. Returns the number of points.
 */
export async function submitMap(r: Resources, lattice: Lattice, points: ArrayLike<number>, read: boolean): Promise<number> {
  const dim = lattice.dim;
  const m = points.length / dim;
  const pipeline = await r.pipeline('map');
  const q = r.device.queue;
  const input = points instanceof Float32Array ? points : Float32Array.from(points);
  const centre = frameCentre(lattice);
  const cBuf = r.uploadControls(lattice, centre);
  const nk = normalisedKnots(lattice);
  const inv = inverseFrameRows(lattice);
  const { size, degree } = axes3(lattice);
  const origin: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < dim; c++) origin[c] = lattice.frame.origin[c];
  const rational = lattice.weights ? 1 : 0;

  const kBuf = r.knots.ensure(nk.knots.byteLength);
  const inBuf = r.mapIn.ensure(m * dim * 4);
  const outBuf = r.mapOut.ensure(m * dim * 4);
  const flagBuf = r.mapInside.ensure(m * 4);
  q.writeBuffer(kBuf, 0, nk.knots.buffer, 0, nk.knots.byteLength);
  q.writeBuffer(inBuf, 0, input.buffer, input.byteOffset, m * dim * 4);

  const wgSize = r.wg.map;
  const maxWg = r.device.limits.maxComputeWorkgroupsPerDimension;
  const seq = planPasses(r, {
    name: 'map',
    unit: 'points',
    slot: 'map',
    pipeline,
    layout: r.mapLayout,
    params: MAP_PARAMS,
    items: m,
    bytesPerItem: [dim * 4, 4],
    maxPerChunk: maxWg * maxWg * wgSize,
    buffers: [r.ctrl, r.knots, r.mapIn, r.mapOut, r.mapInside],
    groups: (c) => Math.ceil(c.count / wgSize),
    values: (c, dispatchX) => ({
      inv0: inv[0],
      count: c.count,
      inv1: inv[1],
      dispatch_x: dispatchX,
      inv2: inv[2],
      rational,
      origin,
      inside_tol: MAP_INSIDE_TOLERANCE_F32,
      centre,
      dim,
      degree,
      size,
      knot_offset: nk.offset,
      last_span: nk.lastSpan,
    }),
    entries: (c) => [
      { binding: 1, resource: { buffer: cBuf } },
      { binding: 2, resource: { buffer: kBuf } },
      { binding: 3, resource: { buffer: inBuf, offset: c.start * dim * 4, size: c.count * dim * 4 } },
      { binding: 4, resource: { buffer: outBuf, offset: c.start * dim * 4, size: c.count * dim * 4 } },
      { binding: 5, resource: { buffer: flagBuf, offset: c.start * 4, size: c.count * 4 } },
    ],
  });
  const rb = read ? r.readback.ensure(m * dim * 4) : null;
  const rbFlags = read ? r.readbackInside.ensure(m * 4) : null;
  await submitScoped(r.device, 'ffd map', (enc) => {
    encodePasses(enc, seq, 1);
    if (rb && rbFlags) {
      enc.copyBufferToBuffer(outBuf, 0, rb, 0, m * dim * 4);
      enc.copyBufferToBuffer(flagBuf, 0, rbFlags, 0, m * 4);
    }
  });
  return m;
}

/** Maps the points and reads the results back. Allocates them. */
export async function mapAndRead(r: Resources, lattice: Lattice, points: ArrayLike<number>): Promise<MapResult32> {
  const m = await submitMap(r, lattice, points, true);
  const [out, flags] = await Promise.all([readMapped(r.readback.buffer, m * lattice.dim * 4), readMapped(r.readbackInside.buffer, m * 4)]);
  return { points: new Float32Array(out), inside: Uint8Array.from(new Uint32Array(flags)) };
}
