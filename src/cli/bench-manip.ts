/**
 * `ffd bench --manip`: the median time of one direct-manipulation solve (what a Direct drag runs per pointer move)
 * for each option variant of MANIP_VARIANTS, on a uniform cubic B-spline lattice (default 16×16) with its centre
 * dragged by a small step (the displacement bound proves it) and by 1.5 spacings (the plain step folds; noFold
 * searches for the proven fraction, docs/mathematics.md#fold-free-direct-manipulation). Not a timed test: the
 * numbers depend on the machine and its load.
 */
import { createLattice, median, solveDirectManipulation, type Lattice, type ManipConstraint, type ManipOptions } from '../core';

/** The option variants timed: one line each (name, options). */
export const MANIP_VARIANTS: readonly { name: string; options: ManipOptions }[] = [
  { name: 'plain (min-norm)', options: {} },
  { name: 'noFold', options: { noFold: true } },
  { name: 'membrane', options: { energy: { kind: 'membrane' } } },
  { name: 'bending', options: { energy: { kind: 'bending' } } },
  { name: 'bending + noFold', options: { energy: { kind: 'bending' }, noFold: true } },
  { name: 'mirror y', options: { symmetry: { axis: 'y' } } },
  { name: 'C¹ at side u0', options: { continuity: { u0: 1 } } },
  { name: 'lock: x only', options: { lock: 'x' } },
];

/** The drags timed, in spacing units along the first axis. */
const DRAGS: readonly { name: string; spacings: number }[] = [
  { name: 'small (0.2 spacing)', spacings: 0.2 },
  { name: 'folding (1.5 spacings)', spacings: 1.5 },
];

export interface ManipBenchRow {
  variant: string;
  drag: string;
  runs: number;
  medianMs: number;
  minMs: number;
  maxMs: number;
  /** noFold: the fraction applied and the certificates run (null for the other variants). */
  fraction: number | null;
  certifications: number | null;
}

/** The lattice of the benchmark: uniform cubic B-spline, `size` control points per axis, spacing 1. */
export function manipBenchLattice(size: readonly number[]): Lattice {
  const dim = size.length as 2 | 3;
  const axes = size.map((n, a) => size.map((_, b) => (a === b ? n - 1 : 0)));
  return createLattice({ dim, size: Array.from(size), basis: 'bspline', degree: 3, knots: 'uniform', frame: { origin: new Array(dim).fill(0), axes } });
}

/** Times every variant on every drag: one warm-up, then `runs` solves each. Allocates. */
export function runManipBenchmark(size: readonly number[], runs: number): ManipBenchRow[] {
  const lattice = manipBenchLattice(size);
  const dim = lattice.dim;
  const rows: ManipBenchRow[] = [];
  for (const drag of DRAGS) {
    const by = new Array(dim).fill(0);
    by[0] = drag.spacings;
    const constraints: ManipConstraint[] = [{ at: new Array(dim).fill(0.5), by }];
    for (const v of MANIP_VARIANTS) {
      let r = solveDirectManipulation(lattice, constraints, v.options);
      const times: number[] = [];
      for (let i = 0; i < runs; i++) {
        const t0 = performance.now();
        r = solveDirectManipulation(lattice, constraints, v.options);
        times.push(performance.now() - t0);
      }
      rows.push({
        variant: v.name,
        drag: drag.name,
        runs,
        medianMs: median(times),
        minMs: Math.min(...times),
        maxMs: Math.max(...times),
        fraction: r.fold ? r.fold.fraction : null,
        certifications: r.fold ? r.fold.certifications : null,
      });
    }
  }
  return rows;
}
