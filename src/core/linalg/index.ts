/** Small dense linear algebra: matrices (row-major Float64Array), SVD, pseudoinverse, skeleton decomposition. */
export {
  type Matrix,
  matrix,
  fromRows,
  toRows,
  clone,
  identity,
  transpose,
  multiply,
  sub,
  scale,
  maxAbs,
  frobeniusNorm,
  maxAbsDiff,
  selectColumns,
  shapeOf,
  assertMatrix,
  assertFinite,
} from './matrix';
export { type Svd, svd, svdReconstruct, EPS, MAX_SWEEPS } from './svd';
export {
  type PenroseResiduals,
  pinv,
  pinvOfSvd,
  rank,
  rankOfSingularValues,
  defaultRankTol,
  pinvFullRowRank,
  pinvFullColRank,
  inverse,
  solveMinNorm,
  penroseResiduals,
} from './pinv';
export { type Cholesky, cholesky, forwardSubstitute, backSubstituteTransposed } from './cholesky';
export {
  type Rref,
  type Skeleton,
  type SkeletonOptions,
  rref,
  skeleton,
  THESIS_SKELETON_EXAMPLE,
} from './skeleton';
