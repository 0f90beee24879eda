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
  if (why !== null) throw new CliError(`${what} must be a finite number (got "${text}": it ${why})`);
  return parseDecimal(text);
}

function parseEnergy(text: string): ManipOptions['energy'] {
  const [kind, lam, ...rest] = text.split(':');
  if (!ENERGY_KINDS.includes(kind as EnergyKind) || rest.length > 0)
    throw new CliError(`--energy must be ${ENERGY_KINDS.join('|')}, with membrane and bending optionally :λ (e.g. bending:0.01; got "${text}")`);
  if (lam === undefined) return { kind: kind as EnergyKind };
  if (kind === 'norm') throw new CliError(`--energy norm takes no λ (it is W = I; got "${text}")`);
  const l = decimal(lam, `--energy ${kind}:λ`);
  if (!(l >= 0)) throw new CliError(`--energy ${kind}:λ must be ≥ 0 (got "${lam}")`);
  return { kind: kind as EnergyKind, lambda: l };
}

function parseSymmetry(lattice: Lattice, text: string): ManipOptions['symmetry'] {
  const dim = lattice.dim;
  const slash = text.indexOf('/');
  if (slash >= 0) {
    // An oblique plane (2D: a line) by a point on it and its normal.
    const point = numberTuple(text.slice(0, slash), '--symmetry POINT/NORMAL: the point', dim, dim);
    const normal = numberTuple(text.slice(slash + 1), '--symmetry POINT/NORMAL: the normal', dim, dim);
    if (normal.every((x) => x === 0)) throw new CliError(`--symmetry POINT/NORMAL: the normal must not be zero (got "${text}")`);
    return { point, normal };
  }
  const m = /^([xyz])(?:=(.+))?$/.exec(text.trim());
  const axes = 'xyz'.slice(0, dim);
  if (!m || !axes.includes(m[1]))
    throw new CliError(
      `--symmetry must be ${axes.split('').join('|')}[=C], the mirror plane axis = C (default: through the frame centre), or POINT/NORMAL (e.g. ${dim === 2 ? '2,2/1,1' : '2,2,2/1,1,0'}) (got "${text}")`,
    );
  return { axis: m[1] as 'x' | 'y' | 'z', ...(m[2] === undefined ? {} : { at: decimal(m[2], `--symmetry ${m[1]}=C`) }) };
}

function parseContinuity(lattice: Lattice, text: string): ContinuitySpec {
  const order = (v: string, what: string): 0 | 1 | 2 => {
    if (v !== '0' && v !== '1' && v !== '2') throw new CliError(`${what} must be 0, 1 or 2 (C⁰, C¹ or C² continuity; got "${v}")`);
    return Number(v) as 0 | 1 | 2;
  };
  const t = text.trim();
  if (!t.includes('=')) return order(t, '--continuity');
  const sides = SIDES.slice(0, 2 * lattice.dim);
  const spec: Partial<Record<Side, 0 | 1 | 2>> = {};
  for (const part of t.split(',')) {
    const [side, v] = part.split('=').map((s) => s.trim());
    if (!sides.includes(side as Side) || v === undefined)
      throw new CliError(`--continuity must be 0|1|2 or per side like ${sides[0]}=1,${sides[1]}=0 with sides ${sides.join(', ')} (got "${part}")`);
    spec[side as Side] = order(v, `--continuity ${side}`);
  }
  return spec;
}

function parseLocks(lattice: Lattice, texts: readonly string[]): LockSpec {
  const dim = lattice.dim;
  const axes = (t: string, what: string) => {
    const a = t.split(',').map((s) => s.trim()).join('');
    if (!/^[xyz]+$/.test(a) || new Set(a).size !== a.length || [...a].some((c) => 'xyz'.indexOf(c) >= dim))
      throw new CliError(`${what} must list the axes a control point may move along, ${'xyz'.slice(0, dim).split('').join('|')}[,…] (got "${t}")`);
    return a;
  };
  let global: string | undefined;
  const points: PointLock[] = [];
  for (const t of texts) {
    const eq = t.indexOf('=');
    if (eq < 0) {
      if (global !== undefined) throw new CliError(`--lock: give the global axes once (got "${global}" and "${t}")`);
      global = axes(t, '--lock');
      continue;
    }
    const idx = numberTuple(t.slice(0, eq), `--lock ${dim === 2 ? 'I,J' : 'I,J,K'}=AXES index`, dim, dim);
    idx.forEach((v, a) => {
      if (!Number.isInteger(v) || v < 0 || v >= lattice.size[a])
        throw new CliError(`--lock ${t}: index ${a + 1} must be an integer from 0 to ${lattice.size[a] - 1} (got ${v})`);
    });
    points.push({ point: idx, axes: axes(t.slice(eq + 1), `--lock ${t.slice(0, eq)}=AXES`) });
  }
  return points.length === 0 ? global! : { ...(global === undefined ? {} : { axes: global }), points };
}

function readPoints(lattice: Lattice, path: string, what: string): Float64Array {
  return parsePointsCsv(readInputText(path, what, { bytes: MAX_POINTS_FILE_BYTES, name: 'MAX_POINTS_FILE_BYTES' }), lattice.dim, path === '-' ? 'standard input' : path);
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
  if (bary !== undefined) options.fixBarycentre = readPoints(lattice, bary, 'barycentre points file');
  const area = flag(args, 'preserve-area');
  if (area !== undefined) {
    if (lattice.dim !== 2) throw new CliError('--preserve-area needs a 2D lattice (in 3D: --preserve-volume FILE.obj|FILE.stl)');
    options.preserveArea = readPoints(lattice, area, 'polygon file');
  }
  const vol = flag(args, 'preserve-volume');
  if (vol !== undefined) {
    if (lattice.dim !== 3) throw new CliError('--preserve-volume needs a 3D lattice (in 2D: --preserve-area FILE.csv)');
    options.preserveVolume = readMesh(vol, '--preserve-volume');
  }
}

/** The report lines: which energy, symmetry, continuity and locks were used; the extra rows and the measure. */
export function smoothReport(options: ManipOptions, r: ManipResult, fmt: (x: number) => string): string[] {
  const lines: string[] = [];
  const e = r.energy;
  lines.push(`  energy ${e.kind}${e.kind === 'norm' ? ' (min ‖ΔP‖₂)' : ` (λ = ${fmt(e.lambda)})`}, ${r.reducedUnknowns} reduced unknowns`);
  const s = options.symmetry;
  if (s) lines.push(`  symmetry: ${'axis' in s ? `mirror ${s.axis} = ${s.at ?? 'frame centre'}` : `mirror plane through (${Array.from(s.point).join(', ')}) with normal (${Array.from(s.normal).join(', ')})`}`);
  const c = options.continuity;
  if (c !== undefined)
    lines.push(`  continuity: ${typeof c === 'number' ? `C${c} on every side` : Object.entries(c).map(([k, v]) => `${k} C${v}`).join(', ')}`);
  if (options.lock !== undefined) lines.push(`  locks: ${describeLock(options.lock)}`);
  for (const l of r.linear) lines.push(`  ${l.label} kept: residual ${fmt(l.residual)}`);
  const m = r.measure;
  if (m) lines.push(`  ${m.kind} ${fmt(m.before)} → ${fmt(m.after)}: changed by ${fmt(m.change)} (${fmt(100 * m.relative)} %, exact after the step; the constraint is linearised)`);
  return lines;
}
