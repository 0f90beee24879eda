/**
 * The lattice files of other FFD tools on the command line (the registry src/core/io/lattice-files/index.ts):
 * - `ffd import FILE [--from ID] [--block K]`: prints the scene of one block (the format from the extension unless
 *   --from names it; several blocks are listed on stderr, --block chooses one by its 1-based number or its name);
 * - `ffd export lattice --format ID [--deformed] [--out FILE [--force]] [--into MESH]`: the scene's lattice in
 *   that format, on stdout or in FILE (the rules of files.ts: no link followed, an existing file only with --force).
 * Files are read with the limits of input.ts before a byte is parsed.
 */
import {
  LATTICE_FILE_FORMATS,
  latticeFileFormat,
  latticeFileIds,
  latticeFormatForFile,
  MAX_INPUT_BYTES,
  MAX_MESH_FILE_CHARS,
  serializeScene,
  type LatticeBlock,
  type Lattice,
} from '../core';
import { t } from '../i18n';
import { latticeFileName } from '../i18n/lattice-file-names';
import { CliError, flag, type FlagSpec, type ParsedArgs } from './args';
import { writeOutputFile } from './files';
import { readInputText } from './input';

export const IMPORT_FLAGS: Record<string, FlagSpec> = { from: { value: true }, block: { value: true } };

const readable = () => LATTICE_FILE_FORMATS.filter((f) => f.read);

function describeBlock(b: LatticeBlock, n: number): string {
  const l = b.lattice;
  return `  ${t('cli.import.block', { number: n, name: b.name || t('cli.import.unnamed'), dim: l.dim, size: l.size.join('×'), basis: l.basis, degree: l.degree.join(',') })}`;
}

/** The block --block names: a 1-based number or a block's name; the first when absent. */
function chooseBlock(blocks: LatticeBlock[], file: string, k: string | undefined): LatticeBlock {
  if (k === undefined) return blocks[0];
  const names = blocks.map((b) => b.name).filter((n) => n !== '');
  const choices = names.length ? t('cli.import.choicesNamed', { count: blocks.length, names: names.join(', ') }) : t('cli.import.choices', { count: blocks.length });
  if (/^\d+$/.test(k.trim())) {
    const n = Number(k);
    if (n < 1 || n > blocks.length)
      throw new CliError(t('cli.import.outOfRange', { value: k, file, blocks: t('cli.import.blocks', { count: blocks.length }), choices }));
    return blocks[n - 1];
  }
  const b = blocks.find((x) => x.name === k);
  if (!b) throw new CliError(t('cli.import.noSuchBlock', { value: k, file, choices }));
  return b;
}

/** `ffd import FILE`: prints the scene JSON of the chosen block. */
export function runImport(args: ParsedArgs): void {
  const [file, extra] = args.positional;
  if (file === undefined) throw new CliError(t('cli.import.needsFile', { extensions: readable().map((f) => f.extensions.join('|')).join(', ') }));
  if (extra !== undefined) throw new CliError(t('cli.main.unexpected', { argument: extra, command: 'import' }));
  const from = flag(args, 'from');
  const ids = readable().map((f) => f.id);
  if (from !== undefined && !ids.includes(from as never)) throw new CliError(t('cli.args.choice', { flag: '--from', allowed: ids.join(', '), value: from }));
  const format = from !== undefined ? latticeFileFormat(from) : latticeFormatForFile(file);
  if (!format?.read)
    throw new CliError(t('cli.import.unknownFormat', { file, ids: ids.join('|') }));
  const text = readInputText(file, latticeFileName(format.id), { bytes: MAX_INPUT_BYTES, name: 'MAX_INPUT_BYTES' });
  const blocks = format.read(text, file);
  if (blocks.length > 1) {
    process.stderr.write(`${t('cli.import.holds', { file, blocks: t('cli.import.blocks', { count: blocks.length }) })}\n${blocks.map((b, i) => describeBlock(b, i + 1)).join('\n')}\n`);
    if (flag(args, 'block') === undefined) process.stderr.write(`${t('cli.import.printingFirst')}\n`);
  }
  const block = chooseBlock(blocks, file, flag(args, 'block'));
  process.stdout.write(serializeScene(block.lattice, block.name === '' ? undefined : block.name));
}

/** `ffd export lattice --format ID`: the lattice in a lattice file format; `name` is the scene's name. */
export function runLatticeExport(lattice: Lattice, args: ParsedArgs, name: string | undefined): void {
  const id = flag(args, 'format');
  const ids = latticeFileIds();
  if (id === undefined) throw new CliError(t('cli.lattice.needsFormat', { ids: ids.join('|') }));
  if (!ids.includes(id as never)) throw new CliError(t('cli.lattice.badFormat', { ids: ids.join(', '), value: id }));
  const format = latticeFileFormat(id);
  if (!format.dims.includes(lattice.dim))
    throw new CliError(t('cli.lattice.dims', { format: id, dims: format.dims.map((d) => `${d}D`).reduce((a, b) => t('cli.lattice.and', { first: a, second: b })), dim: lattice.dim }));
  const intoPath = flag(args, 'into');
  if (intoPath !== undefined && id !== 'su2') throw new CliError(t('cli.export.appliesTo', { flag: '--into', to: '--format su2' }));
  const into = intoPath === undefined ? undefined : readInputText(intoPath, t('cli.input.su2Mesh'), { bytes: MAX_MESH_FILE_CHARS, name: 'MAX_MESH_FILE_CHARS' });
  const text = format.write(lattice, { deformed: args.flags.has('deformed'), name: flag(args, 'name') ?? name, into });
  const out = flag(args, 'out');
  if (out === undefined) {
    if (args.flags.has('force')) throw new CliError(t('cli.forceWithOut'));
    process.stdout.write(text);
  } else writeOutputFile(out, text, args.flags.has('force'));
}
