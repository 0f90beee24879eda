/**
 * PLOT3D `.xyz` (ASCII, multi-block, 2D and 3D) as pyGeo reads its FFD lattices (pyGeo's pyBlock._readPlot3D with
 * FFD=True): the file's points become the explicit control points of a clamped uniform B-spline lattice of order
 * min(4, n) per axis (degree min(3, n − 1)). Format and index mapping: docs/formats.md#lattice-files.
 *
 * Layout (numbers separated by any white space, as pyGeo's readNValues reads them): the block count; the dimensions
 * of every block (ni nj nk, 2D: ni nj); then per block all x, all y (and all z), i fastest. FFD Lab's axis u is
 * PLOT3D's i, v is j, w is k: PLOT3D's point (i, j, k) is FFD Lab's control point (i, j, k), whose index runs with
 * the first axis slowest (lattice.ts). A 3D block with nk = 1 and one z for all its points is a 2D lattice.
 */
import { FfdError } from '../../errors';
import { MAX_CONTROL_POINTS, MAX_SIZE_PER_AXIS } from '../../limits';
import { createLattice, deformedControlPoints, type Lattice } from '../../lattice/lattice';
import { parseDecimal, parseDecimalInteger } from '../decimal';
import { formatExact } from '../number-format';
import type { LatticeBlock, LatticeFileFormat, LatticeWriteOptions } from '../lattice-file';

const COORDS = ['x', 'y', 'z'] as const;
/** Numbers per line the writer prints. */
const PER_LINE = 6;

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13 || c === 11 || c === 12;
}

/** The file's white-space-separated words, one at a time, with the line each is on. */
class Words {
  pos = 0;
  line = 1;
  /** Line of the word next() returned last. */
  wordLine = 1;
  constructor(private readonly text: string) {}

  /** The next word, or null at the end of the text. */
  next(): string | null {
    const t = this.text;
    while (this.pos < t.length && isSpace(t.charCodeAt(this.pos))) {
      if (t.charCodeAt(this.pos) === 10) this.line++;
      this.pos++;
    }
    if (this.pos >= t.length) return null;
    const start = this.pos;
    while (this.pos < t.length && !isSpace(t.charCodeAt(this.pos))) this.pos++;
    this.wordLine = this.line;
    return t.slice(start, this.pos);
  }

  /** Words left from here to the end, counted without building them; the cursor ends at the end of the text. */
  countRest(): number {
    const t = this.text;
    let n = 0;
    for (let inWord = false; this.pos < t.length; this.pos++) {
      const space = isSpace(t.charCodeAt(this.pos));
      if (!space && !inWord) n++;
      inWord = !space;
    }
    return n;
  }

  /** Words on the line of the word next() returned last, from it to the line's end. Moves nothing. */
  wordsLeftOnLine(): number {
    const t = this.text;
    let n = 1, p = this.pos;
    for (;;) {
      while (p < t.length && isSpace(t.charCodeAt(p)) && t.charCodeAt(p) !== 10) p++;
      if (p >= t.length || t.charCodeAt(p) === 10) return n;
      while (p < t.length && !isSpace(t.charCodeAt(p))) p++;
      n++;
    }
  }
}

/** The block dimensions of the `per`-number layout, or null where a word is no positive integer (or missing). */
function layoutDims(text: string, blocks: number, per: 2 | 3): number[] | null {
  const w = new Words(text);
  w.next();
  const dims: number[] = [];
  for (let i = 0; i < blocks * per; i++) {
    const word = w.next();
    const v = word === null ? NaN : parseDecimalInteger(word);
    if (!(v >= 1)) return null;
    dims.push(v);
  }
  return dims;
}

/** Words a file of this layout has: the count, the dimensions, per coordinate one number per point. */
function layoutWords(dims: readonly number[], per: 2 | 3): number {
  let n = 1 + dims.length;
  for (let b = 0; b < dims.length; b += per) n += per * dims.slice(b, b + per).reduce((x, y) => x * y, 1);
  return n;
}

/**
 * 3D (ni nj nk, x y z) or 2D (ni nj, x y): the layout whose word count the file has (3D first, pyGeo's); when
 * neither fits, the one its dimensions line looks like (2 or 2·blocks numbers: 2D), so the error names the rule.
 */
function chooseLayout(text: string, blocks: number, total: number, dimsLineWords: number): 2 | 3 {
  for (const per of [3, 2] as const) {
    if (1 + per * blocks > total) continue;
    const dims = layoutDims(text, blocks, per);
    if (dims !== null && layoutWords(dims, per) === total) return per;
  }
  return dimsLineWords === 2 || dimsLineWords === 2 * blocks ? 2 : 3;
}

/** Reads every block of a PLOT3D file (see the module doc). Throws one FfdError naming the file, line and rule. */
export function readPlot3d(text: string, file: string): LatticeBlock[] {
  const at = (line: number) => `${file} line ${line}`;
  const words = new Words(text);
  const first = words.next();
  if (first === null) throw new FfdError(at(1), '', 'must start with the number of blocks (PLOT3D multi-block), but the file is empty');
  const blocks = parseDecimalInteger(first);
  const countLine = words.wordLine;
  const rest = new Words(text);
  rest.next();
  const second = rest.next();
  const dimsLineWords = second === null ? 0 : rest.wordsLeftOnLine();
  const total = 1 + words.countRest();
  if (!(blocks >= 1) || 1 + 2 * blocks > total)
    throw new FfdError(at(countLine), first, `must be the number of blocks, a whole number from 1 that the file has dimensions for (${total - 1} more numbers follow)`);
  const per = chooseLayout(text, blocks, total, dimsLineWords);

  const w = new Words(text);
  w.next();
  const sizes: number[][] = [];
  const dimsLines: number[] = [];
  for (let b = 0; b < blocks; b++) {
    const size: number[] = [];
    for (let a = 0; a < per; a++) {
      const word = w.next();
      const axis = 'ijk'[a];
      if (word === null) throw new FfdError(at(w.wordLine), 'the end of the file', `must hold block ${b + 1}'s ${axis} dimension (the header lists ${per} dimensions per block)`);
      const v = parseDecimalInteger(word);
      const min = per === 3 && a === 2 ? 1 : 2;
      if (!(v >= min && v <= MAX_SIZE_PER_AXIS))
        throw new FfdError(
          at(w.wordLine),
          word,
          min === 1
            ? `block ${b + 1}'s ${axis} dimension must be a whole number from ${min} to ${MAX_SIZE_PER_AXIS} (nk = 1: a 2D grid)`
            : `block ${b + 1}'s ${axis} dimension must be a whole number from ${min} to ${MAX_SIZE_PER_AXIS} (FFD Lab lattices have 2 points per axis at least)`,
        );
      size.push(v);
    }
    const count = size.reduce((x, y) => x * y, 1);
    if (count > MAX_CONTROL_POINTS)
      throw new FfdError(at(w.wordLine), size.join('x'), `block ${b + 1} must have at most ${MAX_CONTROL_POINTS} points (it has ${count})`);
    sizes.push(size);
    dimsLines.push(w.wordLine);
  }

  const out: LatticeBlock[] = [];
  for (let b = 0; b < blocks; b++) {
    const size = sizes[b];
    const count = size.reduce((x, y) => x * y, 1);
    const flat = size.length === 3 && size[2] === 1;
    const dim = flat ? 2 : (size.length as 2 | 3);
    const points = new Float64Array(count * dim);
    const [ni, nj] = size;
    const nk = size.length === 3 ? size[2] : 1;
    let z0 = 0;
    for (let c = 0; c < per; c++) {
      for (let p = 0; p < count; p++) {
        const word = w.next();
        if (word === null)
          throw new FfdError(at(w.wordLine), 'the end of the file', `block ${b + 1} (${size.join('×')} = ${count} points) must have ${count} ${COORDS.slice(0, per).join(', ')} values each; the file ends after ${p} of its ${COORDS[c]} values`);
        const v = parseDecimal(word);
        if (Number.isNaN(v))
          throw new FfdError(at(w.wordLine), word, `block ${b + 1} (${size.join('×')} = ${count} points): its ${COORDS[c]} value ${p + 1} must be a decimal number such as 0.25, -1.5 or 2e-3`);
        const i = p % ni, j = Math.floor(p / ni) % nj, k = Math.floor(p / (ni * nj));
        if (c < dim) points[(dim === 3 ? (i * nj + j) * nk + k : i * nj + j) * dim + c] = v;
        else if (p === 0) z0 = v;
        else if (v !== z0)
          throw new FfdError(at(w.wordLine), word, `block ${b + 1} (${size.join('×')} = ${count} points) has nk = 1, so it is read as a 2D lattice and every z must be the same (the first is ${formatExact(z0)})`);
      }
    }
    out.push({ name: `block ${b + 1}`, lattice: blockLattice(dim, flat ? [ni, nj] : size, points, at(dimsLines[b]), b) });
  }
  const extra = w.next();
  if (extra !== null)
    throw new FfdError(at(w.wordLine), extra, `is a number after the last block: the dimensions account for ${layoutWords(sizes.flat(), per)} numbers, the file has ${total}`);
  return out;
}

/**
 * The lattice of a block: clamped B-spline of degree min(3, n − 1) per axis (pyGeo's order min(4, n)), the points as
 * its explicit control points, and as frame the parallelepiped of its corner points: origin P(0,0,0), axis a from
 * there to the last point along axis a (the domain points are mapped from).
 */
function blockLattice(dim: 2 | 3, size: readonly number[], points: Float64Array, where: string, b: number): Lattice {
  const origin = Array.from(points.subarray(0, dim));
  const axes: number[][] = [];
  for (let a = 0; a < dim; a++) {
    const idx = [0, 0, 0];
    idx[a] = size[a] - 1;
    const at = (dim === 2 ? idx[0] * size[1] + idx[1] : (idx[0] * size[1] + idx[1]) * size[2] + idx[2]) * dim;
    axes.push(origin.map((o, c) => points[at + c] - o));
  }
  try {
    return createLattice({ dim, size, basis: 'bspline', knots: 'clamped', points, frame: { origin, axes } });
  } catch (e) {
    if (e instanceof FfdError) throw new FfdError(where, e.value, `block ${b + 1}: its corner points must span a frame: ${e.field} ${e.rule}`);
    throw e;
  }
}

/**
 * One block of PLOT3D text: `1`, the dimensions (ni nj nk, or ni nj for a 2D lattice), then all x, all y (and z),
 * i fastest, PER_LINE numbers a line in shortest round-trip form (formatExact: they read back as the same doubles).
 * The undeformed control points, or the deformed ones with `deformed`. Allocates the text.
 */
export function writePlot3d(lattice: Lattice, options: LatticeWriteOptions = {}): string {
  if (lattice.basis === 'nurbs')
    throw new FfdError('lattice.basis', lattice.basis, 'must be bernstein or bspline for PLOT3D: the file holds points only, no NURBS weights');
  const dim = lattice.dim;
  const pts = options.deformed ? deformedControlPoints(lattice) : lattice.base;
  const [ni, nj] = lattice.size;
  const nk = dim === 3 ? lattice.size[2] : 1;
  const lines = ['1', lattice.size.join(' ')];
  const row: string[] = [];
  for (let c = 0; c < dim; c++) {
    for (let k = 0; k < nk; k++)
      for (let j = 0; j < nj; j++)
        for (let i = 0; i < ni; i++) {
          row.push(formatExact(pts[((i * nj + j) * nk + k) * dim + c]));
          if (row.length === PER_LINE) lines.push(row.splice(0).join(' '));
        }
    if (row.length > 0) lines.push(row.splice(0).join(' '));
  }
  return lines.join('\n') + '\n';
}

export const PLOT3D_FORMAT: LatticeFileFormat = {
  id: 'plot3d',
  label: 'PLOT3D grid, as pyGeo reads FFD lattices (.xyz)',
  extensions: ['.xyz', '.fmt', '.p3d'],
  dims: [2, 3],
  read: readPlot3d,
  write: writePlot3d,
};
