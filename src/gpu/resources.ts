/**
 * The GPU objects of the evaluator on one device generation: shader modules and pipelines (created once, on first
 * use), bind group layouts, the bind-group cache, and the buffers, grown on demand (see GrowableBuffer). After a
 * device loss the evaluator makes a new Resources; the old one's objects died with their device.
 */
import { GrowableBuffer } from './buffers';
import type { GpuDevice } from './device';
import { GRID_PARAMS, MAP_PARAMS } from './layout';
import { packControls } from './tables';
import { TimestampQuery } from './timing';
import { SHADER_PARTS, type ShaderKind } from './wgsl';
import type { WorkgroupSizes } from './workgroups';
import type { Lattice } from '../core';

export class Resources {
  readonly device: GPUDevice;
  readonly generation: number;
  /** The largest storage binding one dispatch writes, in bytes. */
  readonly bindingLimit: number;
  readonly gridLayout: GPUBindGroupLayout;
  readonly mapLayout: GPUBindGroupLayout;
  readonly uniforms: GrowableBuffer;
  readonly ctrl: GrowableBuffer;
  readonly spans: GrowableBuffer;
  readonly basis: GrowableBuffer;
  readonly knots: GrowableBuffer;
  readonly gridOut: GrowableBuffer;
  readonly jacobianOut: GrowableBuffer;
  /** Output of the passes that are read back or timed, so that they never overwrite a buffer handed out. */
  readonly scratchOut: GrowableBuffer;
  readonly mapIn: GrowableBuffer;
  readonly mapOut: GrowableBuffer;
  readonly mapInside: GrowableBuffer;
  readonly readback: GrowableBuffer;
  readonly readbackInside: GrowableBuffer;
  private readonly modules = new Map<ShaderKind, Promise<GPUShaderModule>>();
  private readonly pipelines = new Map<ShaderKind, Promise<GPUComputePipeline>>();
  private readonly bindGroups = new Map<string, { key: string; groups: GPUBindGroup[] }>();
  private readonly gridPipelineLayout: GPUPipelineLayout;
  private readonly mapPipelineLayout: GPUPipelineLayout;
  private timer: TimestampQuery | null = null;
  /** Grid outputs that callers name (see slot()), made on first use. */
  private readonly slots = new Map<string, GrowableBuffer>();
  /** Packed control points before upload (8 floats each), grown on demand. */
  private controls = new Float32Array(0);

  /** maxBindingBytes: a smaller binding limit than the device's (forces chunking; tests use it). */
  constructor(
    private readonly gpu: GpuDevice,
    readonly wg: Readonly<WorkgroupSizes>,
    maxBindingBytes?: number,
  ) {
    const device = gpu.device;
    this.device = device;
    this.generation = gpu.generation;
    const lim = device.limits.maxStorageBufferBindingSize;
    this.bindingLimit = Math.min(lim, maxBindingBytes ?? lim);
    const max = device.limits.maxBufferSize;
    const U = GPUBufferUsage;
    const buf = (label: string, usage: number) => new GrowableBuffer(device, `ffd ${label}`, usage, max);
    this.uniforms = buf('params (uniform)', U.UNIFORM | U.COPY_DST);
    this.ctrl = buf('control points', U.STORAGE | U.COPY_DST);
    this.spans = buf('grid spans', U.STORAGE | U.COPY_DST);
    this.basis = buf('grid basis values', U.STORAGE | U.COPY_DST);
    this.knots = buf('normalised knots', U.STORAGE | U.COPY_DST);
    this.gridOut = buf('grid output', U.STORAGE | U.VERTEX | U.COPY_SRC);
    this.jacobianOut = buf('jacobian output', U.STORAGE | U.VERTEX | U.COPY_SRC);
    this.scratchOut = buf('read-back pass output', U.STORAGE | U.COPY_SRC);
    this.mapIn = buf('map input points', U.STORAGE | U.COPY_DST);
    this.mapOut = buf('map output points', U.STORAGE | U.VERTEX | U.COPY_SRC);
    this.mapInside = buf('map inside flags', U.STORAGE | U.VERTEX | U.COPY_SRC);
    this.readback = buf('readback', U.MAP_READ | U.COPY_DST);
    this.readbackInside = buf('readback (inside flags)', U.MAP_READ | U.COPY_DST);

    const S = GPUShaderStage.COMPUTE;
    const storage = (binding: number, type: GPUBufferBindingType): GPUBindGroupLayoutEntry => ({ binding, visibility: S, buffer: { type } });
    this.gridLayout = device.createBindGroupLayout({
      label: 'ffd grid/jacobian bind group layout',
      entries: [
        { binding: 0, visibility: S, buffer: { type: 'uniform', minBindingSize: GRID_PARAMS.size } },
        storage(1, 'read-only-storage'),
        storage(2, 'read-only-storage'),
        storage(3, 'read-only-storage'),
        storage(4, 'storage'),
      ],
    });
    this.mapLayout = device.createBindGroupLayout({
      label: 'ffd map bind group layout',
      entries: [
        { binding: 0, visibility: S, buffer: { type: 'uniform', minBindingSize: MAP_PARAMS.size } },
        storage(1, 'read-only-storage'),
        storage(2, 'read-only-storage'),
        storage(3, 'read-only-storage'),
        storage(4, 'storage'),
        storage(5, 'storage'),
      ],
    });
    this.gridPipelineLayout = device.createPipelineLayout({ label: 'ffd grid/jacobian pipeline layout', bindGroupLayouts: [this.gridLayout] });
    this.mapPipelineLayout = device.createPipelineLayout({ label: 'ffd map pipeline layout', bindGroupLayouts: [this.mapLayout] });
  }

  /** The compiled module of one pass (throws GpuShaderError); a failed compile is tried again on the next call. */
  module(kind: ShaderKind): Promise<GPUShaderModule> {
    let m = this.modules.get(kind);
    if (!m) {
      m = this.gpu.compile(`ffd ${kind} module`, SHADER_PARTS[kind]);
      this.modules.set(kind, m);
      m.catch(() => this.modules.delete(kind));
    }
    return m;
  }

  /**
   * The pipeline of one pass (2D and 3D alike: the dimension is a uniform, which halves the pipelines to build),
   * created on first use.
   */
  pipeline(kind: ShaderKind): Promise<GPUComputePipeline> {
    let p = this.pipelines.get(kind);
    if (!p) {
      p = this.createPipeline(kind);
      this.pipelines.set(kind, p);
      p.catch(() => this.pipelines.delete(kind));
    }
    return p;
  }

  /** Bind groups for a key; made again only when the key (buffer versions, chunk plan) changes. */
  bindGroupsFor(slot: string, key: string, make: () => GPUBindGroup[]): GPUBindGroup[] {
    const hit = this.bindGroups.get(slot);
    if (hit && hit.key === key) return hit.groups;
    const groups = make();
    this.bindGroups.set(slot, { key, groups });
    return groups;
  }

  /**
   * Packs the control points relative to `centre` (see packControls) and writes them to the control buffer, which it
   * returns. Allocates only when the lattice has more control points than any before.
   */
  uploadControls(lattice: Lattice, centre: readonly number[]): GPUBuffer {
    const count = lattice.base.length / lattice.dim;
    if (this.controls.length < count * 8) this.controls = new Float32Array(count * 8);
    const packed = packControls(lattice, centre, this.controls);
    const buffer = this.ctrl.ensure(count * 32);
    this.device.queue.writeBuffer(buffer, 0, packed.buffer, packed.byteOffset, count * 32);
    return buffer;
  }

  /**
   * The grid output buffer called `name` (usage as gridOut's), made on first use: a caller that keeps several
   * results alive at once (the page draws one while the next is evaluated) gives each its own slot.
   */
  slot(name: string): GrowableBuffer {
    let b = this.slots.get(name);
    if (!b) {
      const U = GPUBufferUsage;
      b = new GrowableBuffer(this.device, `ffd grid output (${name})`, U.STORAGE | U.VERTEX | U.COPY_SRC, this.device.limits.maxBufferSize);
      this.slots.set(name, b);
    }
    return b;
  }

  /** The timestamp query objects, made on first use; null when the device has no 'timestamp-query'. */
  timestamps(): TimestampQuery | null {
    if (!this.device.features.has('timestamp-query')) return null;
    this.timer ??= new TimestampQuery(this.device);
    return this.timer;
  }

  destroy(): void {
    const all = [this.uniforms, this.ctrl, this.spans, this.basis, this.knots, this.gridOut, this.jacobianOut, this.scratchOut];
    for (const b of [...all, this.mapIn, this.mapOut, this.mapInside, this.readback, this.readbackInside, ...this.slots.values()]) b.destroy();
    this.timer?.destroy();
  }

  private async createPipeline(kind: ShaderKind): Promise<GPUComputePipeline> {
    const module = await this.module(kind);
    const wg = this.wg;
    const constants: Record<string, number> =
      kind === 'map'
        ? { WG: wg.map }
        : kind === 'grid'
          ? { WG_X: wg.gridX, WG_Y: wg.gridY, TILE_COLS: wg.tileCols }
          : { WG_X: wg.jacobianX, WG_Y: wg.jacobianY, TILE_COLS: wg.tileCols };
    const label = `ffd ${kind} pipeline`;
    try {
      return await this.device.createComputePipelineAsync({
        label,
        layout: kind === 'map' ? this.mapPipelineLayout : this.gridPipelineLayout,
        compute: { module, entryPoint: 'main', constants },
      });
    } catch (e) {
      throw new Error(`${label}: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
}
