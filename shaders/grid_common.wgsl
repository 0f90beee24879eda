// Bindings and helpers of the dense-grid passes (ffd_grid.wgsl, ffd_jacobian.wgsl); the host prepends
// structs.wgsl and this file to the entry point's source.
//
// A workgroup computes a tile of WG_Y output rows × WG_X columns. Spans grow with the sample index, so the tile's
// columns need the control columns lo .. lo + width − 1 only (its "footprint" along axis 2). When the footprint
// fits in TILE_COLS, the workgroup first collapses axes 0 and 1 of that footprint into workgroup memory (one
// homogeneous point per tile row and control column), then every invocation sums its degree + 1 staged points.
// A wider footprint (a grid coarser than the lattice) reads the control points from storage directly.

override WG_X: u32 = 16u;      // tile columns (the fastest output axis)
override WG_Y: u32 = 8u;       // tile rows
override TILE_COLS: u32 = 24u; // control columns staged per tile row; ≥ WG_X + degree keeps dense grids staged

@group(0) @binding(0) var<uniform> params: GridParams;
// Two vec4 per control point: (w·(P − centre), w) and (w·ΔP, 0); polynomial bases have w = 1.
@group(0) @binding(1) var<storage, read> ctrl: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> spans: array<u32>;
@group(0) @binding(3) var<storage, read> basis: array<f32>;
@group(0) @binding(4) var<storage, read_write> out: array<f32>;

// (first staged control column, footprint width) of the tile, written by invocation 0.
var<workgroup> tile_footprint: vec2<u32>;

struct Tile {
  valid: bool,
  row0: u32, // first output row (global)
  col0: u32, // first column
}

fn tile_of(wid: vec3<u32>) -> Tile {
  let tiles_y = (params.row_count + WG_Y - 1u) / WG_Y;
  let id = wid.x + wid.y * params.dispatch_x;
  let valid = id < params.tiles_x * tiles_y;
  return Tile(valid, params.row_start + (id / params.tiles_x) * WG_Y, (id % params.tiles_x) * WG_X);
}

// Footprint of the tile's columns along axis 2: (lo, width). Spans are non-decreasing in the sample index.
fn footprint(col0: u32) -> vec2<u32> {
  let r = params.degree.z;
  let last = min(col0 + WG_X, params.counts.z) - 1u;
  let first_span = spans[params.span_offset.z + col0];
  let last_span = spans[params.span_offset.z + last];
  return vec2<u32>(first_span - r, last_span - first_span + r + 1u);
}

fn control_index(i: u32, j: u32, k: u32) -> u32 {
  return (i * params.size.y + j) * params.size.z + k;
}

// Samples (a, b) on axes 0 and 1 of output row `row`.
fn row_samples(row: u32) -> vec2<u32> {
  return vec2<u32>(row / params.counts.y, row % params.counts.y);
}

// Whether output row `row` belongs to this chunk.
fn in_chunk(row: u32) -> bool {
  return row < params.row_start + params.row_count;
}

// The tile's footprint: invocation 0 computes it, every invocation reads it. Call in uniform control flow
// (workgroupUniformLoad), after the `tile.valid` test.
fn shared_footprint(tile: Tile, lidx: u32) -> vec2<u32> {
  if (lidx == 0u) {
    tile_footprint = footprint(tile.col0);
  }
  return workgroupUniformLoad(&tile_footprint);
}

// One invocation's output point: its row and column, whether it exists, and its index `o` in this chunk's `out`.
struct Cell {
  row: u32,
  col: u32,
  live: bool,
  o: u32,
}

fn cell_of(tile: Tile, lid: vec3<u32>) -> Cell {
  let row = tile.row0 + lid.y;
  let col = tile.col0 + lid.x;
  return Cell(row, col, in_chunk(row) && col < params.counts.z, (row - params.row_start) * params.counts.z + col);
}

// Axes 0 and 1 of output row `row`: the first control indices (i0, j0) of its samples, where their basis values
// start in `basis` (n0, n1) and where their derivatives start (m0, m1; Jacobian pass only).
struct RowBasis {
  i0: u32,
  j0: u32,
  n0: u32,
  n1: u32,
  m0: u32,
  m1: u32,
}

fn row_basis(row: u32) -> RowBasis {
  let ab = row_samples(row);
  let p0 = params.degree.x;
  let p1 = params.degree.y;
  return RowBasis(
    spans[params.span_offset.x + ab.x] - p0,
    spans[params.span_offset.y + ab.y] - p1,
    params.basis_offset.x + ab.x * (p0 + 1u),
    params.basis_offset.y + ab.y * (p1 + 1u),
    params.deriv_offset.x + ab.x * (p0 + 1u),
    params.deriv_offset.y + ab.y * (p1 + 1u),
  );
}

// Axis 2 of column `col`: its first control column k0, where its basis values start (n2) and where its
// derivatives start (m2; Jacobian pass only).
struct ColBasis {
  k0: u32,
  n2: u32,
  m2: u32,
}

fn col_basis(col: u32) -> ColBasis {
  let r = params.degree.z;
  return ColBasis(
    spans[params.span_offset.z + col] - r,
    params.basis_offset.z + col * (r + 1u),
    params.deriv_offset.z + col * (r + 1u),
  );
}
