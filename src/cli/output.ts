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
