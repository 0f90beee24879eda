/** The conflicts of a direct-manipulation request: constraints that cannot all be met, and why. */
import type { Lattice } from '../lattice/lattice';
import type { ConstraintRows } from './basis-row';

export interface ConstraintConflict {
  /** Constraint indices (in the order given). */
  constraints: number[];
  reason: string;
}

/**
 * Why constraints are not met: the same point asked to move differently, a point whose support is all pinned,
 * and (unscaled) linearly dependent constraints with inconsistent targets. `tol` is the residual that counts as
 * met. Allocates the list.
 */
export function findConflicts(
  lattice: Lattice,
  params: Float64Array,
  dq: Float64Array,
  rows: ConstraintRows,
  pinned: Uint8Array,
  residuals: Float64Array,
  tol: number,
  /** The rank of the solved system, said as a comparison ("rank 1 < 2 constraints", "rank 5 of 7 rows"). */
  rankNote: string,
  scale: number,
): ConstraintConflict[] {
  const dim = lattice.dim;
  const k = residuals.length;
  const { idx: rowIdx, val: rowVal, len: rowLen, stride: S } = rows;
  const conflicts: ConstraintConflict[] = [];
  const covered = new Uint8Array(k);
  const fmt = (c: number) => Array.from(params.subarray(c * dim, (c + 1) * dim)).join(', ');
  // The same parameters asked to move differently.
  for (let c = 0; c < k; c++) {
    if (covered[c]) continue;
    const group = [c];
    for (let d = c + 1; d < k; d++) {
      let same = true;
      for (let a = 0; a < dim && same; a++) same = params[c * dim + a] === params[d * dim + a];
      if (same) group.push(d);
    }
    if (group.length < 2) continue;
    let differ = false;
    for (const d of group)
      for (let a = 0; a < dim; a++) if (Math.abs(dq[d * dim + a] - dq[c * dim + a]) > tol) differ = true;
    if (differ) {
      group.forEach((d) => (covered[d] = 1));
      conflicts.push({
        constraints: group,
        reason: `the same point (${fmt(c)}) is asked to move by different displacements; the least-squares answer moves it by their mean`,
      });
    }
  }
  for (let c = 0; c < k; c++) {
    if (covered[c]) continue;
    let free = 0;
    for (let e = 0; e < rowLen[c]; e++) if (!pinned[rowIdx[c * S + e]] && rowVal[c * S + e] !== 0) free++;
    let moving = false;
    for (let a = 0; a < dim; a++) if (dq[c * dim + a] !== 0) moving = true;
    if (free === 0 && moving) {
      covered[c] = 1;
      conflicts.push({
        constraints: [c],
        reason: `no free control point influences the point at (${fmt(c)}): every control point of its support is pinned`,
      });
    }
  }
  if (scale === 1) {
    const rest: number[] = [];
    for (let c = 0; c < k; c++) if (!covered[c] && residuals[c] > tol) rest.push(c);
    if (rest.length > 0)
      conflicts.push({
        constraints: rest,
        reason: `these constraints are linearly dependent (${rankNote}) with inconsistent targets; the least-squares answer misses them`,
      });
  }
  return conflicts;
}
