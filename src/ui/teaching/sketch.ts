/**
 * A theory figure as data (no DOM): the SVG nodes it draws, in screen units, and the same marks in world units for
 * TikZ. The page renders the nodes (figure.ts); both exports are pure functions of the sketch, so the tests
 * compile every panel's figure with pdflatex and rsvg-convert without a browser.
 */
import { escapeXml } from '../../core';
import type { Pt } from './math';
import { tikzDocument, type TikzItem } from './tikz';

export type Attrs = Record<string, string | number>;

/** One SVG element of a figure: tag, attributes (class included) and text content. */
export interface SketchNode {
  readonly tag: 'path' | 'circle' | 'text' | 'polygon' | 'rect';
  readonly attrs: Attrs;
  readonly text?: string;
}

export interface SketchOptions {
  /** World rectangle [xmin, xmax, ymin, ymax]. */
  world: [number, number, number, number];
  width: number;
  height: number;
  label: string;
}

/** Screen margin of a figure around the world rectangle, in px. */
const PAD = 24;

/** World → screen mapping of a figure and the record of what was drawn on it. */
export class Sketch {
  world: [number, number, number, number];
  readonly width: number;
  readonly height: number;
  readonly label: string;
  private nodeList: SketchNode[] = [];
  private items: TikzItem[] = [];

  constructor(opts: SketchOptions) {
    this.world = opts.world;
    this.width = opts.width;
    this.height = opts.height;
    this.label = opts.label;
  }

  get nodes(): readonly SketchNode[] {
    return this.nodeList;
  }

  X(x: number): number {
    const [x0, x1] = this.world;
    return PAD + ((x - x0) / (x1 - x0)) * (this.width - 2 * PAD);
  }
  Y(y: number): number {
    const [, , y0, y1] = this.world;
    return this.height - PAD - ((y - y0) / (y1 - y0)) * (this.height - 2 * PAD);
  }
  /** Screen point (px in the figure's viewBox) → world point. */
  toWorld(sx: number, sy: number): Pt {
    const [x0, x1, y0, y1] = this.world;
    return [x0 + ((sx - PAD) / (this.width - 2 * PAD)) * (x1 - x0), y0 + ((this.height - PAD - sy) / (this.height - 2 * PAD)) * (y1 - y0)];
  }

  /** Forgets everything drawn. */
  clear(): void {
    this.nodeList = [];
    this.items = [];
  }

  /**
   * A polyline through world points; `fillOpacity` sets the node's fill-opacity presentation attribute (not an
   * inline style, which the page's Content-Security-Policy refuses).
   */
  path(pts: readonly (readonly [number, number])[], cls: string, tikz = 'draw', closed = false, fillOpacity?: number): void {
    const d = pts.map((p, i) => `${i ? 'L' : 'M'}${this.X(p[0]).toFixed(2)},${this.Y(p[1]).toFixed(2)}`).join('') + (closed ? 'Z' : '');
    this.items.push({ kind: 'path', pts: pts.map((p) => [p[0], p[1]]), style: tikz, closed });
    this.nodeList.push({ tag: 'path', attrs: fillOpacity === undefined ? { d, class: cls } : { d, class: cls, 'fill-opacity': fillOpacity.toFixed(3) } });
  }

  /** A dot at a world point, radius r px. */
  dot(x: number, y: number, r: number, cls: string, tikz = 'fill'): void {
    this.items.push({ kind: 'dot', pts: [[x, y]], style: tikz, r });
    this.nodeList.push({ tag: 'circle', attrs: { cx: this.X(x).toFixed(2), cy: this.Y(y).toFixed(2), r, class: cls } });
  }

  /**
   * A text label at a world point, offset (dx, dy) px. Sub- and superscripts are written `P_i^r` (shown as typed,
   * typeset as math in TikZ).
   */
  text(x: number, y: number, s: string, cls = 'tp-label', dx = 6, dy = -6): void {
    this.items.push({ kind: 'text', pts: [[x, y]], style: '', text: s });
    this.nodeList.push({ tag: 'text', attrs: { x: (this.X(x) + dx).toFixed(2), y: (this.Y(y) + dy).toFixed(2), class: cls }, text: s });
  }

  /** An arrow from a to b (the head is a screen-size triangle). */
  arrow(a: readonly [number, number], b: readonly [number, number], cls: string): void {
    this.path([a, b], cls, 'draw,->');
    const ax = this.X(a[0]), ay = this.Y(a[1]), bx = this.X(b[0]), by = this.Y(b[1]);
    const len = Math.hypot(bx - ax, by - ay);
    if (len < 1) return;
    const ux = (bx - ax) / len, uy = (by - ay) / len, s = 9;
    const points = `${bx},${by} ${bx - s * ux - s * 0.45 * uy},${by - s * uy + s * 0.45 * ux} ${bx - s * ux + s * 0.45 * uy},${by - s * uy - s * 0.45 * ux}`;
    this.nodeList.push({ tag: 'polygon', attrs: { points, class: cls + ' tp-head' } });
  }

  /** A filled world rectangle (a shading; not drawn in TikZ). */
  rect(x0: number, y0: number, x1: number, y1: number, attrs: Attrs): void {
    const sx = Math.min(this.X(x0), this.X(x1)), sy = Math.min(this.Y(y0), this.Y(y1));
    this.nodeList.push({ tag: 'rect', attrs: { x: sx, y: sy, width: Math.abs(this.X(x1) - this.X(x0)), height: Math.abs(this.Y(y1) - this.Y(y0)), ...attrs } });
  }

  /** The figure as a TikZ picture in world coordinates. */
  toTikz(): string {
    return tikzDocument(this.items, this.world);
  }
}

/** Attributes a figure's SVG export keeps (geometry); classes and interaction attributes are dropped. */
const GEOMETRY = new Set(['d', 'cx', 'cy', 'r', 'x', 'y', 'width', 'height', 'points']);

/**
 * The sketch as a standalone SVG document: its nodes, then `extra` nodes drawn on top (the figure's handles), each
 * with the inline CSS `style(i)` gives node i of that sequence (the page passes the computed styles, so the file
 * looks as the theme and presentation mode draw it) and `r` overriding a circle's radius when given; `background`
 * fills the figure first.
 */
export function sketchSvg(
  sketch: Sketch,
  extra: readonly SketchNode[],
  style: (i: number) => { style: string; r?: string },
  background: string,
): string {
  const attr = (k: string, v: string | number): string => ` ${k}="${escapeXml(String(v))}"`;
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg"${attr('viewBox', `0 0 ${sketch.width} ${sketch.height}`)}${attr('width', sketch.width)}${attr('height', sketch.height)} role="img"${attr('aria-label', sketch.label)}>`,
    `<rect width="100%" height="100%"${attr('fill', background)}/>`,
  ];
  [...sketch.nodes, ...extra].forEach((node, i) => {
    const s = style(i);
    let a = '';
    for (const [k, v] of Object.entries(node.attrs)) if (GEOMETRY.has(k) && !(k === 'r' && s.r !== undefined)) a += attr(k, v);
    if (s.r !== undefined) a += attr('r', s.r);
    if (s.style) a += attr('style', s.style);
    lines.push(node.text === undefined ? `<${node.tag}${a}/>` : `<${node.tag}${a}>${escapeXml(node.text)}</${node.tag}>`);
  });
  lines.push('</svg>');
  return lines.join('\n') + '\n';
}
