/**
 * The quadratic energies of smooth direct manipulation (docs/mathematics.md#smooth-direct-manipulation):
 * ΔP minimises ‖ΔP‖²_W = Σ_axes ΔP_·,aᵀ W ΔP_·,a subject to the constraints, with W an N×N matrix on the control
 * points (the same for every coordinate):
 *   norm      W = I (the minimum-norm solution of the thesis, eq. 3.14);
 *   membrane  W = Σ_a D₁,aᵀD₁,a + λI, D₁,a the first differences along lattice axis a (null space: constants);
 *   bending   W = Σ_a D₂,aᵀD₂,a + 2 Σ_(a<b) D_ab,aᵀD_ab + λI, second differences along each axis and the mixed
 *             ones (the discrete thin-plate energy f_uu² + 2f_uv² + f_vv²; null space: affine functions of the
 *             lattice index).
 * Differences are taken in index units (one lattice step = 1). λ > 0 makes W positive definite.
 */
import { FfdError } from '../errors';
import { controlCount, type Lattice } from '../lattice/lattice';

export type EnergyKind = 'norm' | 'membrane' | 'bending';
export const ENERGY_KINDS: readonly EnergyKind[] = ['norm', 'membrane', 'bending'];

export interface EnergySpec {
  kind: EnergyKind;
  /** Weight of the identity mixed into membrane and bending (default DEFAULT_LAMBDA; 0 allowed where pins remove the null space). */
  lambda?: number;
}

/** The default λ: small enough that the energy decides, large enough that W is well conditioned (cond ≲ 10⁵). */
export const DEFAULT_LAMBDA = 1e-3;

/** The energy of a spec after validation: kind and λ (0 for norm). Throws FfdError naming the field. */
export function validateEnergy(spec: EnergySpec | undefined): { kind: EnergyKind; lambda: number } {
  if (spec === undefined) return { kind: 'norm', lambda: 0 };
  if (!spec || typeof spec !== 'object') throw new FfdError('energy', spec, 'must be {kind: "norm" | "membrane" | "bending", lambda?}');
  if (!ENERGY_KINDS.includes(spec.kind)) throw new FfdError('energy.kind', spec.kind, `must be one of ${ENERGY_KINDS.join(', ')}`);
  const lam = spec.lambda;
  if (spec.kind === 'norm') {
    if (lam !== undefined) throw new FfdError('energy.lambda', lam, 'applies to membrane and bending only (norm is W = I)');
    return { kind: 'norm', lambda: 0 };
  }
  if (lam !== undefined && (typeof lam !== 'number' || !Number.isFinite(lam) || lam < 0))
    throw new FfdError('energy.lambda', lam, 'must be a finite number ≥ 0');
  return { kind: spec.kind, lambda: lam ?? DEFAULT_LAMBDA };
}

/** Adds c·s·sᵀ to the dense N×N matrix w for the stencil (indices, coefficients). Allocates nothing. */
function addStencil(w: Float64Array, n: number, idx: readonly number[], coef: readonly number[], c: number): void {
  for (let p = 0; p < idx.length; p++)
    for (let q = 0; q < idx.length; q++) w[idx[p] * n + idx[q]] += c * coef[p] * coef[q];
}

/**
 * The dense N×N matrix W of the energy (row-major), N = controlCount(lattice). Allocates it.
 */
export function energyMatrix(lattice: Lattice, kind: EnergyKind, lambda: number): Float64Array {
  const n = controlCount(lattice);
  const w = new Float64Array(n * n);
  const dim = lattice.dim;
  const size = [lattice.size[0], lattice.size[1], dim === 3 ? lattice.size[2] : 1];
  const stride = [size[1] * size[2], size[2], 1];
  const diag = kind === 'norm' ? 1 : lambda;
  for (let i = 0; i < n; i++) w[i * n + i] += diag;
  if (kind === 'norm') return w;
  const m = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    m[0] = Math.floor(i / stride[0]);
    m[1] = Math.floor(i / stride[1]) % size[1];
    m[2] = i % size[2];
    for (let a = 0; a < dim; a++) {
      if (kind === 'membrane') {
        if (m[a] + 1 < size[a]) addStencil(w, n, [i, i + stride[a]], [-1, 1], 1);
      } else {
        if (m[a] + 2 < size[a]) addStencil(w, n, [i, i + stride[a], i + 2 * stride[a]], [1, -2, 1], 1);
        for (let b = a + 1; b < dim; b++)
          if (m[a] + 1 < size[a] && m[b] + 1 < size[b])
            addStencil(w, n, [i, i + stride[a], i + stride[b], i + stride[a] + stride[b]], [1, -1, -1, 1], 2);
      }
    }
  }
  return w;
}
