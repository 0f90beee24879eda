/**
 * The weighted minimum-norm solve of direct manipulation (docs/mathematics.md#smooth-direct-manipulation): on the
 * reduced unknowns ΔP = T y, minimise ‖A y − b‖₂ and, among the minimisers, yᵀ W_r y with W_r = Tᵀ(W ⊗ I_dim)T.
 * With the Cholesky factor W_r = L Lᵀ and z = Lᵀ y this is the minimum-norm least-squares z = (A L⁻ᵀ)⁺ b (SVD,
 * linalg/pinv.ts), y = L⁻ᵀ z — the same as y = W_r⁻¹Aᵀ(A W_r⁻¹Aᵀ)⁺b, without squaring A's condition number.
 * A stacks the point rows (constraint c, axis a: b_c ⊗ e_a) and the extra linear rows (linear-constraints.ts).
 */
import { FfdError } from '../errors';
import type { Lattice } from '../lattice/lattice';
import { backSubstituteTransposed, cholesky, forwardSubstitute } from '../linalg/cholesky';
import { matrix } from '../linalg/matrix';
import { defaultRankTol, pinvOfSvd, rankOfSingularValues } from '../linalg/pinv';
import { svd } from '../linalg/svd';
import type { ConstraintRows } from './basis-row';
import type { LinearRow } from './linear-constraints';
import type { ReducedUnknowns } from './reduced-unknowns';

export interface WeightedSolve {
  /** The reduced solution y (T.count numbers). */
  y: Float64Array;
  /** Rank and singular values of A L⁻ᵀ (rows: k·dim point rows, then the extra rows). */
  rank: number;
  singularValues: Float64Array;
  rows: number;
}

/**
 * Solves for y. `W` is the N×N energy matrix (energy.ts), `dq` the k·dim requested displacements, `extra` the
 * linear rows (target 0). Throws FfdError when W_r is not positive definite (λ = 0 and a null-space motion of the
 * energy that no pin removes). Allocates.
 */
export function solveWeighted(
  lattice: Lattice,
  rows: ConstraintRows,
  dq: Float64Array,
  extra: readonly LinearRow[],
  W: Float64Array,
  T: ReducedUnknowns,
  tolerance: number | undefined,
): WeightedSolve {
  const dim = lattice.dim;
  const N = W.length === 0 ? 0 : Math.round(Math.sqrt(W.length));
  const m = T.count;
  const k = rows.len.length;
  const r = k * dim + extra.length;
  const { point, partner, vec, mirrorVec } = T;

  // W_r = Tᵀ (W ⊗ I) T, summed over the non-zeros of W: column p touches its representative (vector t_p) and its
  // mirror partner (R t_p); colsAt lists the columns touching each control point.
  const colsAt: number[][] = Array.from({ length: N }, () => []);
  for (let p = 0; p < m; p++) {
    colsAt[point[p]].push(p);
    if (partner[p] >= 0) colsAt[partner[p]].push(p);
  }
  const at = (q: number, k: number) => (point[q] === k ? vec : mirrorVec);
  const Wr = matrix(m, m);
  for (let p = 0; p < m; p++)
    for (let side = 0; side < 2; side++) {
      const i = side === 0 ? point[p] : partner[p];
      if (i < 0) continue;
      const vp = side === 0 ? vec : mirrorVec;
      for (let k = 0; k < N; k++) {
        const wik = W[i * N + k];
        if (wik === 0) continue;
        for (const q of colsAt[k]) {
          const vq = at(q, k);
          let d = 0;
          for (let a = 0; a < dim; a++) d += vp[p * dim + a] * vq[q * dim + a];
          Wr.data[p * m + q] += wik * d;
        }
      }
    }
  let L;
  try {
    L = cholesky(Wr, 'energy');
  } catch (e) {
    if (e instanceof FfdError)
      throw new FfdError('energy.lambda', 0, `must be > 0 here: the energy has a null space (constants for membrane, affine motions for bending) that the pins do not remove (${e.rule})`);
    throw e;
  }

  // A (r × m) in the reduced unknowns, then C = A L⁻ᵀ row by row: row c of C is L⁻¹ (row c of A)ᵀ.
  const full = new Float64Array(N * dim);
  const C = matrix(r, m);
  const b = new Float64Array(r);
  const { idx, val, len, stride } = rows;
  const row = new Float64Array(m);
  for (let c = 0; c < r; c++) {
    full.fill(0);
    if (c < k * dim) {
      const con = Math.floor(c / dim), a = c % dim;
      for (let e = 0; e < len[con]; e++) full[idx[con * stride + e] * dim + a] += val[con * stride + e];
      b[c] = dq[c];
    } else full.set(extra[c - k * dim].coef);
    for (let p = 0; p < m; p++) {
      let s = 0;
      for (let a = 0; a < dim; a++) {
        s += full[point[p] * dim + a] * vec[p * dim + a];
        if (partner[p] >= 0) s += full[partner[p] * dim + a] * mirrorVec[p * dim + a];
      }
      row[p] = s;
    }
    forwardSubstitute(L, row);
    C.data.set(row, c * m);
  }
  const dec = svd(C);
  const sv = dec.S;
  const tol = tolerance ?? defaultRankTol(r, m, sv.length > 0 ? sv[0] : 0);
  const Cp = pinvOfSvd(dec, r, m, tol);
  const y = new Float64Array(m);
  for (let p = 0; p < m; p++) {
    let s = 0;
    for (let c = 0; c < r; c++) s += Cp.data[p * r + c] * b[c];
    y[p] = s;
  }
  backSubstituteTransposed(L, y);
  return { y, rank: rankOfSingularValues(sv, tol), singularValues: sv, rows: r };
}
