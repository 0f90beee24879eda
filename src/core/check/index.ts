/** Injectivity checks: displacement bounds, sampled and certified Jacobian determinant. */
export {
  LEE_2D_BOUND,
  CHOI_LEE_K2,
  CHOI_LEE_K3,
  CHOI_LEE_3D_BOUND,
  boundNotApplicableReason,
  displacementBound,
  type DisplacementBoundReport,
} from './bound';
export {
  GRID_TOLERANCE,
  latticeSpacing,
  displacementInSpacingUnits,
  maxDisplacement,
  type LatticeSpacing,
  type MaxDisplacement,
} from './spacing';
export { evaluateJacobian, jacobianAt, frameOrientation, type JacobianAt } from './jacobian';
export {
  jacobianGrid,
  sampleJacobian,
  JACOBIAN_SUMMATIONS,
  type JacobianGridOptions,
  type JacobianSummation,
  type FoldedSample,
  type JacobianSampleOptions,
  type JacobianSampleReport,
} from './jacobian-grid';
export {
  CERTIFY_TOLERANCE,
  certifyJacobian,
  cellCounts,
  jacobianDeterminantPatch,
  spanExtraction,
  type CertifiedVerdict,
  type CertifyOptions,
  type CertifiedReport,
} from './certify';
export { evaluatePatch, type Patch } from './bernstein-patch';
export { checkInjectivity, type InjectivityOptions, type InjectivityReport } from './report';
