/**
 * The real programs that consume the exports (gnuplot, pdflatex, octave, rsvg-convert, VTK under Debian's
 * /usr/bin/python3). A test that needs one
 * finds it here. `npm test` installs them first where it can (e2e/setup-machine.mjs); when one is missing anyway,
 * its tests fail and say how to install it — they are never skipped.
 */
import { spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

/** Debian's Python, which has VTK (python3-vtk9); not the `python3` on PATH, which may be another one. */
export const VTK_PYTHON = '/usr/bin/python3';
/** The arguments that print VTK's version under VTK_PYTHON (and fail without VTK). */
export const VTK_VERSION_ARGS = ['-c', 'import vtk; print("VTK " + vtk.vtkVersion.GetVTKVersion())'];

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
  [VTK_PYTHON]: 'sudo apt-get install -y --no-install-recommends python3-vtk9 python3-numpy (Debian\'s VTK and numpy for /usr/bin/python3)',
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

/** The text of the files a document \\inputs (absolute paths). */
function inputs(doc: string): string {
  return [...doc.matchAll(/\\input\{([^}]+)\}/g)].map((m) => readFileSync(m[1], 'utf8')).join('\n');
}

/**
 * A pdflatex run on LaTeX fragments in `dir`: each fragment goes into a minimal article that loads only the given
 * packages (-interaction=nonstopmode -halt-on-error), \\parindent 0 (a fragment is not a paragraph of text), and
 * must compile with no warning, no missing glyph and — unless `overfull: false` — no overfull box; a fragment
 * with a \\label is compiled twice, as LaTeX asks on the first run. Returns the log.
 */
export function latexCompiler(tool: Tool, dir: string): (fragment: string, packages: string[], opts?: { overfull?: boolean }) => string {
  let n = 0;
  return (fragment, packages, opts = {}) => {
    const name = `doc${++n}`;
    const doc = [
      '\\documentclass{article}',
      ...packages.map((p) => `\\usepackage{${p}}`),
      '\\setlength{\\parindent}{0pt}',
      '\\begin{document}',
      fragment.trimEnd(),
      '\\end{document}',
      '',
    ].join('\n');
    writeFileSync(join(dir, `${name}.tex`), doc);
    const pdflatex = () => run(tool.command, ['-interaction=nonstopmode', '-halt-on-error', '-no-shell-escape', `${name}.tex`], { cwd: dir });
    let r = pdflatex();
    if (r.status === 0 && /\\label\{/.test(doc + (/\\input\{/.test(doc) ? inputs(doc) : ''))) r = pdflatex();
    const log = existsSync(join(dir, `${name}.log`)) ? readFileSync(join(dir, `${name}.log`), 'latin1') : '';
    const errors = log.split('\n').filter((l) => l.startsWith('!')).join('\n');
    expect(r.status, `pdflatex ${name}.tex failed:\n${errors}\n${r.stdout.slice(-2000)}`).toBe(0);
    expect(readFileSync(join(dir, `${name}.pdf`)).subarray(0, 5).toString()).toBe('%PDF-');
    expect(log).not.toMatch(/(LaTeX|Package \w+) Warning/);
    expect(log).not.toMatch(/Missing character/);
    if (opts.overfull !== false) expect(log, `${name}.tex`).not.toMatch(/Overfull \\[hv]box/);
    return log;
  };
}

/** Width and height from a PNG's IHDR chunk; throws unless the file is a PNG. */
function pngSize(path: string): [number, number] {
  const b = readFileSync(path);
  expect(b.subarray(1, 4).toString()).toBe('PNG');
  return [b.readUInt32BE(16), b.readUInt32BE(20)];
}

/** Renders an SVG document with rsvg-convert in `dir` (no message on stderr, status 0); returns the PNG's size. */
export function renderSvg(tool: Tool, dir: string, svg: string, name: string): [number, number] {
  writeFileSync(join(dir, `${name}.svg`), svg);
  const r = run(tool.command, ['-o', join(dir, `${name}.png`), join(dir, `${name}.svg`)]);
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  return pngSize(join(dir, `${name}.png`));
}

/** What the real VTK reads from a file (tests/exports/read-vtk.py): points and point data as VTK holds them. */
export interface VtkContents {
  readonly type: string;
  /** Structured grids: points per axis (i, j, k). */
  readonly dimensions?: number[];
  readonly points: number[][];
  readonly arrays: Record<string, number[][]>;
  readonly vectors: string | null;
  readonly scalars: string | null;
  /** Meshes: the point ids of each cell, and VTK's cell type of each (5 = VTK_TRIANGLE). */
  readonly cells?: number[][];
  readonly cellTypes?: number[];
}

/**
 * Reads .vts/.vtu/.vtp/.vtk files with VTK, all in one Python process (starting VTK takes about a second); any
 * error or warning VTK reports fails the test.
 */
export function readVtkFiles(tool: Tool, paths: readonly string[]): VtkContents[] {
  const r = run(tool.command, [join(__dirname, 'read-vtk.py'), ...paths]);
  expect(r.stderr, paths.join(' ')).toBe('');
  expect(r.status, paths.join(' ')).toBe(0);
  return JSON.parse(r.stdout) as VtkContents[];
}
