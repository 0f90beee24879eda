/**
 * The files the `ffd` command writes (`--out`). A target is never a symbolic link (dangling or not) and never
 * anything but a regular file; an existing file is replaced only with `--force`; nothing is written under /proc,
 * /sys or /dev. Every target is checked before the first byte is written, then each file is written to a
 * temporary name in its directory (opened with O_EXCL | O_NOFOLLOW) and moved into place — renamed over the old
 * file with --force, hard-linked without (which fails, atomically, on a name that appeared meanwhile) — so a
 * target holds either the whole new file or what it held before.
 */
import { closeSync, constants, linkSync, lstatSync, mkdirSync, openSync, realpathSync, renameSync, unlinkSync, writeSync } from 'node:fs';
import { basename, dirname, join, relative, resolve, sep } from 'node:path';
import { t } from '../i18n';
import { CliError } from './args';

export interface OutputFile {
  readonly name: string;
  readonly content: string | Uint8Array;
}

/** Trees of the kernel's and devices' pseudo-files: no export belongs there. */
const SPECIAL_TREES = ['/proc', '/sys', '/dev'];
let temporaries = 0;

function refuse(path: string, why: string): CliError {
  return new CliError(t('cli.files.cannotWrite', { path, why }));
}

function code(e: unknown): string {
  return (e as NodeJS.ErrnoException).code ?? (e as Error).message;
}

/** The real path `path` will have: its nearest existing ancestor resolved through links, plus the rest. */
function realTarget(path: string): string {
  let existing = resolve(path);
  while (!exists(existing)) existing = dirname(existing);
  try {
    return join(realpathSync(existing), relative(existing, resolve(path)));
  } catch (e) {
    throw refuse(path, t('cli.files.unresolved', { path: existing, code: code(e) }));
  }
}

function exists(path: string): boolean {
  try {
    lstatSync(path);
    return true;
  } catch {
    return false;
  }
}

function refuseSpecial(shown: string, real: string): void {
  for (const tree of SPECIAL_TREES)
    if (real === tree || real.startsWith(tree + sep)) throw refuse(shown, t('cli.files.special', { tree }));
}

/** Throws unless `path` may receive a new file: absent, or (with force) an existing regular file. */
function checkTarget(path: string, shown: string, force: boolean): void {
  let st;
  try {
    st = lstatSync(path);
  } catch {
    return;
  }
  if (st.isSymbolicLink()) throw refuse(shown, t('cli.files.link'));
  if (!st.isFile()) throw refuse(shown, t('cli.files.notRegular'));
  if (!force) throw refuse(shown, t('cli.files.exists'));
}

function writeOne(dir: string, file: OutputFile, shown: string, force: boolean): void {
  const target = join(dir, file.name);
  const temp = join(dir, `.${basename(file.name)}.${process.pid}.${temporaries++}.tmp`);
  let fd: number | undefined;
  try {
    fd = openSync(temp, constants.O_WRONLY | constants.O_CREAT | constants.O_EXCL | constants.O_NOFOLLOW, 0o666);
    const bytes = typeof file.content === 'string' ? Buffer.from(file.content, 'utf8') : file.content;
    for (let at = 0; at < bytes.length; ) at += writeSync(fd, bytes, at, bytes.length - at);
    closeSync(fd);
    fd = undefined;
    if (force) renameSync(temp, target);
    else {
      linkSync(temp, target);
      unlinkSync(temp);
    }
  } catch (e) {
    if (fd !== undefined) closeSync(fd);
    if (exists(temp)) unlinkSync(temp);
    if (code(e) === 'EEXIST') throw refuse(shown, t('cli.files.exists'));
    throw refuse(shown, code(e));
  }
}

/**
 * Writes `files` into the directory `dir` (created when missing), refusing before anything is written when one
 * target may not be written (see the module doc). Returns the paths written, as `join(dir, name)`.
 */
export function writeOutputFiles(dir: string, files: readonly OutputFile[], force: boolean): string[] {
  const real = realTarget(dir);
  refuseSpecial(dir, real);
  if (exists(real)) {
    if (!lstatSync(real).isDirectory()) throw refuse(dir, t('cli.files.notDirectory'));
    for (const f of files) checkTarget(join(real, f.name), join(dir, f.name), force);
  }
  try {
    mkdirSync(real, { recursive: true });
  } catch (e) {
    throw new CliError(t('cli.files.cannotCreate', { path: dir, code: code(e) }));
  }
  return files.map((f) => {
    const shown = join(dir, f.name);
    writeOne(real, f, shown, force);
    return shown;
  });
}

/** Writes one file at `path` (its directory must exist), with the same rules. */
export function writeOutputFile(path: string, content: string | Uint8Array, force: boolean): void {
  const dir = dirname(resolve(path));
  if (!exists(dir)) throw refuse(path, t('cli.files.noDirectory'));
  const real = realpathSync(dir);
  refuseSpecial(path, join(real, basename(path)));
  checkTarget(join(real, basename(path)), path, force);
  writeOne(real, { name: basename(path), content }, path, force);
}
