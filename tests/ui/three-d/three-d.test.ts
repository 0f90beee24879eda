/** The 3D mode's DOM-free parts: camera and projection, picking, constrained drags, URL state, the scene model. */
import { describe, expect, it } from 'vitest';
import { cloneLattice, controlCount, createLattice, deformMesh, mapPoints, meshBounds, parseObj, serializeBinaryStl, serializeObj, solveDirectManipulation, uvSphere, parseStl } from '../../../src/core';
import { eye, fitCamera, orbit, pan, project, screenRay, viewDirection, viewProjection, zoom, type OrbitCamera } from '../../../src/ui/three-d/camera';
import { dragDelta, rayAxis, rayPlane } from '../../../src/ui/three-d/drag';
import { builtinMesh, BUILTIN_MODELS, ModelFileError, readModelFile } from '../../../src/ui/three-d/models';
import { pickMesh, pickScreenPoint, pointOnTriangle, rayTriangle } from '../../../src/ui/three-d/pick';
import { edgeIndices } from '../../../src/ui/three-d/render-gpu';
import { DEFAULT_SHAPE, fitLattice, Scene3D } from '../../../src/ui/three-d/scene3d';
import { decodeState, encodeState } from '../../../src/ui/three-d/state';

const vp = { width: 800, height: 600 };
const cam: OrbitCamera = { target: [0.5, -0.25, 1], distance: 6, yaw: 0.7, pitch: 0.3, fovY: Math.PI / 4 };

describe('camera', () => {
  it('puts the target at the centre of the screen and the eye at the given distance', () => {
    const m = viewProjection(cam, vp);
    const [x, y, z] = project(m, vp, cam.target);
    expect(x).toBeCloseTo(400, 9);
    expect(y).toBeCloseTo(300, 9);
    expect(z).toBeGreaterThan(-1);
    expect(z).toBeLessThan(1);
    const e = eye(cam);
    expect(Math.hypot(e[0] - 0.5, e[1] + 0.25, e[2] - 1)).toBeCloseTo(6, 12);
  });

  it('world +z projects upwards on screen (y down) and the view direction points at the target', () => {
    const m = viewProjection(cam, vp);
    const up = project(m, vp, [0.5, -0.25, 1.5]);
    expect(up[1]).toBeLessThan(300);
    const d = viewDirection(cam);
    const e = eye(cam);
    for (let c = 0; c < 3; c++) expect(e[c] + 6 * d[c]).toBeCloseTo(cam.target[c], 12);
  });

  it('screenRay inverts the projection: the ray through a projected point passes through it', () => {
    const m = viewProjection(cam, vp);
    const p = [1.3, 0.4, -0.7];
    const [sx, sy] = project(m, vp, p);
    const r = screenRay(cam, vp, sx, sy);
    const w = [p[0] - r.origin[0], p[1] - r.origin[1], p[2] - r.origin[2]];
    const t = w[0] * r.dir[0] + w[1] * r.dir[1] + w[2] * r.dir[2];
    for (let c = 0; c < 3; c++) expect(r.origin[c] + t * r.dir[c]).toBeCloseTo(p[c], 9);
    expect(Math.hypot(...r.dir)).toBeCloseTo(1, 12);
  });

  it('fitCamera sees the whole box; orbit clamps the pitch; zoom scales the distance; pan keeps the view direction', () => {
    const b = [-1, -2, -0.5, 3, 2, 0.5];
    const c = fitCamera(b);
    const m = viewProjection(c, vp);
    for (const x of [b[0], b[3]]) for (const y of [b[1], b[4]]) for (const z of [b[2], b[5]]) {
      const [sx, sy] = project(m, vp, [x, y, z]);
      expect(sx).toBeGreaterThan(0);
      expect(sx).toBeLessThan(vp.width);
      expect(sy).toBeGreaterThan(0);
      expect(sy).toBeLessThan(vp.height);
    }
    expect(orbit(c, 0, 1e6).pitch).toBeLessThan(Math.PI / 2);
    expect(orbit(c, 0, -1e6).pitch).toBeGreaterThan(-Math.PI / 2);
    expect(zoom(c, 0.5).distance).toBeCloseTo(c.distance / 2, 12);
    const p = pan(c, vp, 40, -25);
    expect(viewDirection(p)).toEqual(viewDirection(c).map((v) => expect.closeTo(v, 12)));
    // The world point under the target moves with the cursor by (40, -25) px.
    const s0 = project(viewProjection(p, vp), vp, c.target);
    expect(s0[0]).toBeCloseTo(440, 6);
    expect(s0[1]).toBeCloseTo(275, 6);
  });
});

describe('picking', () => {
  it('Möller–Trumbore: hit parameter and barycentrics of a known triangle, miss outside, no hit behind', () => {
    const p = [0, 0, 0, 1, 0, 0, 0, 1, 0];
    const b = new Float64Array(2);
    expect(rayTriangle(0.25, 0.5, 2, 0, 0, -1, p, 0, 3, 6, b)).toBeCloseTo(2, 14);
    expect(b[0]).toBeCloseTo(0.25, 14);
    expect(b[1]).toBeCloseTo(0.5, 14);
    expect(rayTriangle(0.8, 0.8, 2, 0, 0, -1, p, 0, 3, 6, b)).toBeNaN();
    expect(rayTriangle(0.25, 0.25, 2, 0, 0, 1, p, 0, 3, 6, b)).toBeNaN();
  });

  it('pickMesh returns the nearest surface point of a sphere and its barycentric point lies on it', () => {
    const s = uvSphere(1, 32, 16);
    const h = pickMesh({ origin: [0, 0, 5], dir: [0, 0, -1] }, s.positions, s.indices)!;
    expect(h).not.toBeNull();
    expect(h.point[2]).toBeGreaterThan(0.99);
    expect(h.t).toBeCloseTo(5 - h.point[2], 12);
    const q = pointOnTriangle(s.positions, s.indices, h.triangle, h.b);
    for (let c = 0; c < 3; c++) expect(q[c]).toBeCloseTo(h.point[c], 12);
    expect(pickMesh({ origin: [3, 3, 5], dir: [0, 0, -1] }, s.positions, s.indices)).toBeNull();
  });

  it('pickScreenPoint takes the nearest handle within the radius, the front one among coincident ones', () => {
    const screen = [10, 10, 50, 50, 52, 50];
    const depth = [0, 0.5, 0.2];
    expect(pickScreenPoint(screen, depth, 11, 11, 6)).toBe(0);
    expect(pickScreenPoint(screen, depth, 51, 50, 6)).toBe(2);
    expect(pickScreenPoint(screen, depth, 100, 100, 6)).toBe(-1);
  });
});

describe('3D drags', () => {
  it('the view-plane drag moves perpendicular to the view direction and follows the cursor', () => {
    const anchor = [0.2, 0.1, 0.3];
    const m = viewProjection(cam, vp);
    const [sx, sy] = project(m, vp, anchor);
    const d = dragDelta(screenRay(cam, vp, sx, sy), screenRay(cam, vp, sx + 30, sy - 20), anchor, viewDirection(cam), null);
    const v = viewDirection(cam);
    expect(d[0] * v[0] + d[1] * v[1] + d[2] * v[2]).toBeCloseTo(0, 12);
    const moved = project(m, vp, [anchor[0] + d[0], anchor[1] + d[1], anchor[2] + d[2]]);
    expect(moved[0]).toBeCloseTo(sx + 30, 6);
    expect(moved[1]).toBeCloseTo(sy - 20, 6);
  });

  it('an axis drag changes only that coordinate and lands where the axis passes nearest the cursor ray', () => {
    const anchor = [0.2, 0.1, 0.3];
    const m = viewProjection(cam, vp);
    const target = [0.2, 0.1, 1.1];
    const [ax, ay] = project(m, vp, anchor);
    const [tx, ty] = project(m, vp, target);
    for (const axis of [0, 1, 2] as const) {
      const d = dragDelta(screenRay(cam, vp, ax, ay), screenRay(cam, vp, ax + 25, ay + 10), anchor, viewDirection(cam), axis);
      for (let c = 0; c < 3; c++) if (c !== axis) expect(d[c]).toBe(0);
      expect(Math.abs(d[axis])).toBeGreaterThan(0);
    }
    const d = dragDelta(screenRay(cam, vp, ax, ay), screenRay(cam, vp, tx, ty), anchor, viewDirection(cam), 2);
    expect(d[2]).toBeCloseTo(0.8, 9);
    expect(rayAxis({ origin: [0, 0, 5], dir: [0, 0, -1] }, [0, 0, 0], 2)).toBeNull();
    expect(rayPlane({ origin: [0, 0, 5], dir: [0, 0, 1] }, [0, 0, 0], [0, 0, 1])).toBeNull();
  });
});

describe('URL state', () => {
  it('round trips model, wireframe, a NURBS lattice with weights, uniform knots and sparse displacements exactly', () => {
    const l = createLattice({ dim: 3, size: [5, 3, 4], basis: 'nurbs', degree: [3, 2, 2], knots: 'uniform', placement: 'greville', frame: { origin: [-1.1, -0.3, 0.25], axes: [[2.2, 0, 0], [0, 0.6, 0], [0.1, 0, 3.3]] } });
    l.weights![7] = 2.5;
    l.displacements.set([0.1, -1 / 3, 1e-17], 3 * 11);
    l.displacements[3 * 59 + 2] = -0.75;
    const text = encodeState({ model: 'torus', wireframe: true, lattice: l });
    expect(text).not.toContain('"displacements"');
    const s = decodeState(text);
    expect(s.model).toBe('torus');
    expect(s.wireframe).toBe(true);
    for (const k of ['size', 'degree', 'basis', 'knotKind', 'placement'] as const) expect(s.lattice[k]).toEqual(l[k]);
    expect(Array.from(s.lattice.weights!)).toEqual(Array.from(l.weights!));
    expect(Array.from(s.lattice.displacements)).toEqual(Array.from(l.displacements));
    expect(Array.from(s.lattice.base)).toEqual(Array.from(l.base));
    expect(Array.from(s.lattice.frame.axes)).toEqual(Array.from(l.frame.axes));
  });

  it('refuses a bad model, a 2D lattice and malformed displacements with messages that say so', () => {
    const l = fitLattice(builtinMesh('sphere'), DEFAULT_SHAPE);
    const ok = new URLSearchParams(encodeState({ model: 'sphere', wireframe: false, lattice: l }));
    const bad = (k: string, v: string) => {
      const p = new URLSearchParams(ok);
      p.set(k, v);
      return () => decodeState(p.toString());
    };
    expect(bad('m', 'teapot')).toThrow(/model "teapot"/);
    expect(bad('d', '3:1,2')).toThrow(/index:dx,dy,dz/);
    expect(bad('d', '999:1,2,3')).toThrow(/below 64/);
    expect(bad('s', '{"dim":2,"size":[3,3]}')).toThrow(/3D|dim|frame|size/);
    expect(bad('s', 'nope')).toThrow(/not valid JSON/);
  });
});

describe('scene model', () => {
  it('the fitted, undeformed lattice leaves every vertex of every built-in model in place (all bases and knots)', () => {
    for (const { id } of BUILTIN_MODELS) {
      const mesh = builtinMesh(id);
      for (const shape of [DEFAULT_SHAPE, { size: [5, 4, 6] as [number, number, number], basis: 'bspline' as const, knots: 'uniform' as const, degree: 3 }, { size: [3, 4, 3] as [number, number, number], basis: 'bernstein' as const, knots: 'clamped' as const, degree: 3 }, { size: [4, 4, 4] as [number, number, number], basis: 'nurbs' as const, knots: 'clamped' as const, degree: 2 }]) {
        const l = fitLattice(mesh, shape);
        const { mesh: out, outside } = deformMesh(l, mesh);
        expect(outside).toBe(0);
        const ext = Math.max(...meshBounds(mesh.positions).slice(3).map((v, c) => v - meshBounds(mesh.positions)[c]));
        let err = 0;
        for (let i = 0; i < out.positions.length; i++) err = Math.max(err, Math.abs(out.positions[i] - mesh.positions[i]));
        expect(err, `${id} ${shape.basis} ${shape.knots}`).toBeLessThan(1e-12 * ext);
      }
    }
  });

  it('the frame is the bounding box with a 10 % margin', () => {
    const l = fitLattice(builtinMesh('bar'), DEFAULT_SHAPE);
    expect(Array.from(l.frame.origin).map((v) => +v.toFixed(12))).toEqual([-0.3, -0.3, -1.2]);
    expect(Array.from(l.frame.axes).map((v) => +v.toFixed(12))).toEqual([0.6, 0, 0, 0, 0.6, 0, 0, 0, 2.4]);
  });

  it('moves the selection together, undoes and redoes, enters numbers, nudges', () => {
    const mesh = builtinMesh('box');
    const s = new Scene3D(mesh, fitLattice(mesh, DEFAULT_SHAPE));
    s.select(5, false);
    s.select(9, true);
    expect(s.selected).toEqual([5, 9]);
    s.begin();
    s.moveSelectedFromStart([0.1, 0, 0]);
    s.moveSelectedFromStart([0.2, -0.1, 0.05]);
    s.commit();
    expect(Array.from(s.lattice.displacements.subarray(15, 18))).toEqual([0.2, -0.1, 0.05]);
    expect(Array.from(s.lattice.displacements.subarray(27, 30))).toEqual([0.2, -0.1, 0.05]);
    s.select(9, true);
    expect(s.selected).toEqual([5]);
    s.nudge([0, 0, 0.5]);
    s.setCoordinate(5, 0, 7);
    expect(s.controlPoint(5)[0]).toBeCloseTo(7, 14);
    expect(s.undo()).toBe(true);
    expect(s.lattice.displacements[17]).toBeCloseTo(0.55, 15);
    expect(s.undo() && s.undo()).toBe(true);
    expect(s.lattice.displacements.every((d) => d === 0)).toBe(true);
    expect(s.undo()).toBe(false);
    expect(s.redo()).toBe(true);
    expect(s.lattice.displacements[15]).toBe(0.2);
    expect(() => s.setCoordinate(5, 1, NaN)).toThrow(/finite/);
  });

  it('direct manipulation: the grabbed surface point lands on its target exactly', () => {
    const mesh = builtinMesh('sphere');
    const s = new Scene3D(mesh, fitLattice(mesh, { size: [5, 5, 5], basis: 'bspline', knots: 'clamped', degree: 3 }));
    const h = pickMesh({ origin: [0.1, 0.2, 5], dir: [0, 0, -1] }, mesh.positions, mesh.indices)!;
    const at = s.parametersOf(pointOnTriangle(mesh.positions, mesh.indices, h.triangle, h.b))!;
    s.begin();
    s.directFromStart(at, [0.1, 0, 0.3]);
    s.directFromStart(at, [0.2, -0.1, 0.4]);
    s.commit();
    const x = pointOnTriangle(mesh.positions, mesh.indices, h.triangle, h.b);
    const moved = mapPoints(s.lattice, x).points;
    expect(moved[0] - x[0]).toBeCloseTo(0.2, 10);
    expect(moved[1] - x[1]).toBeCloseTo(-0.1, 10);
    expect(moved[2] - x[2]).toBeCloseTo(0.4, 10);
    expect(s.parametersOf([9, 9, 9])).toBeNull();
    expect(controlCount(s.lattice)).toBe(125);
  });

  it('a Direct drag keeps one solver: every step equals the one-shot solve from the drag\'s start, bit for bit, also after the options change', () => {
    const mesh = builtinMesh('sphere');
    const s = new Scene3D(mesh, fitLattice(mesh, { size: [6, 5, 5], basis: 'bspline', knots: 'clamped', degree: 3 }));
    s.lattice.displacements[40] = 0.05; // a start that is not the identity
    const h = pickMesh({ origin: [0.1, 0.2, 5], dir: [0, 0, -1] }, mesh.positions, mesh.indices)!;
    const at = s.parametersOf(pointOnTriangle(mesh.positions, mesh.indices, h.triangle, h.b))!;
    const start = cloneLattice(s.lattice);
    const oneShot = (by: number[]) => Array.from(solveDirectManipulation(start, [{ at, by }], { ...s.directOptions, noFold: true }).displacements);
    s.begin();
    for (const by of [[0.1, 0, 0.3], [0.2, -0.1, 0.4], [0.05, 0.02, -0.1]]) {
      s.directFromStart(at, by);
      expect(Array.from(s.lattice.displacements)).toEqual(oneShot(by));
    }
    s.directOptions = { energy: { kind: 'bending' } };
    s.directFromStart(at, [0.2, -0.1, 0.4]);
    const bending = oneShot([0.2, -0.1, 0.4]);
    expect(Array.from(s.lattice.displacements)).toEqual(bending);
    // The energy matters: the minimum-norm solve of the same step differs.
    expect(bending).not.toEqual(Array.from(solveDirectManipulation(start, [{ at, by: [0.2, -0.1, 0.4] }], { noFold: true }).displacements));
    s.commit();
  });

  it('warnings: the 3D Choi–Lee bound applies to uniform cubic lattices and is broken by a large move; det J sees a fold', () => {
    const mesh = builtinMesh('sphere');
    const s = new Scene3D(mesh, fitLattice(mesh, { size: [5, 5, 5], basis: 'bspline', knots: 'uniform', degree: 3 }));
    let w = s.warnings();
    expect(w.bound.applicable).toBe(true);
    expect(w.bound.bound).toBeCloseTo(0.4033, 4);
    expect(w.bound.holds).toBe(true);
    expect(w.detJ.folded).toBe(0);
    s.select(62, false);
    s.nudge([0, 0, 2.4]);
    s.select(63, false);
    s.nudge([0, 0, -2.4]);
    w = s.warnings();
    expect(w.bound.holds).toBe(false);
    expect(w.detJ.folded).toBeGreaterThan(0);
  });
});

describe('model files', () => {
  it('reads OBJ and binary/ASCII STL, and refuses bad, empty, unknown and huge files with the file name', () => {
    const box = builtinMesh('box');
    const obj = readModelFile('b.obj', new TextEncoder().encode(serializeObj(box)));
    expect(obj.indices.length).toBe(box.indices.length);
    const stl = readModelFile('b.STL', serializeBinaryStl(box));
    expect(stl.indices.length).toBe(box.indices.length);
    expect(() => readModelFile('x.ply', new Uint8Array(10))).toThrow(/x\.ply: not an \.obj or \.stl/);
    expect(() => readModelFile('e.obj', new Uint8Array(0))).toThrow(/empty/);
    expect(() => readModelFile('bad.obj', new TextEncoder().encode('v 1 2\nf 1 2 3\n'))).toThrow(ModelFileError);
    expect(() => readModelFile('bad.obj', new TextEncoder().encode('v 1 2\nf 1 2 3\n'))).toThrow(/^bad\.obj line 1 must give a vertex/);
    expect(() => readModelFile('none.obj', new TextEncoder().encode('v 0 0 0\n'))).toThrow(/^none\.obj must contain at least one triangle/);
    expect(() => readModelFile('big.stl', { length: 65 * 2 ** 20 } as Uint8Array)).toThrow(/65\.0 MiB is more than the 64 MiB/);
    expect(parseObj(serializeObj(box)).positions).toEqual(box.positions);
    expect(parseStl(serializeBinaryStl(box)).indices.length).toBe(box.indices.length);
  });

  it('edgeIndices lists each undirected edge once', () => {
    const e = edgeIndices([0, 1, 2, 2, 1, 3]);
    expect(e.length / 2).toBe(5);
  });
});
