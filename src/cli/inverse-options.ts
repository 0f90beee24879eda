/**
 * The smooth-manipulation flags of `ffd inverse` (docs/mathematics.md#smooth-direct-manipulation): --energy,
 * --symmetry, --continuity, --lock, --fix-barycentre, --preserve-area / --preserve-volume → ManipOptions, and the
 * report lines that say which were used.
 */
import {
  describeLock,
  ENERGY_KINDS,
  MAX_POINTS_FILE_BYTES,
  parseDecimal,
  decimalProblem,
  SIDES,
  type ContinuitySpec,
  type EnergyKind,
  type Lattice,
  type LockSpec,
  type ManipOptions,
  type ManipResult,
  type PointLock,
  type Side,
} from '../core';
import { language, localiseNumberText, point, t } from '../i18n';
import { phraseText, translateRule } from '../i18n/errors';
import { CliError, flag, numberTuple, type FlagSpec, type ParsedArgs } from './args';
import { readInputText } from './input';
import { parsePointsCsv, readMesh } from './map';

export const SMOOTH_FLAGS: Record<string, FlagSpec> = {
  energy: { value: true },
  symmetry: { value: true },
  continuity: { value: true },
  lock: { value: true, repeat: true },
  'fix-barycentre': { value: true },
  'preserve-area': { value: true },
  'preserve-volume': { value: true },
};

function decimal(text: string, what: string): number {
  const why = decimalProblem(text);
  if (why !== null) throw new CliError(t('cli.smooth.finite', { what, value: text, why: translateRule(why) }));
  return parseDecimal(text);
}

function parseEnergy(text: string): ManipOptions['energy'] {
  const [kind, lam, ...rest] = text.split(':');
  if (!ENERGY_KINDS.includes(kind as EnergyKind) || rest.length > 0)
    throw new CliError(t('cli.smooth.energy', { kinds: ENERGY_KINDS.join('|'), value: text }));
  if (lam === undefined) return { kind: kind as EnergyKind };
  if (kind === 'norm') throw new CliError(t('cli.smooth.energyNorm', { value: text }));
  const l = decimal(lam, `--energy ${kind}:λ`);
  if (!(l >= 0)) throw new CliError(t('cli.smooth.lambda', { flag: `--energy ${kind}:λ`, value: lam }));
  return { kind: kind as EnergyKind, lambda: l };
}

function parseSymmetry(lattice: Lattice, text: string): ManipOptions['symmetry'] {
  const dim = lattice.dim;
  const slash = text.indexOf('/');
  if (slash >= 0) {
    // An oblique plane (2D: a line) by a point on it and its normal.
    const point = numberTuple(text.slice(0, slash), t('cli.smooth.symmetryPoint'), dim, dim);
    const normal = numberTuple(text.slice(slash + 1), t('cli.smooth.symmetryNormal'), dim, dim);
    if (normal.every((x) => x === 0)) throw new CliError(t('cli.smooth.zeroNormal', { value: text }));
    return { point, normal };
  }
  const m = /^([xyz])(?:=(.+))?$/.exec(text.trim());
  const axes = 'xyz'.slice(0, dim);
  if (!m || !axes.includes(m[1]))
    throw new CliError(t('cli.smooth.symmetry', { axes: axes.split('').join('|'), example: dim === 2 ? '2,2/1,1' : '2,2,2/1,1,0', value: text }));
  return { axis: m[1] as 'x' | 'y' | 'z', ...(m[2] === undefined ? {} : { at: decimal(m[2], `--symmetry ${m[1]}=C`) }) };
}

function parseContinuity(lattice: Lattice, text: string): ContinuitySpec {
  const order = (v: string, what: string): 0 | 1 | 2 => {
    if (v !== '0' && v !== '1' && v !== '2') throw new CliError(t('cli.smooth.order', { what, value: v }));
    return Number(v) as 0 | 1 | 2;
  };
  const trimmed = text.trim();
  if (!trimmed.includes('=')) return order(trimmed, '--continuity');
  const sides = SIDES.slice(0, 2 * lattice.dim);
  const spec: Partial<Record<Side, 0 | 1 | 2>> = {};
  for (const part of trimmed.split(',')) {
    const [side, v] = part.split('=').map((s) => s.trim());
    if (!sides.includes(side as Side) || v === undefined)
      throw new CliError(t('cli.smooth.continuity', { example: `${sides[0]}=1,${sides[1]}=0`, sides: sides.join(', '), value: part }));
    spec[side as Side] = order(v, `--continuity ${side}`);
  }
  return spec;
}

function parseLocks(lattice: Lattice, texts: readonly string[]): LockSpec {
  const dim = lattice.dim;
  const axes = (list: string, what: string) => {
    const a = list.split(',').map((s) => s.trim()).join('');
    if (!/^[xyz]+$/.test(a) || new Set(a).size !== a.length || [...a].some((c) => 'xyz'.indexOf(c) >= dim))
      throw new CliError(t('cli.smooth.lockAxes', { what, axes: 'xyz'.slice(0, dim).split('').join('|'), value: list }));
    return a;
  };
  let global: string | undefined;
  const points: PointLock[] = [];
  for (const entry of texts) {
    const eq = entry.indexOf('=');
    if (eq < 0) {
      if (global !== undefined) throw new CliError(t('cli.smooth.lockTwice', { first: global, second: entry }));
      global = axes(entry, '--lock');
      continue;
    }
    const idx = numberTuple(entry.slice(0, eq), t('cli.what.index', { flag: `--lock ${dim === 2 ? 'I,J' : 'I,J,K'}=AXES` }), dim, dim);
    idx.forEach((v, a) => {
      if (!Number.isInteger(v) || v < 0 || v >= lattice.size[a])
        throw new CliError(t('cli.index', { flag: `--lock ${entry}`, axis: a + 1, max: lattice.size[a] - 1, value: String(v) }));
    });
    points.push({ point: idx, axes: axes(entry.slice(eq + 1), `--lock ${entry.slice(0, eq)}=AXES`) });
  }
  return points.length === 0 ? global! : { ...(global === undefined ? {} : { axes: global }), points };
}

function readPoints(lattice: Lattice, path: string, what: string): Float64Array {
  return parsePointsCsv(readInputText(path, what, { bytes: MAX_POINTS_FILE_BYTES, name: 'MAX_POINTS_FILE_BYTES' }), lattice.dim, path === '-' ? t('cli.input.stdin') : path);
}

/** Adds the smooth-manipulation options given on the command line to `options`. */
export function smoothOptions(lattice: Lattice, args: ParsedArgs, options: ManipOptions): void {
  const energy = flag(args, 'energy');
  if (energy !== undefined) options.energy = parseEnergy(energy);
  const sym = flag(args, 'symmetry');
  if (sym !== undefined) options.symmetry = parseSymmetry(lattice, sym);
  const cont = flag(args, 'continuity');
  if (cont !== undefined) options.continuity = parseContinuity(lattice, cont);
  const locks = args.flags.get('lock');
  if (locks) options.lock = parseLocks(lattice, locks);
  const bary = flag(args, 'fix-barycentre');
  if (bary !== undefined) options.fixBarycentre = readPoints(lattice, bary, t('cli.input.barycentre'));
  const area = flag(args, 'preserve-area');
  if (area !== undefined) {
    if (lattice.dim !== 2) throw new CliError(t('cli.smooth.area3d'));
    options.preserveArea = readPoints(lattice, area, t('cli.input.polygon'));
  }
  const vol = flag(args, 'preserve-volume');
  if (vol !== undefined) {
    if (lattice.dim !== 3) throw new CliError(t('cli.smooth.volume2d'));
    options.preserveVolume = readMesh(vol, '--preserve-volume');
  }
}

/** A linear row's report label ('barycentre x', 'area', 'volume') in the language in effect. */
function linearLabel(label: string): string {
  if (label === 'area') return t('cli.smooth.area');
  if (label === 'volume') return t('cli.smooth.volume');
  const axis = /^barycentre ([xyz])$/.exec(label);
  return axis ? t('cli.smooth.barycentre', { axis: axis[1] }) : label;
}

/** The report lines: which energy, symmetry, continuity and locks were used; the extra rows and the measure. */
export function smoothReport(options: ManipOptions, r: ManipResult, fmt: (x: number) => string): string[] {
  const lines: string[] = [];
  const e = r.energy;
  const reduced = t('cli.smooth.reduced', { count: r.reducedUnknowns });
  lines.push(`  ${e.kind === 'norm' ? t('cli.smooth.energyNormLine', { reduced }) : t('cli.smooth.energyLine', { kind: e.kind, lambda: fmt(e.lambda), reduced })}`);
  const s = options.symmetry;
  if (s) {
    const coords = (v: ArrayLike<number>) => point(Array.from(v, String));
    const plane =
      'axis' in s
        ? t('cli.smooth.mirrorAxis', { axis: s.axis, at: s.at === undefined ? t('cli.smooth.frameCentre') : localiseNumberText(String(s.at), language()) })
        : t('cli.smooth.mirrorPlane', { point: coords(s.point), normal: coords(s.normal) });
    lines.push(`  ${t('cli.smooth.symmetryLine', { plane })}`);
  }
  const c = options.continuity;
  if (c !== undefined)
    lines.push(`  ${t('cli.smooth.continuityLine', { sides: typeof c === 'number' ? t('cli.smooth.everySide', { order: `C${c}` }) : Object.entries(c).map(([k, v]) => `${k} C${v}`).join(', ') })}`);
  if (options.lock !== undefined) lines.push(`  ${t('cli.smooth.locks', { locks: describeLock(options.lock).split('; ').map(phraseText).join('; ') })}`);
  for (const l of r.linear) lines.push(`  ${t('cli.smooth.kept', { label: linearLabel(l.label), residual: fmt(l.residual) })}`);
  const m = r.measure;
  if (m)
    lines.push(`  ${t('cli.smooth.measure', { kind: t(m.kind === 'area' ? 'cli.smooth.area' : 'cli.smooth.volume'), before: fmt(m.before), after: fmt(m.after), change: fmt(m.change), percent: fmt(100 * m.relative) })}`);
  return lines;
}
