// Jacobian determinant of the deformation on the dense grid of ffd_grid.wgsl: J = det(∂X/∂x) for the map from
// the undeformed world point x = X0 + Σ s_a·axis_a to the deformed point X, i.e. det(∂X/∂s) / det(frame axes).
// J > 0 everywhere on a one-to-one map; J ≤ 0 marks a fold. The identity map gives J = 1.
// Basis derivatives d/ds (normalised parameters) come from the host like the values. NURBS: X = A/W,
// ∂X/∂s = (∂A/∂s − X·∂W/∂s) / W. Output: one f32 per grid point, same order as the positions.

var<workgroup> stage_val: array<vec4<f32>, WG_Y * TILE_COLS>;
var<workgroup> stage_d0: array<vec4<f32>, WG_Y * TILE_COLS>;
var<workgroup> stage_d1: array<vec4<f32>, WG_Y * TILE_COLS>;

struct Partials {
  val: vec4<f32>, // Σ N H (H = homogeneous deformed control point)
  d0: vec4<f32>,  // ∂/∂s0
  d1: vec4<f32>,  // ∂/∂s1
}

// Axes 0 and 1 collapsed for one row, with the two partial derivatives (d0 is 0 on a 2D lattice: its trivial
// axis has derivative 0).
fn collapse_row_d(row: u32, k: u32) -> Partials {
  let rb = row_basis(row);
  var s = Partials(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
  for (var i = 0u; i <= params.degree.x; i++) {
    let ni = basis[rb.n0 + i];
    let di = basis[rb.m0 + i];
    for (var j = 0u; j <= params.degree.y; j++) {
      let c = 2u * control_index(rb.i0 + i, rb.j0 + j, k);
      let hc = ctrl[c] + ctrl[c + 1u];
      let nj = basis[rb.n1 + j];
      s.val += (ni * nj) * hc;
      s.d0 += (di * nj) * hc;
      s.d1 += (ni * basis[rb.m1 + j]) * hc;
    }
  }
  return s;
}

// ∂x/∂s of the affine point from homogeneous sums (value h, partial dh).
fn partial(h: vec4<f32>, dh: vec4<f32>) -> vec3<f32> {
  if (params.rational == 0u) {
    return dh.xyz;
  }
  return (dh.xyz - (h.xyz / h.w) * dh.w) / h.w;
}

fn store_det(o: u32, s: Partials, d2: vec4<f32>) {
  let x1 = partial(s.val, s.d1);
  let x2 = partial(s.val, d2);
  var det: f32;
  if (params.dim == 3u) {
    det = dot(partial(s.val, s.d0), cross(x1, x2));
  } else {
    det = x1.x * x2.y - x2.x * x1.y;
  }
  out[o] = det * params.inv_frame_det;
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
  var s = Partials(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
  var d2 = vec4<f32>(0.0);

  if (fp.y <= TILE_COLS) {
    for (var e = lidx; e < WG_Y * fp.y; e += WG_X * WG_Y) {
      let y = e / fp.y;
      let k = e % fp.y;
      var t = Partials(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
      if (in_chunk(tile.row0 + y)) {
        t = collapse_row_d(tile.row0 + y, fp.x + k);
      }
      stage_val[y * TILE_COLS + k] = t.val;
      stage_d0[y * TILE_COLS + k] = t.d0;
      stage_d1[y * TILE_COLS + k] = t.d1;
    }
    workgroupBarrier();
    if (cell.live) {
      let cb = col_basis(cell.col);
      let t0 = lid.y * TILE_COLS + cb.k0 - fp.x;
      for (var k = 0u; k <= r; k++) {
        let n = basis[cb.n2 + k];
        let v = stage_val[t0 + k];
        s.val += n * v;
        s.d0 += n * stage_d0[t0 + k];
        s.d1 += n * stage_d1[t0 + k];
        d2 += basis[cb.m2 + k] * v;
      }
    }
  } else if (cell.live) {
    let cb = col_basis(cell.col);
    for (var k = 0u; k <= r; k++) {
      let n = basis[cb.n2 + k];
      let t = collapse_row_d(cell.row, cb.k0 + k);
      s.val += n * t.val;
      s.d0 += n * t.d0;
      s.d1 += n * t.d1;
      d2 += basis[cb.m2 + k] * t.val;
    }
  }
  if (cell.live) {
    store_det(cell.o, s, d2);
  }
}
