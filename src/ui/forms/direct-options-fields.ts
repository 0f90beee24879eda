/**
 * The Direct panel's solve selectors (2D and 3D): energy, mirror, continuity, axis lock. They show the store's
 * options (sync) and send each change as an intent; they hold no state of their own (docs/architecture.md).
 */
import { h } from '../dom';
import { t } from '../../i18n';
import { directChoiceLabels, describeDirectOptions, type DirectSolveOptions } from '../state/direct-options';
import { selectField } from './form';

export class DirectOptionsFields {
  readonly root: HTMLElement;
  private readonly energy;
  private readonly symmetry;
  private readonly continuity;
  private readonly lock;
  private readonly summary = h('p', { class: 'hint' });

  /** `prefix` keeps the test ids of the 2D and 3D panels apart ('direct-' / '3d-direct-'). */
  constructor(dim: 2 | 3, prefix: string, change: (patch: Partial<DirectSolveOptions>) => void) {
    const l = directChoiceLabels(dim);
    this.energy = selectField(t('forms.direct.energy'), l.energy, (v) => change({ energy: v as DirectSolveOptions['energy'] }), `${prefix}energy`);
    this.symmetry = selectField(t('forms.direct.symmetry'), l.symmetry, (v) => change({ symmetry: v as DirectSolveOptions['symmetry'] }), `${prefix}symmetry`);
    this.continuity = selectField(t('forms.direct.continuity'), l.continuity, (v) => change({ continuity: v as DirectSolveOptions['continuity'] }), `${prefix}continuity`);
    this.lock = selectField(t('forms.direct.lock'), l.lock, (v) => change({ lock: v as DirectSolveOptions['lock'] }), `${prefix}lock`);
    this.summary.dataset.testid = `${prefix}solve-summary`;
    this.root = h('div', { class: 'direct-options' }, this.energy.row, this.symmetry.row, this.continuity.row, this.lock.row, this.summary);
  }

  sync(o: DirectSolveOptions): void {
    this.energy.input.value = o.energy;
    this.symmetry.input.value = o.symmetry;
    this.continuity.input.value = o.continuity;
    this.lock.input.value = o.lock;
    const text = describeDirectOptions(o);
    if (this.summary.textContent !== text) this.summary.textContent = text;
  }
}
