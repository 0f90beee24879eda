/**
 * Compare mode (thesis FFD1): the two schemes side by side, the density h = 1..10, and how far apart they are —
 * max / mean / RMS of |S_left − S_right| over the surface samples — with each side's evaluation time.
 */
import { h } from '../../dom';
import { num, t } from '../../../i18n';
import { SCHEMES, type SchemeId } from '../compute/schemes';
import { formatSmall } from '../compute/stats';
import { COMPARE_DENSITY_MAX } from '../../state/view';
import type { Store } from '../../state/store';
import { numberField, section, selectField, showValue } from '../../forms/form';
import type { Panel, PanelContext } from './panel';

export class ComparePanel implements Panel {
  readonly root: HTMLElement;
  private readonly left;
  private readonly right;
  private readonly density;
  private readonly densityRange: HTMLInputElement;
  private readonly counts = h('span', { class: 'readout' });
  private readonly stats = h('dl', { class: 'stats' });

  constructor(private readonly store: Store) {
    const options = SCHEMES.map((sc) => [sc.id, sc.label] as const);
    this.left = selectField(t('editor.compare.left'), options, (v) => store.setView((s) => (s.compare.left = v as SchemeId)), 'scheme-left');
    this.right = selectField(t('editor.compare.right'), options, (v) => store.setView((s) => (s.compare.right = v as SchemeId)), 'scheme-right');
    this.density = numberField(t('editor.density'), { min: 1, max: COMPARE_DENSITY_MAX, integer: true, step: 1, testid: 'density', keepsShown: true }, (v) =>
      store.setView((s) => (s.density = v)),
    );
    this.densityRange = h('input', { type: 'range', min: 1, max: COMPARE_DENSITY_MAX, step: 1, 'aria-label': t('editor.compare.densityRange') });
    this.densityRange.addEventListener('input', () => store.setView((s) => (s.density = this.densityRange.valueAsNumber)));
    this.stats.dataset.testid = 'difference-stats';
    this.root = section(
      t('editor.compare.title'),
      h('div', { class: 'row2' }, this.left.row, this.right.row),
      h('div', { class: 'row2' }, this.density.row, this.densityRange),
      h('p', { class: 'hint' }, this.counts),
      h('h3', {}, t('editor.compare.difference')),
      this.stats,
    );
  }

  update(ctx: PanelContext): void {
    const v = this.store.view;
    this.left.input.value = v.compare.left;
    this.right.input.value = v.compare.right;
    const d = Math.min(v.density, COMPARE_DENSITY_MAX);
    showValue(this.density.input, String(d));
    this.densityRange.value = String(d);
    const f = ctx.frame;
    if (!f) {
      this.counts.textContent = ctx.gridError ?? '';
      this.stats.replaceChildren();
      return;
    }
    this.counts.textContent = t('editor.compare.counts', { nu: f.counts[0], nv: f.counts[1] });
    // [the stat's id (data-stat, code), its name, its value]
    const rows: [string, string, string][] = [];
    if (f.difference) {
      rows.push(['max', t('editor.compare.max'), formatSmall(f.difference.max)], ['mean', t('editor.compare.mean'), formatSmall(f.difference.mean)], ['RMS', t('editor.compare.rms'), formatSmall(f.difference.rms)]);
    } else rows.push(['—', '—', f.differenceNote ?? t('editor.notAvailable')]);
    for (const side of f.sides) rows.push([`time-${side.key}`, t('editor.compare.time', { side: side.label }), side.error ? t('editor.noSurface') : t('editor.ms', { ms: num(side.evalMs, 2) })]);
    this.stats.replaceChildren(...rows.flatMap(([id, k, val]) => [h('dt', {}, k), h('dd', { 'data-stat': id }, val)]));
  }
}
