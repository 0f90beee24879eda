// The 2D editor's canvas on WebGPU (src/ui/render/webgpu2d.ts): the evaluated surface grid, the ghost grid,
// displacement arrows, fold markers, the heat map and the warped picture, in the same geometry as the Canvas2D
// renderer. Every position is a world point (x, y), f32, two floats per point in the order the core writes grids
// ((a * n_v + b) * 2); `view` takes it to device pixels (y down) exactly like Viewport.sx/sy times the device pixel
// ratio, then to clip space. Widths and radii are in device pixels, so lines stay crisp at any DPI. Anti-aliasing:
// 4× MSAA for the triangles, analytic coverage for the round dots.

struct View {
  // device px = origin + world * vec2(scale, -scale)
  origin: vec2f,
  scale: f32,
  _pad0: f32,
  // the drawing buffer in device pixels
  size: vec2f,
  _pad1: vec2f,
};

struct Style {
  colour: vec4f,
  // outline of dots (alpha 0: none)
  stroke: vec4f,
  // lines: full width; dots: radius (device px)
  width: f32,
  // dots: outline width (device px)
  strokeWidth: f32,
  // textured meshes: opacity
  alpha: f32,
  // dots: 1 = a square of side 2·width instead of a disc
  square: f32,
};

@group(0) @binding(0) var<uniform> view: View;
@group(0) @binding(1) var<uniform> style: Style;

fn toPx(w: vec2f) -> vec2f {
  return view.origin + w * vec2f(view.scale, -view.scale);
}

fn pxToClip(p: vec2f) -> vec4f {
  return vec4f(p.x / view.size.x * 2.0 - 1.0, 1.0 - p.y / view.size.y * 2.0, 0.0, 1.0);
}

// ---- lines: one instance per segment (a pair of point indices), a quad of 6 vertices -----------------------------

@group(1) @binding(0) var<storage, read> points: array<vec2f>;
@group(1) @binding(1) var<storage, read> segments: array<vec2u>;

// Corner vi of the quad (two triangles): t along the segment (0 | 1) and the side (−1 | 1).
fn quadT(vi: u32) -> f32 {
  return select(0.0, 1.0, vi == 1u || vi == 4u || vi == 5u);
}
fn quadS(vi: u32) -> f32 {
  return select(-1.0, 1.0, vi == 2u || vi == 3u || vi == 5u);
}

@vertex fn vsLine(@builtin(vertex_index) vi: u32, @builtin(instance_index) ii: u32) -> @builtin(position) vec4f {
  let seg = segments[ii];
  let p0 = toPx(points[seg.x]);
  let p1 = toPx(points[seg.y]);
  let d = p1 - p0;
  let len = length(d);
  var dir = vec2f(1.0, 0.0);
  if (len > 1e-6) { dir = d / len; }
  let n = vec2f(-dir.y, dir.x);
  let hw = 0.5 * style.width;
  let t = quadT(vi);
  // Each end is extended by half the width, so that consecutive segments overlap at their joint (no notches).
  let p = mix(p0, p1, t) + dir * (2.0 * t - 1.0) * hw + n * quadS(vi) * hw;
  return pxToClip(p);
}

@fragment fn fsFlat() -> @location(0) vec4f {
  return vec4f(style.colour.rgb * style.colour.a, style.colour.a);
}

// ---- dots: one instance per point, a quad with a round, anti-aliased disc (and an optional outline) -------------

struct DotOut {
  @builtin(position) clip: vec4f,
  @location(0) local: vec2f,
};

// The samples drawn as dots (indices into points): all of them, or a subset on dense grids.
@group(1) @binding(4) var<storage, read> dotIndex: array<u32>;

@vertex fn vsDot(@builtin(vertex_index) vi: u32, @builtin(instance_index) ii: u32) -> DotOut {
  let c = toPx(points[dotIndex[ii]]);
  let r = style.width + 0.5 * style.strokeWidth + 1.0;
  let local = vec2f(2.0 * quadT(vi) - 1.0, quadS(vi)) * r;
  var o: DotOut;
  o.clip = pxToClip(c + local);
  o.local = local;
  return o;
}

@fragment fn fsDot(i: DotOut) -> @location(0) vec4f {
  var d = length(i.local);
  if (style.square > 0.5) { d = max(abs(i.local.x), abs(i.local.y)); }
  let r = style.width;
  let hs = 0.5 * style.strokeWidth;
  let outer = clamp(r + hs + 0.5 - d, 0.0, 1.0);
  if (outer <= 0.0) { discard; }
  var c = style.colour;
  if (style.stroke.a > 0.0 && hs > 0.0) {
    // inside r − hs: fill; in the ring: the outline colour
    let inner = clamp(r - hs + 0.5 - d, 0.0, 1.0);
    c = mix(style.stroke, style.colour, inner);
  }
  let a = c.a * outer;
  return vec4f(c.rgb * a, a);
}

// ---- filled triangles (arrow heads): a plain list of world points -----------------------------------------------

@vertex fn vsFill(@location(0) pos: vec2f) -> @builtin(position) vec4f {
  return pxToClip(toPx(pos));
}

// ---- textured meshes (heat map, picture): world position + texture coordinates in [0, 1]² -------------------------

// (bindings 2 and 3 of group 1: the point buffers above hold 0, 1 and 4)
@group(1) @binding(2) var tex: texture_2d<f32>;
@group(1) @binding(3) var samp: sampler;

struct TexOut {
  @builtin(position) clip: vec4f,
  @location(0) uv: vec2f,
};

@vertex fn vsTex(@location(0) pos: vec2f, @location(1) uv: vec2f) -> TexOut {
  var o: TexOut;
  o.clip = pxToClip(toPx(pos));
  o.uv = uv;
  return o;
}

@fragment fn fsTex(i: TexOut) -> @location(0) vec4f {
  let c = textureSample(tex, samp, i.uv);
  let a = c.a * style.alpha;
  return vec4f(c.rgb * a, a);
}
