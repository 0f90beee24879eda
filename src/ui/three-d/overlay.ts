/**
 * The SVG overlay of the 3D mode: lattice edges (neighbours along u, v and w) and control points projected from 3D,
 * drawn back to front so that nearer handles cover farther ones.
 *
 * Two layers, because painting and focus need different orders: the painted dots (`.ffd3d-point`, pointer input)
 * are re-sorted by depth every frame, which would drop the keyboard focus of a moved element; the handles
 * (data-testid="control-point-3d", data-index="i,j,k", role button, a spoken label) stay in index order, so Tab walks
 * i, j, k and a focused handle keeps its focus while the camera orbits. They are invisible and take no pointer
 * input; the focused one's dot is drawn with a focus ring.
 */
import { controlMultiIndex, type Lattice } from '../../core';
import { t } from '../../i18n';
import { controlPointLabel3d } from '../a11y/labels';

const SVG = 'http://www.w3.org/2000/svg';

export class LatticeOverlay {
  readonly svg: SVGSVGElement;
  private readonly edges: SVGPathElement;
  private readonly dotLayer: SVGGElement;
  private readonly handleLayer: SVGGElement;
  private dots: SVGCircleElement[] = [];
  private handleEls: SVGCircleElement[] = [];
  /** The control point each handle's aria-label was written for (flat xyz; NaN: not yet). */
  private labelled = new Float64Array(0);
  /** The lattice size the handles were built for (their data-index depends on it). */
  private builtSize = '';

  constructor(parent: HTMLElement) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'ffd3d-overlay');
    this.svg.setAttribute('data-testid', '3d-overlay');
    this.edges = document.createElementNS(SVG, 'path');
    this.edges.setAttribute('class', 'ffd3d-edges');
    this.dotLayer = document.createElementNS(SVG, 'g');
    this.dotLayer.setAttribute('aria-hidden', 'true');
    this.handleLayer = document.createElementNS(SVG, 'g');
    this.handleLayer.setAttribute('aria-label', t('three.overlay.label'));
    this.svg.append(this.edges, this.dotLayer, this.handleLayer);
    parent.append(this.svg);
  }

  /**
   * screen: flat xy per control point (CSS px); depth: NDC z (NaN behind the eye); points: the deformed control
   * points, flat xyz (the handles' spoken positions).
   */
  draw(lattice: Lattice, points: ArrayLike<number>, screen: Float64Array, depth: Float64Array, selected: readonly number[], presentation: boolean, width: number, height: number): void {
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
    if (size !== this.builtSize) this.rebuild(lattice, size, count);
    const focused = this.focusedIndex();
    const order = Array.from({ length: count }, (_, a) => a).sort((a, b) => (depth[b] || 0) - (depth[a] || 0));
    const r = presentation ? 8 : 5.5;
    const sel = new Set(selected);
    for (const a of order) {
      const c = this.dots[a];
      const sx = screen[2 * a].toFixed(1);
      const sy = screen[2 * a + 1].toFixed(1);
      c.setAttribute('cx', sx);
      c.setAttribute('cy', sy);
      c.setAttribute('r', String(sel.has(a) ? r + 1.5 : r));
      c.classList.toggle('selected', sel.has(a));
      c.classList.toggle('focused', a === focused);
      c.style.display = ok(a) ? '' : 'none';
      this.dotLayer.append(c);
      const hEl = this.handleEls[a];
      // Only the focused handle follows its dot (where a screen reader outlines it); the others stay put, which
      // saves three attribute writes per point on every orbiting frame of a 12×12×12 lattice.
      if (a === focused) {
        hEl.setAttribute('cx', sx);
        hEl.setAttribute('cy', sy);
        hEl.setAttribute('r', String(r));
      }
      const pressed = sel.has(a) ? 'true' : 'false';
      if (hEl.getAttribute('aria-pressed') !== pressed) hEl.setAttribute('aria-pressed', pressed);
      const x = points[3 * a], y = points[3 * a + 1], z = points[3 * a + 2];
      const w = this.labelled;
      if (w[3 * a] !== x || w[3 * a + 1] !== y || w[3 * a + 2] !== z) {
        w[3 * a] = x;
        w[3 * a + 1] = y;
        w[3 * a + 2] = z;
        hEl.setAttribute('aria-label', controlPointLabel3d(controlMultiIndex(lattice, a), x, y, z));
      }
    }
  }

  private rebuild(lattice: Lattice, size: string, count: number): void {
    const focused = this.focusedIndex();
    this.builtSize = size;
    this.dots = [];
    this.handleEls = [];
    this.labelled = new Float64Array(3 * count).fill(NaN);
    const dots = document.createDocumentFragment();
    const handles = document.createDocumentFragment();
    for (let a = 0; a < count; a++) {
      const dot = document.createElementNS(SVG, 'circle');
      dot.setAttribute('class', 'ffd3d-point');
      this.dots.push(dot);
      dots.append(dot);
      const hEl = document.createElementNS(SVG, 'circle');
      hEl.setAttribute('class', 'ffd3d-handle');
      hEl.setAttribute('data-testid', 'control-point-3d');
      hEl.setAttribute('data-index', controlMultiIndex(lattice, a).join(','));
      hEl.setAttribute('tabindex', '0');
      hEl.setAttribute('role', 'button');
      hEl.setAttribute('aria-roledescription', t('three.overlay.handle'));
      this.handleEls.push(hEl);
      handles.append(hEl);
    }
    this.dotLayer.replaceChildren(dots);
    this.handleLayer.replaceChildren(handles);
    if (focused >= 0) this.handleEls[Math.min(focused, count - 1)]?.focus({ preventScroll: true });
  }

  /** The flat control index of a painted dot (pointer input), or −1. */
  indexOf(target: EventTarget | null): number {
    return target instanceof SVGCircleElement ? this.dots.indexOf(target) : -1;
  }

  /** The flat control index of a handle (keyboard input), or −1. */
  handleIndexOf(target: EventTarget | null): number {
    return target instanceof SVGCircleElement ? this.handleEls.indexOf(target) : -1;
  }

  /** The index of the handle that has the keyboard focus, or −1. */
  focusedIndex(): number {
    return this.handleIndexOf(document.activeElement);
  }

  focus(index: number): void {
    this.handleEls[index]?.focus({ preventScroll: true });
  }

  destroy(): void {
    this.svg.remove();
  }
}
