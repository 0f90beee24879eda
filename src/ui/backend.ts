/**
 * What computes the editor's dense grids: the evaluator of src/gpu (WebGPU when an adapter and a device are there,
 * the CPU otherwise, with the reason), and the page's record of it — the store's page.backend, the status line's
 * words, the renderer choice's reason. Shader compilation runs after the first frame, so that a slow (software)
 * adapter does not hold the page back; a failed compilation or a device lost for good falls back to the CPU.
 */
import { gpuReasonText } from '../i18n/errors';
import { adapterLabel, createEvaluator, type AutoEvaluator } from '../gpu';
import { t } from '../i18n';
import { countText } from './chrome/count-text';
import type { BackendState } from './chrome/status-line';
import { errorText } from './dom';
import type { Store } from './state/store';

/**
 * Lattice and Direct mode grids with more samples than this are evaluated on the GPU when WebGPU is the backend
 * (smaller ones, Compare mode, the table and the exports stay on the f64 CPU path, which is faster there).
 */
export const GPU_MIN_POINTS = 129 * 129;

export class Backend {
  private current: AutoEvaluator | null = null;
  private described: BackendState = { active: 'cpu', reason: t('chrome.renderer.detecting'), adapter: null, detail: t('chrome.backend.cpuDetail') };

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
        this.fallBack(t('chrome.backend.shadersFailed', { error: errorText(e) }));
      });
  }

  /** Adopts the evaluator (WebGPU or its CPU fallback) as it is now. */
  use(e: AutoEvaluator): void {
    this.current = e;
    this.described =
      e.backend === 'webgpu' && e.adapter
        ? {
            active: 'webgpu',
            reason: null,
            adapter: e.adapter.software ? t('chrome.backend.softwareAdapter', { adapter: adapterLabel(e.adapter) }) : adapterLabel(e.adapter),
            detail: t('chrome.backend.gpuDetail', { points: countText(GPU_MIN_POINTS) }),
          }
        : { active: 'cpu', reason: e.reason ? gpuReasonText(e.reason) : t('chrome.backend.unavailable'), adapter: null, detail: t('chrome.backend.cpuDetail') };
    this.publish();
  }

  /** Falls back to the CPU for good, saying why. */
  fallBack(reason: string): void {
    this.current = null;
    this.described = { active: 'cpu', reason, adapter: this.described.adapter, detail: t('chrome.backend.cpuDetail') };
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
