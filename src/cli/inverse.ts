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
import { indexText, language, listSeparator, localiseNumberText, point, t } from '../i18n';
import { phraseText } from '../i18n/errors';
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

/** A number of the report, 6 significant digits (exponent form outside [1e-3, 1e6)), in the language's notation. */
const plain = (x: number) => (x === 0 ? '0' : Math.abs(x) >= 1e-3 && Math.abs(x) < 1e6 ? formatSignificant(x, 6) : x.toExponential(3));
const fmt = (x: number) => localiseNumberText(plain(x), language());
const tuple = (v: ArrayLike<number>) => point(Array.from(v, plain));

function parsePin(lattice: Lattice, text: string): ManipOptions['pin'] {
  const trimmed = text.trim();
  if (trimmed === 'border' || trimmed === 'boundary') return trimmed;
  const dim = lattice.dim;
  const list: number[][] = [];
  for (const part of trimmed.split(';')) {
    if (part.trim() === '') continue;
    const idx = numberTuple(part, t('cli.inverse.pinIndex', { part }), dim, dim);
    idx.forEach((v, a) => {
      if (!Number.isInteger(v) || v < 0 || v >= lattice.size[a])
        throw new CliError(t('cli.index', { flag: `--pin ${part}`, axis: a + 1, max: lattice.size[a] - 1, value: String(v) }));
    });
    list.push(idx);
  }
  if (list.length === 0) throw new CliError(t('cli.inverse.pin', { example: dim === 2 ? '0,0;3,3' : '0,0,0;3,3,3', value: text }));
  return list;
}

export function runInverse(lattice: Lattice, args: ParsedArgs, name?: string): void {
  const dim = lattice.dim;
  const ats = args.flags.get('at') ?? [];
  const bys = args.flags.get('by') ?? [];
  const points = args.flags.get('point') ?? [];
  const tos = args.flags.get('to') ?? [];
  if (ats.length !== bys.length)
    throw new CliError(t('cli.inverse.pairs', { first: '--at', second: '--by', firstCount: String(ats.length), secondCount: String(bys.length) }));
  if (points.length !== tos.length)
    throw new CliError(t('cli.inverse.pairs', { first: '--point', second: '--to', firstCount: String(points.length), secondCount: String(tos.length) }));
  if (ats.length + points.length === 0)
    throw new CliError(t('cli.inverse.none'));
  const coords = dim === 2 ? 'X,Y' : 'X,Y,Z';
  const constraints: ManipConstraint[] = [];
  const labels: string[] = [];
  ats.forEach((text, i) => {
    const at = numberTuple(text, `--at ${dim === 2 ? 'U,V' : 'U,V,W'}`, dim, dim);
    at.forEach((s) => {
      if (!(s >= 0 && s <= 1)) throw new CliError(t('cli.inverse.atRange', { flag: `--at ${text}`, value: String(s) }));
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
        t(inv.status === 'outside' ? 'cli.inverse.outside' : 'cli.inverse.notConverged', { flag: `--point ${text}`, closest: tuple(inv.point), distance: fmt(inv.distance), params: tuple(inv.params) }),
      );
    constraints.push({ at: inv.params, to });
    labels.push(t('cli.inverse.pointLabel', { point: tuple(x), params: tuple(inv.params), to: tuple(to) }));
  });
  const options: ManipOptions = {};
  const pinText = flag(args, 'pin');
  if (pinText !== undefined) options.pin = parsePin(lattice, pinText);
  const limitText = flag(args, 'limit');
  if (limitText !== undefined) {
    const L = parseDecimal(limitText);
    if (!(L > 0)) throw new CliError(t('cli.inverse.limit', { value: limitText }));
    options.limit = L;
  }
  const scaleToLimit = args.flags.has('scale-to-limit');
  if (scaleToLimit && options.limit === undefined) throw new CliError(t('cli.inverse.scaleNeedsLimit'));
  if (scaleToLimit) options.onLimit = 'scale';
  if (args.flags.has('no-fold')) options.noFold = true;
  const strict = args.flags.has('strict');
  smoothOptions(lattice, args, options);

  const r = applyDirectManipulation(lattice, constraints, options);
  const lines: string[] = [];
  lines.push(
    t('cli.inverse.summary', { constraints: t('cli.inverse.constraints', { count: r.constraints }), free: t('cli.inverse.free', { count: r.unknowns }), pinned: r.pinned, rank: r.rank }),
  );
  labels.forEach((l, c) => lines.push(`  ${t('cli.inverse.constraintResidual', { index: c, label: l, residual: fmt(r.residuals[c]) })}`));
  lines.push(...smoothReport(options, r, fmt));
  lines.push(`  ${t(r.exact ? 'cli.inverse.residualExact' : 'cli.inverse.residual', { residual: fmt(r.residual) })}`);
  const m = r.maxDisplacement;
  const max = fmt(m.value);
  lines.push(`  ${m.index >= 0 ? t('cli.inverse.maxAt', { max, index: indexText(m.multiIndex), axis: m.axis }) : t('cli.inverse.max', { max })}`);
  const problems: string[] = [];
  if (r.limit) {
    const L = r.limit;
    const bound = fmt(L.bound);
    if (L.status === 'within') lines.push(`  ${t('cli.inverse.limitHolds', { bound })}`);
    else if (L.status === 'scaled') lines.push(`  ${t('cli.inverse.limitScaled', { bound, count: L.violatingCount, scale: fmt(L.scale) })}`);
    else {
      const who = L.violating.slice(0, 8).map((v) => `[${indexText(v.multiIndex)}] ${fmt(v.value)}`).join(listSeparator());
      lines.push(`  ${t('cli.inverse.limitExceeded', { bound, count: L.violatingCount, points: `${who}${L.violatingCount > 8 ? `${listSeparator()}…` : ''}` })}`);
      problems.push(t('cli.inverse.problemLimit', { bound, max: fmt(L.max) }));
    }
    for (const f of L.infeasible) {
      const msg = t('cli.inverse.infeasible', { index: f.constraint, needed: fmt(f.needed), axis: f.axis, low: fmt(f.reachable[0]), high: fmt(f.reachable[1]) });
      lines.push(`  ${t('cli.inverse.infeasibleLine', { message: msg })}`);
      problems.push(msg);
    }
  }
  const f = r.fold;
  if (f) {
    const test = t(f.test === 'displacement-bound' ? 'cli.inverse.testBound' : 'cli.inverse.testCertified');
    const pct = localiseNumberText(formatSignificant(100 * f.fraction, 4), language());
    if (f.status === 'full') lines.push(`  ${t('cli.inverse.foldFull', { percent: pct, test, claim: phraseText(f.claim) })}`);
    else if (f.status === 'start-not-proven') {
      lines.push(`  ${t('cli.inverse.foldNone', { claim: phraseText(f.claim) })}`);
      problems.push(t('cli.inverse.problemStart'));
    } else {
      const stop = localiseNumberText(formatSignificant(100 * f.stop!.fraction, 4), language());
      lines.push(`  ${t('cli.inverse.foldPart', { percent: pct, test, count: f.certifications })}`);
      lines.push(`  ${t(f.undecided ? 'cli.inverse.foldUndecided' : 'cli.inverse.foldFolded', { percent: stop, claim: phraseText(f.stop!.claim) })}`);
      problems.push(t(f.undecided ? 'cli.inverse.problemUndecided' : 'cli.inverse.problemFolds', { percent: pct }));
    }
  }
  for (const c of r.conflicts) {
    const msg = t('cli.inverse.conflict', { count: c.constraints.length, indices: c.constraints.map((i) => `[${i}]`).join(', '), reason: phraseText(c.reason) });
    lines.push(`  ${t('cli.inverse.warning', { message: msg })}`);
    problems.push(msg);
  }
  if (!r.exact && r.conflicts.length === 0 && !(r.limit && r.limit.status === 'scaled') && !(f && f.fraction < 1))
    problems.push(t('cli.inverse.problemUnmet', { residual: fmt(r.residual) }));
  process.stderr.write(lines.join('\n') + '\n');
  if (strict && problems.length > 0) throw new CliError(`--strict: ${problems[0]}`);
  process.stdout.write(serializeScene(lattice, name));
}
