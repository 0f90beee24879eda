/**
 * The axis indicator of the 3D view: the world's x, y and z axes as a small triad in the view's upper right corner,
 * turned with the camera (the view matrix's rotation), coloured (x red, y green, z blue) and labelled, the nearer
 * axes drawn over the farther ones. An SVG of its own over the canvas, aria-hidden (the view's label says the
 * camera's controls).
 */
import type { mat4 } from 'gl-matrix';

const SVG = 'http://www.w3.org/2000/svg';
const AXES = ['x', 'y', 'z'] as const;

/** One axis of the triad: its screen direction (CSS px, y down) for a length of 1 and its depth towards the eye. */
export interface TriadAxis {
  readonly axis: 'x' | 'y' | 'z';
  readonly dx: number;
  readonly dy: number;
  /** Camera-space z of the axis's tip: larger is nearer the eye. */
  readonly depth: number;
}

/**
 * The world axes seen through a view matrix (column-major, mat4.lookAt): world axis a goes to camera-space
 * (m[4a], m[4a+1], m[4a+2]); the screen's y is down. Sorted far to near (the drawing order). Allocates the result.
 */
export function triadAxes(view: mat4 | ArrayLike<number>): TriadAxis[] {
  return AXES.map((axis, a) => ({ axis, dx: view[4 * a], dy: -view[4 * a + 1], depth: view[4 * a + 2] })).sort((p, q) => p.depth - q.depth);
}

export class AxisTriad {
  readonly svg: SVGSVGElement;
  private readonly lines: Record<string, SVGLineElement> = {};
  private readonly labels: Record<string, SVGTextElement> = {};

  constructor(parent: HTMLElement) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'ffd3d-triad');
    this.svg.setAttribute('data-testid', '3d-axes');
    this.svg.setAttribute('aria-hidden', 'true');
    for (const a of AXES) {
      const g = document.createElementNS(SVG, 'g');
      g.setAttribute('class', `ffd3d-axis ffd3d-axis-${a}`);
      g.setAttribute('data-axis', a);
      const line = document.createElementNS(SVG, 'line');
      const text = document.createElementNS(SVG, 'text');
      text.textContent = a;
      text.setAttribute('text-anchor', 'middle');
      text.setAttribute('dominant-baseline', 'central');
      g.append(line, text);
      this.lines[a] = line;
      this.labels[a] = text;
      this.svg.append(g);
    }
    parent.append(this.svg);
  }

  /** Turns the triad to the view matrix; `sizePx` is the triad's box (CSS px). */
  draw(view: mat4, sizePx: number): void {
    const c = sizePx / 2;
    const len = sizePx * 0.3;
    this.svg.setAttribute('width', String(sizePx));
    this.svg.setAttribute('height', String(sizePx));
    this.svg.setAttribute('viewBox', `0 0 ${sizePx} ${sizePx}`);
    for (const { axis, dx, dy } of triadAxes(view)) {
      const line = this.lines[axis];
      line.setAttribute('x1', c.toFixed(1));
      line.setAttribute('y1', c.toFixed(1));
      line.setAttribute('x2', (c + dx * len).toFixed(1));
      line.setAttribute('y2', (c + dy * len).toFixed(1));
      const t = this.labels[axis];
      t.setAttribute('x', (c + dx * len * 1.45).toFixed(1));
      t.setAttribute('y', (c + dy * len * 1.45).toFixed(1));
      t.setAttribute('font-size', (sizePx * 0.16).toFixed(1));
      // Far to near: the nearer axis is appended last, so it is drawn on top.
      this.svg.append(line.parentNode!);
    }
  }
}
