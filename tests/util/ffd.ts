/** The `ffd` command as a user runs it: a child process, its stdout, stderr and exit status. */
import { spawnSync } from 'node:child_process';
import { join, resolve } from 'node:path';

export const ROOT = resolve(__dirname, '../..');

/**
 * Runs `ffd args`. The locale variables are cleared, so the command speaks English whatever the machine's locale;
 * `env` sets them (or anything else) for a test of the language choice.
 */
export function ffd(args: readonly string[], input?: string, env: Readonly<Record<string, string>> = {}): { code: number | null; out: string; err: string } {
  const r = spawnSync(process.execPath, ['--import', 'tsx', join(ROOT, 'src/cli/main.ts'), ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    input,
    maxBuffer: 64 << 20,
    env: { ...process.env, FFD_DEBUG: '', LC_ALL: '', LC_MESSAGES: '', LANG: '', ...env },
  });
  return { code: r.status, out: r.stdout, err: r.stderr };
}
