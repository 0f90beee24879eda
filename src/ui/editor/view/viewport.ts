/**
 * World ↔ screen mapping of one plot pane: equal scale on both axes, y up, the world box fitted into the pane
 * with pixel margins (room for tick labels), centred. Screen units are CSS pixels.
 */
import { niceStep } from '../../../core';

export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

export interface Margins {
  left: number;
  right: number;
  top: number;
  bottom: number;
}

export class Viewport {
  /** CSS pixels per world unit (the same along x and y). */
  scale = 1;
  /** Screen position of world (0, 0). */
  ox = 0;
  oy = 0;
  width = 1;
  height = 1;

  /** Fits `box` into width × height pixels minus margins, equal axis scale, centred. */
  fit(box: Box, width: number, height: number, m: Margins): void {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
    const bw = Math.max(box.x1 - box.x0, 1e-9);
    const bh = Math.max(box.y1 - box.y0, 1e-9);
    const aw = Math.max(1, this.width - m.left - m.right);
    const ah = Math.max(1, this.height - m.top - m.bottom);
    this.scale = Math.min(aw / bw, ah / bh);
    this.ox = m.left + (aw - bw * this.scale) / 2 - box.x0 * this.scale;
    this.oy = m.top + (ah - bh * this.scale) / 2 + box.y1 * this.scale;
  }

  /** Copies another viewport's mapping (panes of Compare mode share one). */
  copy(o: Viewport): void {
    this.scale = o.scale;
    this.ox = o.ox;
    this.oy = o.oy;
    this.width = o.width;
    this.height = o.height;
  }

  sx(x: number): number {
    return this.ox + x * this.scale;
  }
  sy(y: number): number {
    return this.oy - y * this.scale;
  }
  wx(px: number): number {
    return (px - this.ox) / this.scale;
  }
  wy(py: number): number {
    return (this.oy - py) / this.scale;
  }
  /** The world box visible in the pane. */
  visible(): Box {
    return { x0: this.wx(0), x1: this.wx(this.width), y0: this.wy(this.height), y1: this.wy(0) };
  }
}

/** Bounding box of flat 2D point lists; the unit box when they are empty. */
export function boundsOf(sets: readonly ArrayLike<number>[]): Box {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const p of sets)
    for (let o = 0; o + 1 < p.length; o += 2) {
      const x = p[o];
      const y = p[o + 1];
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  if (!Number.isFinite(x0)) return { x0: 0, y0: 0, x1: 1, y1: 1 };
  return { x0, y0, x1, y1 };
}

/** The box grown by `f` of its larger side on every edge. */
export function padBox(b: Box, f: number): Box {
  const d = Math.max(b.x1 - b.x0, b.y1 - b.y0, 1e-9) * f;
  return { x0: b.x0 - d, y0: b.y0 - d, x1: b.x1 + d, y1: b.y1 + d };
}

export function unionBox(a: Box, b: Box): Box {
  return { x0: Math.min(a.x0, b.x0), y0: Math.min(a.y0, b.y0), x1: Math.max(a.x1, b.x1), y1: Math.max(a.y1, b.y1) };
}

/**
 * Tick values in [lo, hi] at a "nice" step (1, 2 or 5 × 10^k) so that ticks are at least `minPx` pixels apart at
 * `scale` pixels per unit. Lattice units: on the thesis lattices the step is 1 and ticks fall on control points.
 */
export function niceTicks(lo: number, hi: number, scale: number, minPx: number): { step: number; values: number[] } {
  const step = niceStep(minPx / Math.max(scale, 1e-12));
  const values: number[] = [];
  const start = Math.ceil(lo / step - 1e-9);
  for (let k = start; k * step <= hi + 1e-9 * step && values.length < 200; k++) values.push(Math.abs(k * step) < 1e-12 ? 0 : k * step);
  return { step, values };
}
