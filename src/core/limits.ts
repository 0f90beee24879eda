/**
 * Every limit of FFD Lab, in one table (README "Limits"): what the library's validators refuse (their messages
 * quote these numbers), what the CLI refuses before it starts work, what the page's editors and links accept, and
 * the fixed scratch capacities the allocation-free kernels are sized for.
 */

/** Largest file a user hands in: a scene (counted in characters of its text) or the page's OBJ/STL model. 64 MiB. */
export const MAX_INPUT_BYTES = 64 * 1024 * 1024;
/** Largest OBJ text or STL file the mesh parsers read (the CLI's `map --mesh`). 256 MiB. */
export const MAX_MESH_FILE_CHARS = 256 * 1024 * 1024;
export const MAX_MESH_VERTICES = 5_000_000;
export const MAX_MESH_TRIANGLES = 10_000_000;
/** Largest points CSV `ffd map --points` reads (256 MiB), and the points it maps at most. */
export const MAX_POINTS_FILE_BYTES = 256 * 1024 * 1024;
export const MAX_MAP_POINTS = 10_000_000;
/** Nesting depth of a JSON document the strict reader accepts (a scene nests 4 deep, the URL state 5). */
export const MAX_JSON_DEPTH = 64;

/** Control points per axis of a lattice, and in all. */
export const MAX_SIZE_PER_AXIS = 4096;
export const MAX_CONTROL_POINTS = 1_000_000;
/** Degree per axis of a lattice or curve. */
export const MAX_DEGREE = 10;
/** Coordinates per control point of a B-spline curve. */
export const MAX_CURVE_DIM = 16;
/**
 * Largest ratio of the largest to the smallest NURBS weight: weights are scale-invariant and are normalised before
 * use, but beyond this ratio the rational basis's denominator Σ N w (and W^(dim+1) in the certified test) would
 * leave the range of doubles.
 */
export const MAX_WEIGHT_RATIO = 1e50;
/** The thesis's density H per axis ((size − 1)·H + 1 samples), and the samples of any evaluated grid in all. */
export const MAX_DENSITY = 4096;
export const MAX_GRID_POINTS = 1 << 28;
/** Samples per axis `ffd eval --grid` and `ffd export --grid` accept. */
export const MAX_GRID_COUNT = 65536;
/** `ffd bench`: samples per axis and in all (the timed grids are evaluated several times). */
export const MAX_BENCH_GRID_COUNT = 16384;
export const MAX_BENCH_POINTS = 1 << 26;
/**
 * Working memory an export may need (the evaluated grid's arrays plus the text of formats written in one piece):
 * the CLI refuses a grid, density or format whose estimate (exportWorkEstimate) is larger, before evaluating. 512 MiB.
 */
export const MAX_WORK_BYTES = 512 * 1024 * 1024;
/**
 * Points per slab when a grid is evaluated and written slab by slab (lattice/grid-slabs.ts: `ffd eval` streams
 * csv, text, table, matlab and json this way): 2¹⁶ points, 2 MiB of positions and displacements in 2D.
 */
export const STREAM_SLAB_POINTS = 1 << 16;
/**
 * Samples one streamed export writes at most: 2²⁵ (8192 × 4096; a CSV of about 3 GB). Memory no longer bounds a
 * streamed export, so this bounds its work and its file, checked before anything is evaluated.
 */
export const MAX_STREAM_POINTS = 1 << 25;
/** Characters of one exported document built in memory (V8 strings hold at most about 2²⁹). */
export const MAX_DOCUMENT_CHARS = 1 << 28;
/** det J samples of the sampled injectivity test (`ffd check --density`): about 10–20 s on one core. */
export const MAX_JACOBIAN_SAMPLES = 1 << 24;
/** Density and subdivision levels `ffd check` accepts. */
export const MAX_CHECK_DENSITY = 1024;
export const MAX_CHECK_SUBDIVISIONS = 20;
/**
 * Stored entries of a sensitivity matrix (sensitivityMatrix): M · Π (p_a + 1) for ∂X/∂P, plus dim times that for
 * ∂X/∂w, checked before anything is allocated. 2²⁴ entries are 192 MiB of CSR arrays.
 */
export const MAX_SENSITIVITY_ENTRIES = 1 << 24;
/** Characters of a scene's `name`, and of a LaTeX \label key. */
export const MAX_NAME_CHARS = 200;

/** The page's 2D editor (Compare, Lattice, Direct): control points per axis, degree per axis. */
export const EDITOR_MAX_SIZE_PER_AXIS = 64;
export const EDITOR_MAX_DEGREE = 5;
/** The editor's density h: 1..10 in Compare (the thesis's FFD1), 1..1024 in Lattice and Direct mode. */
export const COMPARE_MAX_DENSITY = 10;
export const EDITOR_MAX_DENSITY = 1024;
/** Samples per axis the editor evaluates and draws at most, and in all. */
export const EDITOR_MAX_GRID_AXIS = 2049;
export const EDITOR_MAX_GRID_POINTS = 2049 * 2049;
/**
 * A share link (the page's URL state): its JSON at most LINK_MAX_STATE_BYTES — decompression stops as soon as it
 * would pass it, so a small link that inflates to gigabytes is refused after reading this much (a 64×64 lattice
 * with every point moved is about 0.4 MB) — and its base64url data at most LINK_MAX_CHARS characters.
 */
export const LINK_MAX_STATE_BYTES = 4 * 1024 * 1024;
export const LINK_MAX_CHARS = 4 * 1024 * 1024;
/** The page's 3D section: control points per axis (2..12), degree per axis, triangles of a user's model. */
export const PAGE_3D_MAX_SIZE_PER_AXIS = 12;
export const PAGE_3D_MAX_DEGREE = 5;
export const PAGE_3D_MAX_TRIANGLES = 1_000_000;

/**
 * Stricter limits a caller imposes on a scene (parseScene / sceneFromObject): checked on the raw `dim`, `size` and
 * `degree` fields before anything is allocated. `owner` names who sets them in messages ("for the page's editor").
 */
export interface SceneLimits {
  readonly dim?: 2 | 3;
  readonly maxSizePerAxis?: number;
  readonly maxDegree?: number;
  readonly owner?: string;
}

/** What the page's 2D editor accepts (a link, a file, ffdLab.setScene). */
export const EDITOR_SCENE_LIMITS: SceneLimits = {
  dim: 2,
  maxSizePerAxis: EDITOR_MAX_SIZE_PER_AXIS,
  maxDegree: EDITOR_MAX_DEGREE,
  owner: "the page's 2D editor",
};
/** What the page's 3D section accepts. */
export const PAGE_3D_SCENE_LIMITS: SceneLimits = {
  dim: 3,
  maxSizePerAxis: PAGE_3D_MAX_SIZE_PER_AXIS,
  maxDegree: PAGE_3D_MAX_DEGREE,
  owner: "the page's 3D section",
};

/** Degree the B-spline basis kernels' scratch holds (basisFuns, basisFunsDeriv): above MAX_DEGREE on purpose. */
export const BASIS_SCRATCH_DEGREE = 64;
/** Numbers de Boor's scratch holds: comps · (p + 1), i.e. degree 10 with 17 homogeneous coordinates fits. */
export const DE_BOOR_SCRATCH = 64 * 8;
