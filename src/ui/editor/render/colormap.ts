/**
 * Colour maps of the heat-map layers, as RGBA bytes. `sequential` (a perceptually ordered blue → yellow ramp, after
 * viridis) for magnitudes; `folds` for det J: folded samples (σ·det J ≤ 0) red, the rest a light-to-dark ramp.
 */

/** Viridis, 9 stops (Smith & van der Walt, matplotlib), linearly interpolated. */
const VIRIDIS = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
] as const;

/** Writes the colour of t ∈ [0, 1] into out[o..o+3]. */
export function sequential(t: number, out: Uint8ClampedArray, o: number, alpha = 255): void {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(x));
  const f = x - i;
  const a = VIRIDIS[i];
  const b = VIRIDIS[i + 1];
  out[o] = a[0] + (b[0] - a[0]) * f;
  out[o + 1] = a[1] + (b[1] - a[1]) * f;
  out[o + 2] = a[2] + (b[2] - a[2]) * f;
  out[o + 3] = alpha;
}

/** det J colour: ≤ 0 (a fold) red; otherwise t = det/max in a blue ramp. */
export function foldColour(det: number, max: number, out: Uint8ClampedArray, o: number, alpha = 255): void {
  if (!(det > 0)) {
    out[o] = 220;
    out[o + 1] = 38;
    out[o + 2] = 38;
    out[o + 3] = 255;
    return;
  }
  const t = Math.min(1, det / (max || 1));
  out[o] = 235 - 180 * t;
  out[o + 1] = 240 - 120 * t;
  out[o + 2] = 250 - 60 * t;
  out[o + 3] = alpha;
}

/** CSS gradient stops of the sequential map, for the legend. */
export function sequentialCss(): string {
  return VIRIDIS.map((c, i) => `rgb(${c.join(',')}) ${((i / (VIRIDIS.length - 1)) * 100).toFixed(0)}%`).join(', ');
}
