/**
 * The orbit camera of the 3D mode: a target, a distance and two angles (yaw about world +z, pitch above the xy
 * plane), a vertical field of view; matrices from gl-matrix (mat4.perspective, mat4.lookAt), column-major f32.
 * Screen coordinates are CSS pixels, origin top left, y down. Storage is Float64Array (chosen here, in m4/v3):
 * gl-matrix's default f32 would cost the picking and drag math 1e-6 of the scene. DOM-free.
 */
import { mat4, vec3, vec4 } from 'gl-matrix';

/** A zero 4×4 matrix in f64 storage. */
export const m4 = (): mat4 => new Float64Array(16);
const v3 = (): vec3 => new Float64Array(3);
const v4 = (): vec4 => new Float64Array(4);

export interface OrbitCamera {
  target: [number, number, number];
  distance: number;
  /** Radians about +z, 0 looks from +x towards the target… see eye(). */
  yaw: number;
  /** Radians above the xy plane, kept inside (−π/2, π/2). */
  pitch: number;
  /** Vertical field of view, radians. */
  fovY: number;
}

export interface Viewport {
  width: number;
  height: number;
}

export const PITCH_LIMIT = Math.PI / 2 - 0.01;

/** A camera looking at the centre of the bounds [minX, minY, minZ, maxX, maxY, maxZ] from far enough to see them. */
export function fitCamera(bounds: ArrayLike<number>, yaw = -0.6, pitch = 0.45, fovY = Math.PI / 4, aspect = 1): OrbitCamera {
  const c: [number, number, number] = [(bounds[0] + bounds[3]) / 2, (bounds[1] + bounds[4]) / 2, (bounds[2] + bounds[5]) / 2];
  const r = Math.max(1e-6, 0.5 * Math.hypot(bounds[3] - bounds[0], bounds[4] - bounds[1], bounds[5] - bounds[2]));
  // The bounding sphere fits the narrower of the two half-angles (a portrait view is narrower than it is tall).
  const half = Math.min(fovY / 2, Math.atan(Math.tan(fovY / 2) * aspect));
  return { target: c, distance: (r / Math.sin(half)) * 1.2, yaw, pitch, fovY };
}

/** Eye position: target + distance·(cos p cos y, cos p sin y, sin p). Writes out. */
export function eye(cam: OrbitCamera, out = v3()): vec3 {
  const cp = Math.cos(cam.pitch);
  return vec3.set(
    out,
    cam.target[0] + cam.distance * cp * Math.cos(cam.yaw),
    cam.target[1] + cam.distance * cp * Math.sin(cam.yaw),
    cam.target[2] + cam.distance * Math.sin(cam.pitch),
  );
}

/** Near and far planes that enclose a sphere of radius `radius` around the target. */
function clipPlanes(cam: OrbitCamera): [number, number] {
  return [Math.max(cam.distance * 0.01, 1e-4), cam.distance * 10 + 10];
}

/** View matrix (mat4.lookAt, world +z up). Writes out. */
export function viewMatrix(cam: OrbitCamera, out = m4()): mat4 {
  return mat4.lookAt(out, eye(cam), cam.target, [0, 0, 1]);
}

/** Projection matrix (mat4.perspective, OpenGL clip z ∈ [−1, 1]). Writes out. */
export function projectionMatrix(cam: OrbitCamera, vp: Viewport, out = m4()): mat4 {
  const [near, far] = clipPlanes(cam);
  return mat4.perspective(out, cam.fovY, vp.width / Math.max(1, vp.height), near, far);
}

/** projection · view. Writes out. */
export function viewProjection(cam: OrbitCamera, vp: Viewport, out = m4()): mat4 {
  const v = viewMatrix(cam);
  projectionMatrix(cam, vp, out);
  return mat4.multiply(out, out, v);
}

/**
 * Projects world points (flat xyz) to screen: out[2i], out[2i+1] in CSS px and depth[i] = NDC z ∈ [−1, 1]
 * (NaN behind the eye). Allocates nothing when out/depth are given.
 */
export function projectPoints(
  vpMatrix: mat4,
  vp: Viewport,
  points: ArrayLike<number>,
  out = new Float64Array((points.length / 3) * 2),
  depth: Float64Array | null = null,
): Float64Array {
  const m = vpMatrix;
  const n = points.length / 3;
  for (let i = 0; i < n; i++) {
    const x = points[3 * i], y = points[3 * i + 1], z = points[3 * i + 2];
    const cx = m[0] * x + m[4] * y + m[8] * z + m[12];
    const cy = m[1] * x + m[5] * y + m[9] * z + m[13];
    const cz = m[2] * x + m[6] * y + m[10] * z + m[14];
    const cw = m[3] * x + m[7] * y + m[11] * z + m[15];
    out[2 * i] = ((cx / cw + 1) / 2) * vp.width;
    out[2 * i + 1] = ((1 - cy / cw) / 2) * vp.height;
    if (depth) depth[i] = cw > 0 ? cz / cw : NaN;
  }
  return out;
}

/** One world point to screen [x, y, ndcZ]. Allocates the result. */
export function project(vpMatrix: mat4, vp: Viewport, p: ArrayLike<number>): [number, number, number] {
  const s = new Float64Array(2);
  const d = new Float64Array(1);
  projectPoints(vpMatrix, vp, [p[0], p[1], p[2]], s, d);
  return [s[0], s[1], d[0]];
}

export interface Ray {
  origin: [number, number, number];
  /** Unit direction. */
  dir: [number, number, number];
}

/** The ray from the eye through screen point (sx, sy): unprojects the near and far NDC points. Allocates. */
export function screenRay(cam: OrbitCamera, vp: Viewport, sx: number, sy: number): Ray {
  const inv = mat4.invert(m4(), viewProjection(cam, vp));
  const nx = (2 * sx) / vp.width - 1;
  const ny = 1 - (2 * sy) / vp.height;
  const a = vec4.transformMat4(v4(), [nx, ny, -1, 1], inv!);
  const b = vec4.transformMat4(v4(), [nx, ny, 1, 1], inv!);
  const o: [number, number, number] = [a[0] / a[3], a[1] / a[3], a[2] / a[3]];
  const f = [b[0] / b[3], b[1] / b[3], b[2] / b[3]];
  const d = [f[0] - o[0], f[1] - o[1], f[2] - o[2]];
  const len = Math.hypot(d[0], d[1], d[2]);
  return { origin: o, dir: [d[0] / len, d[1] / len, d[2] / len] };
}

/** Unit vector from the eye to the target. */
export function viewDirection(cam: OrbitCamera): [number, number, number] {
  const e = eye(cam);
  const d = [cam.target[0] - e[0], cam.target[1] - e[1], cam.target[2] - e[2]];
  const l = Math.hypot(d[0], d[1], d[2]);
  return [d[0] / l, d[1] / l, d[2] / l];
}

/** Rotates the camera by screen pixels (0.01 rad per px); pitch clamped. Returns a new camera. */
export function orbit(cam: OrbitCamera, dxPx: number, dyPx: number): OrbitCamera {
  const pitch = Math.min(PITCH_LIMIT, Math.max(-PITCH_LIMIT, cam.pitch + dyPx * 0.01));
  return { ...cam, target: [...cam.target], yaw: cam.yaw - dxPx * 0.01, pitch };
}

/** Moves the target in the view plane so that the world under the cursor follows it. Returns a new camera. */
export function pan(cam: OrbitCamera, vp: Viewport, dxPx: number, dyPx: number): OrbitCamera {
  const worldPerPx = (2 * cam.distance * Math.tan(cam.fovY / 2)) / Math.max(1, vp.height);
  const v = viewMatrix(cam);
  // Rows of the view matrix are the camera's right and up axes in world coordinates.
  const right = [v[0], v[4], v[8]];
  const up = [v[1], v[5], v[9]];
  const t = cam.target;
  const k = worldPerPx;
  return {
    ...cam,
    target: [t[0] - (dxPx * right[0] - dyPx * up[0]) * k, t[1] - (dxPx * right[1] - dyPx * up[1]) * k, t[2] - (dxPx * right[2] - dyPx * up[2]) * k],
  };
}

/** Multiplies the distance by factor (clamped to [1e-3, 1e6]). Returns a new camera. */
export function zoom(cam: OrbitCamera, factor: number): OrbitCamera {
  return { ...cam, target: [...cam.target], distance: Math.min(1e6, Math.max(1e-3, cam.distance * factor)) };
}
