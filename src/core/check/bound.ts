/**
 * The sufficient displacement bounds for uniform cubic B-spline lattices (thesis §2.3.2, Theorem 17; docs/mathematics.md#displacement-bounds).
 *
 * 2D: Lee, Wolberg, Chwa, Shin, "Image metamorphosis with scattered feature constraints", IEEE TVCG 2 (1996):
 *   if every control displacement satisfies |ΔP_ij|∞ ≤ 0.48 (spacing units), the map is one-to-one (the thesis's
 *   Theorem 17 with "≤"; the proof sketch shows x_u > |x_v|, y_v > |y_u|, hence det J > 0 on the whole domain).
 * 3D: Choi, Lee, "Injectivity conditions of 2D and 3D uniform cubic B-spline functions", Graphical Models 62
 *   (2000) 411–427: locally injective everywhere if every component |Δx|, |Δy|, |Δz| < 1/K₃ spacing, K₃ ≈ 2.479472335,
 *   1/K₃ ≈ 0.4033. (The same paper gives 1/K₂ ≈ 0.4887 for 2D, K₂ ≈ 2.046392675.) The digits of K₂, K₃ are those
 *   reproduced by registration codes that implement the paper (e.g. A. Klein's `pirt`); the paper's own text was not
 *   available to check them against.
 *
 * Both are SUFFICIENT, not necessary: a lattice beyond the bound may still be injective (use the Jacobian checks).
 * They hold only for uniform cubic B-splines (every knot interval equal, also outside the domain, degree 3 on every
 * axis) over an undeformed lattice that is an affine grid; for every other lattice the report says "not applicable".
 */
import { controlCount, type Lattice } from '../lattice/lattice';
import { latticeSpacing, maxDisplacement, type LatticeSpacing, type MaxDisplacement } from './spacing';

/** Lee et al. 1996 / thesis Theorem 17: 2D bound, inclusive (|ΔP|∞ ≤ 0.48). */
export const LEE_2D_BOUND = 0.48;
/** Choi & Lee 2000, the constant K₃ of the 3D condition (as reproduced by implementations, see the module doc). */
export const CHOI_LEE_K3 = 2.479472335;
/** Choi & Lee 2000: 3D bound 1/K₃ ≈ 0.4033116, strict (|Δ| < 1/K₃). */
export const CHOI_LEE_3D_BOUND = 1 / CHOI_LEE_K3;

export interface DisplacementBoundReport {
  applicable: boolean;
  /** Why the bound does (not) apply, in words. */
  reason: string;
  /** The bound in spacing units (null when not applicable). */
  bound: number | null;
  /** True for "≤ bound" (Theorem 17), false for "< bound" (Choi & Lee). */
  inclusive: boolean;
  source: string;
  /** Largest control displacement in spacing units (reported also when the bound does not apply). */
  maxDisplacement: MaxDisplacement;
  /** How the spacing was measured (see LatticeSpacing.kind). */
  spacing: LatticeSpacing['kind'];
  /** Whether the sufficient condition holds (null when not applicable). It proves det J > 0; false proves nothing. */
  holds: boolean | null;
}

/** Why the bound does not apply to this lattice, or null when it does. */
function boundNotApplicableReason(lattice: Lattice, spacing: LatticeSpacing = latticeSpacing(lattice)): string | null {
  if (lattice.basis === 'bernstein') return 'the bound is for uniform cubic B-spline lattices; this is a Bernstein (Bézier) lattice';
  if (lattice.basis === 'nurbs') {
    const w = lattice.weights!;
    for (let i = 1; i < controlCount(lattice); i++)
      if (w[i] !== w[0]) return 'the bound is for uniform cubic B-splines; these NURBS weights are not all equal';
  }
  for (let a = 0; a < lattice.dim; a++) {
    if (lattice.degree[a] !== 3) return `the bound is for cubic B-splines; axis ${'uvw'[a]} has degree ${lattice.degree[a]}`;
    const k = lattice.knots[a];
    const h = k[1] - k[0];
    for (let i = 1; i < k.length; i++)
      if (!(Math.abs(k[i] - k[i - 1] - h) <= 1e-12 * Math.abs(k[k.length - 1] - k[0])) || !(h > 0))
        return `the bound is for uniform B-splines (all knot intervals equal); the ${lattice.knotKind} knots of axis ${'uvw'[a]} are not`;
  }
  if (spacing.kind !== 'lattice') return 'the undeformed control points do not form an affine grid, so there is no lattice spacing';
  return null;
}

/**
 * The displacement bound of Theorem 17 (2D, 0.48) or Choi & Lee (3D, 1/K₃) checked on the lattice's current
 * displacements. Allocates the report.
 */
export function displacementBound(lattice: Lattice): DisplacementBoundReport {
  const spacing = latticeSpacing(lattice);
  const max = maxDisplacement(lattice, spacing);
  const why = boundNotApplicableReason(lattice, spacing);
  if (why !== null)
    return { applicable: false, reason: why, bound: null, inclusive: true, source: '', maxDisplacement: max, spacing: spacing.kind, holds: null };
  if (lattice.dim === 2)
    return {
      applicable: true,
      reason: 'uniform cubic B-spline lattice (2D): |ΔP|∞ ≤ 0.48 spacing is sufficient for a one-to-one map',
      bound: LEE_2D_BOUND,
      inclusive: true,
      source: 'Lee, Wolberg, Chwa, Shin, IEEE TVCG 2 (1996); thesis Theorem 17',
      maxDisplacement: max,
      spacing: spacing.kind,
      // 1e-12 absorbs the rounding of the spacing-unit conversion; it is covered by Choi & Lee's 1/K₂ ≈ 0.4887.
      holds: max.value <= LEE_2D_BOUND + 1e-12,
    };
  return {
    applicable: true,
    reason: 'uniform cubic B-spline lattice (3D): every |ΔP| component < 1/K₃ ≈ 0.4033 spacing is sufficient for local injectivity',
    bound: CHOI_LEE_3D_BOUND,
    inclusive: false,
    source: 'Choi, Lee, Graphical Models 62 (2000) 411–427, K₃ = 2.479472335',
    maxDisplacement: max,
    spacing: spacing.kind,
    holds: max.value < CHOI_LEE_3D_BOUND,
  };
}
