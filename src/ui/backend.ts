/**
 * What computes the editor's dense grids: the evaluator of src/gpu (WebGPU when an adapter and a device are there,
 * the CPU otherwise, with the reason), and the page's record of it — the store's page.backend, the status line's
 * words, the renderer choice's reason. Shader compilation runs after the first frame, so that a slow (software)
 * adapter does not hold the page back; a failed compilation or a device lost for good falls back to the CPU.
 */
import { adapterLabel, createEvaluator, type AutoEvaluator } from '../gpu';
import type { BackendState } from './chrome/status-line';
import { errorText } from './dom';
import type { Store } from './state/store';

/**
 * Lattice and Direct mode grids with more samples than this are evaluated on the GPU when WebGPU is the backend
 * (smaller ones, Compare mode, the table and the exports stay on the f64 CPU path, which is faster there).
 */
export const GPU_MIN_POINTS = 129 * 129;

const CPU_DETAIL = 'every grid evaluated on the CPU (f64)';

export class Backend {
  private current: AutoEvaluator | null = null;
  private described: BackendState = { active: 'cpu', reason: 'detecting WebGPU…', adapter: null, detail: CPU_DETAIL };

  constructor(
    private readonly store: Store,
    /** Told whenever the backend changed (the status line, the renderer choice, a fresh grid). */
    private readonly changed: (state: BackendState, evaluator: AutoEvaluator | null) => void,
  ) {}

  /** The evaluator in use (null while detecting, or after a fall back to the CPU for good). */
  get evaluator(): AutoEvaluator | null {
    return this.current;
  }
  get state(): BackendState {
    return this.described;
  }

  /** Creates the evaluator and adopts it; resolves once the backend is known. */
  async connect(): Promise<void> {
    const evaluator = await createEvaluator({ warmUp: 'none' });
    this.use(evaluator);
    evaluator.onBackendChange(() => this.use(evaluator));
    const gpu = evaluator.gpu;
    if (gpu)
      void gpu.warmUp('modules').catch((e: unknown) => {
        evaluator.destroy();
        this.fallBack(`the WebGPU shaders could not be built: ${errorText(e)}`);
      });
  }

  /** Adopts the evaluator (WebGPU or its CPU fallback) as it is now. */
  use(e: AutoEvaluator): void {
    this.current = e;
    const points = GPU_MIN_POINTS.toLocaleString('en');
    this.described =
      e.backend === 'webgpu' && e.adapter
        ? {
            active: 'webgpu',
            reason: null,
            adapter: `${adapterLabel(e.adapter)}${e.adapter.software ? ', software adapter' : ''}`,
            detail: `Lattice/Direct grids above ${points} points evaluated on the GPU (f32); Compare, smaller grids, tables and exports on the CPU (f64)`,
          }
        : { active: 'cpu', reason: e.reason ?? 'WebGPU not available', adapter: null, detail: CPU_DETAIL };
    this.publish();
  }

  /** Falls back to the CPU for good, saying why. */
  fallBack(reason: string): void {
    this.current = null;
    this.described = { active: 'cpu', reason, adapter: this.described.adapter, detail: CPU_DETAIL };
    this.publish();
  }

  /**
   * Automation: as if the driver lost the GPU device (see GpuDevice.simulateLoss); resolves once the device is
   * rebuilt or the evaluator has fallen back (after repeated losses).
   */
  async loseGpu(): Promise<void> {
    const g = this.current?.gpu;
    if (!g) throw new Error(`there is no GPU device to lose (backend ${this.described.active})`);
    g.gpu.simulateLoss();
    await g.gpu.whenSettled();
  }

  private publish(): void {
    this.store.setPage({ backend: this.described.active });
    this.changed(this.described, this.current);
  }
}
