/** Which layers the plot shows: surface as lines/points, ghost grid, arrows, vectors, heat maps, the picture. */
import { h } from '../../dom';
import { t } from '../../../i18n';
import type { Store } from '../../state/store';
import type { HeatKind, SurfaceStyle } from '../../state/view';
import { button, checkField, section, selectField } from '../../forms/form';
import type { Panel, PanelContext } from './panel';

export class LayersPanel implements Panel {
  readonly root: HTMLElement;
  private readonly surface;
  private readonly heat;
  private readonly ghost;
  private readonly arrows;
  private readonly vectors;
  private readonly picture;
  private readonly pictureName = h('span', { class: 'readout' });

  constructor(
    private readonly store: Store,
    private readonly pictureInfo: () => string,
    chooseImage: () => void,
    useSample: () => void,
  ) {
    this.surface = selectField(t('editor.layers.surface'), [['both', t('editor.layers.surface.both')], ['lines', t('editor.layers.surface.lines')], ['points', t('editor.layers.surface.points')]], (v) =>
      store.setView((s) => (s.layers.surface = v as SurfaceStyle)),
      'surface-style',
    );
    this.heat = selectField(
      t('editor.layers.heat'),
      [['none', t('editor.layers.heat.none')], ['displacement', t('editor.heat.displacement')], ['difference', t('editor.heat.difference')], ['jacobian', t('editor.layers.heat.jacobian')]],
      (v) => store.setView((s) => (s.layers.heat = v as HeatKind)),
      'heat',
    );
    this.ghost = checkField(t('editor.layers.ghost'), (on) => store.setView((s) => (s.layers.ghost = on)));
    this.arrows = checkField(t('editor.layers.arrows'), (on) => store.setView((s) => (s.layers.arrows = on)));
    this.vectors = checkField(t('editor.layers.vectors'), (on) => store.setView((s) => (s.layers.vectors = on)));
    this.picture = checkField(t('editor.layers.picture'), (on) => store.setView((s) => (s.layers.picture = on)), 'picture');
    this.root = section(
      t('editor.layers.title'),
      h('div', { class: 'row2' }, this.surface.row, this.heat.row),
      this.ghost.row,
      this.arrows.row,
      this.vectors.row,
      this.picture.row,
      h(
        'div',
        { class: 'buttons' },
        button(t('editor.layers.yourImage'), chooseImage, { testid: 'choose-image', title: t('editor.layers.yourImage.title') }),
        button(t('editor.layers.builtIn'), useSample),
      ),
      h('p', { class: 'hint' }, this.pictureName),
    );
  }

  update(_ctx: PanelContext): void {
    const l = this.store.view.layers;
    this.surface.input.value = l.surface;
    this.heat.input.value = l.heat;
    this.ghost.input.checked = l.ghost;
    this.arrows.input.checked = l.arrows;
    this.vectors.input.checked = l.vectors;
    this.picture.input.checked = l.picture;
    this.pictureName.textContent = this.pictureInfo();
  }
}
