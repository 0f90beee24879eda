/**
 * The lines of a lattice file as its readers see them, and the one way they report a bad line: the file, the
 * line number and the line itself, then what is wrong (docs/formats.md#lattice-files).
 */
import { FfdError, formatValue } from '../../errors';

export interface FileLine {
  /** 1-based line number. */
  readonly number: number;
  /** The line without its terminator. */
  readonly text: string;
  /** Offsets in the text: where the line starts, and where the next one starts (after the terminator). */
  readonly start: number;
  readonly end: number;
}

/** Splits text at \n, \r\n or \r. Allocates the lines. */
export function fileLines(text: string): FileLine[] {
  const lines: FileLine[] = [];
  const re = /\r\n|\n|\r/g;
  let start = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    lines.push({ number: lines.length + 1, text: text.slice(start, m.index), start, end: re.lastIndex });
    start = re.lastIndex;
  }
  if (start < text.length) lines.push({ number: lines.length + 1, text: text.slice(start), start, end: text.length });
  return lines;
}

/** `box.prm line 12 ("parameter x: 5 0 0 0.1") index i` as an FfdError field. */
export function lineField(file: string, line: FileLine, what: string): string {
  return `${file} line ${line.number} (${formatValue(line.text.trim())})${what ? ' ' + what : ''}`;
}

/** The FfdError of a bad line. */
export function lineError(file: string, line: FileLine, what: string, value: unknown, rule: string): FfdError {
  return new FfdError(lineField(file, line, what), value, rule);
}

/** Re-throws an FfdError of the lattice constructor under the file line that set the offending value. */
export function underLine(file: string, line: FileLine | null, e: unknown): never {
  if (e instanceof FfdError) throw new FfdError(line ? lineField(file, line, e.field) : `${file} ${e.field}`, e.value, e.rule);
  throw e;
}
