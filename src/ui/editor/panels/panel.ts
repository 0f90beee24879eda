/** The contract between the page and its side panels. */
import type { FrameModel } from '../compute/frame-model';
import type { DirectDrag } from '../edit/direct-ops';
import type { Store } from '../../state/store';

export interface PanelContext {
  readonly store: Store;
  /** The last computed frame (null before the first one or when the grid is refused). */
  readonly frame: FrameModel | null;
  /** Why no grid was computed (e.g. the density is too high), else null. */
  readonly gridError: string | null;
  readonly directDrag: DirectDrag | null;
  /** World positions of the surface handles, 2 per handle. */
  readonly handlePositions: ArrayLike<number>;
}

export interface Panel {
  readonly root: HTMLElement;
  update(ctx: PanelContext): void;
  /** Enter on a point: focus this panel's numeric entry of the selection (panels that have one). */
  focusEntry?(): void;
}
