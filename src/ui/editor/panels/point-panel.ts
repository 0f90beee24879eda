/**
 * Numeric entry for the selected point: a control point's displacement (Δx, Δy), position (x, y) and NURBS weight,
 * or a Direct-mode surface point's position. Each committed value is one undo step; Escape returns to the point.
 */
import { h } from '../../dom';
import { t } from '../../../i18n';
import { coord } from '../../a11y/labels';
import { clean, controlPosition, resetLattice, resetPoint, setControlDisplacement, setControlPosition } from '../edit/control-ops';
import { nudgeHandles } from '../edit/direct-ops';
import type { Store } from '../../state/store';
import { button, COORD, numberField, section, showValue } from '../../forms/form';
import type { Panel, PanelContext } from './panel';

export class PointPanel implements Panel {
  readonly root: HTMLElement;
  private readonly title = h('p', { class: 'point-title' });
  private readonly control: HTMLElement;
  private readonly surface: HTMLElement;
  private readonly dx;
  private readonly dy;
  private readonly x;
  private readonly y;
  private readonly w;
  private readonly hx;
  private readonly hy;
  private readonly resetPointBtn: HTMLButtonElement;
  private positions: ArrayLike<number> = [];

  constructor(
    private readonly store: Store,
    private readonly announce: (k: number) => void,
    private readonly refocus: () => void,
  ) {
    const withSel = (fn: (k: number) => void) => () => {
      const k = store.selected;
      if (k !== null) fn(k);
    };
    const commit = (fn: (k: number, v: number) => void) => (v: number) => {
      const k = store.selected;
      if (k === null) return;
      store.edit(() => fn(k, v));
      announce(k);
    };
    const l = () => store.lattice;
    this.dx = numberField('Δx', { ...COORD, testid: 'entry-dx' }, commit((k, v) => setControlDisplacement(l(), k, v, l().displacements[2 * k + 1])));
    this.dy = numberField('Δy', { ...COORD, testid: 'entry-dy' }, commit((k, v) => setControlDisplacement(l(), k, l().displacements[2 * k], v)));
    this.x = numberField('x', { ...COORD, testid: 'entry-x' }, commit((k, v) => setControlPosition(l(), k, v, controlPosition(l(), k)[1])));
    this.y = numberField('y', { ...COORD, testid: 'entry-y' }, commit((k, v) => setControlPosition(l(), k, controlPosition(l(), k)[0], v)));
    this.w = numberField(t('editor.point.weight'), { min: 0.01, max: 100, step: 0.1, testid: 'entry-weight' }, (v) => {
      const k = store.selected;
      const wts = l().weights;
      if (k === null || !wts) return;
      store.edit(() => (wts[k] = v));
      announce(k);
    });
    const handleCommit = (axis: 0 | 1) => (v: number) => {
      const sel = store.selectedHandles;
      if (sel.length === 0) return;
      const k = sel[0];
      const cur = [this.positions[2 * k], this.positions[2 * k + 1]];
      const d = [0, 0];
      d[axis] = clean(v - cur[axis]);
      nudgeHandles(store, sel, d[0], d[1]);
    };
    this.hx = numberField('x', { ...COORD, testid: 'entry-handle-x' }, handleCommit(0));
    this.hy = numberField('y', { ...COORD, testid: 'entry-handle-y' }, handleCommit(1));
    for (const f of [this.dx, this.dy, this.x, this.y, this.w, this.hx, this.hy])
      f.input.addEventListener('keydown', (e) => {
        if (e.key === 'Escape') {
          e.preventDefault();
          e.stopPropagation();
          this.refocus();
        }
      });
    this.resetPointBtn = button(t('editor.point.reset'), withSel((k) => resetPoint(store, k)), { testid: 'reset-point' });
    this.control = h(
      'div',
      {},
      h('div', { class: 'row2' }, this.dx.row, this.dy.row),
      h('div', { class: 'row2' }, this.x.row, this.y.row),
      this.w.row,
    );
    this.surface = h('div', {}, h('div', { class: 'row2' }, this.hx.row, this.hy.row));
    this.root = section(
      t('editor.point.title'),
      this.title,
      this.control,
      this.surface,
      h('div', { class: 'buttons' }, this.resetPointBtn, button(t('editor.point.resetLattice'), () => resetLattice(store), { testid: 'reset-lattice' })),
    );
  }

  /** Moves focus to the first entry field (Enter on a point). */
  focusEntry(): void {
    const f = this.store.view.mode === 'direct' ? this.hx : this.dx;
    if (!f.input.disabled) {
      f.input.focus();
      f.input.select();
    }
  }

  update(ctx: PanelContext): void {
    const st = this.store;
    const l = st.lattice;
    this.positions = ctx.handlePositions;
    const direct = st.view.mode === 'direct';
    this.control.hidden = direct;
    this.surface.hidden = !direct;
    this.w.row.hidden = !l.weights;
    if (direct) {
      const k = st.selectedHandles[0];
      const has = k !== undefined && k < st.view.direct.handles.length;
      this.title.textContent = has
        ? st.selectedHandles.length > 1
          ? t('editor.point.surfaceTogether', { n: k + 1, others: st.selectedHandles.length - 1 })
          : t('editor.point.surface', { n: k + 1 })
        : t('editor.point.noSurface');
      for (const f of [this.hx, this.hy]) f.input.disabled = !has;
      // The owner (the selected points) keeps text typed for one point from being applied to another.
      const owner = st.selectedHandles.join(',');
      showValue(this.hx.input, has ? coord(ctx.handlePositions[2 * k]) : '', owner);
      showValue(this.hy.input, has ? coord(ctx.handlePositions[2 * k + 1]) : '', owner);
      this.resetPointBtn.disabled = true;
      return;
    }
    const k = st.selected;
    const has = k !== null;
    const nj = l.size[1];
    this.title.textContent = has ? t('editor.point.control', { i: Math.floor(k / nj), j: k % nj }) : t('editor.point.none');
    for (const f of [this.dx, this.dy, this.x, this.y, this.w]) f.input.disabled = !has;
    this.resetPointBtn.disabled = !has;
    if (!has) {
      for (const f of [this.dx, this.dy, this.x, this.y, this.w]) showValue(f.input, '');
      return;
    }
    const [x, y] = controlPosition(l, k);
    const owner = String(k);
    showValue(this.dx.input, String(+l.displacements[2 * k].toFixed(12)), owner);
    showValue(this.dy.input, String(+l.displacements[2 * k + 1].toFixed(12)), owner);
    showValue(this.x.input, String(+x.toFixed(12)), owner);
    showValue(this.y.input, String(+y.toFixed(12)), owner);
    showValue(this.w.input, l.weights ? String(l.weights[k]) : '', l.weights ? owner : '');
  }
}
