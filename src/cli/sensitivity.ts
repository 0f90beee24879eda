/**
 * `ffd sensitivity`: the sparse matrix ∂X/∂P (or ∂X/∂w of a NURBS lattice) of points from a CSV file or of a
 * parameter grid, as Matrix Market, CSV triplets or JSON; with --adjoint, the gradient ∂I/∂P per control point
 * (and ∂I/∂w) from ∂I/∂X per point (docs/mathematics.md#sensitivities).
 */
import { extname } from 'node:path';
import {
  adjointProduct,
  assertSensitivityFits,
  exportAdjointCsv,
  gridParameters,
  MAX_POINTS_FILE_BYTES,
  sensitivityMatrix,
  sensitivityPieces,
  SENSITIVITY_FORMATS,
  type Lattice,
  type SensitivityFormat,
} from '../core';
import { t } from '../i18n';
import { choice, CliError, flag, type FlagSpec, type ParsedArgs } from './args';
import { gridFromArgs } from './eval';
import { writeOutputFile } from './files';
import { readInputText } from './input';
import { parsePointsCsv } from './map';
import { stdoutWriter } from './output';

export const SENSITIVITY_FLAGS: Record<string, FlagSpec> = {
  points: { value: true },
  grid: { value: true },
  parameters: { value: false },
  format: { value: true },
  weights: { value: false },
  adjoint: { value: true },
  out: { value: true },
  force: { value: false },
};

const POINTS_LIMIT = { bytes: MAX_POINTS_FILE_BYTES, name: 'MAX_POINTS_FILE_BYTES' };

function shown(path: string): string {
  return path === '-' ? t('cli.input.stdin') : path;
}

/** Checks the flags that exclude each other, before anything is read. */
function checkFlags(lattice: Lattice, args: ParsedArgs): void {
  const points = flag(args, 'points');
  const grid = flag(args, 'grid');
  if ((points === undefined) === (grid === undefined))
    throw new CliError(t('cli.sens.needsInput'));
  if (grid !== undefined && args.flags.has('parameters')) throw new CliError(t('cli.sens.parameters'));
  const adjoint = flag(args, 'adjoint');
  if (adjoint !== undefined) {
    if (flag(args, 'format') !== undefined) throw new CliError(t('cli.sens.formatAdjoint'));
    if (args.flags.has('weights')) throw new CliError(t('cli.sens.weightsAdjoint'));
    if (adjoint === '-' && points === '-') throw new CliError(t('cli.sens.bothStdin'));
  }
  if (args.flags.has('weights') && !lattice.weights) throw new CliError(t('cli.sens.weightsNurbs'));
  if (flag(args, 'out') === undefined && args.flags.has('force')) throw new CliError(t('cli.forceWithOut'));
}

/** The format: --format, else --out's extension when it is .mtx, .csv or .json, else mtx. */
function formatFromArgs(args: ParsedArgs): SensitivityFormat {
  const out = flag(args, 'out');
  const ext = out === undefined ? '' : extname(out).toLowerCase().slice(1);
  return choice(args, 'format', SENSITIVITY_FORMATS, (SENSITIVITY_FORMATS as readonly string[]).includes(ext) ? (ext as SensitivityFormat) : 'mtx');
}

export function runSensitivity(lattice: Lattice, args: ParsedArgs, name: string | undefined): void {
  checkFlags(lattice, args);
  const dim = lattice.dim;
  const adjoint = flag(args, 'adjoint');
  const weights = adjoint !== undefined ? lattice.weights !== null : args.flags.has('weights');
  const format = adjoint === undefined ? formatFromArgs(args) : 'csv';
  const pointsPath = flag(args, 'points');
  let points: Float64Array;
  if (pointsPath !== undefined) points = parsePointsCsv(readInputText(pointsPath, t('cli.input.points'), POINTS_LIMIT), dim, shown(pointsPath));
  else {
    const counts = gridFromArgs(lattice, args);
    assertSensitivityFits(lattice, counts.reduce((a, b) => a * b, 1), weights);
    points = gridParameters(counts);
  }
  const input = pointsPath !== undefined && !args.flags.has('parameters') ? 'world' : 'parameters';
  const sens = sensitivityMatrix(lattice, points, { input, weights });
  const m = sens.dXdP.rows;
  let gradient: Float64Array | undefined;
  if (adjoint !== undefined) {
    gradient = parsePointsCsv(readInputText(adjoint, t('cli.input.gradient'), POINTS_LIMIT), dim, shown(adjoint));
    if (gradient.length !== m * dim)
      throw new CliError(t('cli.sens.rows', { source: shown(adjoint), rows: gradient.length / dim, points: m, row: dim === 2 ? 'dI/dx,dI/dy' : 'dI/dx,dI/dy,dI/dz' }));
  }
  const pieces =
    gradient !== undefined
      ? [exportAdjointCsv(lattice, adjointProduct(sens, gradient))]
      : sensitivityPieces(lattice, sens, { format, matrix: args.flags.has('weights') ? 'dXdw' : 'dXdP', name });
  const out = flag(args, 'out');
  if (out === undefined) {
    const w = stdoutWriter();
    for (const piece of pieces) w.text(piece);
    w.flush();
  } else writeOutputFile(out, Buffer.concat(Array.from(pieces, (p) => Buffer.from(p, 'utf8'))), args.flags.has('force'));
  const outside = m - sens.inside.reduce((a, b) => a + b, 0);
  const cols = sens.dXdP.cols;
  const what =
    gradient !== undefined
      ? t(weights ? 'cli.sens.gradientWeights' : 'cli.sens.gradient', { count: cols })
      : t('cli.sens.matrix', { matrix: args.flags.has('weights') ? 'dX/dw' : 'dX/dP', format });
  const counts = { points: t('cli.sens.points', { count: m }), cols: t('cli.sens.controlPoints', { count: cols }), nonZeros: t('cli.sens.nonZeros', { count: sens.dXdP.values.length }) };
  const report = outside ? t('cli.sens.reportOutside', { ...counts, outside: t('cli.sens.outside', { count: outside }), what }) : t('cli.sens.report', { ...counts, what });
  process.stderr.write(`${report}${out ? ` → ${out}` : ''}\n`);
}
