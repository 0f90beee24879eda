/**
 * The `ffd` command: `npm run --silent ffd -- <command> [options]` (runs with tsx, no build step).
 * Errors print one line on stderr and exit with status 2; nothing prints a stack trace. Every message is in the
 * language of `--lang` or the locale (lang.ts), from the catalogue (src/i18n/messages).
 */
import { bundleFileNames, exportFileName, exportFormat, FfdError, LATTICE_FILE_FORMATS, MESH_FORMATS, serializeScene, type FormatOption } from '../core';
import { t, type MessageKey } from '../i18n';
import { errorMessage } from '../i18n/errors';
import { latticeFileName } from '../i18n/lattice-file-names';
import { CliError, parseArgs, type FlagSpec } from './args';
import { BENCH_FLAGS, runBench } from './bench';
import { CHECK_FLAGS, runCheck } from './check';
import { EVAL_FLAGS, EVAL_FORMATS, gridFromArgs, runEval, type EvalFormat } from './eval';
import { EXPORT_FLAGS, runExport } from './export';
import { INVERSE_FLAGS, runInverse } from './inverse';
import { applyLanguage } from './lang';
import { IMPORT_FLAGS, runImport } from './lattice-files';
import { MAP_FLAGS, runMap } from './map';
import { SCENE_FLAGS, sceneFromArgs } from './scene-options';
import { runSensitivity, SENSITIVITY_FLAGS } from './sensitivity';

/** Format flags shown beside a format in the help. */
const HELP_FLAGS: Partial<Record<FormatOption, string>> = { decimal: '--decimal comma', title: '--title', label: '--label', name: '--name', terminal: '--terminal' };

/** The help's one-line description of each format `ffd eval` writes (the English ones are the format table's). */
const FORMAT_DESCRIPTIONS: Record<EvalFormat, MessageKey> = {
  csv: 'cli.format.csv',
  json: 'cli.format.json',
  text: 'cli.format.text',
  table: 'cli.format.table',
  latex: 'cli.format.latex',
  'latex-tabular': 'cli.format.latexTabular',
  'latex-booktabs': 'cli.format.latexBooktabs',
  pmatrix: 'cli.format.pmatrix',
  bmatrix: 'cli.format.bmatrix',
  matlab: 'cli.format.matlab',
  vts: 'cli.format.vts',
  vtk: 'cli.format.vtk',
  gnuplot: 'cli.format.gnuplot',
  tikz: 'cli.format.tikz',
  svg: 'cli.format.svg',
};

/** The wrapped text, each line indented by `indent` spaces, at most 118 columns. */
function wrap(text: string, indent: number): string {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    if (line && indent + line.length + 1 + word.length > 118) {
      lines.push(line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  lines.push(line);
  return lines.map((l) => ' '.repeat(indent) + l).join('\n');
}

/** One help line per format `ffd eval` writes (the format table), with the flags that apply to it. */
function formatLines(): string {
  return EVAL_FORMATS.map((id) => {
    const flags = exportFormat(id).options.flatMap((o) => HELP_FLAGS[o] ?? []);
    return `            ${id.padEnd(16)}${t(FORMAT_DESCRIPTIONS[id])}${flags.length ? ` (${flags.join(', ')})` : ''}`;
  }).join('\n');
}

/** `ffd help`, in the language in effect; each command's block is indented here (a message has no white space at its ends). */
function helpText(): string {
  const only2d = bundleFileNames(2).filter((n) => !bundleFileNames(3).includes(n));
  const latticeIds = LATTICE_FILE_FORMATS.map((f) => f.id);
  const sections = [
    t('cli.help.intro'),
    '  ' + t('cli.help.eval', { formats: formatLines(), script: exportFileName('figure', 'gnuplot'), data: exportFileName('figure', 'gnuplot-data') }),
    '  ' + t('cli.help.exportAll', { files: wrap(t('cli.help.bundleFiles', { files: bundleFileNames(2).join(', '), only2d: only2d.join(', ') }), 33) }),
    '  ' + t('cli.help.exportLattice', {
      ids: latticeIds.join('|'),
      formats: LATTICE_FILE_FORMATS.map((f) => `            ${f.id.padEnd(16)}${latticeFileName(f.id)}, ${f.dims.join('D/')}D`).join('\n'),
    }),
    '  ' + t('cli.help.import', { ids: LATTICE_FILE_FORMATS.filter((f) => f.read).map((f) => f.id).join('|') }),
    '  ' + t('cli.help.map', { meshFormats: MESH_FORMATS.join('|') }),
    '  ' + t('cli.help.rest'),
  ];
  return sections.join('\n') + '\n';
}

const COMMANDS: Record<string, Record<string, FlagSpec>> = {
  eval: { ...SCENE_FLAGS, ...EVAL_FLAGS },
  map: { ...SCENE_FLAGS, ...MAP_FLAGS },
  export: { ...SCENE_FLAGS, ...EXPORT_FLAGS },
  scene: { ...SCENE_FLAGS },
  bench: BENCH_FLAGS,
  import: IMPORT_FLAGS,
  inverse: { ...SCENE_FLAGS, ...INVERSE_FLAGS },
  check: { ...SCENE_FLAGS, ...CHECK_FLAGS },
  sensitivity: { ...SCENE_FLAGS, ...SENSITIVITY_FLAGS },
};

/**
 * Runs one command line; `env` gives the locale (LC_ALL, LC_MESSAGES, LANG) when it has no --lang. The exit status,
 * or a promise of it when the command runs on worker threads (`eval --threads`, `bench --threads`).
 */
export function main(argv: readonly string[], env: Readonly<Record<string, string | undefined>> = process.env): number | Promise<number> {
  const [command, ...rest] = applyLanguage(argv, env);
  if (command === undefined || command === 'help' || command === '--help' || command === '-h') {
    process.stdout.write(helpText());
    return command === undefined ? 2 : 0;
  }
  const specs = COMMANDS[command];
  if (!specs) throw new CliError(t('cli.main.unknownCommand', { command, commands: Object.keys(COMMANDS).join(', ') }));
  const args = parseArgs(rest, specs, command);
  if (args.positional.length > 0 && command !== 'export' && command !== 'import') throw new CliError(t('cli.main.unexpected', { argument: args.positional[0], command }));
  if (command === 'bench') {
    const running = runBench(args);
    if (running) return running.then(() => 0);
  } else if (command === 'import') runImport(args);
  else {
    const { lattice, name } = sceneFromArgs(args);
    if (command === 'eval') {
      const running = runEval(lattice, args);
      if (running) return running.then(() => 0);
    } else if (command === 'map') runMap(lattice, args);
    else if (command === 'export') runExport(lattice, args, gridFromArgs, name);
    else if (command === 'inverse') runInverse(lattice, args, name);
    else if (command === 'check') runCheck(lattice, args);
    else if (command === 'sensitivity') runSensitivity(lattice, args, name);
    else process.stdout.write(serializeScene(lattice, name));
  }
  return 0;
}

function run(): void {
  process.stdout.on('error', (e: NodeJS.ErrnoException) => {
    if (e.code === 'EPIPE') process.exit(0);
    throw e;
  });
  const fail = (e: unknown): void => {
    if (e instanceof CliError || e instanceof FfdError) {
      process.stderr.write(`ffd: ${errorMessage(e)}\n`);
      process.exitCode = 2;
    } else {
      process.stderr.write(`ffd: ${t('cli.main.internal', { message: (e as Error)?.message ?? String(e) })}\n`);
      if (process.env.FFD_DEBUG) process.stderr.write(`${(e as Error)?.stack ?? ''}\n`);
      process.exitCode = 70;
    }
  };
  try {
    const status = main(process.argv.slice(2));
    if (typeof status === 'number') process.exitCode = status;
    else status.then((code) => (process.exitCode = code), fail);
  } catch (e) {
    fail(e);
  }
}

const invokedDirectly = typeof process !== 'undefined' && /main\.[cm]?[jt]s$/.test(process.argv[1] ?? '');
if (invokedDirectly) run();
