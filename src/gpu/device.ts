/**
 * The one place that acquires a WebGPU device: it reports a missing `navigator.gpu`, a null adapter and a failed
 * `requestDevice` as a reason string; requests the adapter's larger storage-buffer limits and `timestamp-query`
 * where available; rebuilds the device after `device.lost` (unless it was destroyed on purpose) and gives up after
 * repeated losses, so that callers fall back to the CPU; records uncaptured errors; compiles WGSL with
 * compilation messages mapped back to the original files and lines.
 */
import { assembleWgsl, formatCompilationMessages, type WgslPart } from './wgsl';

/** What the page shows about the adapter (and what a bug report needs). */
export interface AdapterSummary {
  readonly vendor: string;
  readonly architecture: string;
  readonly device: string;
  readonly description: string;
  /** True when the adapter says it is a fallback (software) adapter, or it is SwiftShader. */
  readonly software: boolean;
  readonly timestampQuery: boolean;
  /** The device's limits that bound the evaluator's buffers and dispatches. */
  readonly limits: {
    readonly maxStorageBufferBindingSize: number;
    readonly maxBufferSize: number;
    readonly maxComputeWorkgroupsPerDimension: number;
    readonly maxComputeInvocationsPerWorkgroup: number;
    readonly maxComputeWorkgroupStorageSize: number;
    readonly minStorageBufferOffsetAlignment: number;
    readonly minUniformBufferOffsetAlignment: number;
  };
}

/** "vendor / architecture" (or the description): one short line. */
export function adapterLabel(a: AdapterSummary): string {
  const parts = [a.vendor, a.architecture].filter((s) => s !== '');
  if (parts.length) return parts.join(' / ');
  return a.description || 'adapter without vendor information';
}

export type GpuMessageKind = 'uncaptured-error' | 'device-lost' | 'rebuilt' | 'failed' | 'compilation';

export interface GpuMessage {
  readonly kind: GpuMessageKind;
  readonly text: string;
}

export type GpuState = 'ready' | 'rebuilding' | 'failed' | 'destroyed';

export interface AcquireOptions {
  /** The WebGPU entry point; default `navigator.gpu`. Pass null to force "no WebGPU" (the CPU path). */
  gpu?: GPU | null;
  powerPreference?: GPUPowerPreference;
  /** Unexpected device losses tolerated before giving up (state 'failed'); default 3. */
  maxLosses?: number;
  /** How long requestAdapter/requestDevice may take before they count as failed; default 10 000 ms. */
  timeoutMs?: number;
  /** Every message (uncaptured errors, losses, rebuilds, compilation messages) as it happens. */
  onMessage?: (m: GpuMessage) => void;
}

export type AcquireResult = { readonly ok: true; readonly gpu: GpuDevice } | { readonly ok: false; readonly reason: string };

/** Thrown by GPU operations when no usable device is left; `reason` says why. */
export class GpuUnavailableError extends Error {
  readonly reason: string;
  constructor(reason: string) {
    super(`WebGPU is not available: ${reason}`);
    this.name = 'GpuUnavailableError';
    this.reason = reason;
  }
}

/** A WGSL module that did not compile; the message lists "file:line:column error: …" for every problem. */
export class GpuShaderError extends Error {
  constructor(label: string, details: string) {
    super(`WGSL module "${label}" did not compile:\n${details}`);
    this.name = 'GpuShaderError';
  }
}

const MESSAGE_LOG = 50;

function entryPoint(options: AcquireOptions): GPU | null {
  if (options.gpu !== undefined) return options.gpu;
  const nav = (globalThis as { navigator?: Navigator }).navigator;
  return nav && 'gpu' in nav && nav.gpu ? nav.gpu : null;
}

function withTimeout<T>(p: Promise<T>, ms: number, what: string): Promise<T> {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const t = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} gave no answer in ${ms} ms`)), ms);
  });
  return Promise.race([p, t]).finally(() => clearTimeout(timer));
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

function summarise(adapter: GPUAdapter, device: GPUDevice): AdapterSummary {
  const info = (adapter.info ?? {}) as Partial<GPUAdapterInfo> & { isFallbackAdapter?: boolean };
  const str = (s: unknown) => (typeof s === 'string' ? s : '');
  const l = device.limits;
  const summary = {
    vendor: str(info.vendor),
    architecture: str(info.architecture),
    device: str(info.device),
    description: str(info.description),
    software: false,
    timestampQuery: device.features.has('timestamp-query'),
    limits: {
      maxStorageBufferBindingSize: l.maxStorageBufferBindingSize,
      maxBufferSize: l.maxBufferSize,
      maxComputeWorkgroupsPerDimension: l.maxComputeWorkgroupsPerDimension,
      maxComputeInvocationsPerWorkgroup: l.maxComputeInvocationsPerWorkgroup,
      maxComputeWorkgroupStorageSize: l.maxComputeWorkgroupStorageSize,
      minStorageBufferOffsetAlignment: l.minStorageBufferOffsetAlignment,
      minUniformBufferOffsetAlignment: l.minUniformBufferOffsetAlignment,
    },
  };
  const text = `${summary.vendor} ${summary.architecture} ${summary.description}`.toLowerCase();
  summary.software = info.isFallbackAdapter === true || text.includes('swiftshader') || text.includes('llvmpipe') || text.includes('lavapipe');
  return summary;
}

/**
 * Asks for an adapter and a device. Never rejects: a missing `navigator.gpu`, a null adapter or a failed
 * `requestDevice` give `{ ok: false, reason }`.
 */
export async function acquireGpu(options: AcquireOptions = {}): Promise<AcquireResult> {
  const gpu = entryPoint(options);
  if (!gpu) return { ok: false, reason: 'navigator.gpu is missing: this browser has no WebGPU, or it is switched off' };
  const opened = await openDevice(gpu, options);
  if (!opened.ok) return opened;
  return { ok: true, gpu: new GpuDevice(gpu, options, opened.adapter, opened.device) };
}

type Opened = { ok: true; adapter: GPUAdapter; device: GPUDevice } | { ok: false; reason: string };

async function openDevice(gpu: GPU, options: AcquireOptions): Promise<Opened> {
  const ms = options.timeoutMs ?? 10_000;
  let adapter: GPUAdapter | null;
  try {
    adapter = await withTimeout(
      gpu.requestAdapter(options.powerPreference ? { powerPreference: options.powerPreference } : undefined),
      ms,
      'requestAdapter()',
    );
  } catch (e) {
    return { ok: false, reason: `requestAdapter() failed: ${errorText(e)}` };
  }
  if (!adapter) return { ok: false, reason: 'requestAdapter() returned no adapter (no usable GPU, or WebGPU is blocked)' };
  const features: GPUFeatureName[] = adapter.features.has('timestamp-query') ? ['timestamp-query'] : [];
  // The larger binding and buffer limits let big grids go in one dispatch; smaller devices get chunked dispatches.
  const raised: GPUDeviceDescriptor = {
    label: 'ffd-lab device',
    requiredFeatures: features,
    requiredLimits: {
      maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize,
      maxBufferSize: adapter.limits.maxBufferSize,
    },
  };
  let first: unknown;
  for (const descriptor of [raised, { label: 'ffd-lab device (default limits)' }]) {
    try {
      const device = await withTimeout(adapter.requestDevice(descriptor), ms, 'requestDevice()');
      return { ok: true, adapter, device };
    } catch (e) {
      first ??= e;
    }
  }
  return { ok: false, reason: `requestDevice() failed: ${errorText(first)}` };
}

/**
 * A device that survives losses: `device` is the current one and `generation` counts rebuilds, so that owners of
 * GPU objects know when to create theirs again. Created by acquireGpu.
 */
export class GpuDevice {
  private current: GPUDevice;
  private currentAdapter: AdapterSummary;
  private gen = 0;
  private losses = 0;
  private status: GpuState = 'ready';
  private why: string | null = null;
  private settled: Promise<void> = Promise.resolve();
  private readonly listeners = new Set<(state: GpuState) => void>();
  private readonly log: GpuMessage[] = [];
  private readonly maxLosses: number;
  /** Devices given up by simulateLoss: their own later 'destroyed' loss is not news. */
  private readonly abandoned = new WeakSet<GPUDevice>();

  /** @internal use acquireGpu */
  constructor(
    private readonly gpu: GPU,
    private readonly options: AcquireOptions,
    adapter: GPUAdapter,
    device: GPUDevice,
  ) {
    this.maxLosses = options.maxLosses ?? 3;
    this.current = device;
    this.currentAdapter = summarise(adapter, device);
    this.watch(device);
  }

  /** The current device. Throws GpuUnavailableError after the helper gave up or was destroyed. */
  get device(): GPUDevice {
    if (this.status === 'failed' || this.status === 'destroyed') throw new GpuUnavailableError(this.why ?? this.status);
    return this.current;
  }
  get generation(): number {
    return this.gen;
  }
  get state(): GpuState {
    return this.status;
  }
  /** Why the helper gave up (state 'failed' or 'destroyed'); null otherwise. */
  get failure(): string | null {
    return this.why;
  }
  get adapter(): AdapterSummary {
    return this.currentAdapter;
  }
  /** The last messages (oldest first); copies. */
  get messages(): readonly GpuMessage[] {
    return [...this.log];
  }
  /** Unexpected device losses so far. */
  get lossCount(): number {
    return this.losses;
  }

  /** Resolves once no rebuild is in progress (the state is then 'ready', 'failed' or 'destroyed'). */
  whenSettled(): Promise<void> {
    return this.settled;
  }

  /**
   * Behaves exactly as if the driver had lost the current device (reason 'unknown'): the same rebuild, the same
   * loss count, the same fallback after repeated losses; the lost device is destroyed. For regression suites
   * that check the page's recovery and fallback (window.ffdLab.loseGpu) — a real loss cannot be provoked.
   */
  simulateLoss(message = 'simulated device loss'): void {
    const d = this.current;
    if (this.status !== 'ready') return;
    this.abandoned.add(d);
    this.lost(d, { reason: 'unknown', message } as GPUDeviceLostInfo, true);
    d.destroy();
  }

  /** Calls fn after every state change; returns the unsubscribe function. */
  onChange(fn: (state: GpuState) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Records a message (and passes it to options.onMessage). */
  note(kind: GpuMessageKind, text: string): void {
    const m = { kind, text };
    this.log.push(m);
    if (this.log.length > MESSAGE_LOG) this.log.shift();
    this.options.onMessage?.(m);
  }

  /**
   * Creates the module of the concatenated parts, labelled `label`, and checks it: `checked` resolves with the
   * module once its compilation messages are in (warnings are recorded) and rejects with GpuShaderError, naming
   * "file:line:column" of the original files, when there are errors. For renderers that build their pipelines at
   * once; everything else awaits compile().
   */
  createModule(label: string, parts: readonly WgslPart[]): { readonly module: GPUShaderModule; readonly checked: Promise<GPUShaderModule> } {
    const assembled = assembleWgsl(parts);
    const module = this.device.createShaderModule({ label, code: assembled.code });
    const checked = module.getCompilationInfo().then((info) => {
      if (info.messages.length === 0) return module;
      const text = formatCompilationMessages(assembled, info.messages);
      this.note('compilation', `${label}:\n${text}`);
      if (info.messages.some((m) => m.type === 'error')) throw new GpuShaderError(label, text);
      return module;
    });
    return { module, checked };
  }

  /** The module of the concatenated parts once it compiled (see createModule); rejects with GpuShaderError. */
  async compile(label: string, parts: readonly WgslPart[]): Promise<GPUShaderModule> {
    return this.createModule(label, parts).checked;
  }

  /** Destroys the device for good (no rebuild). */
  destroy(): void {
    if (this.status === 'destroyed') return;
    this.setState('destroyed', this.why ?? 'destroyed by its owner');
    this.current.destroy();
  }

  private setState(state: GpuState, why: string | null): void {
    this.status = state;
    this.why = why;
    for (const fn of this.listeners) fn(state);
  }

  private watch(device: GPUDevice): void {
    const onError = (e: Event) => {
      const err = (e as GPUUncapturedErrorEvent).error;
      this.note('uncaptured-error', `${err?.constructor?.name ?? 'GPUError'}: ${err?.message ?? String(e)}`);
    };
    if (typeof device.addEventListener === 'function') device.addEventListener('uncapturederror', onError);
    else (device as { onuncapturederror: unknown }).onuncapturederror = onError;
    void device.lost.then((info) => this.lost(device, info));
  }

  private lost(device: GPUDevice, info: GPUDeviceLostInfo, simulated = false): void {
    if (device !== this.current || this.status === 'destroyed' || this.status === 'failed') return;
    if (this.abandoned.has(device) && !simulated) return;
    const what = `${info.reason || 'unknown'}${info.message ? `: ${info.message}` : ''}`;
    if (info.reason === 'destroyed') {
      this.note('device-lost', `device destroyed (${what})`);
      this.setState('destroyed', `the GPU device was destroyed (${what})`);
      return;
    }
    this.losses++;
    this.note('device-lost', `device lost (${what}), loss ${this.losses} of ${this.maxLosses} tolerated`);
    if (this.losses >= this.maxLosses) {
      this.fail(`the GPU device was lost ${this.losses} times (last: ${what})`);
      return;
    }
    this.setState('rebuilding', null);
    this.settled = this.rebuild();
  }

  private fail(why: string): void {
    this.note('failed', why);
    this.setState('failed', why);
  }

  private async rebuild(): Promise<void> {
    const opened = await openDevice(this.gpu, this.options);
    if (this.status !== 'rebuilding') {
      if (opened.ok) opened.device.destroy();
      return;
    }
    if (!opened.ok) {
      this.fail(`rebuilding the lost GPU device failed: ${opened.reason}`);
      return;
    }
    this.current = opened.device;
    this.currentAdapter = summarise(opened.adapter, opened.device);
    this.gen++;
    this.watch(opened.device);
    this.note('rebuilt', `device rebuilt (generation ${this.gen})`);
    this.setState('ready', null);
  }
}
