/**
 * Lattice mode (thesis FFD2 and beyond): size 2..64 per axis, degree 1..5 per axis, basis (B-spline, NURBS,
 * Bernstein), knots clamped / uniform / custom (an editable knot vector per axis, validated as you type: the
 * message names the field, the value and the rule), placement grid / Greville, evaluator and density.
 */
import { EDITOR_MAX_DEGREE, EDITOR_MAX_SIZE_PER_AXIS, FfdError, isBezierLattice, METHODS, type Lattice, type Method } from '../../../core';
import { errorText, h } from '../../dom';
import { t, type MessageKey } from '../../../i18n';
import { rebuildLattice } from '../edit/control-ops';
import { resizeNote } from '../edit/resize';
import { DENSITY_MAX } from '../../state/view';
import type { Store } from '../../state/store';
import { messageLine, numberField, section, selectField, showMessage, showValue } from '../../forms/form';
import { formatKnot, readKnot } from '../../forms/knot-text';
import type { Panel, PanelContext } from './panel';

const AXES = ['u', 'v'] as const;

const METHOD_TEXT: Record<Method, MessageKey> = {
  deboor: 'editor.lattice.method.deboor',
  bernstein: 'editor.lattice.method.bernstein',
  fast: 'editor.lattice.method.fast',
  pointwise: 'editor.lattice.method.pointwise',
};

export class LatticePanel implements Panel {
  readonly root: HTMLElement;
  private readonly size;
  private readonly degree;
  private readonly basis;
  private readonly knots;
  private readonly knotText: HTMLInputElement[];
  private readonly knotRows: HTMLElement;
  private readonly placement;
  private readonly method;
  private readonly density;
  private readonly counts = h('span', { class: 'readout' });
  private readonly message = messageLine('lattice-message');
  private readonly knotMessage = messageLine('knot-message');
  /** What the last resize kept and dropped; shown while its lattice is the scene's (gone after Undo or an edit). */
  private readonly resizeText = h('p', { class: 'hint', role: 'status', 'data-testid': 'resize-note', hidden: true });
  private resized: Lattice | null = null;
  private knotDraft = false;
  private shown: Lattice | null = null;

  constructor(private readonly store: Store) {
    /**
     * Builds the next lattice; a refused option leaves the lattice and returns the FfdError (field, value, rule),
     * which a numeric field shows at itself (`fromField`) and the lists in the panel's message line.
     */
    const apply = (make: (l: Lattice) => Lattice, fromField = false): string | null => {
      let error: string | null = null;
      try {
        store.replaceLattice(make(store.lattice));
      } catch (e) {
        error = errorText(e);
      }
      showMessage(this.message, fromField ? null : error);
      return error;
    };
    const sizeField = (a: 0 | 1) =>
      numberField(t('editor.lattice.size', { axis: AXES[a] }), { min: 2, max: EDITOR_MAX_SIZE_PER_AXIS, integer: true, step: 1, testid: `size-${AXES[a]}` }, (v) =>
      {
        const before = store.lattice;
        let note: string | null = null;
        const error = apply((l) => {
          const size = [...l.size];
          size[a] = v;
          const degree = l.basis === 'bernstein' ? undefined : l.degree.map((p, b) => Math.min(p, size[b] - 1));
          note = resizeNote(l, size);
          return rebuildLattice(l, { size, degree, knots: l.knotKind === 'explicit' ? 'clamped' : undefined });
        }, true);
        if (!error && store.lattice !== before) {
          this.resized = store.lattice;
          showMessage(this.resizeText, note);
        }
        return error;
      });
    const degreeField = (a: 0 | 1) =>
      numberField(t('editor.lattice.degree', { axis: AXES[a] }), { min: 1, max: EDITOR_MAX_DEGREE, integer: true, step: 1, testid: `degree-${AXES[a]}` }, (v) =>
        apply((l) => {
          const degree = [...l.degree];
          degree[a] = v;
          const basis = l.basis === 'bernstein' ? 'bspline' : l.basis;
          return rebuildLattice(l, { degree, basis, knots: l.knotKind === 'explicit' ? 'clamped' : undefined });
        }, true),
      );
    this.size = [sizeField(0), sizeField(1)];
    this.degree = [degreeField(0), degreeField(1)];
    this.basis = selectField(
      t('editor.lattice.basis'),
      [['bspline', 'B-spline'], ['nurbs', t('editor.lattice.basis.nurbs')], ['bernstein', t('editor.lattice.basis.bernstein')]],
      (v) => apply((l) => rebuildLattice(l, { basis: v as Lattice['basis'], degree: v === 'bernstein' ? undefined : [...l.degree] })),
      'basis',
    );
    this.knots = selectField(
      t('editor.lattice.knots'),
      [['clamped', t('editor.lattice.knots.clamped')], ['uniform', t('editor.lattice.knots.uniform')], ['explicit', t('editor.lattice.knots.explicit')]],
      (v) => {
        if (v === 'explicit') {
          this.knotDraft = true;
          this.fillKnotText(store.lattice);
          this.render();
          this.knotText[0].focus();
          return;
        }
        this.knotDraft = false;
        apply((l) => rebuildLattice(l, { knots: v as 'clamped' | 'uniform' }));
      },
      'knots',
    );
    this.knotText = AXES.map((ax) => {
      const input = h('input', { type: 'text', spellcheck: 'false', autocomplete: 'off', 'aria-label': t('editor.lattice.knotVector', { axis: ax }) });
      input.dataset.testid = `knots-${ax}`;
      input.addEventListener('input', () => this.validateKnots(false));
      input.addEventListener('change', () => this.validateKnots(true));
      return input;
    });
    this.knotRows = h(
      'div',
      { class: 'knot-rows' },
      ...AXES.map((ax, a) => h('label', { class: 'field wide' }, h('span', { class: 'field-label' }, t('editor.lattice.knotsOf', { axis: ax })), this.knotText[a])),
      this.knotMessage,
    );
    this.placement = selectField(
      t('editor.lattice.placement'),
      [['grid', t('editor.lattice.placement.grid')], ['greville', t('editor.lattice.placement.greville')]],
      (v) => apply((l) => rebuildLattice(l, { placement: v as Lattice['placement'] })),
      'placement',
    );
    this.method = selectField(t('editor.lattice.evaluator'), METHODS.map((m) => [m, t(METHOD_TEXT[m])] as const), (v) =>
      store.setView((s) => (s.method = v as Method)),
      'method',
    );
    this.density = numberField(t('editor.density'), { min: 1, max: DENSITY_MAX, integer: true, step: 1, testid: 'lattice-density' }, (v) =>
      store.setView((s) => (s.density = v)),
    );
    this.root = section(
      t('editor.lattice.title'),
      h('div', { class: 'row2' }, this.size[0].row, this.size[1].row),
      h('div', { class: 'row2' }, this.degree[0].row, this.degree[1].row),
      h('div', { class: 'row2' }, this.basis.row, this.knots.row),
      this.knotRows,
      h('div', { class: 'row2' }, this.placement.row, this.method.row),
      h('div', { class: 'row2' }, this.density.row, h('p', { class: 'hint' }, this.counts)),
      this.message,
      this.resizeText,
    );
  }

  private fillKnotText(l: Lattice): void {
    this.knotText.forEach((input, a) => (input.value = Array.from(l.knots[a], formatKnot).join(', ')));
    showMessage(this.knotMessage, null);
  }

  /** Parses both knot fields; shows the first problem. With `commit`, applies valid vectors as one undo step. */
  private validateKnots(commit: boolean): void {
    const l = this.store.lattice;
    try {
      const vectors = this.knotText.map((input, a) => {
        const parts = input.value.split(/[\s,;]+/).filter((x) => x !== '');
        return parts.map((p, i) => readKnot(`knots[${AXES[a]}][${i}]`, p));
      });
      const next = rebuildLattice(l, { knots: vectors, basis: l.basis === 'bernstein' ? 'bspline' : l.basis });
      showMessage(this.knotMessage, null);
      this.knotText.forEach((i) => i.removeAttribute('aria-invalid'));
      if (commit) {
        this.knotDraft = false;
        this.store.replaceLattice(next);
      }
    } catch (e) {
      const msg = errorText(e);
      showMessage(this.knotMessage, msg);
      const axis = e instanceof FfdError ? AXES.findIndex((ax) => e.field.includes(`[${ax}]`)) : -1;
      this.knotText.forEach((input, a) => input.setAttribute('aria-invalid', String(axis === a || axis < 0)));
    }
  }

  private render(): void {
    const l = this.store.lattice;
    const custom = this.knotDraft || l.knotKind === 'explicit';
    this.knotRows.hidden = !custom;
    this.knots.input.value = custom ? 'explicit' : l.knotKind;
  }

  update(ctx: PanelContext): void {
    const l = this.store.lattice;
    const v = this.store.view;
    AXES.forEach((_, a) => {
      this.degree[a].input.disabled = l.basis === 'bernstein';
      showValue(this.size[a].input, String(l.size[a]));
      showValue(this.degree[a].input, String(l.degree[a]));
    });
    this.basis.input.value = l.basis;
    this.placement.input.value = l.placement;
    this.method.input.value = v.method;
    const bez = isBezierLattice(l);
    (this.method.input.querySelector('option[value="bernstein"]') as HTMLOptionElement).disabled = !bez;
    this.knots.input.disabled = l.basis === 'bernstein';
    showValue(this.density.input, String(v.density));
    if (l !== this.shown) {
      this.shown = l;
      if (l !== this.resized && !this.resizeText.hidden) showMessage(this.resizeText, null);
      if (l.knotKind === 'explicit') this.fillKnotText(l);
      else if (!this.knotDraft) showMessage(this.knotMessage, null);
    }
    this.render();
    const f = ctx.frame;
    const onGpu = f?.sides[0]?.key === 'webgpu';
    this.counts.textContent = f
      ? t(onGpu ? 'editor.lattice.countsGpu' : 'editor.lattice.counts', { nu: f.counts[0], nv: f.counts[1] })
      : ctx.gridError ?? '';
  }
}
