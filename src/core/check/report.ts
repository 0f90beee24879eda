/** All injectivity checks of a lattice in one report (what `ffd check` prints). */
import type { Lattice } from '../lattice/lattice';
import { displacementBound, type DisplacementBoundReport } from './bound';
import { certifyJacobian, type CertifiedReport, type CertifyOptions } from './certify';
import { sampleJacobian, type JacobianSampleOptions, type JacobianSampleReport } from './jacobian-grid';

export interface InjectivityReport {
  /** The sufficient displacement bound (Theorem 17 / Choi & Lee), or why it does not apply. */
  bound: DisplacementBoundReport;
  /** det J sampled on a dense grid. */
  jacobian: JacobianSampleReport;
  /** The certified Bernstein-form test of det J. */
  certified: CertifiedReport;
}

export interface InjectivityOptions extends JacobianSampleOptions, CertifyOptions {}

/** Runs displacementBound, sampleJacobian and certifyJacobian with the same orientation. Allocates the report. */
export function checkInjectivity(lattice: Lattice, options: InjectivityOptions = {}): InjectivityReport {
  const bound = displacementBound(lattice);
  const jacobian = sampleJacobian(lattice, options);
  const certified = certifyJacobian(lattice, { ...options, orientation: jacobian.orientation });
  return { bound, jacobian, certified };
}
