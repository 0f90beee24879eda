/**
 * `ffd inverse`: direct manipulation (thesis FFD3, eq. 3.14, on any lattice): `--at U,V[,W] --by DX,DY[,DZ]`
 * pairs (in order), `--point X,Y[,Z] --to X2,Y2[,Z2]` pairs (a point of the current deformed domain, found by point
 * inversion), `--pin border|boundary|I,J[,K];…`, `--limit L` (spacing units), `--scale-to-limit`, `--no-fold` (only the
 * largest step proven injective, docs/mathematics.md#fold-free-direct-manipulation), `--strict`, and the
 * smooth-manipulation flags of inverse-options.ts (--energy, --symmetry, --continuity, --lock, --fix-barycentre,
 * --preserve-area / --preserve-volume).
 * Prints the resulting scene (JSON, with the name of the `--scene` file when it has one) on stdout and a report on
 * stderr.
 */
import {
  applyDirectManipulation,
  formatSignificant,
  invertPoint,
  parseDecimal,
  serializeScene,
  type Lattice,
  type ManipConstraint,
  type ManipOptions,
} from '../core';
import { CliError, flag, numberTuple, type FlagSpec, type ParsedArgs } from './args';
import { SMOOTH_FLAGS, smoothOptions, smoothReport } from './inverse-options';

export const INVERSE_FLAGS: Record<string, FlagSpec> = {
  at: { value: true, repeat: true },
  by: { value: true, repeat: true },
  point: { value: true, repeat: true },
  to: { value: true, repeat: true },
  pin: { value: true },
  limit: { value: true },
  'scale-to-limit': { value: false },
  'no-fold': { value: false },
  strict: { value: false },
  ...SMOOTH_FLAGS,
};

const fmt = (x: number) => (x === 0 ? '0' : Math.abs(x) >= 1e-3 && Math.abs(x) < 1e6 ? formatSignificant(x, 6) : x.toExponential(3));
const tuple = (v: ArrayLike<number>) => `(${Array.from(v, fmt).join(', ')})`;

function parsePin(lattice: Lattice, text: string): ManipOptions['pin'] {
  const t = text.trim();
  if (t === 'border' || t === 'boundary') return t;
  const dim = lattice.dim;
  const list: number[][] = [];
  for (const part of t.split(';')) {
    if (part.trim() === '') continue;
    const idx = numberTuple(part, `--pin index "${part}"`, dim, dim);
    idx.forEach((v, a) => {
      if (!Number.isInteger(v) || v < 0 || v >= lattice.size[a])
        throw new CliError(`--pin ${part}: index ${a + 1} must be an integer from 0 to ${lattice.size[a] - 1} (got ${v})`);
    });
    list.push(idx);
  }
  if (list.length === 0) throw new CliError(`--pin must be border, boundary or a list like ${dim === 2 ? '0,0;3,3' : '0,0,0;3,3,3'} (got "${text}")`);
  return list;
}

export function runInverse(lattice: Lattice, args: ParsedArgs, name?: string): void {
  const dim = lattice.dim;
  const ats = args.flags.get('at') ?? [];
  const bys = args.flags.get('by') ?? [];
  const points = args.flags.get('point') ?? [];
  const tos = args.flags.get('to') ?? [];
  if (ats.length !== bys.length)
    throw new CliError(`give one --by for each --at, in order (got ${ats.length} --at and ${bys.length} --by)`);
  if (points.length !== tos.length)
    throw new CliError(`give one --to for each --point, in order (got ${points.length} --point and ${tos.length} --to)`);
  if (ats.length + points.length === 0)
    throw new CliError('give at least one constraint: --at U,V --by DX,DY or --point X,Y --to X2,Y2');
  const coords = dim === 2 ? 'X,Y' : 'X,Y,Z';
  const constraints: ManipConstraint[] = [];
  const labels: string[] = [];
  ats.forEach((text, i) => {
    const at = numberTuple(text, `--at ${dim === 2 ? 'U,V' : 'U,V,W'}`, dim, dim);
    at.forEach((s) => {
      if (!(s >= 0 && s <= 1)) throw new CliError(`--at ${text}: parameters must lie in [0, 1] (got ${s})`);
    });
    const by = numberTuple(bys[i], `--by ${dim === 2 ? 'DX,DY' : 'DX,DY,DZ'}`, dim, dim);
    constraints.push({ at, by });
    labels.push(`--at ${tuple(at)} --by ${tuple(by)}`);
  });
  points.forEach((text, i) => {
    const x = numberTuple(text, `--point ${coords}`, dim, dim);
    const to = numberTuple(tos[i], `--to ${coords}`, dim, dim);
    const inv = invertPoint(lattice, x);
    if (!inv.converged)
      throw new CliError(
        `--point ${text}: ${inv.status === 'outside' ? 'is not in the deformed domain' : 'point inversion did not converge'} (closest point ${tuple(inv.point)} at distance ${fmt(inv.distance)}, parameters ${tuple(inv.params)})`,
      );
    constraints.push({ at: inv.params, to });
    labels.push(`--point ${tuple(x)} (parameters ${tuple(inv.params)}) --to ${tuple(to)}`);
  });
  const options: ManipOptions = {};
  const pinText = flag(args, 'pin');
  if (pinText !== undefined) options.pin = parsePin(lattice, pinText);
  const limitText = flag(args, 'limit');
  if (limitText !== undefined) {
    const L = parseDecimal(limitText);
    if (!(L > 0)) throw new CliError(`--limit must be a positive number of lattice spacings, e.g. 0.48 (got "${limitText}")`);
    options.limit = L;
  }
  const scaleToLimit = args.flags.has('scale-to-limit');
  if (scaleToLimit && options.limit === undefined) throw new CliError('--scale-to-limit needs --limit');
  if (scaleToLimit) options.onLimit = 'scale';
  if (args.flags.has('no-fold')) options.noFold = true;
  const strict = args.flags.has('strict');
  smoothOptions(lattice, args, options);

  const r = applyDirectManipulation(lattice, constraints, options);
  const lines: string[] = [];
  lines.push(`ffd inverse: ${r.constraints} constraint${r.constraints === 1 ? '' : 's'}, ${r.unknowns} free control points in reach (${r.pinned} pinned), rank ${r.rank}`);
  labels.forEach((l, c) => lines.push(`  [${c}] ${l}: residual ${fmt(r.residuals[c])}`));
  lines.push(...smoothReport(options, r, fmt));
  lines.push(`  residual ‖BΔP − ΔQ‖ = ${fmt(r.residual)}${r.exact ? ' (every constraint met)' : ''}`);
  const m = r.maxDisplacement;
  lines.push(
    `  max |ΔP| = ${fmt(m.value)} spacing${m.index >= 0 ? ` at control point [${m.multiIndex.join(',')}] (axis ${m.axis})` : ''}`,
  );
  const problems: string[] = [];
  if (r.limit) {
    const L = r.limit;
    if (L.status === 'within') lines.push(`  limit ${fmt(L.bound)}: holds`);
    else if (L.status === 'scaled')
      lines.push(`  limit ${fmt(L.bound)}: the min-norm solution exceeded it at ${L.violatingCount} control points; scaled by ${fmt(L.scale)} (the points move by ${fmt(L.scale)}·ΔQ)`);
    else {
      const who = L.violating.slice(0, 8).map((v) => `[${v.multiIndex.join(',')}] ${fmt(v.value)}`).join(', ');
      lines.push(`  limit ${fmt(L.bound)}: EXCEEDED at ${L.violatingCount} control points: ${who}${L.violatingCount > 8 ? ', …' : ''}`);
      problems.push(`the min-norm solution exceeds --limit ${fmt(L.bound)} (max ${fmt(L.max)} spacing)`);
    }
    for (const f of L.infeasible) {
      const msg = `constraint [${f.constraint}] needs ${fmt(f.needed)} spacing along ${f.axis}, but any displacement within the limit reaches only [${fmt(f.reachable[0])}, ${fmt(f.reachable[1])}]`;
      lines.push(`  infeasible: ${msg}`);
      problems.push(msg);
    }
  }
  const f = r.fold;
  if (f) {
    const test = f.test === 'displacement-bound' ? 'the displacement bound' : 'the certified Bernstein-form det J test';
    const pct = `${formatSignificant(100 * f.fraction, 4)} %`;
    if (f.status === 'full') lines.push(`  no-fold: the whole step (${pct}) is proven fold-free by ${test}: ${f.claim}`);
    else if (f.status === 'start-not-proven') {
      lines.push(`  no-fold: 0 % applied: ${f.claim}`);
      problems.push('the lattice before the step is not certified fold-free, so --no-fold applied nothing');
    } else {
      lines.push(`  no-fold: ${pct} of the step applied, proven fold-free by ${test} (${f.certifications} certificates)`);
      lines.push(`  no-fold: ${f.undecided ? 'UNDECIDED' : 'folded'} at ${formatSignificant(100 * f.stop!.fraction, 4)} %: ${f.stop!.claim}`);
      problems.push(`--no-fold stopped at ${pct} of the step (${f.undecided ? 'the certified test is undecided beyond it' : 'a larger step folds'})`);
    }
  }
  for (const c of r.conflicts) {
    const msg = `constraint${c.constraints.length > 1 ? 's' : ''} ${c.constraints.map((i) => `[${i}]`).join(', ')}: ${c.reason}`;
    lines.push(`  warning: ${msg}`);
    problems.push(msg);
  }
  if (!r.exact && r.conflicts.length === 0 && !(r.limit && r.limit.status === 'scaled') && !(f && f.fraction < 1))
    problems.push(`the constraints are not met (residual ${fmt(r.residual)})`);
  process.stderr.write(lines.join('\n') + '\n');
  if (strict && problems.length > 0) throw new CliError(`--strict: ${problems[0]}`);
  process.stdout.write(serializeScene(lattice, name));
}
