/**
 * SU2 FFD boxes (the FFD section of an `.su2` mesh, or the section alone; its lines are read in su2-section.ts):
 * every box becomes a block named by its FFD_TAG (docs/formats.md#lattice-files).
 *
 * - BEZIER → the Bernstein basis, FFD_DEGREE + 1 points per axis; BSPLINE_UNIFORM → a B-spline lattice of
 *   FFD_DEGREE + 1 points and degree BSPLINE_ORDER − 1 per axis on SU2's open uniform knots (clamped, equally spaced
 *   inside: FFD Lab's `clamped` knots).
 * - Axes: SU2's i, j, k are FFD Lab's first, second and third axis, and SU2 lists control points with k fastest —
 *   FFD Lab's own order. Corner 0 is (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0), 4..7 the same at k = 1 (VTK's
 *   hexahedron); in 2D the 4 corners x y are corners 0..3.
 * - The control points are the lattice's explicit undeformed points, exactly as printed (no displacements), so
 *   reading and writing back gives the same numbers. The frame is the parallelepiped on corners 0, 1, 3 and 4
 *   (0, 1, 3 in 2D); it places world points when FFD Lab maps them (exact for a parallelepiped box; SU2 inverts the
 *   box itself for a tapered one). A box without control points (FFD_CONTROL_POINTS= 0, before SU2_DEF's
 *   FFD_SETTING) gets SU2's regular lattice: the corners blended trilinearly at (i/I, j/J, k/K).
 * - 2D: SU2 keeps two layers k = 0, 1 at z = −0.5, 0.5; FFD Lab reads layer 0's x y (layer 1 must repeat them) and
 *   writes both layers.
 *
 * Writing: the box's lines — tag, degrees, blending, corners (the corner control points of the undeformed lattice),
 * control points (undeformed, or deformed with `deformed`) — tab-separated in shortest round-trip numbers. With
 * `into` (a mesh or FFD text), the box named `name` (or the only box) is replaced and every other byte is kept, its
 * FFD_LEVEL, parents, children and surface points among them; a new tag is added as a further box, and a text
 * without an FFD section gets one at its end. The mesh's points are not moved.
 */
import { FfdError } from '../../errors';
import { controlIndex, createLattice, deformedControlPoints, isBezierLattice, type Lattice } from '../../lattice/lattice';
import { formatExact } from '../number-format';
import { stripBom } from '../text-input';
import type { LatticeBlock, LatticeFileFormat, LatticeWriteOptions } from '../lattice-file';
import { lineError, underLine } from './file-lines';
import { readSu2Section, type Su2Box } from './su2-section';

/** Corner c of SU2's box as (i, j, k) in {0, 1}: VTK's hexahedron order. */
const CORNER_IJK = [
  [0, 0, 0],
  [1, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
  [0, 0, 1],
  [1, 0, 1],
  [1, 1, 1],
  [0, 1, 1],
];
/** Relative tolerance for a 2D box's second layer repeating the first. */
const LAYER_TOLERANCE = 1e-12;

/** Reads every FFD box of the text. Throws FfdError naming the file and line; a text without boxes is refused. */
export function readSu2(text: string, file: string): LatticeBlock[] {
  const section = readSu2Section(stripBom(text), file);
  if (section.boxes.length === 0)
    throw new FfdError(file, section.nboxLine ? 'FFD_NBOX= 0' : 'no FFD_NBOX= line', 'must hold at least one SU2 FFD box');
  return section.boxes.map((box) => ({ name: box.tag, lattice: boxLattice(box, file) }));
}

function boxLattice(box: Su2Box, file: string): Lattice {
  const dim = box.dim;
  const size = box.degree.map((d) => d + 1);
  const count = size.reduce((a, b) => a * b, 1);
  const c = box.corners;
  const frame = {
    origin: c[0],
    axes: (dim === 3 ? [1, 3, 4] : [1, 3]).map((k) => c[k].map((v, a) => v - c[0][a])),
  };
  const points = new Float64Array(count * dim);
  if (box.points) {
    const scale = Math.max(1, ...c.flat().map(Math.abs));
    for (let n = 0; n < count; n++) {
      const src = dim === 3 ? n : 2 * n;
      for (let a = 0; a < dim; a++) points[n * dim + a] = box.points[src * 3 + a];
      if (dim === 2)
        for (let a = 0; a < 2; a++)
          if (Math.abs(box.points[(src + 1) * 3 + a] - box.points[src * 3 + a]) > LAYER_TOLERANCE * scale)
            throw lineError(file, box.pointsLine, '', box.pointsLine.text.trim(),
              `must list a 2D box whose layer k = 1 repeats layer k = 0's x and y (control point ${Math.floor(n / size[1])} ${n % size[1]} differs)`);
    }
  } else {
    const nk = dim === 3 ? size[2] : 1;
    for (let i = 0; i < size[0]; i++)
      for (let j = 0; j < size[1]; j++)
        for (let k = 0; k < nk; k++) {
          const t = [i / (size[0] - 1), j / (size[1] - 1), dim === 3 ? k / (size[2] - 1) : 0];
          const p = (dim === 3 ? (i * size[1] + j) * size[2] + k : i * size[1] + j) * dim;
          for (let corner = 0; corner < (dim === 3 ? 8 : 4); corner++) {
            let w = 1;
            for (let a = 0; a < dim; a++) w *= CORNER_IJK[corner][a] ? t[a] : 1 - t[a];
            for (let a = 0; a < dim; a++) points[p + a] += w * c[corner][a];
          }
        }
  }
  const bezier = box.blending === 'BEZIER';
  try {
    return createLattice({
      dim,
      size,
      basis: bezier ? 'bernstein' : 'bspline',
      degree: bezier ? undefined : box.order.map((o) => o - 1),
      knots: 'clamped',
      frame,
      points,
    });
  } catch (e) {
    underLine(file, e instanceof FfdError && e.field.startsWith('frame') ? box.cornerLine : box.degreeLine, e);
  }
}

/** The lines of one box, without terminators. */
function boxLines(lattice: Lattice, tag: string, level: string[], parents: string[], surface: string[], deformed: boolean): string[] {
  const dim = lattice.dim;
  const clampedBspline = lattice.basis === 'bspline' && lattice.knotKind === 'clamped';
  if (lattice.basis === 'nurbs' || !(isBezierLattice(lattice) || clampedBspline))
    throw new FfdError('lattice.basis', `${lattice.basis} (${lattice.knotKind} knots)`, 'must be Bernstein or a B-spline on clamped knots: SU2 blends with BEZIER or BSPLINE_UNIFORM (open uniform knots)');
  const axes = 'IJK'.slice(0, dim).split('');
  const lines = [`FFD_TAG= ${tag}`, ...level, ...axes.map((a, i) => `FFD_DEGREE_${a}= ${lattice.size[i] - 1}`)];
  if (lattice.basis === 'bernstein' || isBezierLattice(lattice)) lines.push('FFD_BLENDING= BEZIER');
  else lines.push('FFD_BLENDING= BSPLINE_UNIFORM', ...axes.map((a, i) => `BSPLINE_ORDER_${a}= ${lattice.degree[i] + 1}`));
  lines.push(...parents);
  const s = lattice.size;
  const corner = (ijk: number[]) => controlIndex(lattice, ijk[0] * (s[0] - 1), ijk[1] * (s[1] - 1), dim === 3 ? ijk[2] * (s[2] - 1) : 0) * dim;
  const base = lattice.base;
  lines.push(`FFD_CORNER_POINTS= ${dim === 3 ? 8 : 4}`);
  for (const ijk of CORNER_IJK.slice(0, dim === 3 ? 8 : 4)) {
    const p = corner(ijk);
    lines.push(Array.from(base.subarray(p, p + dim), formatExact).join('\t'));
  }
  const pts = deformed ? deformedControlPoints(lattice) : base;
  const nk = dim === 3 ? s[2] : 2;
  lines.push(`FFD_CONTROL_POINTS= ${s[0] * s[1] * nk}`);
  for (let i = 0; i < s[0]; i++)
    for (let j = 0; j < s[1]; j++)
      for (let k = 0; k < nk; k++) {
        const p = controlIndex(lattice, i, j, dim === 3 ? k : 0) * dim;
        const z = dim === 3 ? pts[p + 2] : k === 0 ? -0.5 : 0.5;
        lines.push([i, j, k].join('\t') + '\t' + [pts[p], pts[p + 1], z].map(formatExact).join('\t'));
      }
  lines.push(...surface);
  return lines;
}

/** Splits kept text into its lines (without terminators); '' gives none. */
function keptLines(text: string): string[] {
  if (text === '') return [];
  return text.replace(/(\r\n|\n|\r)$/, '').split(/\r\n|\n|\r/);
}

/** Writes the lattice as an SU2 FFD section, or into a mesh's FFD section (`into`); see the module doc. */
export function writeSu2(lattice: Lattice, options: LatticeWriteOptions = {}): string {
  const tag = (options.name ?? '').replace(/\s+/g, '') || 'BOX';
  const deformed = options.deformed === true;
  if (options.into === undefined) {
    const lines = ['FFD_NBOX= 1', 'FFD_NLEVEL= 1', ...boxLines(lattice, tag, ['FFD_LEVEL= 0'], ['FFD_PARENTS= 0', 'FFD_CHILDREN= 0'], ['FFD_SURFACE_POINTS= 0'], deformed)];
    return lines.join('\n') + '\n';
  }
  const into = options.into;
  const file = 'the SU2 file written into';
  const section = readSu2Section(into, file);
  const nl = section.newline;
  if (section.meshDim !== null && section.meshDim !== lattice.dim)
    throw new FfdError('lattice.dim', lattice.dim, `must match the mesh written into (NDIME= ${section.meshDim})`);
  const named = options.name === undefined ? null : section.boxes.find((b) => b.tag === tag);
  const target = named ?? (options.name === undefined && section.boxes.length === 1 ? section.boxes[0] : null);
  if (options.name === undefined && section.boxes.length > 1)
    throw new FfdError('name', 'nothing', `must name the box to replace: the file has ${section.boxes.length} (${section.boxes.map((b) => b.tag).join(', ')})`);
  if (target) {
    const box = boxLines(lattice, target.tag, keptLines(target.levelText), keptLines(target.parentsText), keptLines(target.surfaceText), deformed);
    return into.slice(0, target.start) + box.join(nl) + nl + into.slice(target.end);
  }
  const box = boxLines(lattice, tag, ['FFD_LEVEL= 0'], ['FFD_PARENTS= 0', 'FFD_CHILDREN= 0'], ['FFD_SURFACE_POINTS= 0'], deformed);
  if (!section.nboxLine) {
    const sep = into === '' || /[\r\n]$/.test(into) ? '' : nl;
    return into + sep + ['FFD_NBOX= 1', 'FFD_NLEVEL= 1', ...box].join(nl) + nl;
  }
  const n = section.boxes.length + 1;
  const head = into.slice(0, section.nboxLine.start) + `FFD_NBOX= ${n}` + into.slice(section.nboxLine.start + section.nboxLine.text.length, section.end);
  const levelFix = section.nlevel === 0 ? head.replace(/FFD_NLEVEL=[^\r\n]*/, 'FFD_NLEVEL= 1') : head;
  const sep = /[\r\n]$/.test(levelFix) ? '' : nl;
  return levelFix + sep + box.join(nl) + nl + into.slice(section.end);
}

export const SU2_FORMAT: LatticeFileFormat = {
  id: 'su2',
  label: 'SU2 FFD box (.su2)',
  extensions: ['.su2'],
  dims: [2, 3],
  read: readSu2,
  write: writeSu2,
};
