/**
 * The editor's side of pointer and keyboard input (input/host.ts): the panes and their handles, focus and
 * spoken descriptions of control and surface points, the keys on the primary pane's points, and the surface
 * handles' world positions, computed once per frame.
 */
import { controlMultiIndex, type Lattice } from '../../core';
import type { Announcer } from '../a11y/announcer';
import { controlPosition } from './edit/control-ops';
import { handlePosition, type DirectDrag } from './edit/direct-ops';
import type { InteractionHost } from './input/host';
import { KeyboardInput } from './input/keyboard';
import { PointerInput } from './input/pointer';
import { controlPointLabel, surfaceHandleLabel } from '../a11y/labels';
import type { Store } from '../state/store';
import type { Pane } from './view/pane';
import type { GridSource } from './grid-source';
import { hasSurface } from './compute/frame-model';
import type { PaneLayout } from './pane-layout';
import { t } from '../../i18n';

/** Hit areas are at least this radius (a 24 px target), CSS px, and this much larger than the drawn point. */
const MIN_HIT_RADIUS = 12;
const HIT_MARGIN = 8;

export interface EditorInputHost {
  /** Draws a waiting change now (a handle just added exists once its frame is drawn). */
  flush(): void;
  /** Records an input event's time stamp (latency). */
  input(timeStamp: number): void;
  /** A direct drag began or ended (the Direct panel shows its guard state). */
  directDragChanged(): void;
  /** Enter on a point: focus the numeric entry of the selection. */
  openEntry(): void;
}

export class EditorInteraction implements InteractionHost {
  readonly pointer: PointerInput;
  readonly keyboard: KeyboardInput;
  /** The running direct drag, or null. */
  directDrag: DirectDrag | null = null;
  private positions = new Float64Array(0);
  private layout: PaneLayout | null = null;
  private grid: GridSource | null = null;

  constructor(
    readonly store: Store,
    readonly announcer: Announcer,
    private readonly host: EditorInputHost,
  ) {
    this.pointer = new PointerInput(this);
    this.keyboard = new KeyboardInput(this, this.pointer, () => host.openEntry());
  }

  /** Connects the panes and the frame model (they are built with this object's pointer input). */
  attach(layout: PaneLayout, grid: GridSource): void {
    this.layout = layout;
    this.grid = grid;
    this.wireKeys(layout.left);
  }

  /** Computes the surface handles' world positions for this frame. */
  updatePositions(): Float64Array {
    const l = this.store.lattice;
    const handles = this.store.view.direct.handles;
    if (this.positions.length !== handles.length * 2) this.positions = new Float64Array(handles.length * 2);
    handles.forEach((hd, k) => {
      const p = handlePosition(l, hd);
      this.positions[2 * k] = p[0];
      this.positions[2 * k + 1] = p[1];
    });
    return this.positions;
  }

  panes(): readonly Pane[] {
    return this.layout?.panes() ?? [];
  }
  radius(): number {
    return this.layout?.radius() ?? 0;
  }
  hitRadius(): number {
    return Math.max(MIN_HIT_RADIUS, this.radius() + HIT_MARGIN);
  }
  handlePositions(): Float64Array {
    return this.positions;
  }
  pickSurface(): { lattice: Lattice; surface: ArrayLike<number> | null; counts: number[] } | null {
    const model = this.grid?.model;
    const side = model?.sides[0];
    if (!hasSurface(side) || !side?.lattice || !model) return null;
    // A grid on the GPU: its copy is asked for, so that the next pick starts from its samples.
    if (!side.surface) side.resident?.requestCopy();
    return { lattice: side.lattice, surface: side.surface, counts: model.counts };
  }
  input(timeStamp: number): void {
    this.host.input(timeStamp);
  }
  setDirectDrag(drag: DirectDrag | null): void {
    this.directDrag = drag;
    this.host.directDragChanged();
  }
  focusControl(k: number): void {
    this.layout?.left.overlay.handles[k]?.focus({ preventScroll: true });
  }
  focusPlot(): void {
    this.layout?.left.svg.focus({ preventScroll: true });
  }
  focusHandle(k: number): void {
    this.host.flush();
    this.layout?.left.overlay.surfaceHandleElements[k]?.focus({ preventScroll: true });
  }
  describeControl(k: number): string {
    const l = this.store.lattice;
    const [i, j] = controlMultiIndex(l, k);
    const [x, y] = controlPosition(l, k);
    return controlPointLabel(i, j, x, y);
  }
  describeHandle(k: number): string {
    const hd = this.store.view.direct.handles[k];
    if (!hd) return t('editor.key.noSuchSurfacePoint');
    const p = handlePosition(this.store.lattice, hd);
    return surfaceHandleLabel(k + 1, hd.u, hd.v, p[0], p[1], hd.pinned);
  }

  /** Focuses the point the selection names (after a numeric entry is left). */
  refocusSelection(): void {
    if (this.store.view.mode === 'direct') {
      const k = this.store.selectedHandles[0];
      if (k !== undefined) this.focusHandle(k);
    } else if (this.store.selected !== null) this.focusControl(this.store.selected);
  }

  /** Focus selects; keys on the primary pane's control points and surface handles go to the keyboard input. */
  private wireKeys(pane: Pane): void {
    pane.svg.addEventListener('focusin', (e) => {
      const t = e.target as Element;
      if (t.matches('[data-testid="control-point"]')) {
        const k = pane.overlay.handles.indexOf(t as SVGCircleElement);
        if (k >= 0 && this.store.view.mode !== 'direct') this.store.select(k);
      } else if (t.matches('[data-testid="surface-handle"]')) {
        const k = Number((t as SVGElement).dataset.index);
        if (!this.store.selectedHandles.includes(k) && !this.pointer.dragging) this.store.selectHandles([k]);
      }
    });
    pane.svg.addEventListener('keydown', (e) => {
      const t = e.target as Element;
      if (t.matches('[data-testid="control-point"]')) {
        const k = pane.overlay.handles.indexOf(t as SVGCircleElement);
        if (k >= 0) this.keyboard.controlKey(k, e);
      } else if (t.matches('[data-testid="surface-handle"]')) this.keyboard.handleKey(Number((t as SVGElement).dataset.index), e);
    });
  }
}
