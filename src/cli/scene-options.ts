/**
 * The scene options every command takes: `--scene FILE.json`, or `--size 4x4[x4] --degree 3[,3[,3]] --basis …
 * --knots … --placement …`, plus `--move I,J[,K]=DX,DY[,DZ]` and `--weight I,J[,K]=W` (repeatable) on top.
 * Default: the thesis's 4×4 cubic lattice on the integer grid.
 */
import {
  BASIS_KINDS,
  controlIndex,
  createLattice,
  MAX_INPUT_BYTES,
  parseScene,
  PLACEMENTS,
  type Lattice,
  type LatticeOptions,
  type Scene,
  validateWeights,
} from '../core';
import { t } from '../i18n';
import { choice, CliError, flag, numberTuple, sizeList, type FlagSpec, type ParsedArgs } from './args';
import { readInputText } from './input';

export const SCENE_FLAGS: Record<string, FlagSpec> = {
  scene: { value: true },
  size: { value: true },
  degree: { value: true },
  basis: { value: true },
  knots: { value: true },
  placement: { value: true },
  move: { value: true, repeat: true },
  weight: { value: true, repeat: true },
};

/**
 * The scene the options describe: the lattice of `--scene FILE` (with the file's name, when it has one) or of the
 * lattice options, with the `--move` and `--weight` edits applied.
 */
export function sceneFromArgs(args: ParsedArgs): Scene {
  const scenePath = flag(args, 'scene');
  let scene: Scene;
  if (scenePath !== undefined) {
    for (const name of ['size', 'degree', 'basis', 'knots', 'placement'])
      if (flag(args, name) !== undefined)
        throw new CliError(t('cli.scene.withScene', { flag: `--${name}` }));
    scene = parseScene(readInputText(scenePath, t('cli.input.scene'), { bytes: MAX_INPUT_BYTES, name: 'MAX_INPUT_BYTES' }));
  } else {
    const sizeText = flag(args, 'size') ?? '4x4';
    const size = sizeList(sizeText, 'size', 2, 3);
    const options: LatticeOptions = { dim: size.length as 2 | 3, size };
    const degreeText = flag(args, 'degree');
    if (degreeText !== undefined) {
      const d = numberTuple(degreeText, '--degree', 1, size.length);
      options.degree = d.length === 1 ? d[0] : d;
    }
    options.basis = choice(args, 'basis', BASIS_KINDS, 'bspline');
    options.knots = choice(args, 'knots', ['clamped', 'uniform'] as const, 'clamped');
    options.placement = choice(args, 'placement', PLACEMENTS, 'grid');
    scene = { lattice: createLattice(options) };
  }
  applyEdits(scene.lattice, args);
  return scene;
}

function parseAssignment(text: string, flagName: string, dim: number, valueCount: number, example: string): { index: number[]; value: number[] } {
  const eq = text.indexOf('=');
  if (eq < 0) throw new CliError(t('cli.scene.assignment', { flag: `--${flagName}`, example, value: text }));
  const index = numberTuple(text.slice(0, eq), t('cli.what.index', { flag: `--${flagName}` }), dim, dim);
  const value = numberTuple(text.slice(eq + 1), t('cli.what.value', { flag: `--${flagName}` }), valueCount, valueCount);
  return { index, value };
}

function applyEdits(lattice: Lattice, args: ParsedArgs): void {
  const dim = lattice.dim;
  const checkIndex = (index: number[], flagName: string, text: string) => {
    index.forEach((v, a) => {
      if (!Number.isInteger(v) || v < 0 || v >= lattice.size[a])
        throw new CliError(t('cli.index', { flag: `--${flagName} ${text}`, axis: a + 1, max: lattice.size[a] - 1, value: String(v) }));
    });
  };
  for (const text of args.flags.get('move') ?? []) {
    const ex = dim === 2 ? 'I,J=DX,DY' : 'I,J,K=DX,DY,DZ';
    const { index, value } = parseAssignment(text, 'move', dim, dim, ex);
    checkIndex(index, 'move', text);
    const o = controlIndex(lattice, index[0], index[1], index[2] ?? 0) * dim;
    for (let c = 0; c < dim; c++) lattice.displacements[o + c] += value[c];
  }
  for (const text of args.flags.get('weight') ?? []) {
    if (!lattice.weights) throw new CliError(t('cli.scene.weightNurbs', { basis: lattice.basis }));
    const { index, value } = parseAssignment(text, 'weight', dim, 1, dim === 2 ? 'I,J=W' : 'I,J,K=W');
    checkIndex(index, 'weight', text);
    if (!(value[0] > 0)) throw new CliError(t('cli.scene.weightPositive', { flag: `--weight ${text}`, value: String(value[0]) }));
    lattice.weights[controlIndex(lattice, index[0], index[1], index[2] ?? 0)] = value[0];
  }
  if (lattice.weights && args.flags.has('weight')) validateWeights(lattice.weights);
}
