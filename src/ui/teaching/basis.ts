/** Panel 2: B-spline basis functions N_i^k on an editable knot vector (figs. 2.4–2.8), with the Bernstein basis. */
import { bernsteinAll, coxDeBoor } from '../../core';
import { exportButtons, Figure, htmlEl } from './figure';
import { fmt, knotContinuity, knotPreset, parseKnots, type KnotContinuity, type Pt } from './math';
import { num, readList, type Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';

export const BASIS_FIGURE: SketchOptions = { world: [0, 5, -0.25, 1.15], width: 640, height: 340, label: 'B-spline basis functions' };
export const BERNSTEIN_FIGURE: SketchOptions = { world: [0, 1, -0.1, 1.1], width: 640, height: 200, label: 'Bernstein basis' };

/** The panel's state from its URL parameters: knot vector, degree k, Bernstein figure shown. */
export function basisState(params: URLSearchParams): { knots: number[]; k: number; bern: boolean } {
  return {
    knots: readList(params, 'knots', [0, 1, 2, 3, 4, 5], 2),
    k: Math.min(5, Math.max(0, Number(params.get('k') ?? 3) | 0)),
    bern: params.get('bern') === '1',
  };
}

/**
 * N_i^k on the knot vector (Cox–de Boor on half-open spans), their sum, the domain shaded, the continuity at each
 * knot; sets the figure's world to the knots' range. Returns the continuity table.
 */
export function drawBasis(fig: Sketch, knots: readonly number[], k: number): KnotContinuity[] {
  const lo = knots[0], hi = knots[knots.length - 1];
  const padW = Math.max(0.5, (hi - lo) * 0.05);
  fig.world = [lo - padW, hi + padW, -0.25, 1.15];
  const m = knots.length - 1;
  const nFun = m - k;
  fig.path([[lo - padW, 0], [hi + padW, 0]], 'tp-axis');
  fig.path([[lo - padW, 1], [hi + padW, 1]], 'tp-grid');
  if (nFun > 0 && knots[k] < knots[m - k]) fig.rect(knots[k], -0.02, knots[m - k], 1.05, { class: 'tp-domain' });
  const S = 240;
  const sum: Pt[] = [];
  const curves: Pt[][] = Array.from({ length: Math.max(0, nFun) }, () => []);
  for (let s = 0; s <= S; s++) {
    const u = lo + ((hi - lo) * s) / S - (s === S ? 1e-9 * Math.max(1, hi - lo) : 0);
    let t = 0;
    for (let i = 0; i < nFun; i++) {
      const v = coxDeBoor(knots, i, k, u);
      curves[i].push([u, v]);
      t += v;
    }
    sum.push([u, t]);
  }
  curves.forEach((c, i) => fig.path(c, `tp-c${i % 6} tp-solid`, 'draw,thick'));
  if (nFun > 0) fig.path(sum, 'tp-sum', 'draw,dashed');
  const cont = knotContinuity(knots, k);
  cont.forEach((c) => {
    fig.path([[c.knot, -0.03], [c.knot, 0.03]], 'tp-axis');
    fig.text(c.knot, 1.05, superscript(c.label), 'tp-label tp-cont', -8, 0);
    if (c.multiplicity > 1) fig.text(c.knot, -0.2, `×${c.multiplicity}`, 'tp-label tp-small', 6, 4);
  });
  return cont;
}

/** The Bernstein basis B_i^k on [0, 1] (the clamped B-splines of k + 1 points). */
export function drawBernstein(fig: Sketch, k: number): void {
  fig.path([[0, 0], [1, 0]], 'tp-axis');
  const b = new Float64Array(k + 1);
  const cs: Pt[][] = Array.from({ length: k + 1 }, () => []);
  for (let s = 0; s <= 100; s++) {
    bernsteinAll(k, s / 100, b);
    for (let i = 0; i <= k; i++) cs[i].push([s / 100, b[i]]);
  }
  cs.forEach((c, i) => fig.path(c, `tp-c${i % 6} tp-solid`, 'draw,thick'));
  fig.text(0, 1, `Bernstein B_i^${k}(t), t ∈ [0,1]: = clamped B-splines with ${k + 1} points`, 'tp-label', 4, 12);
}

export const basisPanel: Panel = {
  id: 'basis',
  title: 'Basis functions',
  mount(root, ctx) {
    let { knots, k, bern } = basisState(ctx.params);
    let selected = 0;

    htmlEl('h2', {}, 'B-spline basis functions N_i^k', root);
    htmlEl('p', { class: 'tp-note' }, 'Cox–de Boor recursion (eq. 2.12) on the knot vector below. Drag a knot (or focus it and use ←/→), change its multiplicity s and watch the continuity at that knot drop to C^(k−s) (fig. 2.8). The dashed line is Σ N_i^k: it is 1 on the domain [t_k, t_(m−k)] (shaded) — the partition of unity.', root);
    const controls = htmlEl('div', { class: 'tp-controls' }, undefined, root);
    const degL = htmlEl('label', {}, 'degree k ', controls);
    const deg = htmlEl('select', { 'aria-label': 'degree k' }, undefined, degL);
    for (let d = 0; d <= 5; d++) htmlEl('option', { value: d }, String(d), deg);
    deg.value = String(k);
    deg.addEventListener('change', () => { k = Number(deg.value); redraw(); });
    const kL = htmlEl('label', {}, ' knots ', controls);
    const kin = htmlEl('input', { type: 'text', size: 34, 'aria-label': 'knot vector', 'data-role': 'knots' }, undefined, kL);
    const err = htmlEl('span', { class: 'tp-error', role: 'alert' }, '', controls);
    kin.addEventListener('change', () => {
      try {
        knots = parseKnots(kin.value);
        err.textContent = '';
        rebuildHandles();
        redraw();
      } catch (e) {
        err.textContent = (e as Error).message;
      }
    });
    const bar = htmlEl('div', { class: 'tp-buttons' }, undefined, root);
    const btn = (label: string, f: () => void, data: string): void => {
      const b = htmlEl('button', { type: 'button', 'data-action': data }, label, bar);
      b.addEventListener('click', () => { f(); rebuildHandles(); redraw(); });
    };
    btn('uniform', () => (knots = knotPreset('uniform', Math.max(knots.length, k + 2), k)), 'uniform');
    btn('clamped', () => (knots = knotPreset('clamped', Math.max(knots.length, 2 * k + 2), k)), 'clamped');
    btn('non-uniform', () => (knots = knotPreset('nonuniform', Math.min(12, Math.max(knots.length, k + 2)), k)), 'nonuniform');
    btn('multiplicity +1 (selected knot)', () => { knots.splice(selected, 0, knots[selected]); }, 'mult-up');
    btn('multiplicity −1 (selected knot)', () => {
      const v = knots[selected];
      if (knots.filter((x) => x === v).length > 1 && knots.length > 2) knots.splice(selected, 1);
    }, 'mult-down');
    btn('add knot', () => knots.push(knots[knots.length - 1] + 1), 'add');
    btn('remove last knot', () => { if (knots.length > 2) knots.pop(); }, 'remove');
    const bl = htmlEl('label', {}, undefined, bar);
    const bcb = htmlEl('input', { type: 'checkbox', 'data-role': 'bernstein' }, undefined, bl);
    bcb.checked = bern;
    bl.append(' Bernstein basis of degree k (on [0,1], for comparison)');
    bcb.addEventListener('change', () => { bern = bcb.checked; redraw(); });

    const row = htmlEl('div', { class: 'tp-row' }, undefined, root);
    const left = htmlEl('div', {}, undefined, row);
    const fig = new Figure(left, { ...BASIS_FIGURE, onChange: () => redraw() });
    exportButtons(left, 'ffd-basis', () => fig);
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, row);
    let bfig: Figure | null = null;
    let bbox: HTMLElement | null = null;
    const bwrap = htmlEl('div', {}, undefined, left);

    function rebuildHandles(): void {
      fig.clearHandles();
      knots.forEach((_, i) =>
        fig.addHandle({
          label: `knot t${i}`,
          axis: 'x',
          cls: 'tp-knot',
          get: () => [knots[i], -0.12],
          set: (x) => {
            const lo = i > 0 ? knots[i - 1] : -Infinity, hi = i + 1 < knots.length ? knots[i + 1] : Infinity;
            knots[i] = Math.round(Math.min(hi, Math.max(lo, x)) * 100) / 100;
            selected = i;
          },
        }).addEventListener('focus', () => { selected = i; redraw(); }),
      );
    }

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      ctx.presentation();
      kin.value = knots.map(fmt).join(', ');
      const cont = fig.draw((f) => drawBasis(f, knots, k));
      const m = knots.length - 1;
      const nFun = m - k;

      if (bern) {
        if (!bfig) {
          bbox = htmlEl('div', {}, undefined, bwrap);
          bfig = new Figure(bbox, BERNSTEIN_FIGURE);
          const shown = bfig;
          exportButtons(bbox, 'ffd-bernstein', () => shown);
        }
        bfig.draw((f) => drawBernstein(f, k));
      } else if (bfig) {
        bbox?.remove();
        bfig = null;
        bbox = null;
      }

      readout.replaceChildren();
      htmlEl('p', {}, nFun > 0 && !(knots[k] < knots[m - k]) ? `${nFun} functions N_0^${k} … N_${nFun - 1}^${k}; the domain [t_${k}, t_${m - k}] is empty, so Σ N = 1 nowhere: add knots` : nFun > 0 ? `${nFun} functions N_0^${k} … N_${nFun - 1}^${k}, ${m + 1} knots, domain [${fmt(knots[k])}, ${fmt(knots[m - k])}]` : `degree ${k} needs at least ${k + 2} knots (has ${m + 1})`, readout);
      const tbl = htmlEl('table', { class: 'tp-table', 'data-table': 'continuity' }, undefined, readout);
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, tbl));
      ['knot', 's', 'continuity'].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, tbl);
      for (const c of cont) {
        const r = htmlEl('tr', {}, undefined, tb);
        htmlEl('td', {}, fmt(c.knot), r);
        htmlEl('td', {}, String(c.multiplicity), r);
        htmlEl('td', { 'data-label': c.label }, c.label, r);
      }
      auto = { degree: k, knots: [...knots], functions: Math.max(0, nFun), continuity: cont.map((c) => ({ knot: c.knot, multiplicity: c.multiplicity, label: c.label })), selectedKnot: selected, bernstein: bern };
      ctx.save({ k: String(k), knots: knots.map(num).join(','), ...(bern ? { bern: '1' } : {}) });
    }
    rebuildHandles();
    redraw();
    return { unmount() {}, automation: () => auto };
  },
};

const SUP: Record<string, string> = { '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '-': '⁻' };
/** 'C^-1' → 'C⁻¹' for the figure's labels. */
function superscript(label: string): string {
  const [base, exp] = label.split('^');
  return base + [...(exp ?? '')].map((ch) => SUP[ch] ?? ch).join('');
}
