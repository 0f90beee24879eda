/** The 3D view's axis indicator (src/ui/three-d/axis-triad.ts): the world axes as the camera sees them. */
import { describe, expect, it } from 'vitest';
import { triadAxes } from '../../../src/ui/three-d/axis-triad';
import { fitCamera, viewMatrix, type OrbitCamera } from '../../../src/ui/three-d/camera';

const cam = (yaw: number, pitch: number): OrbitCamera => ({ target: [0, 0, 0], distance: 5, yaw, pitch, fovY: Math.PI / 4 });
const byAxis = (c: OrbitCamera) => Object.fromEntries(triadAxes(viewMatrix(c)).map((a) => [a.axis, a]));

describe('triadAxes', () => {
  it('from +x (yaw 0, pitch 0): z points up the screen, y to the right, x at the viewer', () => {
    const t = byAxis(cam(0, 0));
    expect(t.z.dx).toBeCloseTo(0, 12);
    expect(t.z.dy).toBeCloseTo(-1, 12);
    expect(t.y.dx).toBeCloseTo(1, 12);
    expect(t.y.dy).toBeCloseTo(0, 12);
    expect(t.x.dx).toBeCloseTo(0, 12);
    expect(t.x.dy).toBeCloseTo(0, 12);
    expect(t.x.depth).toBeCloseTo(1, 12);
  });

  it('from +y (yaw π/2): x points left; from above (pitch near π/2): y points up the screen', () => {
    const side = byAxis(cam(Math.PI / 2, 0));
    expect(side.x.dx).toBeCloseTo(-1, 12);
    expect(side.z.dy).toBeCloseTo(-1, 12);
    const top = byAxis(cam(-Math.PI / 2, Math.PI / 2 - 1e-6));
    expect(top.y.dy).toBeCloseTo(-1, 5);
    expect(top.x.dx).toBeCloseTo(1, 5);
    expect(top.z.depth).toBeCloseTo(1, 5);
  });

  it('is sorted far to near (the drawing order), and turns with the camera', () => {
    const c = fitCamera([0, 0, 0, 1, 1, 1]);
    const axes = triadAxes(viewMatrix(c));
    expect(axes.map((a) => a.depth)).toEqual([...axes.map((a) => a.depth)].sort((p, q) => p - q));
    const turned = triadAxes(viewMatrix({ ...c, yaw: c.yaw + 0.5 }));
    const x0 = axes.find((a) => a.axis === 'x')!, x1 = turned.find((a) => a.axis === 'x')!;
    expect(Math.hypot(x1.dx - x0.dx, x1.dy - x0.dy)).toBeGreaterThan(0.1);
    // Each axis's camera-space direction is a unit vector (the view matrix's rotation part).
    for (const a of axes) expect(Math.hypot(a.dx, a.dy, a.depth)).toBeCloseTo(1, 12);
  });
});
