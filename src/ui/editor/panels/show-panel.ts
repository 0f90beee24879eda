/**
 * Show: the lecture tools of the plot — the morph from the undeformed to the deformed surface (t ∈ [0, 1], a view
 * value of the store: the lattice does not change; Direct mode draws t = 1 and hides it).
 */
import { section } from '../../forms/form';
import { MorphControl } from '../../morph-control';
import type { Store } from '../../state/store';
import type { Panel, PanelContext } from './panel';

export class ShowPanel implements Panel {
  readonly root: HTMLElement;
  private readonly morph: MorphControl;

  constructor(private readonly store: Store) {
    this.morph = new MorphControl({ get: () => store.morph, set: (t) => store.setMorph(t) }, '', 'the surface');
    this.root = section('Show', this.morph.root);
  }

  update(_ctx: PanelContext): void {
    this.morph.root.hidden = this.store.view.mode === 'direct';
    this.morph.sync();
  }
}
