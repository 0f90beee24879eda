// The 3D section's mesh renderer (src/ui/three-d/render-gpu.ts): depth-tested triangles with two-sided Lambert
// lighting from a light at the eye (fsSolid), and the wireframe of the triangle edges (fsLine).
struct View {
  viewProj: mat4x4f,
  eye: vec4f,
  color: vec4f,
};
@group(0) @binding(0) var<uniform> view: View;

struct VsOut {
  @builtin(position) clip: vec4f,
  @location(0) normal: vec3f,
  @location(1) world: vec3f,
};

@vertex fn vs(@location(0) pos: vec3f, @location(1) normal: vec3f) -> VsOut {
  var o: VsOut;
  o.clip = view.viewProj * vec4f(pos, 1.0);
  o.normal = normal;
  o.world = pos;
  return o;
}

@fragment fn fsSolid(i: VsOut) -> @location(0) vec4f {
  let l = normalize(view.eye.xyz - i.world);
  var n = i.normal;
  if (dot(n, n) > 0.0) { n = normalize(n); }
  let d = abs(dot(n, l));
  return vec4f(view.color.rgb * (0.25 + 0.75 * d), 1.0);
}

@fragment fn fsLine(i: VsOut) -> @location(0) vec4f {
  return vec4f(0.12, 0.16, 0.22, 1.0);
}
