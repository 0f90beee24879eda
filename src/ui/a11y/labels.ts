/** Spoken and printed names of points (the accessibility labels and the announcements after a nudge). */
import { formatFixed } from '../../core';
import { language, localiseNumberText, t } from '../../i18n';

/** A coordinate with two decimals, language-neutral ("1.30": the fields' values are written with it). */
export function coord(x: number): string {
  return formatFixed(x, 2);
}

/** A coordinate with `digits` decimals as a label speaks it: in the page's notation ("1.30"; "1,30" in Czech). */
function spoken(x: number, digits = 2): string {
  return localiseNumberText(formatFixed(x, digits), language());
}

/** "control point 1,1 at x 1.30, y 1.40" */
export function controlPointLabel(i: number, j: number, x: number, y: number): string {
  return t('chrome.a11y.controlPoint', { i, j, x: spoken(x), y: spoken(y) });
}

/** "surface point 1 (u 0.33, v 0.50) at x 1.00, y 1.50, pinned" */
export function surfaceHandleLabel(n: number, u: number, v: number, x: number, y: number, pinned: boolean): string {
  return t(pinned ? 'chrome.a11y.surfacePointPinned' : 'chrome.a11y.surfacePoint', { n, u: spoken(u), v: spoken(v), x: spoken(x), y: spoken(y) });
}

/**
 * "control point 1,2,0 at x 0.500, y −0.250, z 1.024" (3D: three decimals, the nudge step is 1 % of the frame);
 * `index` is the point's [i, j, k].
 */
export function controlPointLabel3d(index: readonly number[], x: number, y: number, z: number): string {
  return t('chrome.a11y.controlPoint3d', { i: index[0], j: index[1], k: index[2], x: spoken(x, 3), y: spoken(y, 3), z: spoken(z, 3) });
}
