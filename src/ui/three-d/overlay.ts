/**
 * The SVG overlay of the 3D mode: lattice edges (neighbours along u, v and w) and control points projected from 3D,
 * drawn back to front so that nearer handles cover farther ones. Handles carry data-testid="control-point-3d" and
 * data-index="i,j,k".
 */
import { controlMultiIndex, type Lattice } from '../../core';

const SVG = 'http://www.w3.org/2000/svg';

export class LatticeOverlay {
  readonly svg: SVGSVGElement;
  private readonly edges: SVGPathElement;
  private readonly points: SVGGElement;
  private handles: SVGCircleElement[] = [];
  /** The lattice size the handles were built for (their data-index depends on it). */
  private builtSize = '';

  constructor(parent: HTMLElement) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'ffd3d-overlay');
    this.svg.setAttribute('data-testid', '3d-overlay');
    this.edges = document.createElementNS(SVG, 'path');
    this.edges.setAttribute('class', 'ffd3d-edges');
    this.points = document.createElementNS(SVG, 'g');
    this.svg.append(this.edges, this.points);
    parent.append(this.svg);
  }

  /** screen: flat xy per control point (CSS px); depth: NDC z (NaN behind the eye). */
  draw(lattice: Lattice, screen: Float64Array, depth: Float64Array, selected: readonly number[], presentation: boolean, width: number, height: number): void {
    this.svg.setAttribute('width', String(width));
    this.svg.setAttribute('height', String(height));
    this.svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
    const [l, m, n] = lattice.size;
    const idx = (i: number, j: number, k: number) => (i * m + j) * n + k;
    const ok = (a: number) => depth[a] >= -1 && depth[a] <= 1;
    const seg: string[] = [];
    const line = (a: number, b: number) => {
      if (ok(a) && ok(b)) seg.push(`M${screen[2 * a].toFixed(1)} ${screen[2 * a + 1].toFixed(1)}L${screen[2 * b].toFixed(1)} ${screen[2 * b + 1].toFixed(1)}`);
    };
    for (let i = 0; i < l; i++)
      for (let j = 0; j < m; j++)
        for (let k = 0; k < n; k++) {
          if (i + 1 < l) line(idx(i, j, k), idx(i + 1, j, k));
          if (j + 1 < m) line(idx(i, j, k), idx(i, j + 1, k));
          if (k + 1 < n) line(idx(i, j, k), idx(i, j, k + 1));
        }
    this.edges.setAttribute('d', seg.join(''));
    this.edges.setAttribute('stroke-width', presentation ? '2' : '1');

    const count = l * m * n;
    // Rebuilt for a new size, not only a new count: 3×4×5 and 5×4×3 have the same count but other indices.
    const size = `${l}x${m}x${n}`;
    if (size !== this.builtSize) {
      this.builtSize = size;
      this.points.replaceChildren();
      this.handles = [];
      for (let a = 0; a < count; a++) {
        const c = document.createElementNS(SVG, 'circle');
        c.setAttribute('class', 'ffd3d-point');
        c.setAttribute('data-testid', 'control-point-3d');
        c.setAttribute('data-index', controlMultiIndex(lattice, a).join(','));
        this.handles.push(c);
      }
    }
    const order = Array.from({ length: count }, (_, a) => a).sort((a, b) => (depth[b] || 0) - (depth[a] || 0));
    const r = presentation ? 8 : 5.5;
    const sel = new Set(selected);
    for (const a of order) {
      const c = this.handles[a];
      c.setAttribute('cx', screen[2 * a].toFixed(1));
      c.setAttribute('cy', screen[2 * a + 1].toFixed(1));
      c.setAttribute('r', String(sel.has(a) ? r + 1.5 : r));
      c.classList.toggle('selected', sel.has(a));
      c.style.display = ok(a) ? '' : 'none';
      this.points.append(c);
    }
  }

  /** The flat control index of a handle element, or −1. */
  indexOf(target: EventTarget | null): number {
    return target instanceof SVGCircleElement ? this.handles.indexOf(target) : -1;
  }

  destroy(): void {
    this.svg.remove();
  }
}
