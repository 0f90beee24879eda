/** The legend under the plot: what each line is, and the scale of the heat map shown. */
import { h } from '../../dom';
import { t } from '../../../i18n';
import { sequentialCss } from '../render/colormap';
import { formatSmall } from '../compute/stats';

export interface HeatLegend {
  kind: 'sequential' | 'folds';
  title: string;
  max: number;
  note?: string;
}

export class Legend {
  private readonly items = h('ul', { class: 'legend' });
  private readonly heat = h('div', { class: 'heat-legend', hidden: true });

  constructor(readonly root: HTMLElement) {
    this.heat.dataset.testid = 'heat-legend';
    root.replaceChildren(this.items, this.heat);
  }

  update(compare: boolean, labels: readonly string[], ghost: boolean, heat: HeatLegend | null, picture: boolean): void {
    const li = (cls: string, text: string) => h('li', { class: cls }, text);
    const items = [li('control', t('editor.legend.control')), li('surface', compare ? t('editor.legend.left', { side: labels[0] ?? '' }) : t('editor.legend.deformed'))];
    if (compare) items.push(li('surface-b', t('editor.legend.right', { side: labels[1] ?? '' })));
    if (ghost) items.push(li('ghost', t('editor.legend.ghost')));
    if (picture) items.push(li('picture', t('editor.legend.picture')));
    this.items.replaceChildren(...items);
    this.heat.hidden = heat === null;
    if (!heat) return;
    const bar = h('span', { class: 'heat-bar' });
    bar.style.background =
      heat.kind === 'folds'
        ? 'linear-gradient(90deg, rgb(220,38,38) 0 12%, rgb(235,240,250) 12%, rgb(55,120,190) 100%)'
        : `linear-gradient(90deg, ${sequentialCss()})`;
    this.heat.replaceChildren(
      h('span', { class: 'heat-title' }, heat.title),
      h('span', { class: 'heat-min' }, heat.kind === 'folds' ? t('editor.legend.fold') : '0'),
      bar,
      h('span', { class: 'heat-max' }, formatSmall(heat.max)),
      heat.note ? h('span', { class: 'heat-note' }, heat.note) : '',
    );
  }
}
