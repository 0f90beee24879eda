/**
 * The real programs that consume the exports (gnuplot, pdflatex, octave, rsvg-convert). A test that needs one
 * finds it here. `npm test` installs them first where it can (e2e/setup-machine.mjs); when one is missing anyway,
 * its tests fail and say how to install it — they are never skipped.
 */
import { spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { describe, it } from 'vitest';

export interface Tool {
  readonly command: string;
  /** First line of its version output, for the test log. */
  readonly version: string;
}

const INSTALL: Record<string, string> = {
  gnuplot: 'sudo apt-get install -y gnuplot-nox',
  pdflatex: 'sudo apt-get install -y texlive-latex-base texlive-latex-recommended texlive-pictures (booktabs, TikZ)',
  'octave-cli': 'sudo apt-get install -y --no-install-recommends octave',
  'rsvg-convert': 'sudo apt-get install -y librsvg2-bin',
};

/** The tool if `command versionArgs` runs; null otherwise. */
export function findTool(command: string, versionArgs: readonly string[]): Tool | null {
  const r = spawnSync(command, versionArgs, { encoding: 'utf8', timeout: 30_000 });
  if (r.error || r.status !== 0) return null;
  const first = `${r.stdout}${r.stderr}`.split('\n').find((l) => l.trim() !== '') ?? command;
  return { command, version: first.trim() };
}

export function installHint(command: string): string {
  return INSTALL[command] ?? `install ${command}`;
}

/** describe() that runs `body` with the tool when it is installed; otherwise a failing test that says how to get it. */
export function describeWithTool(
  title: string,
  command: string,
  versionArgs: readonly string[],
  body: (tool: Tool) => void,
): void {
  const tool = findTool(command, versionArgs);
  if (tool) {
    console.log(`[exports] ${title}: using ${tool.version}`);
    describe(title, () => body(tool));
    return;
  }
  const reason = `${command} is not installed (${installHint(command)})`;
  describe(title, () => {
    it(`needs ${command}`, () => {
      throw new Error(`${reason}; \`npm run setup\` installs it (as root with apt-get; npm test runs it first)`);
    });
  });
}

/** Runs a command with a time limit; returns status, stdout and stderr as text. */
export function run(command: string, args: readonly string[], options: { cwd?: string; input?: string } = {}): SpawnSyncReturns<string> {
  return spawnSync(command, args, { encoding: 'utf8', timeout: 120_000, maxBuffer: 64 << 20, ...options });
}
