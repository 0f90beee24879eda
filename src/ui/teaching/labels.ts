/**
 * Figure labels that never collide (pure: no DOM). A label is text in the figures' notation with sub- and
 * superscripts (`P_3^1`, `N_0^3`, `10^-2 ms`: the core's latexLabel reads the same notation for TikZ) at a point;
 * placeLabels puts each one beside its point where it overlaps no label placed before it, no obstacle (dots,
 * handles) and stays inside the figure, moving it further out along a ring of directions when it must, and then
 * drawing a leader line back to its point.
 */

/** A run of a label's text: plain, subscript or superscript. */
export interface TextRun {
  readonly text: string;
  readonly script: 'base' | 'sub' | 'sup';
}

/** An axis-aligned box in figure (viewBox) units: x0 < x1, y0 < y1. */
export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Script size and shifts, in units of the label's font size. */
export const SCRIPT_SIZE = 0.72;
export const SUB_SHIFT = 0.3;
export const SUP_SHIFT = 0.45;

/** `_x` / `^x`: x one run of letters and digits (an optional sign first) or a {braced} group (as latexLabel). */
const SCRIPT = /([_^])(\{[^{}]*\}|[+\-−]?[A-Za-z0-9]+)/g;

/** The runs of a label: `P_i^r` → P, sub i, sup r. */
export function textRuns(text: string): TextRun[] {
  const runs: TextRun[] = [];
  let last = 0;
  for (const m of text.matchAll(SCRIPT)) {
    if (m.index > last) runs.push({ text: text.slice(last, m.index), script: 'base' });
    runs.push({ text: m[2].startsWith('{') ? m[2].slice(1, -1) : m[2], script: m[1] === '_' ? 'sub' : 'sup' });
    last = m.index + m[0].length;
  }
  if (last < text.length || runs.length === 0) runs.push({ text: text.slice(last), script: 'base' });
  return runs;
}

/** The label's text without script marks (what a screen reader and the tests read). */
export function plainText(text: string): string {
  return textRuns(text).map((r) => r.text).join('');
}

/** Advance of a character in em (a generous estimate for the page's sans faces: labels get room, never less). */
function advance(ch: string): number {
  if (' .,:;!|il1()[]\'`'.includes(ch)) return 0.36;
  if ('mwMW—…'.includes(ch)) return 0.9;
  return 0.62;
}

/** Estimated width of a string at font size 1. */
function width(s: string): number {
  let w = 0;
  for (const ch of s) w += advance(ch);
  return w;
}

/**
 * Width of a label's runs at font size `size`; a superscript right after a subscript stands above it (the width of
 * the wider of the two counts).
 */
export function labelWidth(runs: readonly TextRun[], size: number): number {
  let w = 0;
  for (let i = 0; i < runs.length; i++) {
    const r = runs[i];
    const rw = width(r.text) * (r.script === 'base' ? 1 : SCRIPT_SIZE);
    if (r.script === 'sup' && i > 0 && runs[i - 1].script === 'sub') {
      const prev = width(runs[i - 1].text) * SCRIPT_SIZE;
      w += Math.max(0, rw - prev);
    } else w += rw;
  }
  return w * size;
}

/** Height of a label's box: its font size, plus the scripts' reach. */
export function labelHeight(runs: readonly TextRun[], size: number): number {
  const sub = runs.some((r) => r.script === 'sub');
  const sup = runs.some((r) => r.script === 'sup');
  return size * (1.05 + (sub ? SUB_SHIFT * 0.8 : 0) + (sup ? SUP_SHIFT * 0.5 : 0));
}

export interface LabelRequest {
  /** The point labelled, in figure units. */
  readonly ax: number;
  readonly ay: number;
  /** Box size. */
  readonly w: number;
  readonly h: number;
  /** Preferred offset of the box's left/baseline corner from the point (dx right, dy down), or none. */
  readonly dx?: number;
  readonly dy?: number;
}

/** Where a label went: its box, and whether it needs a leader line to its point. */
export interface Placement {
  readonly box: Box;
  readonly leader: boolean;
}

const inside = (a: Box, b: Box): boolean => a.x0 >= b.x0 && a.x1 <= b.x1 && a.y0 >= b.y0 && a.y1 <= b.y1;
const area = (a: Box, b: Box): number => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));

/** The directions tried around a point, from the upper right, in the order a reader expects a label. */
const DIRS: readonly (readonly [number, number])[] = [
  [1, -1], [1, 1], [-1, -1], [-1, 1], [1, 0], [0, -1], [-1, 0], [0, 1],
  [1, -0.5], [1, 0.5], [-1, -0.5], [-1, 0.5], [0.5, -1], [-0.5, -1], [0.5, 1], [-0.5, 1],
];

/**
 * Places the labels in order (earlier ones keep their preferred spot first). `gap` is the distance from the point
 * to the box at the first ring; rings step out by `gap` · 1.6 up to `rings` times. A label that fits nowhere takes
 * the spot of least overlap. Allocates the result.
 */
export function placeLabels(requests: readonly LabelRequest[], obstacles: readonly Box[], bounds: Box, gap: number, rings = 7): Placement[] {
  const placed: Box[] = [];
  const out: Placement[] = [];
  for (const q of requests) {
    const candidates: { box: Box; leader: boolean }[] = [];
    if (q.dx !== undefined && q.dy !== undefined) {
      const x0 = q.ax + q.dx, yb = q.ay + q.dy;
      candidates.push({ box: { x0, x1: x0 + q.w, y0: yb - q.h * 0.78, y1: yb + q.h * 0.22 }, leader: false });
    }
    for (let ring = 0; ring < rings; ring++) {
      const d = gap * (1 + ring * 1.6);
      for (const [ux, uy] of DIRS) {
        const cx = q.ax + ux * (d + q.w / 2), cy = q.ay + uy * (d + q.h / 2);
        candidates.push({ box: { x0: cx - q.w / 2, x1: cx + q.w / 2, y0: cy - q.h / 2, y1: cy + q.h / 2 }, leader: ring >= 2 });
      }
    }
    let best: { box: Box; leader: boolean } | null = null;
    let bestCost = Infinity;
    for (const c of candidates) {
      if (!inside(c.box, bounds)) continue;
      let cost = 0;
      for (const p of placed) cost += area(c.box, p);
      for (const o of obstacles) cost += area(c.box, o);
      if (cost < bestCost) { bestCost = cost; best = c; }
      if (cost === 0) break;
    }
    best ??= candidates[0];
    placed.push(best.box);
    out.push(best);
  }
  return out;
}
