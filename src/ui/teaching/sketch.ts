/**
 * A theory figure as data (no DOM): the SVG nodes it draws, in figure (viewBox) units, and the same marks in world
 * units for TikZ. The figure has numbered axes, a colour legend above the plot and labels placed so that they never
 * collide (labels.ts); its text size is a figure unit too (`fontSize`, set by the page from the size the figure is
 * shown at), so the text scales with the figure. The page renders the nodes (figure.ts); both exports are pure
 * functions of the sketch, so the tests compile every panel's figure with pdflatex and rsvg-convert without a
 * browser.
 */
import { escapeXml } from '../../core';
import { axisTicks, tickTexts, type AxisSpec } from './axes';
import { labelHeight, labelWidth, placeLabels, plainText, SCRIPT_SIZE, SUB_SHIFT, SUP_SHIFT, textRuns, type Box, type LabelRequest, type TextRun } from './labels';
import type { Pt } from './math';
import { tikzDocument, type TikzItem } from './tikz';

export type Attrs = Record<string, string | number>;

/** A tspan of a label: its text, its shift from the run before and its size (figure units). */
export interface SketchRun {
  readonly text: string;
  readonly dx: number;
  readonly dy: number;
  readonly size: number;
}

/** One SVG element of a figure: tag, attributes (class included), text content, and tspans for a label's scripts. */
export interface SketchNode {
  readonly tag: 'path' | 'circle' | 'text' | 'polygon' | 'rect';
  readonly attrs: Attrs;
  readonly text?: string;
  readonly runs?: readonly SketchRun[];
}

/** A legend entry: the class its mark is drawn with (so it takes the curve's colour), its text and kind of mark. */
export interface LegendEntry {
  readonly cls: string;
  readonly text: string;
  readonly mark: 'line' | 'dot' | 'fill' | 'arrow';
  /** The formula symbol the entry names (the page highlights the figure's marks of it). */
  readonly sym?: string;
}

export interface SketchOptions {
  /** World rectangle [xmin, xmax, ymin, ymax]. */
  world: [number, number, number, number];
  width: number;
  height: number;
  label: string;
  /** Equal units along both axes (geometry): the world grows along one axis to fill the plot. */
  equal?: boolean;
  /** The numbered axes (default: both, with round numbers); false: none. */
  x?: AxisSpec | false;
  y?: AxisSpec | false;
}

/** Text size of a figure as a fraction of its width (figure units), before the page's legibility floor. */
export const FONT_PER_WIDTH = 1 / 46;
/** Height of a legend row in text sizes (room for sub- and superscripts). */
const LEGEND_ROW = 1.85;

interface View {
  x0: number; x1: number; y0: number; y1: number;
  l: number; t: number; pw: number; ph: number;
}

interface PendingLabel {
  x: number; y: number; text: string; cls: string; dx?: number; dy?: number; sym?: string;
}

/** World → figure mapping of a figure and the record of what was drawn on it. */
export class Sketch {
  readonly width: number;
  /** The figure's height (the page makes it taller on a narrow screen). */
  height: number;
  readonly label: string;
  readonly equal: boolean;
  xAxis: AxisSpec | false;
  yAxis: AxisSpec | false;
  /** Label text size in figure units. */
  fontSize: number;
  private requested: [number, number, number, number];
  private cache: View | null = null;
  private under: SketchNode[] = [];
  private nodeList: SketchNode[] = [];
  private over: SketchNode[] = [];
  private items: TikzItem[] = [];
  private pending: PendingLabel[] = [];
  private obstacles: Box[] = [];
  private legendRows: { e: LegendEntry; x: number; row: number }[] = [];
  private sym: string | undefined;

  constructor(opts: SketchOptions) {
    this.requested = opts.world;
    this.width = opts.width;
    this.height = opts.height;
    this.label = opts.label;
    this.equal = opts.equal ?? false;
    this.xAxis = opts.x ?? {};
    this.yAxis = opts.y ?? {};
    this.fontSize = opts.width * FONT_PER_WIDTH;
  }

  /** Every node in drawing order: grid and axes, the marks, then labels and the legend. */
  get nodes(): readonly SketchNode[] {
    return [...this.under, ...this.nodeList, ...this.over];
  }

  /** The world rectangle asked for (the view may be wider along one axis: see `equal`). */
  get world(): [number, number, number, number] {
    return this.requested;
  }
  set world(w: [number, number, number, number]) {
    this.requested = w;
    this.cache = null;
  }

  /** The world rectangle the plot shows. */
  get view(): [number, number, number, number] {
    const v = this.frame();
    return [v.x0, v.x1, v.y0, v.y1];
  }

  /** The plot rectangle in figure units (inside the axes and below the legend). */
  get plot(): Box {
    const v = this.frame();
    return { x0: v.l, y0: v.t, x1: v.l + v.pw, y1: v.t + v.ph };
  }

  private frame(): View {
    if (this.cache) return this.cache;
    const F = this.fontSize;
    let [x0, x1, y0, y1] = this.requested;
    const rows = this.legendRows.length ? this.legendRows[this.legendRows.length - 1].row + 1 : 0;
    const t = F * 0.9 + rows * F * LEGEND_ROW + (this.yAxis && this.yAxis.title ? F * 1.3 : 0);
    const yTicks = this.yAxis ? tickTexts(axisTicks(this.yAxis, y0, y1, 6), this.yAxis) : [];
    const l = this.yAxis ? Math.max(2.6 * F, ...yTicks.map((s) => labelWidth(textRuns(s), F * 0.85))) + F * 0.9 : F;
    const b = this.xAxis ? F * 2 + (this.xAxis.title ? F * 1.3 : 0) : F;
    const pw = this.width - l - F * 1.2, ph = this.height - t - b;
    if (this.equal) {
      const sx = pw / (x1 - x0), sy = ph / (y1 - y0);
      if (sx > sy) { const e = (pw / sy - (x1 - x0)) / 2; x0 -= e; x1 += e; } else { const e = (ph / sx - (y1 - y0)) / 2; y0 -= e; y1 += e; }
    }
    return (this.cache = { x0, x1, y0, y1, l, t, pw, ph });
  }

  X(x: number): number {
    const v = this.frame();
    return v.l + ((x - v.x0) / (v.x1 - v.x0)) * v.pw;
  }
  Y(y: number): number {
    const v = this.frame();
    return v.t + v.ph - ((y - v.y0) / (v.y1 - v.y0)) * v.ph;
  }
  /** Figure point (viewBox units) → world point. */
  toWorld(sx: number, sy: number): Pt {
    const v = this.frame();
    return [v.x0 + ((sx - v.l) / v.pw) * (v.x1 - v.x0), v.y0 + ((v.t + v.ph - sy) / v.ph) * (v.y1 - v.y0)];
  }

  /** Forgets everything drawn (the world, the axes and the text size stay). */
  clear(): void {
    this.under = [];
    this.nodeList = [];
    this.over = [];
    this.items = [];
    this.pending = [];
    this.obstacles = [];
    this.legendRows = [];
    this.sym = undefined;
    this.cache = null;
  }

  /** Draws what `draw` draws as marks of the formula symbol `sym` (the page highlights them from the formula). */
  symbol<T>(sym: string, draw: () => T): T {
    const before = this.sym;
    this.sym = before ? `${before} ${sym}` : sym;
    try {
      return draw();
    } finally {
      this.sym = before;
    }
  }

  private push(list: SketchNode[], node: SketchNode): void {
    list.push(this.sym ? { ...node, attrs: { ...node.attrs, 'data-sym': this.sym } } : node);
  }

  /**
   * A polyline through world points; `fillOpacity` sets the node's fill-opacity presentation attribute (not an
   * inline style, which the page's Content-Security-Policy refuses).
   */
  path(pts: readonly (readonly [number, number])[], cls: string, tikz = 'draw', closed = false, fillOpacity?: number): void {
    const d = pts.map((p, i) => `${i ? 'L' : 'M'}${this.X(p[0]).toFixed(2)},${this.Y(p[1]).toFixed(2)}`).join('') + (closed ? 'Z' : '');
    this.items.push({ kind: 'path', pts: pts.map((p) => [p[0], p[1]]), style: tikz, closed });
    this.push(this.nodeList, { tag: 'path', attrs: fillOpacity === undefined ? { d, class: cls } : { d, class: cls, 'fill-opacity': fillOpacity.toFixed(3) } });
  }

  /** A dot at a world point, radius r figure units; labels keep clear of it. */
  dot(x: number, y: number, r: number, cls: string, tikz = 'fill'): void {
    this.items.push({ kind: 'dot', pts: [[x, y]], style: tikz, r });
    const cx = this.X(x), cy = this.Y(y);
    this.push(this.nodeList, { tag: 'circle', attrs: { cx: cx.toFixed(2), cy: cy.toFixed(2), r, class: cls } });
    this.keepClear(x, y, r + 1);
  }

  /** Labels keep clear of a disc of radius r (figure units) around a world point (a handle, a marker). */
  keepClear(x: number, y: number, r: number): void {
    const cx = this.X(x), cy = this.Y(y);
    this.obstacles.push({ x0: cx - r, x1: cx + r, y0: cy - r, y1: cy + r });
  }

  /**
   * A label at a world point in the figures' notation (`P_i^r`: scripts as tspans here, typeset as math in TikZ),
   * preferably at offset (dx, dy) figure units from it (scaled with the text size); placed when the figure is
   * finished, where it overlaps nothing (labels.ts).
   */
  text(x: number, y: number, s: string, cls = 'tp-label', dx = 6, dy = -6): void {
    const k = this.fontSize / 12;
    this.pending.push({ x, y, text: s, cls, dx: dx * k, dy: dy * k, sym: this.sym });
  }

  /** An arrow from a to b (the head is a triangle of the figure's scale). */
  arrow(a: readonly [number, number], b: readonly [number, number], cls: string): void {
    this.path([a, b], cls, 'draw,->');
    const ax = this.X(a[0]), ay = this.Y(a[1]), bx = this.X(b[0]), by = this.Y(b[1]);
    const len = Math.hypot(bx - ax, by - ay);
    if (len < 1) return;
    const ux = (bx - ax) / len, uy = (by - ay) / len, s = this.fontSize * 0.7;
    const f = (v: number): string => v.toFixed(2);
    const points = `${f(bx)},${f(by)} ${f(bx - s * ux - s * 0.45 * uy)},${f(by - s * uy + s * 0.45 * ux)} ${f(bx - s * ux + s * 0.45 * uy)},${f(by - s * uy - s * 0.45 * ux)}`;
    this.push(this.nodeList, { tag: 'polygon', attrs: { points, class: cls + ' tp-head' } });
  }

  /** A filled world rectangle (a shading; not drawn in TikZ). */
  rect(x0: number, y0: number, x1: number, y1: number, attrs: Attrs): void {
    const sx = Math.min(this.X(x0), this.X(x1)), sy = Math.min(this.Y(y0), this.Y(y1));
    this.push(this.under, { tag: 'rect', attrs: { x: sx.toFixed(2), y: sy.toFixed(2), width: Math.abs(this.X(x1) - this.X(x0)).toFixed(2), height: Math.abs(this.Y(y1) - this.Y(y0)).toFixed(2), ...attrs } });
  }

  /** The colour legend above the plot, entries in rows. Call before drawing: it takes room from the plot. */
  legend(entries: readonly LegendEntry[]): void {
    const F = this.fontSize;
    let x = F, row = 0;
    this.legendRows = [];
    for (const e of entries) {
      const w = F * 2.1 + labelWidth(textRuns(e.text), F);
      if (x + w > this.width - F && x > F) { x = F; row++; }
      this.legendRows.push({ e, x, row });
      x += w + F * 0.9;
    }
    this.cache = null;
  }

  /** A text node of the runs with its left baseline at (x, y), font size `size`. */
  private textNode(x: number, y: number, text: string, cls: string, size: number, sym?: string, anchor?: 'middle' | 'end'): SketchNode {
    const runs = textRuns(text);
    const attrs: Attrs = { x: x.toFixed(2), y: y.toFixed(2), class: cls, 'font-size': size.toFixed(2) };
    if (anchor) attrs['text-anchor'] = anchor;
    if (sym) attrs['data-sym'] = sym;
    if (runs.length === 1 && runs[0].script === 'base') return { tag: 'text', attrs, text };
    return { tag: 'text', attrs, text: plainText(text), runs: spans(runs, size) };
  }

  /** Places the labels, draws the axes and the legend: the sketch is complete. */
  finish(): void {
    const F = this.fontSize;
    const v = this.frame();
    const fixed: Box[] = [];
    const tick = F * 0.85;
    const axisLine = (pts: Pt[]): void => { this.under.push({ tag: 'path', attrs: { d: pts.map((p, i) => `${i ? 'L' : 'M'}${p[0].toFixed(2)},${p[1].toFixed(2)}`).join(''), class: 'tp-frame' } }); };
    const worldItem = (sx: number, sy: number, text: string): void => { const [wx, wy] = this.toWorld(sx, sy); this.items.push({ kind: 'text', pts: [[wx, wy]], style: '', text }); };
    const bottom = v.t + v.ph, right = v.l + v.pw;
    if (this.xAxis) {
      axisLine([[v.l, bottom], [right, bottom]]);
      const ticks = axisTicks(this.xAxis, v.x0, v.x1, Math.max(2, Math.floor(v.pw / (F * 4.5))));
      tickTexts(ticks, this.xAxis).forEach((s, i) => {
        const x = this.X(ticks[i]);
        this.under.push({ tag: 'path', attrs: { d: `M${x.toFixed(2)},${v.t.toFixed(2)}L${x.toFixed(2)},${bottom.toFixed(2)}`, class: 'tp-gridline' } });
        axisLine([[x, bottom], [x, bottom + F * 0.35]]);
        this.over.push(this.textNode(x, bottom + F * 1.35, s, 'tp-tick', tick, undefined, 'middle'));
        const w = labelWidth(textRuns(s), tick);
        fixed.push({ x0: x - w / 2, x1: x + w / 2, y0: bottom + F * 0.4, y1: bottom + F * 1.6 });
      });
      if (this.xAxis.title) this.over.push(this.textNode(right, bottom + F * 2.75, this.xAxis.title, 'tp-axis-title', tick, undefined, 'end'));
    }
    if (this.yAxis) {
      axisLine([[v.l, v.t], [v.l, bottom]]);
      const ticks = axisTicks(this.yAxis, v.y0, v.y1, Math.max(2, Math.floor(v.ph / (F * 2.6))));
      tickTexts(ticks, this.yAxis).forEach((s, i) => {
        const y = this.Y(ticks[i]);
        this.under.push({ tag: 'path', attrs: { d: `M${v.l.toFixed(2)},${y.toFixed(2)}L${right.toFixed(2)},${y.toFixed(2)}`, class: 'tp-gridline' } });
        axisLine([[v.l - F * 0.35, y], [v.l, y]]);
        this.over.push(this.textNode(v.l - F * 0.55, y + tick * 0.35, s, 'tp-tick', tick, undefined, 'end'));
        const w = labelWidth(textRuns(s), tick);
        fixed.push({ x0: v.l - F * 0.55 - w, x1: v.l, y0: y - tick * 0.7, y1: y + tick * 0.5 });
      });
      if (this.yAxis.title) this.over.push(this.textNode(F * 0.4, v.t - F * 0.45, this.yAxis.title, 'tp-axis-title', tick));
    }
    for (const { e, x, row } of this.legendRows) {
      const y = F * 1.45 + row * F * LEGEND_ROW, my = y - F * 0.33;
      const sym = e.sym;
      const mark = (n: SketchNode): void => { this.over.push(sym ? { ...n, attrs: { ...n.attrs, 'data-sym': sym } } : n); };
      const cls = `${e.cls} tp-key`;
      if (e.mark === 'dot') mark({ tag: 'circle', attrs: { cx: (x + F * 0.8).toFixed(2), cy: my.toFixed(2), r: (F * 0.3).toFixed(2), class: cls } });
      else if (e.mark === 'fill') mark({ tag: 'rect', attrs: { x: x.toFixed(2), y: (my - F * 0.4).toFixed(2), width: (F * 1.6).toFixed(2), height: (F * 0.8).toFixed(2), class: cls } });
      else mark({ tag: 'path', attrs: { d: `M${x.toFixed(2)},${my.toFixed(2)}L${(x + F * 1.6).toFixed(2)},${my.toFixed(2)}`, class: cls } });
      this.over.push(this.textNode(x + F * 2.1, y, e.text, 'tp-legend', F, sym));
      fixed.push({ x0: x, x1: x + F * 2.1 + labelWidth(textRuns(e.text), F), y0: y - F, y1: y + F * 0.4 });
      worldItem(x + F * 2.1, y + F * 0.3, e.text);
    }
    const requests: LabelRequest[] = this.pending.map((p) => {
      const runs = textRuns(p.text);
      return { ax: this.X(p.x), ay: this.Y(p.y), w: labelWidth(runs, F), h: labelHeight(runs, F), dx: p.dx, dy: p.dy };
    });
    const bounds: Box = { x0: F * 0.2, y0: v.t - F * 0.2, x1: this.width - F * 0.2, y1: bottom + F * 0.3 };
    placeLabels(requests, [...this.obstacles, ...fixed], bounds, F * 0.35).forEach(({ box, leader }, i) => {
      const p = this.pending[i], q = requests[i];
      const baseline = box.y1 - q.h * 0.22 - (textRuns(p.text).some((r) => r.script === 'sub') ? F * SUB_SHIFT * 0.8 : 0);
      if (leader) {
        const tx = Math.min(Math.max(q.ax, box.x0), box.x1), ty = Math.min(Math.max(q.ay, box.y0), box.y1);
        this.over.push({ tag: 'path', attrs: { d: `M${q.ax.toFixed(2)},${q.ay.toFixed(2)}L${tx.toFixed(2)},${ty.toFixed(2)}`, class: 'tp-leader' } });
      }
      this.over.push(this.textNode(box.x0, baseline, p.text, p.cls, p.cls.includes('tp-small') ? F * 0.9 : F, p.sym));
      worldItem(box.x0, box.y1, p.text);
    });
    this.pending = [];
  }

  /** The figure as a TikZ picture in world coordinates. */
  toTikz(): string {
    return tikzDocument(this.items, this.view);
  }
}

/** The tspans of a label's runs at font size `size`: scripts smaller and shifted, a superscript over its subscript. */
function spans(runs: readonly TextRun[], size: number): SketchRun[] {
  const out: SketchRun[] = [];
  let shift = 0;
  let pendingDx = 0;
  runs.forEach((r, i) => {
    const target = r.script === 'sub' ? SUB_SHIFT * size : r.script === 'sup' ? -SUP_SHIFT * size : 0;
    let dx = pendingDx;
    pendingDx = 0;
    if (r.script === 'sup' && i > 0 && runs[i - 1].script === 'sub') {
      const subW = labelWidth([runs[i - 1]], size), supW = labelWidth([r], size);
      dx -= subW;
      pendingDx = Math.max(0, subW - supW);
    }
    out.push({ text: r.text, dx, dy: target - shift, size: r.script === 'base' ? size : size * SCRIPT_SIZE });
    shift = target;
  });
  return out;
}

/** Attributes a figure's SVG export keeps (geometry and text layout); classes and interaction attributes are dropped. */
const GEOMETRY = new Set(['d', 'cx', 'cy', 'r', 'x', 'y', 'width', 'height', 'points', 'font-size', 'text-anchor', 'fill-opacity']);

/** The tspans of a node as SVG text. */
function tspans(runs: readonly SketchRun[]): string {
  const n = (v: number): string => (+v.toFixed(2)).toString();
  return runs.map((r) => `<tspan${r.dx ? ` dx="${n(r.dx)}"` : ''}${r.dy ? ` dy="${n(r.dy)}"` : ''} font-size="${n(r.size)}">${escapeXml(r.text)}</tspan>`).join('');
}

/**
 * The sketch as a standalone SVG document: its nodes, then `extra` nodes drawn on top (the figure's handles), each
 * with the inline CSS `style(i)` gives node i of that sequence (the page passes the computed styles, so the file
 * looks as the theme and presentation mode draw it) and `r` overriding a circle's radius when given; `background`
 * fills the figure first. The document's size is the viewBox's, or `size` when given (the same drawing scaled).
 */
export function sketchSvg(
  sketch: Sketch,
  extra: readonly SketchNode[],
  style: (i: number) => { style: string; r?: string },
  background: string,
  size?: { width: number; height: number },
): string {
  const attr = (k: string, v: string | number): string => ` ${k}="${escapeXml(String(v))}"`;
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg"${attr('viewBox', `0 0 ${sketch.width} ${sketch.height}`)}${attr('width', size?.width ?? sketch.width)}${attr('height', size?.height ?? sketch.height)} role="img"${attr('aria-label', sketch.label)}>`,
    `<rect width="100%" height="100%"${attr('fill', background)}/>`,
  ];
  [...sketch.nodes, ...extra].forEach((node, i) => {
    const s = style(i);
    let a = '';
    for (const [k, v] of Object.entries(node.attrs)) if (GEOMETRY.has(k) && !(k === 'r' && s.r !== undefined)) a += attr(k, v);
    if (s.r !== undefined) a += attr('r', s.r);
    if (s.style) a += attr('style', s.style);
    const body = node.runs ? tspans(node.runs) : node.text !== undefined ? escapeXml(node.text) : null;
    lines.push(body === null ? `<${node.tag}${a}/>` : `<${node.tag}${a}>${body}</${node.tag}>`);
  });
  lines.push('</svg>');
  return lines.join('\n') + '\n';
}
