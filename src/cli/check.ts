/**
 * `ffd check`: injectivity report (JSON) — the displacement bound (Theorem 17 / Choi & Lee) or why it does not
 * apply, the sampled Jacobian determinant (`--density H`), and the certified Bernstein-form verdict
 * (`--subdivisions N`).
 */
import { checkInjectivity, MAX_CHECK_DENSITY, MAX_CHECK_SUBDIVISIONS, type Lattice } from '../core';
import { intFlag, type FlagSpec, type ParsedArgs } from './args';

export const CHECK_FLAGS: Record<string, FlagSpec> = {
  density: { value: true },
  subdivisions: { value: true },
};

export function runCheck(lattice: Lattice, args: ParsedArgs): void {
  const density = intFlag(args, 'density', 8, 1, MAX_CHECK_DENSITY);
  const maxSubdivisions = intFlag(args, 'subdivisions', 8, 0, MAX_CHECK_SUBDIVISIONS);
  const r = checkInjectivity(lattice, { density, maxSubdivisions, maxLocations: 10 });
  const b = r.bound;
  const j = r.jacobian;
  const c = r.certified;
  const doc = {
    format: 'ffd-lab-check',
    version: 1,
    dim: lattice.dim,
    basis: lattice.basis,
    bound: {
      applicable: b.applicable,
      reason: b.reason,
      value: b.bound,
      comparison: b.applicable ? (b.inclusive ? '<=' : '<') : null,
      source: b.applicable ? b.source : null,
      spacing: b.spacing,
      maxDisplacement: b.maxDisplacement.value,
      maxAt: b.maxDisplacement.multiIndex,
      maxAxis: b.maxDisplacement.axis,
      holds: b.holds,
      note: 'sufficient, not necessary: "holds: false" proves nothing',
    },
    jacobian: {
      counts: j.counts,
      samples: j.samples,
      orientation: j.orientation,
      frameOrientation: j.frameOrientation,
      mirrorsFrame: j.orientation !== j.frameOrientation,
      min: j.min,
      max: j.max,
      minAt: j.minAt,
      maxAt: j.maxAt,
      foldedSamples: j.foldedSamples,
      foldedFraction: j.foldedFraction,
      cells: j.cells,
      foldedCells: j.foldedCells,
      foldedCellFraction: j.foldedCellFraction,
      folded: j.locations,
    },
    certified: {
      verdict: c.verdict,
      ...(c.location ? { location: c.location } : {}),
      ...(c.value !== undefined ? { value: c.value } : {}),
      globallyInjective: c.globallyInjective,
      claim: c.claim,
      subdivisions: c.subdivisions,
      maxSubdivisions: c.maxSubdivisions,
      patches: c.patches,
      cells: c.cells,
      degree: c.degree,
      rational: c.rational,
    },
  };
  process.stdout.write(JSON.stringify(doc, null, 2) + '\n');
}
