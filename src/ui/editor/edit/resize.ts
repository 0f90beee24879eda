/**
 * A lattice resize keeps what it can: control point [i;j] of the new lattice takes the displacement (and weight)
 * of point [i;j] of the old one where that point exists, and the note says which displaced points were dropped.
 */
import { controlIndex, type Lattice } from '../../../core';
import { t } from '../../../i18n';

/** How many dropped points the note names before it says "…". */
const NAMED_DROPS = 6;

/**
 * Copies the displacements (and, when both are NURBS, the weights) of the points [i;j] that exist in both
 * lattices from `from` into `to` (writes into `to`, allocates nothing). Points only `to` has stay undisplaced.
 */
export function carryDisplacements(from: Lattice, to: Lattice): void {
  const [nu, nv] = [Math.min(from.size[0], to.size[0]), Math.min(from.size[1], to.size[1])];
  const dim = from.dim;
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const a = controlIndex(from, i, j);
      const b = controlIndex(to, i, j);
      for (let c = 0; c < dim; c++) to.displacements[b * dim + c] = from.displacements[a * dim + c];
      if (from.weights && to.weights) to.weights[b] = from.weights[a];
    }
}

/** What a resize of `from` to `size` keeps and drops: the displaced points [i;j] (non-zero ΔP or weight ≠ 1). */
export function resizeSummary(from: Lattice, size: readonly number[]): { kept: number; dropped: [number, number][] } {
  const dropped: [number, number][] = [];
  let kept = 0;
  for (let i = 0; i < from.size[0]; i++)
    for (let j = 0; j < from.size[1]; j++) {
      const k = controlIndex(from, i, j);
      let moved = from.weights !== null && from.weights[k] !== 1;
      for (let c = 0; c < from.dim; c++) moved ||= from.displacements[k * from.dim + c] !== 0;
      if (!moved) continue;
      if (i < size[0] && j < size[1]) kept++;
      else dropped.push([i, j]);
    }
  return { kept, dropped };
}

/**
 * The panel's note after a resize: "Size 3×4: kept 9 displacements, dropped 3 (points [3;0], [3;1], [3;2])";
 * null when the old lattice had no displaced point (nothing to keep or drop).
 */
export function resizeNote(from: Lattice, size: readonly number[]): string | null {
  const { kept, dropped } = resizeSummary(from, size);
  if (kept === 0 && dropped.length === 0) return null;
  const head = t('editor.resize.kept', { size: size.join('×'), count: kept });
  if (dropped.length === 0) return t('editor.resize.droppedNone', { head });
  const named = dropped.slice(0, NAMED_DROPS).map(([i, j]) => `[${i};${j}]`);
  if (dropped.length > NAMED_DROPS) named.push('…');
  return t('editor.resize.dropped', { head, count: dropped.length, points: named.join(', ') });
}
