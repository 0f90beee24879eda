/** Spoken and printed names of points (the accessibility labels and the announcements after a nudge). */
import { formatFixed } from '../../core';

export function coord(x: number): string {
  return formatFixed(x, 2);
}

/** "control point 1,1 at x 1.30, y 1.40" */
export function controlPointLabel(i: number, j: number, x: number, y: number): string {
  return `control point ${i},${j} at x ${coord(x)}, y ${coord(y)}`;
}

/** "surface point 1 (u 0.33, v 0.50) at x 1.00, y 1.50, pinned" */
export function surfaceHandleLabel(n: number, u: number, v: number, x: number, y: number, pinned: boolean): string {
  return `surface point ${n} (u ${coord(u)}, v ${coord(v)}) at x ${coord(x)}, y ${coord(y)}${pinned ? ', pinned' : ''}`;
}

/** "control point 1,2,0 at x 0.500, y −0.250, z 1.024" (3D: three decimals, the nudge step is 1 % of the frame) */
export function controlPointLabel3d(index: readonly number[], x: number, y: number, z: number): string {
  return `control point ${index.join(',')} at x ${formatFixed(x, 3)}, y ${formatFixed(y, 3)}, z ${formatFixed(z, 3)}`;
}
