/**
 * FFD Lab core: the public API (pure TypeScript, f64 reference). Everything here is documented in the README's
 * "The library" section; what is not listed is internal to src/core. Parameters are normalised (u ∈ [0, 1] per
 * axis) wherever a function takes parameters.
 */

// Errors and limits.
export { FfdError } from './errors';
export {
  MAX_INPUT_BYTES,
  MAX_MESH_FILE_CHARS,
  MAX_MESH_VERTICES,
  MAX_MESH_TRIANGLES,
  MAX_POINTS_FILE_BYTES,
  MAX_MAP_POINTS,
  MAX_JSON_DEPTH,
  MAX_SIZE_PER_AXIS,
  MAX_CONTROL_POINTS,
  MAX_DEGREE,
  MAX_CURVE_DIM,
  MAX_WEIGHT_RATIO,
  MAX_DENSITY,
  MAX_GRID_POINTS,
  MAX_GRID_COUNT,
  MAX_BENCH_GRID_COUNT,
  MAX_BENCH_POINTS,
  MAX_WORK_BYTES,
  MAX_DOCUMENT_CHARS,
  MAX_JACOBIAN_SAMPLES,
  MAX_CHECK_DENSITY,
  MAX_CHECK_SUBDIVISIONS,
  MAX_SENSITIVITY_ENTRIES,
  MAX_NAME_CHARS,
  STREAM_SLAB_POINTS,
  MAX_STREAM_POINTS,
  EDITOR_MAX_SIZE_PER_AXIS,
  EDITOR_MAX_DEGREE,
  COMPARE_MAX_DENSITY,
  EDITOR_MAX_DENSITY,
  EDITOR_MAX_GRID_AXIS,
  EDITOR_MAX_GRID_POINTS,
  LINK_MAX_STATE_BYTES,
  LINK_MAX_CHARS,
  PAGE_3D_MAX_SIZE_PER_AXIS,
  PAGE_3D_MAX_DEGREE,
  PAGE_3D_MAX_TRIANGLES,
  EDITOR_SCENE_LIMITS,
  PAGE_3D_SCENE_LIMITS,
  type SceneLimits,
} from './limits';

// Basis functions: Bernstein, the classic cubics, B-splines.
export { binomial, bernstein, bernsteinAll, bernsteinDerivAll } from './basis/bernstein';
export { fergusonBasis, bezierCubicBasis, coonsBasis, coonsBasisDeriv } from './basis/classic';
export { findSpan, findSpanUniform, lastSpan, basisFuns, basisFunsDeriv, coxDeBoor } from './basis/bspline';

// Knot vectors.
export {
  clampedUniformKnots,
  uniformKnots,
  validateKnots,
  validateDegreeAndSize,
  knotDomain,
  knotMultiplicity,
  grevilleAbscissae,
  hasUniformDomain,
} from './basis/knots';

// Curves: Bézier, B-spline and NURBS, de Boor's algorithm, knot insertion.
export { deBoorPoint } from './curve/deboor';
export { bezierPoint, deCasteljau, deCasteljauLevels } from './curve/bezier';
export {
  createBSplineCurve,
  curveDomain,
  curvePoint,
  curvePointDeBoor,
  curveDerivative,
  type BSplineCurve,
  type BSplineCurveInit,
} from './curve/bspline-curve';
export { insertKnot, deBoorLevels, type DeBoorScheme } from './curve/knot-insertion';

// Lattices and frames.
export {
  createLattice,
  cloneLattice,
  controlCount,
  controlIndex,
  controlMultiIndex,
  deformedControlPoints,
  isBezierLattice,
  BASIS_KINDS,
  PLACEMENTS,
  type BasisKind,
  type KnotKind,
  type Placement,
  type Lattice,
  type LatticeOptions,
} from './lattice/lattice';
export { createFrame, defaultFrame, frameDeterminant, worldToLocal, localToWorld, type Frame } from './lattice/frame';

// Evaluation: dense grids of normalised parameters, one point, the per-axis basis tables.
export { gridCounts, validateCounts, sampleAt, gridParameters, evaluationControl, OUTPUT_KINDS, type EvaluationControl, type OutputKind } from './lattice/grid';
export { evaluateGrid, validateRows, METHODS, type Method, type EvaluateOptions, type RowRange } from './lattice/evaluate';
export { gridSlabs, slabRanges, slabRowCount, splitRows, type GridSlab, type GridSlabOptions } from './lattice/grid-slabs';
export { assertBezierLattice } from './lattice/eval-bernstein';
export { axisBasisTable, type AxisBasisTable } from './lattice/basis-table';

// Mapping: world points through the deformation, one point at normalised parameters.
export { mapPoints, evaluateAtNormalised, type MapResult } from './lattice/map';

// Sensitivities: ∂X/∂P and ∂X/∂w of embedded points as sparse CSR matrices, the adjoint product.
export {
  sensitivityMatrix,
  assertSensitivityFits,
  SENSITIVITY_INPUTS,
  type CsrMatrix,
  type Sensitivity,
  type SensitivityInput,
  type SensitivityOptions,
} from './lattice/sensitivity';
export { adjointProduct, type AdjointResult } from './lattice/adjoint';

// Linear algebra (also as the `linalg` namespace, with the matrix helpers).
export * as linalg from './linalg/index';
export { pinv, rank, solveMinNorm, penroseResiduals } from './linalg/pinv';
export { svd } from './linalg/svd';
export { skeleton, rref, THESIS_SKELETON_EXAMPLE } from './linalg/skeleton';
export type { Matrix } from './linalg/matrix';

// Manipulation: direct manipulation (inverse FFD), point inversion, pinned control points.
export { basisRow, basisSupport } from './manip/basis-row';
export {
  solveDirectManipulation,
  applyDirectManipulation,
  type ManipConstraint,
  type ManipOptions,
  type ManipResult,
  type LinearRowResidual,
} from './manip/direct';
export { directManipulationSolver, type DirectManipulationSolver } from './manip/direct-solver';
export { ENERGY_KINDS, DEFAULT_LAMBDA, energyMatrix, type EnergyKind, type EnergySpec } from './manip/energy';
export { mirrorOf, MIRROR_TOLERANCE, type Mirror, type SymmetrySpec } from './manip/symmetry';
export { lockMask, describeLock, type LockSpec, type PointLock } from './manip/locks';
export { polygonArea, type MeasureChange } from './manip/linear-constraints';
export type { ManipLimitReport, LimitViolation, InfeasibleConstraint } from './manip/limit';
export { foldFreeFraction, type NoFoldOptions, type NoFoldReport, type NoFoldTest } from './manip/no-fold';
export type { ConstraintConflict } from './manip/conflicts';
export { invertPoint, type InvertOptions, type InvertResult, type InvertStatus } from './manip/invert';
export { pinMask, borderControlMask, boundaryControlMask, continuityMask, SIDES, type ContinuitySpec, type PinSpec, type Side } from './manip/pins';

// Injectivity checks: displacement bounds, the Jacobian (at a point, on a grid, certified), the report.
export { displacementBound, LEE_2D_BOUND, CHOI_LEE_K3, CHOI_LEE_3D_BOUND, type DisplacementBoundReport } from './check/bound';
export { latticeSpacing, maxDisplacement, type LatticeSpacing, type MaxDisplacement } from './check/spacing';
export { jacobianAt, frameOrientation, mapOrientation, type JacobianAt } from './check/jacobian';
export { jacobianAtPoints } from './check/jacobian-points';
export {
  jacobianGrid,
  sampleJacobian,
  type JacobianGridOptions,
  type JacobianSummation,
  type FoldedSample,
  type JacobianSampleOptions,
  type JacobianSampleReport,
} from './check/jacobian-grid';
export { certifyJacobian, type CertifiedVerdict, type CertifyOptions, type CertifiedReport } from './check/certify';
export { checkInjectivity, type InjectivityOptions, type InjectivityReport } from './check/report';

// Meshes: primitives, OBJ/STL, bounds, deformation.
export { validateWeights, powerOfTwoScale } from './lattice/weights';
export { validateMesh, assertTriangles, meshBounds, frameAroundBounds, vertexNormals, meshVolume, type Mesh } from './mesh/mesh';
export { uvSphere, torus, cylinder, subdividedBox, weld } from './mesh/primitives';
export { parseObj, serializeObj } from './mesh/obj';
export { parseStl, serializeBinaryStl, serializeAsciiStl } from './mesh/stl';
export { deformMesh, type DeformedMesh } from './mesh/deform';

// Scene files and numbers.
export { parseScene, sceneFromObject, sceneToObject, serializeScene, SCENE_FORMAT, SCENE_VERSION, type Scene } from './io/scene';
export { roundHalfAway, formatFixed, formatExact, formatSignificant } from './io/number-format';
export { parseDecimal, decimalProblem, parseDecimalInteger } from './io/decimal';
export { parseJson } from './io/json';
export { stripBom } from './io/text-input';

// Lattice files of other FFD tools (PyGeM .prm, SU2 FFD boxes): the formats as data, each a reader and a writer.
export { LATTICE_FILE_FORMATS, latticeFileFormat, latticeFormatForFile, latticeFileIds } from './io/lattice-files/index';
export { PRM_FORMAT, readPrm, writePrm } from './io/lattice-files/prm';
export { SU2_FORMAT, readSu2, writeSu2 } from './io/lattice-files/su2';
export type { LatticeFileFormat, LatticeFileId, LatticeBlock, LatticeWriteOptions } from './io/lattice-file';

// Exports: the formats as data, one entry point per kind (the page and the CLI write the same bytes), then the
// building blocks.
export {
  EXPORT_FORMATS,
  VALUE_FORMATS,
  DECIMAL_COMMA_FORMATS,
  FIGURE_FORMATS,
  MESH_FORMATS,
  VTK_MESH_FORMATS,
  exportFormat,
  exportFileName,
  formatIds,
  type ExportFormat,
  type ExportFormatId,
  type ExportKind,
  type FormatOption,
  type ValueFormat,
  type FigureFormat,
  type MeshFormat,
  type VtkMeshFormat,
} from './io/formats';
export {
  surfaceValues,
  surfaceSlabs,
  surfaceExportLines,
  surfaceSlabLines,
  STREAMED_FORMATS,
  controlValues,
  exportValues,
  valueExportLines,
  exportGridJson,
  gridJsonChunks,
  gridJsonHead,
  gridJsonSlabPieces,
  GRID_JSON_TAIL,
  exportFigure,
  type GridJsonOptions,
  type SlabBuffers,
  type SurfaceControls,
  type ValueGrid,
  type ValueExportOptions,
  type FigureExportOptions,
} from './io/export-values';
export { exportBundle, bundleFileNames, bundleWorkEstimate, type BundleOptions, type BundleFile } from './io/export-bundle';
export { exportWorkEstimate, assertExportFits, type ExportWorkEstimate, type GridExportFormat } from './io/export-cost';
export { exportMesh } from './mesh/export-mesh';
export {
  exportVtkStructuredGrid,
  exportVtkMesh,
  deformationArrays,
  VTK_DISPLACEMENT,
  VTK_DISPLACEMENT_MAGNITUDE,
  VTK_DET_J,
  type VtkPointArray,
  type VtkStructuredGrid,
  type VtkTriangleMesh,
  type VtkGridFormat,
} from './io/export-vtk';
export { exportVtkSurface } from './io/export-vtk-surface';
export { exportDeformedMeshVtk } from './mesh/export-vtk-mesh';
// Lattice files of other FFD tools (src/core/io/lattice-file.ts).
export { PLOT3D_FORMAT, readPlot3d, writePlot3d } from './io/lattice-files/plot3d';
export { VTK_FORMAT, VTS_FORMAT, writeLatticeVtk } from './io/lattice-files/vtk';
export { figureFromLattice, niceStep, FIGURE_COLOURS, FIGURE_LABELS, type FigureData, type FigureLabels, type FigureTextOptions } from './io/export-figure';
export { type DecimalSeparator } from './io/export-text';
export { exportCsv, csvCell, parseCsv, exportGridCsv, parseGridCsv, type CsvCell, type GridCsv, type GridCsvOptions } from './io/export-csv';
export {
  escapeLatex,
  latexLabel,
  latexNumber,
  exportDisplacementTableLatex,
  exportMatrixLatex,
  latexTabularLines,
  type LatexTabular,
  type LatexNumberOptions,
  type LatexTableStyle,
  type LatexTableOptions,
  type LatexMatrixEnv,
  type LatexMatrixOptions,
} from './io/export-latex';
export { exportMatlab, type MatlabOptions } from './io/export-matlab';
export { exportGnuplot, gnuplotData, type GnuplotTerminal, type GnuplotOptions, type GnuplotExport } from './io/export-gnuplot';
export { exportTikz, type TikzOptions } from './io/export-tikz';
export { exportSvgFigure, escapeXml, type SvgFigureOptions } from './io/export-svg';
export {
  sensitivityPieces,
  exportSensitivity,
  exportAdjointCsv,
  SENSITIVITY_FORMATS,
  SENSITIVITY_FORMAT_VERSION,
  type SensitivityFormat,
  type SensitivityMatrixId,
  type SensitivityExportOptions,
} from './io/export-sensitivity';

// Timing: the evaluators against a clock the caller passes in (tables 3.3–3.5).
export {
  timeEvaluation,
  thesisTimingComparison,
  thesisTimingLattice,
  benchmarkLattice,
  median,
  THESIS_TIMING,
  DEBOOR_GRID_CAP,
  type Clock,
  type Timing,
} from './timing/timing';
