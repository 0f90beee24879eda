/** The one-to-one bound on the control displacements, in words (thesis Theorem 17; Lee et al. 1996; Choi & Lee). */
import { displacementBound, type Lattice } from '../../../core';
import { coord } from '../../a11y/labels';

/** One sentence from src/core/check's displacementBound: the largest |ΔP|∞ and what the bound says, if it applies. */
export function controlBoundText(l: Lattice): string {
  const r = displacementBound(l);
  const max = coord(r.maxDisplacement.value);
  if (!r.applicable || r.bound === null) return `max |ΔP|∞ = ${max} lattice steps; the one-to-one bound does not apply: ${r.reason}. det J decides.`;
  const b = coord(r.bound);
  return r.holds
    ? `max |ΔP|∞ = ${max} ${r.inclusive ? '≤' : '<'} ${b}: one-to-one guaranteed (${r.source}).`
    : `max |ΔP|∞ = ${max} > ${b}: the bound no longer guarantees one-to-one; det J decides.`;
}
