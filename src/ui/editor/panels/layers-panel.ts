/** Which layers the plot shows: surface as lines/points, ghost grid, arrows, vectors, heat maps, the picture. */
import { h } from '../../dom';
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
    this.surface = selectField('Surface', [['both', 'lines and points'], ['lines', 'lines'], ['points', 'points (thesis plots)']], (v) =>
      store.setView((s) => (s.layers.surface = v as SurfaceStyle)),
      'surface-style',
    );
    this.heat = selectField(
      'Heat map',
      [['none', 'none'], ['displacement', '|displacement|'], ['difference', 'difference of methods'], ['jacobian', 'det J (folds red)']],
      (v) => store.setView((s) => (s.layers.heat = v as HeatKind)),
      'heat',
    );
    this.ghost = checkField('undeformed grid (ghost)', (on) => store.setView((s) => (s.layers.ghost = on)));
    this.arrows = checkField('control displacement arrows', (on) => store.setView((s) => (s.layers.arrows = on)));
    this.vectors = checkField('surface displacement vectors', (on) => store.setView((s) => (s.layers.vectors = on)));
    this.picture = checkField('deformable picture', (on) => store.setView((s) => (s.layers.picture = on)), 'picture');
    this.root = section(
      'Layers',
      h('div', { class: 'row2' }, this.surface.row, this.heat.row),
      this.ghost.row,
      this.arrows.row,
      this.vectors.row,
      this.picture.row,
      h(
        'div',
        { class: 'buttons' },
        button('Your image…', chooseImage, { testid: 'choose-image', title: 'warp a picture of your own (PNG, JPEG, …); it stays on this computer' }),
        button('Built-in picture', useSample),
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
