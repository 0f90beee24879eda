/**
 * Direct mode (thesis FFD3): the surface points held, pinned or moving together, the fold-free guard (the largest
 * step proven one-to-one, docs/mathematics.md#fold-free-direct-manipulation), the one-to-one bound on the control
 * displacements (Theorem 17, where it applies) and fold warnings from det J on the drawn grid.
 */
import { displacementBound } from '../../../core';
import { h } from '../../dom';
import { language, localiseNumberText, point, t } from '../../../i18n';
import { coord } from '../../a11y/labels';
import { formatSmall } from '../compute/stats';
import { GUARD } from '../edit/direct-ops';
import { removeHandles, togglePins } from '../edit/direct-ops';
import type { Store } from '../../state/store';
import { button, checkField, COORD, messageLine, numberField, section, showMessage, showValue } from '../../forms/form';
import type { Panel, PanelContext } from './panel';
import { DirectOptionsFields } from '../../forms/direct-options-fields';
import { controlBoundText } from './bound-text';
import { foldGuardText } from './fold-guard-text';

/** A coordinate as the panel prints it: two decimals, in the page's notation ("1,50" in Czech). */
function shownCoord(x: number): string {
  return localiseNumberText(coord(x), language());
}

export class DirectPanel implements Panel {
  readonly root: HTMLElement;
  private readonly guard;
  private readonly solve: DirectOptionsFields;
  private readonly guardState = h('p', { class: 'state' });
  private readonly boundState = h('p', { class: 'state' });
  private readonly foldState = h('p', { class: 'state' });
  private readonly list = h('tbody');
  private readonly empty = h('p', { class: 'hint' }, t('editor.direct.empty'));
  private listTable!: HTMLTableElement;
  private lastLimit = '';
  /** The guard's verdict on the last drag shown (kept in the idle text after the drag ends). */
  private lastGuard = '';
  private readonly pinBtn: HTMLButtonElement;
  private readonly removeBtn: HTMLButtonElement;

  private readonly qx;
  private readonly qy;
  private readonly qdx;
  private readonly qdy;
  private readonly formMessage = messageLine('direct-form-message');

  constructor(
    private readonly store: Store,
    showFolds: () => void,
    /** Holds the surface point at world (x, y) and moves it by (dx, dy); returns an error text or null. */
    apply: (x: number, y: number, dx: number, dy: number) => string | null,
  ) {
    // The thesis's FFD3 input: typed values wait for "Move the point" (each field checks itself as it is left).
    this.qx = numberField(t('editor.direct.pointX'), { ...COORD, testid: 'direct-x' }, () => {});
    this.qy = numberField(t('editor.direct.pointY'), { ...COORD, testid: 'direct-y' }, () => {});
    this.qdx = numberField('ΔQ x', { step: 0.01, min: -5, max: 5, testid: 'direct-dx' }, () => {});
    this.qdy = numberField('ΔQ y', { step: 0.01, min: -5, max: 5, testid: 'direct-dy' }, () => {});
    showValue(this.qx.input, '1.5');
    showValue(this.qy.input, '1.5');
    showValue(this.qdx.input, '0');
    showValue(this.qdy.input, '0');
    const applyBtn = button(t('editor.direct.apply'), () => {
      const vals = [this.qx, this.qy, this.qdx, this.qdy].map((f) => f.read());
      if (vals.some((v) => v === null)) {
        showMessage(this.formMessage, null);
        return;
      }
      const [x, y, dx, dy] = vals as number[];
      showMessage(this.formMessage, apply(x, y, dx, dy));
    }, { testid: 'direct-apply', title: t('editor.direct.apply.title') });
    this.guard = checkField(t('editor.direct.guard', { bound: GUARD }), (on) =>
      store.setView((v) => (v.direct.guard = on)),
      'guard',
    );
    this.solve = new DirectOptionsFields(2, 'direct-', (patch) => store.setView((v) => Object.assign(v.direct.solve, patch)));
    this.guardState.dataset.testid = 'guard-state';
    this.foldState.dataset.testid = 'fold-state';
    this.boundState.dataset.testid = 'bound-state';
    this.pinBtn = button(t('editor.direct.pin'), () => togglePins(store, store.selectedHandles), { testid: 'pin-handles' });
    this.removeBtn = button(t('editor.direct.remove'), () => removeHandles(store, store.selectedHandles), { testid: 'remove-handles' });
    const showBtn = button(t('editor.direct.showDetJ'), showFolds, { title: t('editor.direct.showDetJ.title') });
    this.root = section(
      t('editor.direct.title'),
      h('p', { class: 'hint' }, t('editor.direct.hint')),
      h('p', { class: 'hint' }, t('editor.direct.typeHint')),
      h('div', { class: 'row2' }, this.qx.row, this.qy.row),
      h('div', { class: 'row2' }, this.qdx.row, this.qdy.row),
      h('div', { class: 'buttons' }, applyBtn),
      this.formMessage,
      this.guard.row,
      this.guardState,
      this.boundState,
      this.foldState,
      h('div', { class: 'buttons' }, showBtn),
      this.empty,
      (this.listTable = h(
        'table',
        { class: 'handles', 'data-testid': 'handle-list' },
        h('thead', {}, h('tr', {}, ...['#', 'u', 'v', 'x', 'y', t('editor.direct.col.pinned')].map((c) => h('th', { scope: 'col' }, c)))),
        this.list,
      )),
      h('div', { class: 'buttons' }, this.pinBtn, this.removeBtn),
      h('h3', {}, t('editor.direct.solve')),
      this.solve.root,
    );
  }

  private shown = '';

  update(ctx: PanelContext): void {
    const st = this.store;
    const l = st.lattice;
    const o = l.frame.origin;
    const ax = l.frame.axes;
    const frameKey = `${Array.from(o)}|${Array.from(ax)}`;
    if (frameKey !== this.shown) {
      // Another frame (a new lattice size, a loaded scene): offer its centre as the point to move.
      this.shown = frameKey;
      showValue(this.qx.input, coord(o[0] + (ax[0] + ax[2]) / 2));
      showValue(this.qy.input, coord(o[1] + (ax[1] + ax[3]) / 2));
    }
    this.guard.input.checked = st.view.direct.guard;
    this.solve.sync(st.view.direct.solve);
    const d = ctx.directDrag;
    if (d) {
      const [dx, dy] = d.delta;
      const r = d.result;
      const fold = r?.fold ?? null;
      // A step scaled by the guard meets the targets scaled alike when the whole solve had no conflict.
      const met = r && (r.exact || (fold !== null && fold.fraction < 1 && r.conflicts.length === 0));
      const residual = formatSmall(r?.residual ?? 0);
      const fit = met ? t(fold && fold.fraction < 1 ? 'editor.direct.metFraction' : 'editor.direct.met', { residual }) : t('editor.direct.leastSquares', { residual });
      const solve = r ? ` · ${t('editor.direct.solveInfo', { rows: r.constraints, cols: r.unknowns, rank: r.rank, fit })}` : '';
      const verdict = d.error ? null : fold ? foldGuardText(fold) : t('editor.direct.guardOff');
      this.lastGuard = verdict ?? this.lastGuard;
      this.guardState.textContent = d.error ? t('editor.direct.refused', { error: d.error }) : t('editor.direct.dragState', { delta: point([coord(dx), coord(dy)]), verdict: verdict ?? '', solve });
      // ok: the whole drag proven; clipped: stopped short (or held still); beyond: unguarded, nothing proven.
      this.guardState.dataset.state = d.error ? 'refused' : !fold ? 'beyond' : fold.status === 'full' ? 'ok' : 'clipped';
      if (r?.limit) {
        const status = r.limit.status === 'within' ? t('editor.direct.within', { bound: GUARD }) : t('editor.direct.beyond', { count: r.limit.violatingCount, bound: GUARD });
        this.lastLimit = t('editor.direct.limit', { max: shownCoord(r.limit.max), status });
      }
    } else {
      const last = this.lastGuard ? ` ${t('editor.direct.lastDrag', { verdict: this.lastGuard })}` : '';
      this.guardState.textContent = guardText(st.view.direct.guard, displacementBound(l).applicable) + last;
      this.guardState.dataset.state = 'idle';
    }
    this.boundState.textContent = `${this.lastLimit ? this.lastLimit + ' ' : ''}${controlBoundText(l)}`;
    const f = ctx.frame?.folds;
    if (f) {
      this.foldState.textContent = f.folded === 0
        ? t('editor.direct.noFold', { samples: f.samples })
        : t('editor.direct.fold', { folded: f.folded, samples: f.samples });
      this.foldState.dataset.state = f.folded === 0 ? 'ok' : 'fold';
    } else this.foldState.textContent = '';

    const handles = st.view.direct.handles;
    const pos = ctx.handlePositions;
    this.empty.hidden = handles.length > 0;
    this.listTable.hidden = handles.length === 0;
    while (this.list.children.length > handles.length) this.list.lastElementChild!.remove();
    while (this.list.children.length < handles.length) {
      const k = this.list.children.length;
      const pin = h('input', { type: 'checkbox', 'aria-label': t('editor.direct.pinPoint', { n: k + 1 }) });
      pin.addEventListener('change', () => togglePins(st, [k]));
      this.list.append(h('tr', {}, h('td'), h('td'), h('td'), h('td'), h('td'), h('td', {}, pin)));
    }
    handles.forEach((hd, k) => {
      const tr = this.list.children[k] as HTMLTableRowElement;
      tr.classList.toggle('selected', st.selectedHandles.includes(k));
      const cells = tr.children;
      cells[0].textContent = String(k + 1);
      cells[1].textContent = shownCoord(hd.u);
      cells[2].textContent = shownCoord(hd.v);
      cells[3].textContent = shownCoord(pos[2 * k]);
      cells[4].textContent = shownCoord(pos[2 * k + 1]);
      (cells[5].firstChild as HTMLInputElement).checked = hd.pinned;
    });
    this.pinBtn.disabled = st.selectedHandles.length === 0;
    this.removeBtn.disabled = st.selectedHandles.length === 0;
  }
}

/**
 * What the guard does on this lattice: it stops each drag at the largest step proven fold-free — by the one-to-one
 * bound on the control displacements where it applies (uniform cubic B-spline lattices) and holds, else by the
 * certified Bernstein-form det J test.
 */
export function guardText(on: boolean, boundApplies: boolean): string {
  const proof = t(boundApplies ? 'editor.direct.proofBound' : 'editor.direct.proofTest', { bound: GUARD });
  return on ? t('editor.direct.guardOn', { proof }) : t('editor.direct.guardOffText');
}
