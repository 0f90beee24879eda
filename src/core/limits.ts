/**
 * The library's size limits and fixed scratch capacities, in one place: what the validators refuse (their messages
 * quote these numbers), what the page and the CLI tell users, and what the allocation-free kernels are sized for.
 */

/** Largest file a user hands in: a scene (counted in characters of its text) or the page's OBJ/STL model. 64 MiB. */
export const MAX_INPUT_BYTES = 64 * 1024 * 1024;
/** Largest OBJ text or STL file the mesh parsers read (the CLI's `map --mesh`). 256 MiB. */
export const MAX_MESH_FILE_CHARS = 256 * 1024 * 1024;
export const MAX_MESH_VERTICES = 5_000_000;
export const MAX_MESH_TRIANGLES = 10_000_000;

/** Control points per axis of a lattice, and in all. */
export const MAX_SIZE_PER_AXIS = 4096;
export const MAX_CONTROL_POINTS = 1_000_000;
/** Degree per axis of a lattice or curve. */
export const MAX_DEGREE = 10;
/** Coordinates per control point of a B-spline curve. */
export const MAX_CURVE_DIM = 16;
/** The thesis's density H per axis ((size − 1)·H + 1 samples), and the samples of any evaluated grid in all. */
export const MAX_DENSITY = 4096;
export const MAX_GRID_POINTS = 1 << 28;
/** Characters of a scene's `name`, and of a LaTeX \label key. */
export const MAX_NAME_CHARS = 200;

/** Degree the B-spline basis kernels' scratch holds (basisFuns, basisFunsDeriv): above MAX_DEGREE on purpose. */
export const BASIS_SCRATCH_DEGREE = 64;
/** Numbers de Boor's scratch holds: comps · (p + 1), i.e. degree 10 with 17 homogeneous coordinates fits. */
export const DE_BOOR_SCRATCH = 64 * 8;
