/**
 * `ffd bench --manip`: the median time of one direct-manipulation solve (what a Direct drag runs per pointer move)
 * for each option variant of MANIP_VARIANTS, on a uniform cubic B-spline lattice (default 16×16) with its centre
 * dragged by a small step (the displacement bound proves it) and by 1.5 spacings (the plain step folds; noFold
 * searches for the proven fraction, docs/mathematics.md#fold-free-direct-manipulation); and how one point's drag
 * scales with the lattice size (runManipScaling). Not a timed test: the numbers depend on the machine and its load.
 */
import { createLattice, directManipulationSolver, median, solveDirectManipulation, type Lattice, type ManipConstraint, type ManipOptions } from '../core';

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

/** The lattice sizes of the size-scaling table: n×n uniform cubic. */
export const MANIP_SCALING_SIZES: readonly number[] = [8, 16, 32, 64];

/**
 * The ways a one-constraint drag is solved in the scaling table, and how far the drag goes (spacings along x): 0.2
 * stays within the 0.48 bound; the noFold drag to 1.5 spacings folds from about 0.65 on, so its later steps stop
 * at the proven fraction and run the certified det J test.
 */
const SCALING_WAYS: readonly { name: string; solver: boolean; options: ManipOptions; reach: number }[] = [
  { name: 'solveDirectManipulation', solver: false, options: {}, reach: 0.2 },
  { name: 'solver (one drag)', solver: true, options: {}, reach: 0.2 },
  { name: 'solver, limit 0.48', solver: true, options: { limit: 0.48 }, reach: 0.2 },
  { name: 'solver, noFold, to 1.5', solver: true, options: { noFold: true }, reach: 1.5 },
];

/** Solves per timed batch (the timer's resolution is far coarser than one solve). */
export const MANIP_SCALING_BATCH = 20;

export interface ManipScaling {
  sizes: number[];
  ways: string[];
  /** Median ms per solve: medianMs[size][way]. */
  medianMs: number[][];
  /** medianMs of the largest size over the smallest, per way. */
  ratio: number[];
}

/**
 * One point dragged on n×n uniform cubic lattices, n from MANIP_SCALING_SIZES: the median ms per solve of each way
 * (a fresh solveDirectManipulation per step, one directManipulationSolver per drag, with the limit), `rounds`
 * interleaved rounds of MANIP_SCALING_BATCH drag steps after a warm-up. Allocates.
 */
export function runManipScaling(rounds: number): ManipScaling {
  const sizes = Array.from(MANIP_SCALING_SIZES);
  const lattices = sizes.map((n) => manipBenchLattice([n, n]));
  const solvers = lattices.map((l) => SCALING_WAYS.map((w) => (w.solver ? directManipulationSolver(l, w.options) : null)));
  const steps = SCALING_WAYS.map((w) =>
    Array.from({ length: MANIP_SCALING_BATCH }, (_, j): ManipConstraint[] => [{ at: [0.5, 0.5], by: [(w.reach * (j + 1)) / MANIP_SCALING_BATCH, 0] }]),
  );
  const batch = (s: number, w: number): number => {
    const solver = solvers[s][w];
    const t0 = performance.now();
    for (const c of steps[w]) {
      if (solver) solver.solve(c);
      else solveDirectManipulation(lattices[s], c, SCALING_WAYS[w].options);
    }
    return (performance.now() - t0) / MANIP_SCALING_BATCH;
  };
  const times = sizes.map(() => SCALING_WAYS.map(() => [] as number[]));
  for (let r = -1; r < rounds; r++)
    for (let s = 0; s < sizes.length; s++)
      for (let w = 0; w < SCALING_WAYS.length; w++) {
        const ms = batch(s, w);
        if (r >= 0) times[s][w].push(ms);
      }
  const medianMs = times.map((row) => row.map((t) => median(t)));
  return {
    sizes,
    ways: SCALING_WAYS.map((w) => w.name),
    medianMs,
    ratio: SCALING_WAYS.map((_, w) => medianMs[sizes.length - 1][w] / medianMs[0][w]),
  };
}
