/**
 * The deformed mesh of the 3D mode: the mesh's vertices mapped through the lattice by the page's evaluator (WebGPU
 * point mapping when active, else the CPU; the CPU when the GPU fails, saying so), one mapping at a time and the
 * newest lattice winning; the normals and bounds that go with it.
 */
import { mapPoints as mapPointsCpu, meshBounds, vertexNormals, type Mesh } from '../../core';
import type { AutoEvaluator } from '../../gpu';
import { t } from '../../i18n';
import { errorText } from '../dom';
import type { Scene3D } from './scene3d';

export interface DeformationHost {
  evaluator(): AutoEvaluator | null;
  /** A new deformed mesh is ready (`newMesh`: the topology changed too). */
  deformed(newMesh: boolean): void;
  /** The mapping caught up with the lattice. */
  finished(): void;
  /** The GPU mapping failed and the CPU was used (the message). */
  failed(message: string): void;
}

export class Deformation {
  positions: Float64Array;
  normals: Float32Array;
  bounds: Float64Array;
  backend: 'webgpu' | 'cpu' | 'pending' = 'pending';
  private running = false;
  private dirty = true;
  private topology = true;
  private stopped = false;
  private readonly idle: (() => void)[] = [];

  constructor(
    private readonly scene: Scene3D,
    private readonly host: DeformationHost,
  ) {
    this.positions = scene.mesh.positions.slice();
    this.normals = vertexNormals(scene.mesh);
    this.bounds = meshBounds(this.positions);
  }

  /** The mesh was replaced: show it undeformed until its mapping arrives. */
  meshChanged(mesh: Mesh): void {
    this.positions = mesh.positions.slice();
    this.normals = vertexNormals(mesh);
    this.topology = true;
    this.request();
  }

  /** Maps the mesh again (the lattice changed). */
  request(): void {
    this.dirty = true;
    if (!this.running) {
      this.running = true;
      void this.run();
    }
  }

  /** Whether the deformed mesh matches the lattice now. */
  get settled(): boolean {
    return !this.running && !this.dirty;
  }

  /** Resolves when the mesh matches the lattice (checked by the frame that draws it: see settle()). */
  whenSettled(): Promise<void> {
    return new Promise((res) => this.idle.push(res));
  }

  /** Called after a frame: resolves the waiters once the drawn mesh matches the lattice. */
  settle(): void {
    if (this.settled) this.idle.splice(0).forEach((f) => f());
  }

  stop(): void {
    this.stopped = true;
  }

  private async run(): Promise<void> {
    while (this.dirty && !this.stopped) {
      this.dirty = false;
      const lattice = this.scene.lattice;
      const mesh = this.scene.mesh;
      const ev = this.host.evaluator();
      let pts: Float64Array;
      let backend: 'webgpu' | 'cpu';
      try {
        if (ev) {
          const r = await ev.mapPoints(lattice, mesh.positions);
          backend = ev.backend;
          pts = Float64Array.from(r.points);
        } else {
          pts = mapPointsCpu(lattice, mesh.positions).points;
          backend = 'cpu';
        }
      } catch (e) {
        pts = mapPointsCpu(lattice, mesh.positions).points;
        backend = 'cpu';
        this.host.failed(t('three.gpuMappingFailed', { reason: errorText(e) }));
      }
      if (this.stopped) return;
      if (mesh !== this.scene.mesh) {
        this.dirty = true;
        continue;
      }
      this.positions = pts;
      this.backend = backend;
      this.normals = vertexNormals({ positions: pts, indices: mesh.indices });
      this.bounds = meshBounds(pts);
      const newMesh = this.topology;
      this.topology = false;
      this.host.deformed(newMesh);
    }
    this.running = false;
    this.host.finished();
  }
}
