/**
 * Show: the lecture tools of the plot — the morph from the undeformed to the deformed surface (t ∈ [0, 1], a view
 * value of the store: the lattice does not change; Direct mode draws t = 1 and hides it) and the control points'
 * labels [i;j] (on by default in Compare, as the thesis's figures).
 */
import { t } from '../../../i18n';
import { checkField, section } from '../../forms/form';
import { MorphControl } from '../../morph-control';
import type { Store } from '../../state/store';
import { pointLabelsShown } from '../../state/view';
import type { Panel, PanelContext } from './panel';

export class ShowPanel implements Panel {
  readonly root: HTMLElement;
  private readonly morph: MorphControl;
  private readonly labels;

  constructor(private readonly store: Store) {
    this.morph = new MorphControl({ get: () => store.morph, set: (t) => store.setMorph(t) }, '', t('editor.show.surface'));
    this.labels = checkField(t('editor.show.labels'), (on) => store.setView((v) => (v.layers.labels = on)), 'labels');
    this.root = section(t('editor.show.title'), this.morph.root, this.labels.row);
  }

  update(_ctx: PanelContext): void {
    this.labels.input.checked = pointLabelsShown(this.store.view);
    this.morph.root.hidden = this.store.view.mode === 'direct';
    this.morph.sync();
  }
}
