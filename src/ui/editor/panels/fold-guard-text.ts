/**
 * The Direct guard's verdict in words (2D panel and the 3D tab): which test proved the drag fold-free and how much
 * of it was applied (core/manip/no-fold.ts; docs/mathematics.md#fold-free-direct-manipulation).
 */
import type { NoFoldReport } from '../../../core';

/** The test that proved the applied step, in a few words. */
function testName(f: NoFoldReport): string {
  if (f.test === 'certified-det-j') return 'certified fold-free (Bernstein det J)';
  return /1\/K₃/.test(f.claim) ? 'fold-free by the 1/K₃ ≈ 0.4033 bound (Choi & Lee)' : 'fold-free by the 0.48 bound (Theorem 17)';
}

/** The percentage of the drag applied, as the panel prints it: "62 %" (never 100 % for a step that stopped). */
export function dragPercent(fraction: number): string {
  const p = Math.floor(fraction * 1000) / 10;
  return `${Number.isInteger(p) ? p.toFixed(0) : p.toFixed(1)} %`;
}

/**
 * One line: "the whole drag: certified fold-free (Bernstein det J)", "stopped at 62 % of the drag: certified
 * fold-free (Bernstein det J); beyond it the surface folds", or why the guard held the lattice still.
 */
export function foldGuardText(f: NoFoldReport): string {
  if (f.status === 'full') return `the whole drag: ${testName(f)}`;
  if (f.status === 'start-not-proven')
    return `held still: the lattice is not certified fold-free before this drag (${f.stop?.verdict ?? 'folded'}), so the guard moves nothing — turn the guard off to move it`;
  const beyond = f.undecided ? 'beyond it the certified test is undecided (it may not fold, but is not proven)' : 'beyond it the surface folds';
  return `stopped at ${dragPercent(f.fraction)} of the drag: ${testName(f)}; ${beyond}`;
}
