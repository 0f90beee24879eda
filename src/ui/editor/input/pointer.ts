/**
 * Pointer input on the plot panes (mouse, pen and touch through Pointer Events, with pointer capture): drag control
 * points (Compare, Lattice) or surface points (Direct). Hit areas are at least 24 px across; where handles overlap,
 * the nearest wins and pressing again on the same spot without moving picks the next one underneath. One drag is
 * one undo step; Escape during a drag puts everything back.
 */
import { applyDirectDrag, beginDirectDrag, addHandle, type DirectDrag } from '../edit/direct-ops';
import { clean, controlPosition, setControlPosition } from '../edit/control-ops';
import { invertPoint } from '../../../core';
import type { Pane } from '../view/pane';
import type { InteractionHost } from './host';
import { t } from '../../../i18n';

/** Drag positions snap to the thesis's step of 0.01 lattice units (hold Alt for free positions). */
export const DRAG_SNAP = 0.01;
/** Presses this close (px) to the previous one cycle through overlapping handles. */
const CYCLE_PX = 3;
/** Movement (px) below which a press is a click, not a drag. */
const CLICK_PX = 2;

type Drag =
  | { kind: 'control'; pointerId: number; pane: Pane; index: number; offX: number; offY: number; downX: number; downY: number; moved: boolean }
  | { kind: 'direct'; pointerId: number; pane: Pane; drag: DirectDrag; startX: number; startY: number; downX: number; downY: number; moved: boolean };

export class PointerInput {
  private drag: Drag | null = null;
  private last: { x: number; y: number; candidates: number[]; pick: number } | null = null;

  constructor(private readonly host: InteractionHost) {}

  get dragging(): boolean {
    return this.drag !== null;
  }

  attach(pane: Pane): void {
    const svg = pane.svg;
    svg.addEventListener('pointerdown', (e) => this.down(pane, e));
    svg.addEventListener('pointermove', (e) => this.move(pane, e));
    svg.addEventListener('pointerup', (e) => this.up(e));
    svg.addEventListener('pointercancel', (e) => this.up(e));
    svg.addEventListener('lostpointercapture', (e) => this.up(e));
    svg.addEventListener('pointerleave', () => {
      if (!this.drag) this.host.store.setHover(null, null);
    });
  }

  /** Escape during a drag: the model returns to where it was when the drag began. */
  cancel(): boolean {
    const d = this.drag;
    if (!d) return false;
    this.drag = null;
    this.host.setDirectDrag(null);
    try {
      d.pane.svg.releasePointerCapture(d.pointerId);
    } catch {
      /* capture already gone */
    }
    this.host.store.cancel();
    this.host.announcer.say(t('editor.key.dragCancelled'));
    return true;
  }

  private local(pane: Pane, e: PointerEvent): [number, number] {
    const r = pane.svg.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /** Control points within the hit radius of (px, py), nearest first. */
  private controlCandidates(pane: Pane, px: number, py: number): number[] {
    const l = this.host.store.lattice;
    const vp = pane.viewport;
    const r2 = this.host.hitRadius() ** 2;
    const n = l.base.length / 2;
    const found: [number, number][] = [];
    for (let k = 0; k < n; k++) {
      const [x, y] = controlPosition(l, k);
      const d = (vp.sx(x) - px) ** 2 + (vp.sy(y) - py) ** 2;
      if (d <= r2) found.push([d, k]);
    }
    found.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    return found.map((f) => f[1]);
  }

  private handleCandidates(pane: Pane, px: number, py: number): number[] {
    const pos = this.host.handlePositions();
    const vp = pane.viewport;
    const r2 = (this.host.hitRadius() + 2) ** 2;
    const found: [number, number][] = [];
    for (let k = 0; k < pos.length / 2; k++) {
      const d = (vp.sx(pos[2 * k]) - px) ** 2 + (vp.sy(pos[2 * k + 1]) - py) ** 2;
      if (d <= r2) found.push([d, k]);
    }
    found.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    return found.map((f) => f[1]);
  }

  /** Nearest candidate, or the next one under the pointer when pressed again on the same spot. */
  private pick(px: number, py: number, candidates: number[]): number {
    const l = this.last;
    let pick = 0;
    if (l && Math.hypot(l.x - px, l.y - py) <= CYCLE_PX && sameSet(l.candidates, candidates)) pick = (l.pick + 1) % candidates.length;
    this.last = { x: px, y: py, candidates, pick };
    return candidates[pick];
  }

  private down(pane: Pane, e: PointerEvent): void {
    if (this.drag || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const store = this.host.store;
    const [px, py] = this.local(pane, e);
    const mode = store.view.mode;
    if (mode !== 'direct') {
      const cands = this.controlCandidates(pane, px, py);
      if (cands.length === 0) {
        this.last = null;
        store.select(null);
        return;
      }
      e.preventDefault();
      const k = this.pick(px, py, cands);
      const [x, y] = controlPosition(store.lattice, k);
      store.begin();
      store.select(k);
      this.host.focusControl(k);
      this.drag = { kind: 'control', pointerId: e.pointerId, pane, index: k, offX: px - pane.viewport.sx(x), offY: py - pane.viewport.sy(y), downX: px, downY: py, moved: false };
      pane.svg.setPointerCapture(e.pointerId);
      return;
    }
    // Direct mode: grab a surface handle, or a new point of the surface.
    const cands = this.handleCandidates(pane, px, py);
    let grabbed: number;
    store.begin();
    if (cands.length > 0) {
      grabbed = this.pick(px, py, cands);
      if (e.shiftKey) {
        const sel = store.selectedHandles.includes(grabbed)
          ? store.selectedHandles.filter((k) => k !== grabbed)
          : [...store.selectedHandles, grabbed];
        store.selectHandles(sel);
        store.commit();
        this.host.focusHandle(grabbed);
        return;
      }
      if (!store.selectedHandles.includes(grabbed)) store.selectHandles([grabbed]);
    } else {
      const vp = pane.viewport;
      const hit = this.pickParameters(vp.wx(px), vp.wy(py), this.host.hitRadius() / vp.scale);
      if (!hit) {
        store.commit();
        store.selectHandles([]);
        this.last = null;
        return;
      }
      grabbed = addHandle(store, clean(hit.u), clean(hit.v));
      store.selectHandles(e.shiftKey ? [...store.selectedHandles, grabbed] : [grabbed]);
    }
    e.preventDefault();
    const drag = beginDirectDrag(store, store.selectedHandles);
    this.host.setDirectDrag(drag);
    this.host.focusHandle(grabbed);
    this.drag = { kind: 'direct', pointerId: e.pointerId, pane, drag, startX: px, startY: py, downX: px, downY: py, moved: false };
    pane.svg.setPointerCapture(e.pointerId);
  }

  /**
   * Parameters (u, v) of the surface point under world (x, y): core point inversion started from the nearest
   * drawn sample (from its own coarse grid when the samples are on the GPU only); accepted when the surface passes
   * within `tolerance` (a miss just outside the border picks the border point).
   */
  pickParameters(x: number, y: number, tolerance: number): { u: number; v: number } | null {
    const pick = this.host.pickSurface();
    if (!pick) return null;
    const { surface, counts } = pick;
    const r = invertPoint(pick.lattice, [x, y], surface ? { start: nearestSample(surface, counts, x, y) } : {});
    return r.distance <= tolerance ? { u: r.params[0], v: r.params[1] } : null;
  }

  private move(pane: Pane, e: PointerEvent): void {
    const d = this.drag;
    const [px, py] = this.local(pane, e);
    if (!d) {
      if (e.pointerType !== 'mouse') return;
      const store = this.host.store;
      if (store.view.mode === 'direct') {
        const c = this.handleCandidates(pane, px, py);
        store.setHover(null, c.length ? c[0] : null);
      } else {
        const c = this.controlCandidates(pane, px, py);
        store.setHover(c.length ? c[0] : null, null);
      }
      pane.svg.classList.toggle('can-grab', store.hover !== null || store.hoverHandle !== null);
      return;
    }
    if (e.pointerId !== d.pointerId || d.pane !== pane) return;
    if (!d.moved && Math.hypot(px - d.downX, py - d.downY) < CLICK_PX) return;
    d.moved = true;
    const store = this.host.store;
    const vp = pane.viewport;
    const snap = (v: number) => (e.altKey ? v : Math.round(v / DRAG_SNAP) * DRAG_SNAP);
    if (d.kind === 'control') {
      const l = store.lattice;
      const x = vp.wx(px - d.offX);
      const y = vp.wy(py - d.offY);
      // Snap the displacement (not the position) so that grid-placed points land on hundredths.
      const dx = snap(x - l.base[2 * d.index]);
      const dy = snap(y - l.base[2 * d.index + 1]);
      setControlPosition(l, d.index, l.base[2 * d.index] + dx, l.base[2 * d.index + 1] + dy);
    } else {
      const dx = snap((px - d.startX) / vp.scale);
      const dy = snap(-(py - d.startY) / vp.scale);
      applyDirectDrag(store, d.drag, clean(dx), clean(dy));
    }
    this.host.input(e.timeStamp);
    store.touched(['values']);
  }

  private up(e: PointerEvent): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointerId) return;
    this.drag = null;
    this.host.setDirectDrag(null);
    try {
      if (d.pane.svg.hasPointerCapture(d.pointerId)) d.pane.svg.releasePointerCapture(d.pointerId);
    } catch {
      /* capture already gone */
    }
    const store = this.host.store;
    store.commit();
    if (d.kind === 'control') this.host.announcer.say(this.host.describeControl(d.index));
    else this.host.announcer.say(this.host.describeHandle(d.drag.moving[0] ?? 0));
    if (d.moved) this.last = null;
  }
}

function sameSet(a: number[], b: number[]): boolean {
  if (a.length !== b.length) return false;
  const s = new Set(a);
  return b.every((x) => s.has(x));
}

/** The (u, v) parameters of the grid sample nearest to world (x, y) (samples flat, (a · n_v + b) · 2). */
function nearestSample(surface: ArrayLike<number>, counts: readonly number[], x: number, y: number): number[] {
  const [nu, nv] = counts;
  let best = 0;
  let bestD = Infinity;
  for (let i = 0; i < nu * nv; i++) {
    const d = (surface[2 * i] - x) ** 2 + (surface[2 * i + 1] - y) ** 2;
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return [nu > 1 ? Math.floor(best / nv) / (nu - 1) : 0, nv > 1 ? (best % nv) / (nv - 1) : 0];
}
