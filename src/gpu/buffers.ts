/** Buffers that are created once and grow only when a larger size is asked for. */

/** Rounds n up to a multiple of m. */
export function alignUp(n: number, m: number): number {
  return Math.ceil(n / m) * m;
}

/**
 * One labelled GPU buffer of a fixed usage. `ensure(bytes)` returns a buffer of at least that size, replacing the
 * old one (and bumping `version`, so bind groups that reference it are made again) only when it is too small.
 */
export class GrowableBuffer {
  private buf: GPUBuffer | null = null;
  private cap = 0;
  private ver = 0;

  constructor(
    private readonly device: GPUDevice,
    readonly label: string,
    private readonly usage: GPUBufferUsageFlags,
    private readonly maxSize: number,
  ) {}

  get version(): number {
    return this.ver;
  }
  get capacity(): number {
    return this.cap;
  }
  /** The current buffer; throws before the first ensure(). */
  get buffer(): GPUBuffer {
    if (!this.buf) throw new Error(`${this.label}: ensure() was not called`);
    return this.buf;
  }

  /**
   * A buffer of at least `bytes` (≥ 256, a multiple of 256). Small buffers grow by 25 % headroom so that a slowly
   * growing grid does not reallocate every frame; buffers over 64 MiB get exactly what they need.
   * Throws RangeError when bytes exceed the device's maxBufferSize.
   */
  ensure(bytes: number): GPUBuffer {
    const need = alignUp(Math.max(bytes, 256), 256);
    if (this.buf && this.cap >= need) return this.buf;
    if (need > this.maxSize)
      throw new RangeError(`${this.label} needs ${need} bytes, more than the device's maxBufferSize ${this.maxSize}`);
    const grown = need > 64 * 2 ** 20 ? need : Math.min(this.maxSize, Math.max(need, alignUp(Math.ceil(this.cap * 1.25), 256)));
    this.buf?.destroy();
    this.buf = this.device.createBuffer({ label: this.label, size: grown, usage: this.usage });
    this.cap = grown;
    this.ver++;
    return this.buf;
  }

  destroy(): void {
    this.buf?.destroy();
    this.buf = null;
    this.cap = 0;
  }
}
