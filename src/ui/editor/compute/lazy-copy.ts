/**
 * A value that is made only when something asks for it, by one asynchronous read (the CPU copy of a grid that lives
 * on the GPU, see gpu-grid.ts): request() starts the read at most once, `settled` is told when it ends (with the
 * error, if it failed), and `asked` remembers that someone wanted it — the next grid is then read back at once.
 */
export class LazyCopy<T> {
  /** Whether request() was called (also when the value was given up front). */
  asked = false;
  private current: T | null;
  private reading = false;

  constructor(
    private readonly read: () => Promise<T>,
    private readonly settled: (error: unknown) => void,
    initial: T | null = null,
  ) {
    this.current = initial;
  }

  /** The value, or null while it was not asked for or is still being read. */
  get value(): T | null {
    return this.current;
  }

  /** Whether a read is running. */
  get pending(): boolean {
    return this.reading;
  }

  /** Asks for the value: starts the read unless the value is here or a read runs already. */
  request(): void {
    this.asked = true;
    if (this.current !== null || this.reading) return;
    this.reading = true;
    this.read().then(
      (v) => {
        this.current = v;
        this.reading = false;
        this.settled(null);
      },
      (e: unknown) => {
        this.reading = false;
        this.settled(e);
      },
    );
  }
}
