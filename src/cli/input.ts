/**
 * The files the `ffd` command reads (a scene, a points CSV, a mesh; `-` is standard input), read with a counter:
 * a regular file larger than the limit is refused before reading, a pipe as soon as more than the limit has
 * arrived, and a device that is not a terminal (/dev/zero, /dev/urandom) or a directory is refused before reading.
 * Nothing is read whole and checked afterwards.
 */
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { isatty } from 'node:tty';
import { t } from '../i18n';
import { CliError } from './args';

/** A read limit and the name the message gives it. */
export interface InputLimit {
  readonly bytes: number;
  readonly name: string;
}

const CHUNK = 1 << 20;
const pause = new Int32Array(new SharedArrayBuffer(4));

function mib(bytes: number): number {
  return +(bytes / 2 ** 20).toFixed(1);
}

function cannotRead(what: string, path: string, why: string): CliError {
  return new CliError(t('cli.input.cannotRead', { what, path, why }));
}

/** Reads the bytes of a file or of standard input (`-`) under the limit. Throws CliError naming the limit. */
export function readInputBytes(path: string, what: string, limit: InputLimit): Buffer {
  let fd: number;
  try {
    fd = path === '-' ? 0 : openSync(path, 'r');
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    throw cannotRead(what, path, code === 'ENOENT' ? t('cli.input.noFile') : (code ?? 'error'));
  }
  const tooLarge = (bytes: string) => new CliError(t('cli.input.tooLarge', { what, path, mib: mib(limit.bytes), bytes, limit: limit.name }));
  try {
    const st = fstatSync(fd);
    if (st.isDirectory()) throw cannotRead(what, path, t('cli.input.directory'));
    if ((st.isCharacterDevice() && !isatty(fd)) || st.isBlockDevice())
      throw cannotRead(what, path, t('cli.input.device'));
    if (st.isFile() && st.size > limit.bytes) throw tooLarge(t('cli.input.bytes', { count: st.size }));
    // Chunks are filled before the next is allocated: a pipe delivers 64 KiB per read.
    const chunks: Buffer[] = [];
    let chunk = Buffer.allocUnsafe(CHUNK);
    let at = 0;
    let total = 0;
    for (;;) {
      let n: number;
      try {
        n = readSync(fd, chunk, at, CHUNK - at, null);
      } catch (e) {
        const code = (e as NodeJS.ErrnoException).code;
        if (code === 'EAGAIN') {
          Atomics.wait(pause, 0, 0, 5);
          continue;
        }
        if (code === 'EOF') break;
        throw cannotRead(what, path, code ?? 'error');
      }
      if (n === 0) break;
      total += n;
      if (total > limit.bytes) throw tooLarge(t('cli.input.arrived', { count: limit.bytes }));
      at += n;
      if (at === CHUNK) {
        chunks.push(chunk);
        chunk = Buffer.allocUnsafe(CHUNK);
        at = 0;
      }
    }
    if (at > 0) chunks.push(chunk.subarray(0, at));
    return chunks.length === 1 ? chunks[0] : Buffer.concat(chunks, total);
  } finally {
    if (path !== '-') closeSync(fd);
  }
}

/** readInputBytes decoded as UTF-8 (invalid sequences become U+FFFD, as readFileSync does). */
export function readInputText(path: string, what: string, limit: InputLimit): string {
  return readInputBytes(path, what, limit).toString('utf8');
}
