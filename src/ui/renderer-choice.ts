/**
 * Which renderer draws a canvas — the editor's 2D panes and the 3D view alike: WebGPU while the evaluator has a
 * usable GPU device, else the Canvas2D fallback — and Canvas2D for good, with the reason, after a WebGPU renderer
 * failed to build or a frame failed on the GPU. A device rebuilt after a loss gets new renderers. Canvas2D keeps
 * drawing while a WebGPU renderer is being built (its shaders compile asynchronously), so the page never shows an
 * empty canvas — nor an empty print: browsers print a WebGPU canvas blank, so Canvas2D draws while the page prints.
 */
import type { GpuDevice, GpuEvaluator } from '../gpu';
import { t, type MessageKey } from '../i18n';
import { errorMessage } from '../i18n/errors';

/** What the choice needs of a renderer. */
export interface ChosenRenderer {
  readonly kind: 'webgpu' | 'canvas2d';
  destroy(): void;
  /** Set on a WebGPU renderer: called once when it fails (the choice then falls back for good). */
  onFailure?: ((reason: string) => void) | null;
}

/** Something drawn by one renderer at a time (a pane, the 3D view). */
export interface RenderTarget<R extends ChosenRenderer> {
  readonly renderer: R;
  /** True once the target is gone (a renderer built for it afterwards is thrown away). */
  readonly destroyed: boolean;
  /** Swaps in `renderer`, drawing on `canvas` (which replaces the target's canvas). */
  useRenderer(renderer: R, canvas: HTMLCanvasElement): void;
}

/** How to make each kind of renderer on a fresh canvas. */
export interface RendererKinds<R extends ChosenRenderer> {
  canvas2d(canvas: HTMLCanvasElement): R;
  /** Compiles and builds; rejects (with the reason) when that fails. */
  webgpu(gpu: GpuDevice, canvas: HTMLCanvasElement): Promise<R>;
}

export interface RenderState {
  readonly active: 'webgpu' | 'canvas2d';
  /**
   * Why Canvas2D draws (null when WebGPU does): one of the fixed reasons below, as they are (the page compares them;
   * reasonText gives the words to show), or a reason in the page's language.
   */
  readonly reason: string | null;
}

/** The reasons while the choice is not settled yet (App.rendererSettled waits them out). */
export const STARTING = 'starting the WebGPU renderer…';
export const DETECTING = 'detecting WebGPU…';
export const REBUILDING = 'the GPU device was lost; rebuilding it…';
export const PRINTING = 'printing (a browser prints a WebGPU canvas blank)';
const CHOSEN = 'Canvas2D chosen (ffdLab.setRenderer)';

/** The fixed reasons' words in the page's language. */
const FIXED_REASON: Readonly<Record<string, MessageKey>> = {
  [STARTING]: 'chrome.renderer.starting',
  [DETECTING]: 'chrome.renderer.detecting',
  [REBUILDING]: 'chrome.renderer.rebuilding',
  [PRINTING]: 'chrome.renderer.printing',
  [CHOSEN]: 'chrome.renderer.chosen',
};

/** A render state's reason as the page shows it: a fixed reason in the page's language, any other as it is. */
export function reasonText(reason: string): string {
  const key = FIXED_REASON[reason];
  return key === undefined ? reason : t(key);
}

export class RendererChoice<R extends ChosenRenderer, T extends RenderTarget<R> = RenderTarget<R>> {
  /** 'canvas2d' keeps every pane on Canvas2D (automation: ffdLab.setRenderer). */
  private forced: 'auto' | 'canvas2d' = 'auto';
  private printing = false;
  private failure: string | null = null;
  private readonly pending = new WeakSet<T>();
  private readonly generation = new WeakMap<T, number>();
  private noGpu = DETECTING;
  private watched: GpuEvaluator | null = null;
  private unwatch: (() => void) | null = null;

  /** `redraw` is called when a renderer was swapped in or failed (draw the targets again). */
  constructor(
    private readonly kinds: RendererKinds<R>,
    private readonly redraw: () => void,
  ) {}

  set(mode: 'auto' | 'canvas2d'): void {
    this.forced = mode;
    if (mode === 'auto') this.failure = null;
    this.redraw();
  }

  /** While the page prints, every target draws with Canvas2D (from its next frame: draw one at once to print it). */
  print(on: boolean): void {
    this.printing = on;
    this.redraw();
  }

  /** Why there is no GPU to draw with (the evaluator's reason); shown while Canvas2D draws for that reason. */
  noGpuReason(reason: string): void {
    this.noGpu = reason;
  }

  /** Gives every target the renderer it should have now. Call at the start of each frame. */
  ensure(panes: readonly T[], gpu: GpuEvaluator | null): void {
    if (gpu !== this.watched) {
      this.unwatch?.();
      this.watched = gpu;
      // A loss, a rebuild or the end of the device: draw again (with Canvas2D until a new renderer is ready).
      this.unwatch = gpu ? gpu.gpu.onChange(() => this.redraw()) : null;
    }
    const want = gpu !== null && gpu.usable && this.forced === 'auto' && this.failure === null && !this.printing;
    const ready = want && gpu.gpu.state === 'ready';
    for (const pane of panes) {
      const current = pane.renderer.kind === 'webgpu' && gpu !== null && this.generation.get(pane) === gpu.generation && ready;
      if (current) continue;
      if (pane.renderer.kind === 'webgpu') {
        // No GPU wanted, or the renderer's device is gone (lost, rebuilding): Canvas2D draws meanwhile.
        const canvas = document.createElement('canvas');
        pane.useRenderer(this.kinds.canvas2d(canvas), canvas);
      }
      if (ready && !this.pending.has(pane)) this.build(pane, gpu);
    }
  }

  state(panes: readonly T[]): RenderState {
    if (panes.length > 0 && panes.every((p) => p.renderer.kind === 'webgpu')) return { active: 'webgpu', reason: null };
    const rebuilding = this.watched?.gpu.state === 'rebuilding';
    const reason =
      this.forced === 'canvas2d'
        ? CHOSEN
        : this.printing
          ? PRINTING
          : this.failure
            ? this.failure
            : rebuilding
              ? REBUILDING
              : panes.some((p) => this.pending.has(p))
                ? STARTING
                : this.noGpu;
    return { active: 'canvas2d', reason };
  }

  private build(pane: T, gpu: GpuEvaluator): void {
    this.pending.add(pane);
    const generation = gpu.generation;
    const canvas = document.createElement('canvas');
    this.kinds.webgpu(gpu.gpu, canvas).then(
      (r) => {
        this.pending.delete(pane);
        if (pane.destroyed || this.forced !== 'auto' || this.printing || this.failure !== null || gpu.gpu.state !== 'ready' || gpu.generation !== generation) {
          r.destroy();
        } else {
          r.onFailure = (reason) => {
            this.failure = t('chrome.renderer.failed', { reason });
            this.redraw();
          };
          pane.useRenderer(r, canvas);
          this.generation.set(pane, generation);
        }
        this.redraw();
      },
      (e: unknown) => {
        this.pending.delete(pane);
        this.failure = t('chrome.renderer.unbuilt', { error: errorMessage(e) });
        this.redraw();
      },
    );
  }
}
