/**
 * The editor's frame loop: at most one frame per animation frame, drawn only when something changed; `flush` draws
 * a waiting change at once (so reads of the model see it); frame waiters and the input → frame latency samples.
 */

export interface FrameInfo {
  readonly frame: number;
  readonly totalMs: number;
  readonly computeMs: number;
  readonly drawMs: number;
  /** Input event → end of the frame that shows it, ms (null when the frame had no new input). */
  readonly latencyMs: number | null;
}

/** What drawing one frame reports back: when the compute part ended, and which input event it answers. */
export interface FrameResult {
  readonly computeEnd: number;
  /** Time stamp of the input event this frame shows (null: none). */
  readonly inputStamp: number | null;
}

/** Latency samples kept (the oldest go first). */
const LATENCY_SAMPLES = 2000;

export class FrameLoop {
  private scheduled = 0;
  private stale = true;
  private started = false;
  private count = 0;
  private waiters: ((f: FrameInfo) => void)[] = [];
  private last: FrameInfo | null = null;
  private readonly latencies: number[] = [];
  private pendingInput: number | null = null;

  constructor(
    /** Draws one frame; `recompute`: the model is stale and must be computed again first. */
    private readonly draw: (recompute: boolean) => FrameResult,
    /** Told about every frame drawn (the status line). */
    private readonly drawn: (info: FrameInfo) => void,
  ) {}

  /** Records the time stamp of an input event that changes the drawing (the first one until a frame takes it). */
  input(timeStamp: number): void {
    if (this.pendingInput === null) this.pendingInput = timeStamp;
  }

  /** The input event waiting to be shown (and forgets it), or null. */
  takeInput(): number | null {
    const t = this.pendingInput;
    this.pendingInput = null;
    return t;
  }

  /** Marks the model stale and schedules a frame. */
  invalidate(): void {
    this.stale = true;
    this.schedule();
  }

  /** Schedules a frame (redraw without recomputing unless invalidated). */
  schedule(): void {
    if (this.scheduled) return;
    this.scheduled = requestAnimationFrame(() => {
      this.scheduled = 0;
      this.drawNow();
    });
  }

  /** Draws the first frame (a recompute) and lets flush() draw from then on. */
  start(): void {
    this.started = true;
    this.stale = true;
    this.drawNow();
  }

  get isStarted(): boolean {
    return this.started;
  }

  /**
   * Draws now when a change is waiting for its frame, so that reads of the model, the table and the panels see
   * every change made so far (a grid evaluated on the GPU still arrives with a later frame: await nextFrame).
   */
  flush(): void {
    if (!this.started || (!this.stale && !this.scheduled)) return;
    if (this.scheduled) cancelAnimationFrame(this.scheduled);
    this.scheduled = 0;
    this.drawNow();
  }

  drawNow(): void {
    const t0 = performance.now();
    const recompute = this.stale;
    this.stale = false;
    const r = this.draw(recompute);
    const t2 = performance.now();
    const latency = r.inputStamp !== null ? t2 - r.inputStamp : null;
    if (latency !== null) {
      this.latencies.push(latency);
      if (this.latencies.length > LATENCY_SAMPLES) this.latencies.shift();
    }
    this.count++;
    const info: FrameInfo = { frame: this.count, totalMs: t2 - t0, computeMs: r.computeEnd - t0, drawMs: t2 - r.computeEnd, latencyMs: latency };
    this.last = info;
    this.drawn(info);
    const waiters = this.waiters;
    this.waiters = [];
    for (const w of waiters) w(info);
  }

  /** Resolves after the next drawn frame. */
  nextFrame(): Promise<FrameInfo> {
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.schedule();
    });
  }

  get frames(): number {
    return this.count;
  }
  get lastFrame(): FrameInfo | null {
    return this.last;
  }
  latencySamples(): number[] {
    return [...this.latencies];
  }
  clearLatency(): void {
    this.latencies.length = 0;
  }
}
