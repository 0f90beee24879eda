/** Buffered stdout writing for large outputs (millions of CSV lines), and a quiet exit on a closed pipe. */

export class LineWriter {
  private parts: string[] = [];
  private size = 0;
  constructor(private readonly sink: (chunk: string) => void) {}

  line(text: string): void {
    this.parts.push(text, '\n');
    this.size += text.length + 1;
    if (this.size > 1 << 20) this.flush();
  }

  /** Text without a line end (a piece of a one-line document). */
  text(piece: string): void {
    this.parts.push(piece);
    this.size += piece.length;
    if (this.size > 1 << 20) this.flush();
  }

  flush(): void {
    if (this.parts.length === 0) return;
    this.sink(this.parts.join(''));
    this.parts = [];
    this.size = 0;
  }
}

export function stdoutWriter(): LineWriter {
  return new LineWriter((chunk) => process.stdout.write(chunk));
}

/**
 * Resolves once stdout has passed on what it holds, at once if it holds little. A pipe (`ffd eval | gzip`) takes
 * the text asynchronously: a large output waits here, so that it is held in memory a slab at a time, not whole.
 */
export function stdoutDrained(): Promise<void> {
  return process.stdout.writableNeedDrain ? new Promise((resolve) => process.stdout.once('drain', () => resolve())) : Promise.resolve();
}
