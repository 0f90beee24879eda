/**
 * PyGeM parameter files (`.prm`, read by `pygem.FFD.read_parameters`, written by `write_parameters`): an INI file
 * (Python's configparser) with a `[Box info]` section — `n control points x|y|z`, `box length x|y|z`,
 * `box origin x|y|z`, `rotation angle x|y|z` in degrees — and a `[Parameters weights]` section whose
 * `parameter x|y|z` values are lines `i j k μ` (docs/formats.md#lattice-files).
 *
 * PyGeM's box: the rotation R = Rx(θx)·Ry(θy)·Rz(θz) (counter-clockwise about each axis, right-hand rule; the box
 * is turned about z first, then y, then x), the box's edge a is L_a·(column a of R), the lattice is Bernstein with
 * n_a points per axis evenly spaced along the edges. μ_a is a displacement along the box's own axis a as a fraction
 * of L_a, applied before the rotation: control point (i, j, k) moves by R·(μx·Lx, μy·Ly, μz·Lz) = Σ_a μ_a·edge_a.
 * FFD Lab reads the box as the frame (origin, edges as axes) and the μ as control displacements, and back.
 *
 * 3D only (PyGeM's FFD is 3D): a 2D lattice is refused when written.
 */
import { FfdError } from '../../errors';
import { createLattice, controlIndex, isBezierLattice, type Lattice } from '../../lattice/lattice';
import { localToWorld } from '../../lattice/frame';
import { parseDecimal, parseDecimalInteger } from '../decimal';
import { formatExact } from '../number-format';
import { stripBom } from '../text-input';
import type { LatticeBlock, LatticeFileFormat, LatticeWriteOptions } from '../lattice-file';
import { fileLines, lineError, underLine, type FileLine } from './file-lines';

const AXES = ['x', 'y', 'z'] as const;
const BOX = 'Box info';
const WEIGHTS = 'Parameters weights';
/**
 * Lengths, angles and μ come out of square roots, arc tangents and divisions, already rounded: they are printed to
 * 15 significant digits (30 rather than 29.999999999999993), well inside the round trip's 1e-12.
 */
const tidy = (x: number) => formatExact(Number(x.toPrecision(15)));
/** Relative tolerance of the writer's checks that the frame is a rotated box and the points sit where it puts them. */
const BOX_TOLERANCE = 1e-9;

interface Entry {
  readonly line: FileLine;
  /** The value's text on the key line and on each continuation line. */
  readonly values: { line: FileLine; text: string }[];
}

/** The sections of an INI file as configparser reads them: keys lower-cased, indented lines continue a value. */
function readIni(text: string, file: string): Map<string, Map<string, Entry>> {
  const sections = new Map<string, Map<string, Entry>>();
  let section: Map<string, Entry> | null = null;
  let entry: Entry | null = null;
  for (const line of fileLines(stripBom(text))) {
    const t = line.text.trim();
    if (t === '' || t.startsWith('#') || t.startsWith(';')) continue;
    if (/^\s/.test(line.text) && entry) {
      entry.values.push({ line, text: t });
      continue;
    }
    if (t.startsWith('[') && t.endsWith(']')) {
      const name = t.slice(1, -1);
      if (sections.has(name)) throw lineError(file, line, 'section', name, 'must appear once');
      section = new Map();
      sections.set(name, section);
      entry = null;
      continue;
    }
    const sep = t.search(/[:=]/);
    if (sep <= 0) throw lineError(file, line, '', t, 'must be a [section], a "key: value" line or an indented continuation');
    if (!section) throw lineError(file, line, '', t, 'must follow a [section] header');
    const key = t.slice(0, sep).trim().toLowerCase();
    if (section.has(key)) throw lineError(file, line, `key "${key}"`, key, 'must appear once in its section');
    const rest = t.slice(sep + 1).trim();
    entry = { line, values: rest === '' ? [] : [{ line, text: rest }] };
    section.set(key, entry);
  }
  return sections;
}

function entryOf(sections: Map<string, Map<string, Entry>>, file: string, section: string, key: string): Entry {
  const e = sections.get(section)?.get(key);
  if (!e) throw new FfdError(`${file} [${section}] "${key}"`, undefined, 'must be set: PyGeM reads it');
  return e;
}

function scalar(sections: Map<string, Map<string, Entry>>, file: string, key: string, integer: boolean): [number, FileLine] {
  const e = entryOf(sections, file, BOX, key);
  const text = e.values.map((v) => v.text).join(' ');
  const v = integer ? parseDecimalInteger(text) : parseDecimal(text);
  if (!Number.isFinite(v)) throw lineError(file, e.line, key, text, integer ? 'must be a whole number' : 'must be a finite decimal number');
  return [v, e.line];
}

/** PyGeM's rotation Rx(θx)·Ry(θy)·Rz(θz), angles in degrees, row-major. Allocates the matrix. */
function rotation(deg: readonly number[]): number[] {
  const [a, b, c] = deg.map((d) => (d * Math.PI) / 180);
  const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cc = Math.cos(c), sc = Math.sin(c);
  return [
    cb * cc, -cb * sc, sb,
    ca * sc + sa * sb * cc, ca * cc - sa * sb * sc, -sa * cb,
    sa * sc - ca * sb * cc, sa * cc + ca * sb * sc, ca * cb,
  ];
}

/** Reads a `.prm` file: one block, a 3D Bernstein lattice with PyGeM's box as its frame and μ as displacements. */
export function readPrm(text: string, file: string): LatticeBlock[] {
  const sections = readIni(text, file);
  const size: number[] = [];
  const length: number[] = [];
  const origin: number[] = [];
  const angle: number[] = [];
  let sizeLine: FileLine | null = null;
  for (const a of AXES) {
    const [n, line] = scalar(sections, file, `n control points ${a}`, true);
    sizeLine ??= line;
    size.push(n);
    length.push(scalar(sections, file, `box length ${a}`, false)[0]);
    origin.push(scalar(sections, file, `box origin ${a}`, false)[0]);
    angle.push(scalar(sections, file, `rotation angle ${a}`, false)[0]);
  }
  const r = rotation(angle);
  const axes = [0, 1, 2].map((a) => [0, 1, 2].map((c) => length[a] * r[c * 3 + a]));
  let lattice: Lattice;
  try {
    lattice = createLattice({ dim: 3, size, basis: 'bernstein', frame: { origin, axes } });
  } catch (e) {
    underLine(file, sizeLine, e);
  }
  const mu = new Float64Array(lattice.displacements.length);
  for (let a = 0; a < 3; a++) {
    const key = `parameter ${AXES[a]}`;
    for (const { line, text: row } of entryOf(sections, file, WEIGHTS, key).values) {
      const parts = row.split(/\s+/);
      if (parts.length !== 4) throw lineError(file, line, key, row, 'must be a line "i j k value" (four numbers)');
      const ijk = parts.slice(0, 3).map(parseDecimalInteger);
      for (let c = 0; c < 3; c++) {
        if (!Number.isInteger(ijk[c])) throw lineError(file, line, `index ${'ijk'[c]}`, parts[c], 'must be a whole number');
        if (ijk[c] < 0 || ijk[c] >= size[c])
          throw lineError(file, line, `index ${'ijk'[c]}`, ijk[c], `must be from 0 to ${size[c] - 1} (the lattice's ${size[c]} points along ${AXES[c]})`);
      }
      const value = parseDecimal(parts[3]);
      if (!Number.isFinite(value)) throw lineError(file, line, 'value', parts[3], 'must be a finite decimal number');
      // PyGeM keeps the last line of an index.
      mu[controlIndex(lattice, ijk[0], ijk[1], ijk[2]) * 3 + a] = value;
    }
  }
  const d = lattice.displacements;
  const ax = lattice.frame.axes;
  for (let p = 0; p < d.length; p += 3)
    for (let c = 0; c < 3; c++) d[p + c] = mu[p] * ax[c] + mu[p + 1] * ax[3 + c] + mu[p + 2] * ax[6 + c];
  return [{ name: '', lattice }];
}

/**
 * Writes a 3D Bézier lattice (Bernstein, or B-spline with size = degree + 1 and clamped knots) whose frame is a
 * rotated box (orthogonal edges, right-handed) and whose undeformed points are evenly spaced in it, as PyGeM's
 * `write_parameters` lays the file out; the μ are the displacements when `deformed`, zero otherwise. The origin in
 * shortest round-trip form, lengths, angles and μ to 15 digits (see `tidy`). Throws FfdError for what a `.prm` cannot hold.
 */
export function writePrm(lattice: Lattice, options: LatticeWriteOptions = {}): string {
  if (lattice.dim !== 3) throw new FfdError('lattice.dim', lattice.dim, 'must be 3: a PyGeM parameter file holds a 3D box');
  if (lattice.basis === 'nurbs' || !isBezierLattice(lattice))
    throw new FfdError('lattice.basis', lattice.basis, "must be Bernstein (a Bézier lattice, size = degree + 1 per axis): PyGeM's FFD is Bernstein");
  const ax = lattice.frame.axes;
  const length = [0, 1, 2].map((a) => Math.hypot(ax[a * 3], ax[a * 3 + 1], ax[a * 3 + 2]));
  const u = [0, 1, 2].map((a) => [0, 1, 2].map((c) => ax[a * 3 + c] / length[a]));
  const dot = (p: number[], q: number[]) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const det = dot(u[0], [u[1][1] * u[2][2] - u[1][2] * u[2][1], u[1][2] * u[2][0] - u[1][0] * u[2][2], u[1][0] * u[2][1] - u[1][1] * u[2][0]]);
  const frameValue = () => [0, 1, 2].map((a) => Array.from(ax.subarray(a * 3, a * 3 + 3)));
  if (Math.abs(dot(u[0], u[1])) > BOX_TOLERANCE || Math.abs(dot(u[0], u[2])) > BOX_TOLERANCE || Math.abs(dot(u[1], u[2])) > BOX_TOLERANCE || det <= 0)
    throw new FfdError('lattice.frame.axes', frameValue(), "must be a rotated box (orthogonal, right-handed axes): PyGeM's box is its lengths turned by a rotation");
  assertEvenlySpaced(lattice, length);

  // R = Rx(a)·Ry(b)·Rz(c) has R[0][2] = sin b, R[1][2] = −sin a cos b, R[2][2] = cos a cos b, R[0][1] = −cos b sin c,
  // R[0][0] = cos b cos c; column a of R is u[a], so R[row][col] = u[col][row].
  const b = Math.asin(Math.max(-1, Math.min(1, u[2][0])));
  let a: number;
  let c: number;
  if (Math.abs(Math.cos(b)) > 1e-12) {
    a = Math.atan2(-u[2][1], u[2][2]);
    c = Math.atan2(-u[1][0], u[0][0]);
  } else {
    // Gimbal lock: only a ± c is defined; c = 0, then R[1][1] = cos a, R[2][1] = sin a.
    a = Math.atan2(u[1][2], u[1][1]);
    c = 0;
  }
  const degrees = [a, b, c].map((r) => (r * 180) / Math.PI);

  const size = lattice.size;
  const lines = [
    '',
    '[Box info]',
    '# Written by FFD Lab: a PyGeM FFD box (pygem.FFD.read_parameters reads it).',
    ...AXES.map((x, i) => `n control points ${x}: ${size[i]}`),
    ...AXES.map((x, i) => `box length ${x}: ${tidy(length[i])}`),
    ...AXES.map((x, i) => `box origin ${x}: ${formatExact(lattice.frame.origin[i])}`),
    '# In degrees; the box is turned about z, then y, then x: R = Rx * Ry * Rz.',
    ...AXES.map((x, i) => `rotation angle ${x}: ${tidy(degrees[i])}`),
    '',
    '',
    '[Parameters weights]',
    `# Displacements along the box's axes, in fractions of the box length (${options.deformed ? 'the deformed lattice' : 'the undeformed lattice: all zero'}).`,
  ];
  const mu = [0, 0, 0];
  const d = lattice.displacements;
  for (let axis = 0; axis < 3; axis++) {
    let first = true;
    for (let i = 0; i < size[0]; i++)
      for (let j = 0; j < size[1]; j++)
        for (let k = 0; k < size[2]; k++) {
          const p = controlIndex(lattice, i, j, k) * 3;
          for (let e = 0; e < 3; e++) mu[e] = options.deformed ? dot([d[p], d[p + 1], d[p + 2]], u[e]) / length[e] : 0;
          lines.push(`${first ? `parameter ${AXES[axis]}: ` : ' '.repeat(13)}${i}   ${j}   ${k}   ${tidy(mu[axis])}`);
          first = false;
        }
    lines.push('');
  }
  return lines.join('\n');
}

/** Throws unless every undeformed control point sits at its place (i/(n−1), j/(m−1), k/(l−1)) in the frame. */
function assertEvenlySpaced(lattice: Lattice, length: number[]): void {
  const scale = Math.hypot(length[0], length[1], length[2], ...lattice.frame.origin);
  const local = new Float64Array(3);
  const at = new Float64Array(3);
  const [n0, n1, n2] = lattice.size;
  for (let i = 0; i < n0; i++)
    for (let j = 0; j < n1; j++)
      for (let k = 0; k < n2; k++) {
        local[0] = i / (n0 - 1);
        local[1] = j / (n1 - 1);
        local[2] = k / (n2 - 1);
        localToWorld(lattice.frame, local, 0, at);
        const p = controlIndex(lattice, i, j, k) * 3;
        const b = lattice.base;
        if (Math.hypot(b[p] - at[0], b[p + 1] - at[1], b[p + 2] - at[2]) > BOX_TOLERANCE * scale)
          throw new FfdError(`lattice.points[${p / 3}]`, [b[p], b[p + 1], b[p + 2]], `must sit at (${i}/${n0 - 1}, ${j}/${n1 - 1}, ${k}/${n2 - 1}) of the box: PyGeM spaces the control points evenly`);
      }
}

export const PRM_FORMAT: LatticeFileFormat = {
  id: 'prm',
  label: 'PyGeM parameters (.prm)',
  extensions: ['.prm'],
  dims: [3],
  read: readPrm,
  write: writePrm,
};
