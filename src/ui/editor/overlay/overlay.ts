/**
 * The SVG overlay of one pane: axis ticks in lattice units, the control polygon, control displacement arrows, the
 * control points' labels [i;j] (point-labels.ts), the control points (selected and hover states), and Direct mode's surface handles. The primary pane's control points
 * are the page's focusable handles (data-testid "control-point", data-index "i,j"); a secondary pane draws the same
 * lattice without focus targets (pointer input there is hit-tested by geometry, see interaction/pointer.ts).
 */
import { controlPointLabel, surfaceHandleLabel } from '../../a11y/labels';
import { PointLabels } from './point-labels';
import { niceTicks, type Margins, type Viewport } from '../view/viewport';
import { s, setAttr } from '../../dom';
import { num, t } from '../../../i18n';

export interface OverlayHandle {
  x: number;
  y: number;
  u: number;
  v: number;
  pinned: boolean;
}

export interface OverlayState {
  viewport: Viewport;
  margins: Margins;
  size: readonly number[];
  base: Float64Array;
  /** Deformed control points. */
  control: Float64Array;
  /** NURBS weights (a point's circle grows with log2 of its weight), or null. */
  weights: Float64Array | null;
  selected: number | null;
  hover: number | null;
  arrows: boolean;
  /** Control points take pointer and keyboard input (false in Direct mode, where surface points do). */
  editable: boolean;
  /** Update the accessible labels of every point (skipped during a drag for speed; the dragged point always). */
  labels: boolean;
  handles: readonly OverlayHandle[];
  selectedHandles: readonly number[];
  hoverHandle: number | null;
  /** Pixel radius of a drawn control point and of its hit area. */
  radius: number;
  /** Size of the text inside the figure (tick labels), CSS px. */
  textPx: number;
  /** Draw the control points' labels [i;j]. */
  pointLabels: boolean;
}

export class Overlay {
  private readonly axes = s('g', { class: 'axes', 'aria-hidden': 'true' });
  private readonly polygon = s('path', { class: 'control-polygon', 'aria-hidden': 'true' });
  private readonly arrows = s('path', { class: 'control-displacement', 'aria-hidden': 'true' });
  private readonly points = s('g', { class: 'control-points' });
  private readonly surfaceHandles = s('g', { class: 'surface-handles' });
  private readonly pointLabels = new PointLabels();
  private readonly ring = s('circle', { class: 'selection-ring', r: '10', 'aria-hidden': 'true' });
  private circles: SVGCircleElement[] = [];
  private sx: string[] = [];
  private sy: string[] = [];
  /** What each circle was last drawn with (see update). */
  private written: string[] = [];
  private handleEls: SVGGElement[] = [];
  /** The lattice size the circles were built for. */
  private builtSize = '';
  private axesKey = '';

  constructor(
    readonly lines: SVGSVGElement,
    readonly svg: SVGSVGElement,
    private readonly primary: boolean,
  ) {
    lines.append(this.axes, this.polygon, this.arrows, this.pointLabels.group);
    svg.append(this.points, this.ring, this.surfaceHandles);
    if (primary) this.points.setAttribute('aria-label', t('editor.legend.control'));
  }

  /** Control point circles (primary pane: the focusable handles). */
  get handles(): readonly SVGCircleElement[] {
    return this.circles;
  }
  get surfaceHandleElements(): readonly SVGGElement[] {
    return this.handleEls;
  }

  update(st: OverlayState): void {
    const vp = st.viewport;
    const w = Math.round(vp.width);
    const h = Math.round(vp.height);
    for (const el of [this.lines, this.svg]) {
      setAttr(el, 'width', String(w));
      setAttr(el, 'height', String(h));
      setAttr(el, 'viewBox', `0 0 ${w} ${h}`);
    }
    this.drawAxes(vp, st.margins, st.textPx);

    const [ni, nj] = st.size;
    // The circles are rebuilt only for a new lattice size: an undo, a cancelled drag or a loaded scene of the same
    // size replaces the lattice object but keeps every circle, and with it the keyboard focus on a point.
    if (`${ni}x${nj}` !== this.builtSize) this.rebuild(ni, nj);

    const px = (x: number) => (vp.ox + x * vp.scale).toFixed(2);
    const py = (y: number) => (vp.oy - y * vp.scale).toFixed(2);
    const c = st.control;
    // Screen coordinates of the control points as text, once per frame (the polygon and the circles use them).
    const n = ni * nj;
    if (this.sx.length !== n) {
      this.sx = new Array<string>(n);
      this.sy = new Array<string>(n);
    }
    const sxs = this.sx;
    const sys = this.sy;
    for (let k = 0; k < n; k++) {
      sxs[k] = px(c[2 * k]);
      sys[k] = py(c[2 * k + 1]);
    }
    let d = '';
    for (let i = 0; i < ni; i++)
      for (let j = 0; j < nj; j++) {
        const k = i * nj + j;
        d += `${j === 0 ? 'M' : 'L'}${sxs[k]} ${sys[k]}`;
      }
    for (let j = 0; j < nj; j++)
      for (let i = 0; i < ni; i++) {
        const k = i * nj + j;
        d += `${i === 0 ? 'M' : 'L'}${sxs[k]} ${sys[k]}`;
      }
    setAttr(this.polygon, 'd', d);
    this.pointLabels.update(st.pointLabels, ni, nj, sxs, sys, st.radius, st.textPx);

    let a = '';
    if (st.arrows)
      for (let k = 0; k < ni * nj; k++) {
        const bx = st.base[2 * k], by = st.base[2 * k + 1], cx = c[2 * k], cy = c[2 * k + 1];
        if (bx !== cx || by !== cy) a += `M${px(bx)} ${py(by)}L${px(cx)} ${py(cy)}`;
      }
    setAttr(this.arrows, 'd', a);

    const r = String(st.radius);
    const wts = st.weights;
    for (let k = 0; k < this.circles.length; k++) {
      const el = this.circles[k];
      const x = c[2 * k], y = c[2 * k + 1];
      const sx = sxs[k];
      const sy = sys[k];
      const rk = wts && wts[k] !== 1 ? (st.radius * Math.min(2, Math.max(0.6, 1 + 0.3 * Math.log2(wts[k])))).toFixed(2) : r;
      // Everything this circle shows, as one string: an unchanged circle (all but one during a drag) costs no DOM
      // reads or writes — on a 64×64 lattice that is most of the overlay's time.
      const key = `${x},${y},${sx},${sy},${rk},${st.selected === k ? 1 : 0}${st.hover === k ? 1 : 0}${st.editable ? 1 : 0}${st.labels ? 1 : 0},${wts ? wts[k] : ''}`;
      if (this.written[k] === key) continue;
      this.written[k] = key;
      setAttr(el, 'cx', sx);
      setAttr(el, 'cy', sy);
      setAttr(el, 'r', rk);
      el.classList.toggle('selected', st.selected === k);
      el.classList.toggle('hover', st.hover === k);
      if (this.primary) {
        setAttr(el, 'tabindex', st.editable ? '0' : '-1');
        setAttr(el, 'aria-disabled', st.editable ? 'false' : 'true');
        if (st.labels || st.selected === k)
          setAttr(el, 'aria-label', controlPointLabel(Math.floor(k / nj), k % nj, x, y) + (wts ? t('editor.overlay.weight', { w: +wts[k].toPrecision(4) }) : ''));
      }
    }
    this.points.classList.toggle('passive', !st.editable);

    if (st.selected !== null && st.selected < ni * nj && st.editable) {
      setAttr(this.ring, 'cx', px(c[2 * st.selected]));
      setAttr(this.ring, 'cy', py(c[2 * st.selected + 1]));
      setAttr(this.ring, 'r', String(st.radius + 5));
      this.ring.style.display = '';
    } else this.ring.style.display = 'none';

    this.updateSurfaceHandles(st, px, py);
  }

  private rebuild(ni: number, nj: number): void {
    const focused = this.circles.indexOf(document.activeElement as SVGCircleElement);
    const oldNj = Number(this.builtSize.split('x')[1]) || 1;
    this.builtSize = `${ni}x${nj}`;
    this.circles = [];
    this.written = [];
    const frag = document.createDocumentFragment();
    for (let i = 0; i < ni; i++)
      for (let j = 0; j < nj; j++) {
        const el = s('circle', { class: this.primary ? 'control-point' : 'control-point-mirror' });
        if (this.primary) {
          el.dataset.testid = 'control-point';
          el.dataset.index = `${i},${j}`;
          el.dataset.i = String(i);
          el.dataset.j = String(j);
          el.setAttribute('role', 'button');
          el.setAttribute('aria-roledescription', t('editor.overlay.draggablePoint'));
          el.setAttribute('tabindex', '0');
        } else el.setAttribute('aria-hidden', 'true');
        this.circles.push(el);
        frag.append(el);
      }
    this.points.replaceChildren(frag);
    // A keyboard user on a point stays on the lattice: the point with the same i, j (clamped to the new size) takes
    // the focus.
    if (focused >= 0) {
      const i = Math.min(Math.floor(focused / oldNj), ni - 1);
      const j = Math.min(focused % oldNj, nj - 1);
      this.circles[i * nj + j]?.focus({ preventScroll: true });
    }
  }

  private updateSurfaceHandles(st: OverlayState, px: (x: number) => string, py: (y: number) => string): void {
    const n = this.primary ? st.handles.length : 0;
    while (this.handleEls.length > n) this.handleEls.pop()!.remove();
    while (this.handleEls.length < n) {
      const g = s('g', { class: 'surface-handle', role: 'button', 'aria-roledescription': t('editor.overlay.draggableSurfacePoint'), tabindex: '0' });
      g.dataset.testid = 'surface-handle';
      g.dataset.index = String(this.handleEls.length);
      g.append(s('circle', { class: 'surface-handle-ring' }), s('path', { class: 'surface-handle-cross' }));
      this.surfaceHandles.append(g);
      this.handleEls.push(g);
    }
    for (let k = 0; k < n; k++) {
      const hd = st.handles[k];
      const g = this.handleEls[k];
      const x = Number(px(hd.x));
      const y = Number(py(hd.y));
      const r = st.radius + 2;
      const ring = g.firstChild as SVGCircleElement;
      setAttr(ring, 'cx', x.toFixed(2));
      setAttr(ring, 'cy', y.toFixed(2));
      setAttr(ring, 'r', String(r));
      const cross = g.lastChild as SVGPathElement;
      setAttr(cross, 'd', hd.pinned
        ? `M${(x - r * 0.6).toFixed(2)} ${(y - r * 0.6).toFixed(2)}L${(x + r * 0.6).toFixed(2)} ${(y + r * 0.6).toFixed(2)}M${(x + r * 0.6).toFixed(2)} ${(y - r * 0.6).toFixed(2)}L${(x - r * 0.6).toFixed(2)} ${(y + r * 0.6).toFixed(2)}`
        : `M${(x - 3).toFixed(2)} ${y.toFixed(2)}L${(x + 3).toFixed(2)} ${y.toFixed(2)}M${x.toFixed(2)} ${(y - 3).toFixed(2)}L${x.toFixed(2)} ${(y + 3).toFixed(2)}`);
      g.classList.toggle('pinned', hd.pinned);
      g.classList.toggle('selected', st.selectedHandles.includes(k));
      g.classList.toggle('hover', st.hoverHandle === k);
      g.dataset.pinned = String(hd.pinned);
      if (st.labels || st.selectedHandles.includes(k)) setAttr(g, 'aria-label', surfaceHandleLabel(k + 1, hd.u, hd.v, hd.x, hd.y, hd.pinned));
    }
  }

  private drawAxes(vp: Viewport, m: Margins, textPx: number): void {
    const key = `${vp.scale.toFixed(4)}|${vp.ox.toFixed(2)}|${vp.oy.toFixed(2)}|${vp.width}|${vp.height}|${textPx}`;
    if (key === this.axesKey) return;
    this.axesKey = key;
    setAttr(this.axes, 'font-size', `${textPx}px`);
    const left = m.left - 6;
    const bottom = vp.height - m.bottom + 6;
    // Tick labels at least this far apart: a label is up to ~3 digits wide (x), one line high with a gap (y).
    const xs = niceTicks(vp.wx(m.left), vp.wx(vp.width - m.right), vp.scale, 3.7 * textPx);
    const ys = niceTicks(vp.wy(vp.height - m.bottom), vp.wy(m.top), vp.scale, 3 * textPx);
    const decimals = (step: number) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    const parts: SVGElement[] = [];
    let grid = '';
    let ticks = '';
    for (const x of xs.values) {
      const sx = vp.sx(x).toFixed(2);
      grid += `M${sx} ${m.top}V${(vp.height - m.bottom).toFixed(2)}`;
      ticks += `M${sx} ${bottom - 6}v6`;
      const label = s('text', { x: sx, y: (bottom + 0.6 * textPx).toFixed(2), 'text-anchor': 'middle', 'dominant-baseline': 'hanging' });
      label.textContent = num(x, decimals(xs.step));
      parts.push(label);
    }
    for (const y of ys.values) {
      const sy = vp.sy(y).toFixed(2);
      grid += `M${m.left} ${sy}H${(vp.width - m.right).toFixed(2)}`;
      ticks += `M${left + 6} ${sy}h-6`;
      const label = s('text', { x: (left - 0.35 * textPx).toFixed(2), y: sy, 'text-anchor': 'end', 'dominant-baseline': 'middle' });
      label.textContent = num(y, decimals(ys.step));
      parts.push(label);
    }
    const frame = s('rect', {
      class: 'plot-frame',
      x: m.left,
      y: m.top,
      width: Math.max(0, vp.width - m.left - m.right).toFixed(2),
      height: Math.max(0, vp.height - m.top - m.bottom).toFixed(2),
    });
    this.axes.replaceChildren(s('path', { class: 'grid-lines', d: grid }), frame, s('path', { class: 'ticks', d: ticks }), ...parts);
  }
}
