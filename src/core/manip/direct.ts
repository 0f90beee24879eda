/**
 * Direct manipulation — inverse FFD (thesis §2.3.3, §3.1.1; Hsu, Hughes, Kaufman 1992; docs/mathematics.md#direct-manipulation).
 *
 * k constraints "the point at normalised parameters u_c moves by ΔQ_c" (or "moves to X_c", ΔQ_c = X_c − F(u_c))
 * give the linear system B ΔP = ΔQ, B the k×N matrix of basis products (basis-row.ts), ΔP the N×dim control
 * displacements, ΔQ k×dim. Pinned control points are removed from the unknowns (their columns dropped), and so
 * are control points no constraint touches (zero columns get zero displacement in the min-norm solution anyway).
 * The solution is the minimum-Frobenius-norm least-squares one, ΔP = B⁺ΔQ (thesis §2.2.5), B⁺ from the SVD
 * (linalg/pinv.ts). For one constraint B⁺ = Bᵀ/(BBᵀ), i.e. thesis eq. 3.14: ΔP_i = b_i ΔQ / Σ_l b_l².
 *
 * Any basis: with fixed weights a NURBS map is linear in the control points, so the same holds exactly with the
 * rational basis R_i (see basis-row.ts); nothing is linearised.
 *
 * Smooth solutions, symmetry, continuity, locks and extra linear rows (docs/mathematics.md#smooth-direct-manipulation):
 * continuity pins rings (pins.ts); any other option switches to the weighted solve of smooth-solve.ts, which
 * minimises ‖ΔP‖²_W (energy.ts) over the allowed displacements ΔP = T y (reduced-unknowns.ts: pins, locks.ts,
 * symmetry.ts) subject to the point rows and the rows of linear-constraints.ts. Without them (energy 'norm') the
 * min-norm path above runs unchanged, bit for bit. The solve itself lives in direct-solver.ts.
 */
import type { MaxDisplacement } from '../check/spacing';
import type { Lattice } from '../lattice/lattice';
import type { ConstraintConflict } from './conflicts';
import { prepareConstraints, solvePrepared, solverState } from './direct-solver';
import type { EnergySpec } from './energy';
import type { ManipLimitReport } from './limit';
import type { MeasureChange } from './linear-constraints';
import type { LockSpec } from './locks';
import type { NoFoldOptions, NoFoldReport } from './no-fold';
import type { ContinuitySpec, PinSpec } from './pins';
import type { SymmetrySpec } from './symmetry';
import type { Mesh } from '../mesh/mesh';

export interface ManipConstraint {
  /** Normalised parameters (u, v[, w]) ∈ [0, 1]^dim of the point on the deformed surface. */
  at: ArrayLike<number>;
  /** Its displacement ΔQ (dim numbers) … */
  by?: ArrayLike<number>;
  /** … or its target position X: ΔQ = X − F(at). Give exactly one of `by` and `to`. */
  to?: ArrayLike<number>;
}

export interface ManipOptions {
  /** Pinned control points (excluded from the unknowns): 'border', 'boundary' (pins.ts) or a list of indices. */
  pin?: PinSpec;
  /** Also pin the lattice border (shortcut; combines with `pin`). */
  pinBorder?: boolean;
  /**
   * Upper bound on the TOTAL displacement (old + new) of every control point, |ΔP|∞ in spacing units
   * (check/spacing.ts), e.g. 0.48 (Theorem 17). Checked on the min-norm solution; see ManipLimitReport.
   */
  limit?: number;
  /** 'report' (default): keep the min-norm solution and report violations; 'scale': shrink it to fit. */
  onLimit?: 'report' | 'scale';
  /** Singular values ≤ this count as zero (default max(k, n)·ε·σ₁, linalg/pinv.ts). */
  rankTolerance?: number;
  /** The energy ΔP minimises: 'norm' (default, ‖ΔP‖₂), 'membrane' or 'bending' mixed with λ·I (energy.ts). */
  energy?: EnergySpec;
  /** A mirror plane: mirrored control points move mirrored, points on it within it (symmetry.ts). */
  symmetry?: SymmetrySpec;
  /** C⁰/C¹/C² continuity with the undeformed space outside the frame, on every side or per side (pins.ts). */
  continuity?: ContinuitySpec;
  /** The axes control points may move along, for all or per point (locks.ts). */
  lock?: LockSpec;
  /** Embedded world points (flat, dim each) whose deformed barycentre stays put. */
  fixBarycentre?: ArrayLike<number>;
  /** 2D: a closed polygon of embedded world points (flat) whose area is preserved to first order. */
  preserveArea?: ArrayLike<number>;
  /** 3D: a closed triangle mesh of embedded world points whose volume is preserved to first order. */
  preserveVolume?: Mesh;
  /**
   * Fold-free: apply only the largest fraction of ΔP (after `limit` scaling) whose result is proven injective
   * (no-fold.ts; docs/mathematics.md#fold-free-direct-manipulation); true, or the certified test's options.
   */
  noFold?: boolean | NoFoldOptions;
}

/** The residual cᵀΔP of one extra linear row (0 is met). */
export interface LinearRowResidual {
  label: string;
  residual: number;
}

export interface ManipResult {
  /** The new control displacements ΔP (N·dim, zero at pinned and untouched points). */
  delta: Float64Array;
  /** lattice.displacements + delta (a new array; a solver's buffer with directManipulationSolver). */
  displacements: Float64Array;
  constraints: number;
  /**
   * Free control points that influence some constraint (the unknowns; dim coordinates each); with the weighted
   * solve, every free control point (the energy couples them all).
   */
  unknowns: number;
  /** Columns of the reduced system: unknowns·dim for the min-norm path, fewer with locks or symmetry. */
  reducedUnknowns: number;
  /** Pinned control points (pins, border and continuity rings). */
  pinned: number;
  /** Rank of the k × unknowns matrix B, or with the weighted solve of its (k·dim + extra rows) × reduced matrix. */
  rank: number;
  singularValues: Float64Array;
  /** Requested ΔQ, k·dim. */
  requested: Float64Array;
  /** Achieved B ΔP, k·dim. */
  achieved: Float64Array;
  /** ‖B ΔP − ΔQ‖_F against the request. */
  residual: number;
  /** Per constraint ‖(B ΔP − ΔQ)_c‖₂. */
  residuals: Float64Array;
  /** Every constraint met: residual ≤ EXACT_TOLERANCE·max(1, max |ΔQ|) = 1e-10·max(1, max |ΔQ|). */
  exact: boolean;
  conflicts: ConstraintConflict[];
  /** Largest total control displacement in spacing units (after the solve). */
  maxDisplacement: MaxDisplacement;
  limit: ManipLimitReport | null;
  /** The energy used and its λ (0 for norm). */
  energy: { kind: EnergySpec['kind']; lambda: number };
  /** The extra linear rows (barycentre, area, volume) and their residuals cᵀΔP after the step. */
  linear: LinearRowResidual[];
  /** The exact area (2D) or volume (3D) change of the preserved shape after the step; null without one. */
  measure: MeasureChange | null;
  /** With `noFold`: the fraction applied, the proof and where it stopped (no-fold.ts); else null. */
  fold: NoFoldReport | null;
}

/**
 * Solves the direct-manipulation problem (see the module doc). Does NOT modify the lattice: the result carries
 * `delta` and the new `displacements`; applyDirectManipulation writes them. Throws FfdError for malformed
 * constraints (NaN, parameters outside [0, 1], both or neither of by/to), bad options, and when every control
 * point is pinned. Conflicting or unreachable constraints are not errors: they are reported (`exact`, `conflicts`,
 * `residuals`) with the least-squares answer. Allocates; O(N). The solves of one drag (same lattice, start and
 * options) cost less with directManipulationSolver (direct-solver.ts): the minimum-norm path then does work in
 * proportion to the constrained points' supports only.
 */
export function solveDirectManipulation(
  lattice: Lattice,
  constraints: readonly ManipConstraint[],
  options: ManipOptions = {},
): ManipResult {
  const prepared = prepareConstraints(lattice, constraints, null);
  return solvePrepared(solverState(lattice, options), prepared);
}

/**
 * Solves like solveDirectManipulation and ADDS the result to lattice.displacements in place (mutates the
 * lattice; nothing else changes). Returns the result.
 */
export function applyDirectManipulation(
  lattice: Lattice,
  constraints: readonly ManipConstraint[],
  options: ManipOptions = {},
): ManipResult {
  const r = solveDirectManipulation(lattice, constraints, options);
  lattice.displacements.set(r.displacements);
  return r;
}
