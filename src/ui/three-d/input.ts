/**
 * Pointer, wheel and keyboard input of the 3D mode: drag to orbit, right/shift-drag to pan, wheel to zoom; drag a
 * control point in the view plane (hold X, Y or Z for an axis), shift-click to select several; the Direct tool grabs
 * the surface; without a mouse, Tab walks the handles, arrows and Page Up/Down nudge, Enter opens the coordinates,
 * Escape leaves the point; 0 or Home resets the view; Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo. One drag is one undo step.
 */
import { controlMultiIndex } from '../../core';
import { t } from '../../i18n';
import { controlPointLabel3d } from '../a11y/labels';
import { orbit, pan, screenRay, viewDirection, zoom, type OrbitCamera, type Ray } from './camera';
import { dragDelta, type Axis } from './drag';
import type { Deformation } from './deformation';
import type { ThreeDFrame } from './frame';
import { pickMesh, pickScreenPoint, pointOnTriangle } from './pick';
import type { Scene3D } from './scene3d';

/** Pick radius around a drawn control point, CSS px (presentation mode: larger dots). */
const PICK_PX = { normal: 7, presentation: 10 } as const;
/** Zoom per wheel unit. */
const WHEEL_ZOOM = 0.0015;
/** A nudge moves by this fraction of the frame's longest axis (Shift: ten times as far). */
const NUDGE_FRACTION = 0.01;

type Drag =
  | { kind: 'orbit' | 'pan'; x: number; y: number; cam: OrbitCamera }
  | { kind: 'points'; ray: Ray; anchor: number[] }
  | { kind: 'direct'; ray: Ray; anchor: number[]; at: [number, number, number] };

export interface InputHost {
  announce(text: string): void;
  presentation(): boolean;
  /** Whether the control-point tool (not Direct) is chosen. */
  pointsTool(): boolean;
  /** The lattice changed (`final`: an edit ended: warnings, URL state). */
  changed(final: boolean): void;
  /** The selection changed. */
  selectionChanged(): void;
  /** Enter on a point: the coordinates. */
  openEntry(): void;
  /** "i,j,k" of control point i. */
  indexText(i: number): string;
}

export class ThreeDInput {
  private drag: Drag | null = null;
  private moved = false;
  private axisHeld: Axis | null = null;
  private readonly onKeyDown = (e: KeyboardEvent) => this.keyDown(e);
  private readonly onKeyUp = (e: KeyboardEvent) => {
    if (axisOfKey(e.key) === this.axisHeld) this.axisHeld = null;
  };
  private readonly onBlur = () => (this.axisHeld = null);

  constructor(
    private readonly scene: Scene3D,
    private readonly frame: ThreeDFrame,
    private readonly deformation: Deformation,
    private readonly host: InputHost,
  ) {
    const view = frame.view;
    view.addEventListener('pointerdown', (e) => this.down(e));
    view.addEventListener('pointermove', (e) => this.move(e));
    view.addEventListener('pointerup', (e) => this.up(e));
    view.addEventListener('pointercancel', (e) => this.up(e));
    view.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    view.addEventListener('contextmenu', (e) => e.preventDefault());
    // A handle that takes the keyboard focus (Tab) selects its point, unless it is already part of the selection
    // (shift-clicked points stay selected together); the focus ring follows on the next frame.
    view.addEventListener('focusin', (e) => {
      const a = frame.overlay.handleIndexOf(e.target);
      if (a >= 0 && !scene.selected.includes(a)) {
        scene.select(a, false);
        host.selectionChanged();
      }
      frame.request();
    });
    view.addEventListener('focusout', () => frame.request());
    window.addEventListener('keydown', this.onKeyDown);
    window.addEventListener('keyup', this.onKeyUp);
    window.addEventListener('blur', this.onBlur);
  }

  destroy(): void {
    window.removeEventListener('keydown', this.onKeyDown);
    window.removeEventListener('keyup', this.onKeyUp);
    window.removeEventListener('blur', this.onBlur);
  }

  /** The spoken name of control point a, as its handle's label. */
  describe(a: number): string {
    const p = this.scene.controlPoint(a);
    return controlPointLabel3d(controlMultiIndex(this.scene.lattice, a), p[0], p[1], p[2]);
  }

  private local(e: { clientX: number; clientY: number }): { x: number; y: number } {
    const r = this.frame.view.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  private down(e: PointerEvent): void {
    const { scene, frame, host } = this;
    frame.view.focus({ preventScroll: true });
    const p = this.local(e);
    const vp = frame.viewport();
    let hit = frame.overlay.indexOf(e.target);
    const radius = host.presentation() ? PICK_PX.presentation : PICK_PX.normal;
    if (hit < 0 && e.button === 0 && host.pointsTool()) hit = pickScreenPoint(frame.screen, frame.depth, p.x, p.y, radius);
    if (hit >= 0 && e.button === 0) {
      const additive = e.shiftKey || e.ctrlKey || e.metaKey;
      if (additive || !scene.selected.includes(hit)) scene.select(hit, additive);
      if (!scene.selected.includes(hit)) {
        host.selectionChanged();
        frame.request();
        return;
      }
      // The pressed point's handle takes the focus, so the keyboard goes on from it (arrows, Enter, Tab).
      frame.overlay.focus(hit);
      scene.begin();
      this.drag = { kind: 'points', ray: screenRay(frame.camera, vp, p.x, p.y), anchor: scene.controlPoint(hit) };
      host.announce(scene.selected.length > 1 ? t('three.announce.selected', { count: scene.selected.length }) : t('three.announce.point', { index: host.indexText(hit) }));
    } else if (e.button === 0 && !host.pointsTool() && !e.shiftKey) {
      const ray = screenRay(frame.camera, vp, p.x, p.y);
      const hitMesh = pickMesh(ray, this.deformation.positions, scene.mesh.indices);
      const at = hitMesh ? scene.parametersOf(pointOnTriangle(scene.mesh.positions, scene.mesh.indices, hitMesh.triangle, hitMesh.b)) : null;
      if (hitMesh && at) {
        scene.begin();
        this.drag = { kind: 'direct', ray, anchor: hitMesh.point, at };
      } else this.drag = { kind: 'orbit', x: e.clientX, y: e.clientY, cam: frame.camera };
    } else {
      this.drag = { kind: e.button === 0 && !e.shiftKey ? 'orbit' : 'pan', x: e.clientX, y: e.clientY, cam: frame.camera };
    }
    frame.view.setPointerCapture(e.pointerId);
    e.preventDefault();
    host.selectionChanged();
    frame.request();
  }

  private move(e: PointerEvent): void {
    const d = this.drag;
    if (!d) return;
    this.moved = true;
    const frame = this.frame;
    const vp = frame.viewport();
    if (d.kind === 'orbit' || d.kind === 'pan') frame.moved = true;
    if (d.kind === 'orbit') frame.camera = orbit(d.cam, e.clientX - d.x, e.clientY - d.y);
    else if (d.kind === 'pan') frame.camera = pan(d.cam, vp, e.clientX - d.x, e.clientY - d.y);
    else if (d.kind === 'points' || d.kind === 'direct') {
      const p = this.local(e);
      const delta = dragDelta(d.ray, screenRay(frame.camera, vp, p.x, p.y), d.anchor, viewDirection(frame.camera), this.axisHeld);
      if (d.kind === 'points') this.scene.moveSelectedFromStart(delta);
      else this.scene.directFromStart(d.at, delta);
      this.host.changed(false);
    }
    frame.request();
  }

  private up(e: PointerEvent): void {
    const d = this.drag;
    if (!d) return;
    if (d.kind === 'orbit' && !this.moved && !e.shiftKey) {
      this.scene.select(-1, false);
      this.host.selectionChanged();
    }
    if (d.kind === 'points' || d.kind === 'direct') {
      this.scene.commit();
      this.host.changed(true);
    }
    this.drag = null;
    this.moved = false;
    const view = this.frame.view;
    if (view.hasPointerCapture(e.pointerId)) view.releasePointerCapture(e.pointerId);
    this.frame.request();
  }

  private wheel(e: WheelEvent): void {
    e.preventDefault();
    this.frame.moved = true;
    this.frame.camera = zoom(this.frame.camera, Math.exp(e.deltaY * WHEEL_ZOOM));
    this.frame.request();
  }

  private keyDown(e: KeyboardEvent): void {
    const { scene, frame, host } = this;
    const target = e.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    const a = axisOfKey(e.key);
    if (a !== null && !e.ctrlKey && !e.metaKey) {
      this.axisHeld = a;
      return;
    }
    const mod = e.ctrlKey || e.metaKey;
    if (mod && (e.key === 'z' || e.key === 'Z')) {
      e.preventDefault();
      if (e.shiftKey ? scene.redo() : scene.undo()) host.changed(true);
      return;
    }
    if (mod && (e.key === 'y' || e.key === 'Y')) {
      e.preventDefault();
      if (scene.redo()) host.changed(true);
      return;
    }
    const onHandle = frame.overlay.handleIndexOf(target);
    if (target !== frame.view && onHandle < 0) return;
    if ((e.key === '0' || e.key === 'Home') && !mod && !e.altKey) {
      e.preventDefault();
      frame.resetView();
      host.announce(t('three.announce.viewReset'));
      return;
    }
    if (onHandle >= 0 && e.key === 'Enter') {
      // Enter on a point opens its numeric entry (as in the 2D editor).
      e.preventDefault();
      if (scene.selected.length > 1) host.announce(t('three.announce.entryMany', { count: scene.selected.length }));
      host.openEntry();
      return;
    }
    const step = this.nudgeStep() * (e.shiftKey ? 10 : 1);
    const moves: Record<string, [number, number, number]> = {
      ArrowLeft: [-step, 0, 0],
      ArrowRight: [step, 0, 0],
      ArrowDown: [0, -step, 0],
      ArrowUp: [0, step, 0],
      PageDown: [0, 0, -step],
      PageUp: [0, 0, step],
    };
    if (moves[e.key] && scene.selected.length) {
      e.preventDefault();
      scene.nudge(moves[e.key]);
      host.changed(true);
      frame.request();
      if (onHandle >= 0) host.announce(this.describe(onHandle));
    } else if (e.key === 'Escape') {
      scene.select(-1, false);
      host.selectionChanged();
      frame.request();
      if (onHandle >= 0) frame.view.focus({ preventScroll: true });
    }
  }

  /** NUDGE_FRACTION of the frame's longest axis. */
  private nudgeStep(): number {
    const a = this.scene.lattice.frame.axes;
    return NUDGE_FRACTION * Math.max(Math.hypot(a[0], a[1], a[2]), Math.hypot(a[3], a[4], a[5]), Math.hypot(a[6], a[7], a[8]));
  }
}

function axisOfKey(k: string): Axis | null {
  return k === 'x' || k === 'X' ? 0 : k === 'y' || k === 'Y' ? 1 : k === 'z' || k === 'Z' ? 2 : null;
}
