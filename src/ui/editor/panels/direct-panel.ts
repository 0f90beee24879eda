/**
 * Direct mode (thesis FFD3): the surface points held, pinned or moving together, the fold-free guard (the largest
 * step proven one-to-one, docs/mathematics.md#fold-free-direct-manipulation), the one-to-one bound on the control
 * displacements (Theorem 17, where it applies) and fold warnings from det J on the drawn grid.
 */
import { displacementBound } from '../../../core';
import { h } from '../../dom';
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

export class DirectPanel implements Panel {
  readonly root: HTMLElement;
  private readonly guard;
  private readonly solve: DirectOptionsFields;
  private readonly guardState = h('p', { class: 'state' });
  private readonly boundState = h('p', { class: 'state' });
  private readonly foldState = h('p', { class: 'state' });
  private readonly list = h('tbody');
  private readonly empty = h('p', { class: 'hint' }, 'No surface point held yet: click or tap the surface, or drag it.');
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
    this.qx = numberField('point x', { ...COORD, testid: 'direct-x' }, () => {});
    this.qy = numberField('point y', { ...COORD, testid: 'direct-y' }, () => {});
    this.qdx = numberField('ΔQ x', { step: 0.01, min: -5, max: 5, testid: 'direct-dx' }, () => {});
    this.qdy = numberField('ΔQ y', { step: 0.01, min: -5, max: 5, testid: 'direct-dy' }, () => {});
    showValue(this.qx.input, '1.5');
    showValue(this.qy.input, '1.5');
    showValue(this.qdx.input, '0');
    showValue(this.qdy.input, '0');
    const applyBtn = button('Move the point', () => {
      const vals = [this.qx, this.qy, this.qdx, this.qdy].map((f) => f.read());
      if (vals.some((v) => v === null)) {
        showMessage(this.formMessage, null);
        return;
      }
      const [x, y, dx, dy] = vals as number[];
      showMessage(this.formMessage, apply(x, y, dx, dy));
    }, { testid: 'direct-apply', title: 'the thesis FFD3 input: a point of the surface and its displacement vector' });
    this.guard = checkField('Stop each drag before it folds (a proven step: the 0.48 bound or the certified det J test)', (on) =>
      store.setView((v) => (v.direct.guard = on)),
      'guard',
    );
    this.solve = new DirectOptionsFields(2, 'direct-', (patch) => store.setView((v) => Object.assign(v.direct.solve, patch)));
    this.guardState.dataset.testid = 'guard-state';
    this.foldState.dataset.testid = 'fold-state';
    this.boundState.dataset.testid = 'bound-state';
    this.pinBtn = button('Pin / unpin', () => togglePins(store, store.selectedHandles), { testid: 'pin-handles' });
    this.removeBtn = button('Remove', () => removeHandles(store, store.selectedHandles), { testid: 'remove-handles' });
    const showBtn = button('Show det J', showFolds, { title: 'heat map of det J, folds in red' });
    this.root = section(
      'Direct manipulation',
      h(
        'p',
        { class: 'hint' },
        'Drag any point of the surface: the lattice follows by the minimum-norm solution ΔP = B⁺ΔQ. ',
        'Shift+click adds points that move together; pinned points (P) stay where they are.',
      ),
      h('p', { class: 'hint' }, 'Or type it, as in the thesis: a point of the surface and its displacement ΔQ.'),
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
        h('thead', {}, h('tr', {}, ...['#', 'u', 'v', 'x', 'y', 'pinned'].map((t) => h('th', { scope: 'col' }, t)))),
        this.list,
      )),
      h('div', { class: 'buttons' }, this.pinBtn, this.removeBtn),
      h('h3', {}, 'Solve'),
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
      const solve = r
        ? ` · B is ${r.constraints}×${r.unknowns}, rank ${r.rank}; ${met ? `targets met${fold && fold.fraction < 1 ? ' for the applied fraction' : ''} (residual ${formatSmall(r.residual)})` : `least squares only (residual ${formatSmall(r.residual)})`}`
        : '';
      const verdict = d.error ? null : fold ? foldGuardText(fold) : 'guard off: the whole drag, fold or not';
      this.lastGuard = verdict ?? this.lastGuard;
      this.guardState.textContent = d.error ? `Refused: ${d.error}` : `ΔQ = (${coord(dx)}, ${coord(dy)}) — ${verdict}${solve}`;
      // ok: the whole drag proven; clipped: stopped short (or held still); beyond: unguarded, nothing proven.
      this.guardState.dataset.state = d.error ? 'refused' : !fold ? 'beyond' : fold.status === 'full' ? 'ok' : 'clipped';
      if (r?.limit) this.lastLimit = `Control displacements after this drag: max |ΔP|∞ = ${coord(r.limit.max)} lattice steps (${r.limit.status === 'within' ? `within ${GUARD}` : `${r.limit.violatingCount} point${r.limit.violatingCount === 1 ? '' : 's'} beyond ${GUARD}`}).`;
    } else {
      const last = this.lastGuard ? ` Last drag: ${this.lastGuard}.` : '';
      this.guardState.textContent = guardText(st.view.direct.guard, displacementBound(l).applicable) + last;
      this.guardState.dataset.state = 'idle';
    }
    this.boundState.textContent = `${this.lastLimit ? this.lastLimit + ' ' : ''}${controlBoundText(l)}`;
    const f = ctx.frame?.folds;
    if (f) {
      this.foldState.textContent = f.folded === 0
        ? `No fold: det J > 0 at all ${f.samples} samples of the drawn grid.`
        : `Fold: det J ≤ 0 at ${f.folded} of ${f.samples} samples — the map is not one-to-one there.`;
      this.foldState.dataset.state = f.folded === 0 ? 'ok' : 'fold';
    } else this.foldState.textContent = '';

    const handles = st.view.direct.handles;
    const pos = ctx.handlePositions;
    this.empty.hidden = handles.length > 0;
    this.listTable.hidden = handles.length === 0;
    while (this.list.children.length > handles.length) this.list.lastElementChild!.remove();
    while (this.list.children.length < handles.length) {
      const k = this.list.children.length;
      const pin = h('input', { type: 'checkbox', 'aria-label': `pin surface point ${k + 1}` });
      pin.addEventListener('change', () => togglePins(st, [k]));
      this.list.append(h('tr', {}, h('td'), h('td'), h('td'), h('td'), h('td'), h('td', {}, pin)));
    }
    handles.forEach((hd, k) => {
      const tr = this.list.children[k] as HTMLTableRowElement;
      tr.classList.toggle('selected', st.selectedHandles.includes(k));
      const cells = tr.children;
      cells[0].textContent = String(k + 1);
      cells[1].textContent = coord(hd.u);
      cells[2].textContent = coord(hd.v);
      cells[3].textContent = coord(pos[2 * k]);
      cells[4].textContent = coord(pos[2 * k + 1]);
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
  const proof = boundApplies
    ? `proven by the ${GUARD} bound on the control displacements ΔP below where it holds, else by the certified Bernstein-form det J test`
    : `proven by the certified Bernstein-form det J test (the ${GUARD} bound on ΔP applies to uniform cubic B-spline lattices only, not to this one)`;
  return on
    ? `Each drag stops before the map folds, at the largest step ${proof}; the step is shortened as a whole so it keeps the cursor's direction.`
    : `Guard off: a drag moves the surface as far as asked, fold or not; det J (the fold check below) says whether the map stays one-to-one.`;
}
