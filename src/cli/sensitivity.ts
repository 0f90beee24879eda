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
  return path === '-' ? 'standard input' : path;
}

/** Checks the flags that exclude each other, before anything is read. */
function checkFlags(lattice: Lattice, args: ParsedArgs): void {
  const points = flag(args, 'points');
  const grid = flag(args, 'grid');
  if ((points === undefined) === (grid === undefined))
    throw new CliError('ffd sensitivity needs either --points FILE.csv (lines "x,y" or "x,y,z"; "-" reads standard input) or --grid N[xM[xK]]');
  if (grid !== undefined && args.flags.has('parameters')) throw new CliError('--parameters applies to --points only (--grid samples the parameters itself)');
  const adjoint = flag(args, 'adjoint');
  if (adjoint !== undefined) {
    if (flag(args, 'format') !== undefined) throw new CliError('--format applies to the matrix; --adjoint prints CSV');
    if (args.flags.has('weights')) throw new CliError('--weights chooses the matrix written; --adjoint prints dI/dw for every NURBS lattice');
    if (adjoint === '-' && points === '-') throw new CliError('--points and --adjoint cannot both read standard input');
  }
  if (args.flags.has('weights') && !lattice.weights) throw new CliError('--weights needs a NURBS lattice (--basis nurbs, or a scene with "basis": "nurbs")');
  if (flag(args, 'out') === undefined && args.flags.has('force')) throw new CliError('--force applies with --out only');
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
  if (pointsPath !== undefined) points = parsePointsCsv(readInputText(pointsPath, 'points file', POINTS_LIMIT), dim, shown(pointsPath));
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
    gradient = parsePointsCsv(readInputText(adjoint, 'dI/dX file', POINTS_LIMIT), dim, shown(adjoint));
    if (gradient.length !== m * dim)
      throw new CliError(`${shown(adjoint)}: ${gradient.length / dim} gradient rows, but there are ${m} points (one row ${dim === 2 ? 'dI/dx,dI/dy' : 'dI/dx,dI/dy,dI/dz'} per point, in their order)`);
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
  const what = gradient !== undefined ? `dI/dP${weights ? ' and dI/dw' : ''} of ${sens.dXdP.cols} control points` : `${args.flags.has('weights') ? 'dX/dw' : 'dX/dP'} as ${format}`;
  process.stderr.write(
    `ffd sensitivity: ${m} point${m === 1 ? '' : 's'} × ${sens.dXdP.cols} control points, ${sens.dXdP.values.length} non-zeros in dX/dP${outside ? `, ${outside} outside the frame (zero rows)` : ''}; ${what}${out ? ` → ${out}` : ''}\n`,
  );
}
