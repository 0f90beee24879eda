/** What the pointer and keyboard handlers need from the page (implemented by app.ts). */
import type { Announcer } from '../../a11y/announcer';
import type { DirectDrag } from '../edit/direct-ops';
import type { Lattice } from '../../../core';
import type { Store } from '../../state/store';
import type { Pane } from '../view/pane';

export interface InteractionHost {
  readonly store: Store;
  readonly announcer: Announcer;
  panes(): readonly Pane[];
  /** Drawn radius of a control point, CSS px. */
  radius(): number;
  /** Radius of a handle's hit area, CSS px (≥ 12: a 24 px target). */
  hitRadius(): number;
  /** World positions of Direct mode's surface handles now, 2 per handle. */
  handlePositions(): Float64Array;
  /**
   * The primary side's evaluated surface (for picking a surface point), or null without one; its samples are null
   * for a grid whose values are on the GPU only (the pick then starts from a coarse grid of its own).
   */
  pickSurface(): { lattice: Lattice; surface: ArrayLike<number> | null; counts: number[] } | null;
  /** Records the time stamp of an input event that changes the drawing (latency measurement). */
  input(timeStamp: number): void;
  /** The running direct drag (the panel shows its guard state), or null. */
  setDirectDrag(drag: DirectDrag | null): void;
  /** Moves keyboard focus to control point k's handle (primary pane). */
  focusControl(k: number): void;
  focusHandle(k: number): void;
  /** Moves keyboard focus to the plot itself (Escape from a point): the next Tab enters the lattice again. */
  focusPlot(): void;
  /** Speaks the state of control point k / surface handle k. */
  describeControl(k: number): string;
  describeHandle(k: number): string;
}
