/**
 * The FFD section of an SU2 mesh file as SU2's `CSurfaceMovement::ReadFFDInfo` reads it and `WriteFFDInfo` writes
 * it: `FFD_NBOX=`, `FFD_NLEVEL=`, then per box `FFD_TAG=`, `FFD_LEVEL=`, `FFD_DEGREE_I=`, `FFD_DEGREE_J=`
 * (`FFD_DEGREE_K=` in 3D), `FFD_BLENDING= BEZIER|BSPLINE_UNIFORM` (then `BSPLINE_ORDER_I/J[/K]=`), `FFD_PARENTS=`
 * and `FFD_CHILDREN=` with one tag line each, `FFD_CORNER_POINTS=` (8 lines x y z; 4 lines x y in 2D),
 * `FFD_CONTROL_POINTS=` (lines i j k x y z) and `FFD_SURFACE_POINTS=` (lines marker point u v w), in that order,
 * one keyword per line (docs/formats.md#lattice-files). The lines of each box are kept with their places in the
 * text, so a writer can replace one box and keep every other byte.
 */
import { FfdError } from '../../errors';
import { parseDecimal, parseDecimalInteger } from '../decimal';
import { fileLines, lineError, type FileLine } from './file-lines';

export interface Su2Box {
  readonly tag: string;
  readonly dim: 2 | 3;
  /** FFD_DEGREE_I/J[/K]: control points per axis − 1. */
  readonly degree: number[];
  readonly blending: 'BEZIER' | 'BSPLINE_UNIFORM';
  /** BSPLINE_ORDER_I/J[/K] (B-spline order = degree + 1); empty for BEZIER. */
  readonly order: number[];
  /** The 8 (3D) or 4 (2D) corners, dim numbers each, in SU2's (VTK hexahedron) order. */
  readonly corners: number[][];
  /** Control points by flat index ((i·m + j)·l + k over SU2's i, j, k, k of 2 layers in 2D), x y z each; null when FFD_CONTROL_POINTS= 0. */
  readonly points: Float64Array | null;
  /** The lines that set the degrees, the corners and the control points (for error messages). */
  readonly degreeLine: FileLine;
  readonly cornerLine: FileLine;
  readonly pointsLine: FileLine;
  /** The box's lines: FFD_TAG .. the last surface point line, as text offsets; and the kept parts. */
  readonly start: number;
  readonly end: number;
  /** Text of FFD_LEVEL, parents and children lines (start of FFD_LEVEL to start of FFD_DEGREE_I). */
  readonly levelText: string;
  readonly parentsText: string;
  /** Text of the FFD_SURFACE_POINTS line and its point lines. */
  readonly surfaceText: string;
}

export interface Su2Section {
  /** NDIME= of the mesh, or null when the text has none (an FFD section given alone). */
  readonly meshDim: 2 | 3 | null;
  /** The FFD_NBOX= line, or null when the text has no FFD section. */
  readonly nboxLine: FileLine | null;
  readonly nlevel: number;
  readonly boxes: Su2Box[];
  /** Offset after the section's last line (the end of the text when there is none). */
  readonly end: number;
  /** The text's line terminator ('\n' unless it uses '\r\n'). */
  readonly newline: string;
}

class Cursor {
  index: number;
  constructor(
    readonly lines: FileLine[],
    readonly file: string,
    start: number,
  ) {
    this.index = start;
  }
  peek(): FileLine | null {
    return this.index < this.lines.length ? this.lines[this.index] : null;
  }
  next(what: string): FileLine {
    const line = this.peek();
    if (!line) {
      const last = this.lines[this.lines.length - 1];
      throw new FfdError(`${this.file} line ${last ? last.number : 0}`, 'end of file', `must go on with ${what}`);
    }
    this.index++;
    return line;
  }
  /** The rest of the next line after `keyword`, which it must start with. */
  keyword(keyword: string, context: string): [string, FileLine] {
    const line = this.next(`"${keyword}" (${context})`);
    const t = line.text.trim();
    if (!t.startsWith(keyword))
      throw lineError(this.file, line, '', t, `must be "${keyword} …" here (${context}; SU2 reads the FFD lines in a fixed order)`);
    return [t.slice(keyword.length).trim(), line];
  }
  count(keyword: string, context: string, max = Number.MAX_SAFE_INTEGER): [number, FileLine] {
    const [rest, line] = this.keyword(keyword, context);
    const n = parseDecimalInteger(rest);
    if (!Number.isInteger(n) || n < 0 || n > max)
      throw lineError(this.file, line, keyword, rest, max < Number.MAX_SAFE_INTEGER ? `must be a whole number from 0 to ${max}` : 'must be a whole number from 0');
    return [n, line];
  }
  numbers(count: number, what: string): [number[], FileLine] {
    const line = this.next(what);
    const parts = line.text.trim().split(/\s+/);
    const values = parts.map(parseDecimal);
    if (parts.length !== count || values.some((v) => !Number.isFinite(v)))
      throw lineError(this.file, line, '', line.text.trim(), `must be ${what}: a line of ${count} numbers`);
    return [values, line];
  }
}

/** Reads the FFD section of a mesh file or of an FFD section alone. Throws FfdError naming the file and line. */
export function readSu2Section(text: string, file: string): Su2Section {
  const lines = fileLines(text);
  const newline = /\r\n/.test(text) ? '\r\n' : '\n';
  let meshDim: 2 | 3 | null = null;
  let at = -1;
  for (let i = 0; i < lines.length; i++) {
    const t = lines[i].text.trim();
    if (meshDim === null && t.startsWith('NDIME=')) {
      const d = parseDecimalInteger(t.slice(6));
      if (d !== 2 && d !== 3) throw lineError(file, lines[i], 'NDIME', t.slice(6).trim(), 'must be 2 or 3');
      meshDim = d;
    }
    if (t.startsWith('FFD_NBOX=')) {
      at = i;
      break;
    }
  }
  if (at < 0) return { meshDim, nboxLine: null, nlevel: 0, boxes: [], end: text.length, newline };
  const c = new Cursor(lines, file, at);
  const [nbox, nboxLine] = c.count('FFD_NBOX=', 'the number of boxes');
  const [nlevel] = c.count('FFD_NLEVEL=', 'the number of levels');
  const boxes: Su2Box[] = [];
  for (let b = 0; b < nbox; b++) boxes.push(readBox(c, text, meshDim, `box ${b + 1} of ${nbox}`));
  const last = lines[c.index - 1];
  return { meshDim, nboxLine, nlevel, boxes, end: last.end, newline };
}

function readBox(c: Cursor, text: string, meshDim: 2 | 3 | null, context: string): Su2Box {
  const [tagText, tagLine] = c.keyword('FFD_TAG=', context);
  const tag = tagText.replace(/\s+/g, '');
  const where = `box "${tag}"`;
  const levelStart = c.peek()?.start ?? text.length;
  c.count('FFD_LEVEL=', where);
  const degreeStart = c.peek()?.start ?? text.length;
  const [di, degreeLine] = c.count('FFD_DEGREE_I=', where);
  const [dj] = c.count('FFD_DEGREE_J=', where);
  const degree = [di, dj];
  const dim: 2 | 3 = c.peek()?.text.trim().startsWith('FFD_DEGREE_K=') ? 3 : 2;
  if (dim === 3) degree.push(c.count('FFD_DEGREE_K=', where)[0]);
  if (meshDim !== null && meshDim !== dim)
    throw lineError(
      c.file,
      degreeLine,
      '',
      degreeLine.text.trim(),
      dim === 3
        ? `must describe a ${meshDim}D box like the mesh (NDIME= ${meshDim}): FFD_DEGREE_K= is for 3D`
        : `must describe a ${meshDim}D box like the mesh (NDIME= ${meshDim}): FFD_DEGREE_K= is missing`,
    );
  const [blendText, blendLine] = c.keyword('FFD_BLENDING=', where);
  if (blendText !== 'BEZIER' && blendText !== 'BSPLINE_UNIFORM')
    throw lineError(c.file, blendLine, 'FFD_BLENDING', blendText, 'must be BEZIER or BSPLINE_UNIFORM');
  const order: number[] = [];
  if (blendText === 'BSPLINE_UNIFORM') for (const a of 'IJK'.slice(0, dim)) order.push(c.count(`BSPLINE_ORDER_${a}=`, where)[0]);
  const parentsStart = c.peek()?.start ?? text.length;
  const [parents] = c.count('FFD_PARENTS=', where);
  for (let i = 0; i < parents; i++) c.next(`parent tag ${i + 1} of ${parents} (${where})`);
  const [children] = c.count('FFD_CHILDREN=', where);
  for (let i = 0; i < children; i++) c.next(`child tag ${i + 1} of ${children} (${where})`);
  const parentsEnd = c.peek()?.start ?? text.length;

  const nCorners = dim === 3 ? 8 : 4;
  const [corners, cornerLine] = c.count('FFD_CORNER_POINTS=', where);
  if (corners !== nCorners)
    throw lineError(c.file, cornerLine, 'FFD_CORNER_POINTS', corners, `must be ${nCorners} for a ${dim}D box`);
  const cornerList: number[][] = [];
  for (let i = 0; i < nCorners; i++)
    cornerList.push(c.numbers(dim, `corner ${i + 1} of ${nCorners} of ${where} (${dim === 3 ? 'x y z' : 'x y'})`)[0]);

  const layers = [degree[0] + 1, degree[1] + 1, dim === 3 ? degree[2] + 1 : 2];
  const expected = layers[0] * layers[1] * layers[2];
  const [nPoints, pointsLine] = c.count('FFD_CONTROL_POINTS=', where);
  if (nPoints !== 0 && nPoints !== expected)
    throw lineError(
      c.file,
      pointsLine,
      'FFD_CONTROL_POINTS',
      nPoints,
      dim === 2 ? `must be 0 or ${layers.join(' × ')} = ${expected} (the degrees + 1 per axis, 2 layers in 2D)` : `must be 0 or ${layers.join(' × ')} = ${expected} (the degrees + 1 per axis)`,
    );
  let points: Float64Array | null = null;
  if (nPoints > 0) {
    points = new Float64Array(expected * 3);
    const seen = new Uint8Array(expected);
    for (let n = 0; n < nPoints; n++) {
      const [v, line] = c.numbers(6, `control point ${n + 1} of ${nPoints} of ${where} (i j k x y z)`);
      for (let a = 0; a < 3; a++)
        if (!Number.isInteger(v[a]) || v[a] < 0 || v[a] >= layers[a])
          throw lineError(c.file, line, `index ${'ijk'[a]}`, v[a], `must be a whole number from 0 to ${layers[a] - 1}`);
      const idx = (v[0] * layers[1] + v[1]) * layers[2] + v[2];
      if (seen[idx]) throw lineError(c.file, line, 'control point', v.slice(0, 3), 'must be listed once');
      seen[idx] = 1;
      points.set(v.slice(3), idx * 3);
    }
  }
  const surfaceStart = c.peek()?.start ?? text.length;
  const [surface] = c.count('FFD_SURFACE_POINTS=', where);
  for (let i = 0; i < surface; i++) c.next(`surface point ${i + 1} of ${surface} (${where})`);
  const end = c.index > 0 ? c.lines[c.index - 1].end : text.length;
  return {
    tag,
    dim,
    degree,
    blending: blendText,
    order,
    corners: cornerList,
    points,
    degreeLine,
    cornerLine,
    pointsLine,
    start: tagLine.start,
    end,
    levelText: text.slice(levelStart, degreeStart),
    parentsText: text.slice(parentsStart, parentsEnd),
    surfaceText: text.slice(surfaceStart, end),
  };
}
