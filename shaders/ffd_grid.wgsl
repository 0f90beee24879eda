// Dense-grid evaluation: deformed positions, displacements or undeformed positions of a 2D or 3D lattice of any
// basis and degree (B-spline with any knots, Bernstein as the clamped Bézier case, NURBS via homogeneous control
// points and one divide). Spans and basis values come precomputed per sample from the host (f64 rounded to f32).
// Output: params.dim packed f32 per point, point (R, c) at (R − row_start)·counts.z + c of this chunk's binding.
//
// The base part Σ N w (P − centre) and the displacement part Σ N w ΔP are summed separately; the centre is added
// last, so a displacement keeps f32 precision relative to its own size and a position relative to the frame.

var<workgroup> stage_base: array<vec4<f32>, WG_Y * TILE_COLS>;
var<workgroup> stage_disp: array<vec4<f32>, WG_Y * TILE_COLS>;

struct Halves {
  base: vec4<f32>,
  disp: vec4<f32>,
}

// Σ_i Σ_j N_i(a) N_j(b) C[s0 − p0 + i][s1 − p1 + j][k]: axes 0 and 1 of the control data collapsed for one row.
fn collapse_row(row: u32, k: u32) -> Halves {
  let rb = row_basis(row);
  var h = Halves(vec4<f32>(0.0), vec4<f32>(0.0));
  for (var i = 0u; i <= params.degree.x; i++) {
    let ni = basis[rb.n0 + i];
    for (var j = 0u; j <= params.degree.y; j++) {
      let n = ni * basis[rb.n1 + j];
      let c = 2u * control_index(rb.i0 + i, rb.j0 + j, k);
      h.base += n * ctrl[c];
      h.disp += n * ctrl[c + 1u];
    }
  }
  return h;
}

fn store(o: u32, h: Halves) {
  var inv = 1.0;
  if (params.rational != 0u) {
    inv = 1.0 / h.base.w;
  }
  var v: vec3<f32>;
  switch (params.output_kind) {
    case 1u: { v = h.disp.xyz * inv; }
    case 2u: { v = params.centre + h.base.xyz * inv; }
    default: { v = params.centre + (h.base.xyz + h.disp.xyz) * inv; }
  }
  if (params.dim == 3u) {
    out[3u * o] = v.x;
    out[3u * o + 1u] = v.y;
    out[3u * o + 2u] = v.z;
  } else {
    out[2u * o] = v.x;
    out[2u * o + 1u] = v.y;
  }
}

@compute @workgroup_size(WG_X, WG_Y, 1)
fn main(
  @builtin(workgroup_id) wid: vec3<u32>,
  @builtin(local_invocation_id) lid: vec3<u32>,
  @builtin(local_invocation_index) lidx: u32,
) {
  let tile = tile_of(wid);
  if (!tile.valid) {
    return;
  }
  let fp = shared_footprint(tile, lidx);
  let cell = cell_of(tile, lid);
  let r = params.degree.z;
  var h = Halves(vec4<f32>(0.0), vec4<f32>(0.0));

  if (fp.y <= TILE_COLS) {
    for (var e = lidx; e < WG_Y * fp.y; e += WG_X * WG_Y) {
      let y = e / fp.y;
      let k = e % fp.y;
      var s = Halves(vec4<f32>(0.0), vec4<f32>(0.0));
      if (in_chunk(tile.row0 + y)) {
        s = collapse_row(tile.row0 + y, fp.x + k);
      }
      stage_base[y * TILE_COLS + k] = s.base;
      stage_disp[y * TILE_COLS + k] = s.disp;
    }
    workgroupBarrier();
    if (cell.live) {
      let cb = col_basis(cell.col);
      let t0 = lid.y * TILE_COLS + cb.k0 - fp.x;
      for (var k = 0u; k <= r; k++) {
        let n = basis[cb.n2 + k];
        h.base += n * stage_base[t0 + k];
        h.disp += n * stage_disp[t0 + k];
      }
    }
  } else if (cell.live) {
    let cb = col_basis(cell.col);
    for (var k = 0u; k <= r; k++) {
      let n = basis[cb.n2 + k];
      let s = collapse_row(cell.row, cb.k0 + k);
      h.base += n * s.base;
      h.disp += n * s.disp;
    }
  }
  if (cell.live) {
    store(cell.o, h);
  }
}
