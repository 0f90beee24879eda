/** Panel 2: B-spline basis functions N_i^k on an editable knot vector (figs. 2.4–2.8), with the Bernstein basis. */
import { bernsteinAll, coxDeBoor } from '../../core';
import { t } from '../../i18n';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { exactText, knotContinuity, knotPreset, local, parseKnots, texNumber, type KnotContinuity, type Pt } from './math';
import { block, type Panel } from './panel';
import type { LegendEntry, Sketch, SketchOptions } from './sketch';

const UNIT_TICKS = { ticks: [0, 0.5, 1] };
export const BASIS_FIGURE: SketchOptions = { world: [0, 5, -0.25, 1.15], width: 640, height: 380, get label() { return t('theory.basis.figure'); }, x: { title: 't' }, y: UNIT_TICKS };
export const BERNSTEIN_FIGURE: SketchOptions = { world: [0, 1, -0.05, 1.05], width: 640, height: 260, get label() { return t('theory.basis.bernsteinFigure'); }, x: { title: 't ∈ [0,1]' }, y: UNIT_TICKS };
/** The opening state: a clamped cubic with seven functions, its domain [0, 4] and the partition of unity visible. */
const DEFAULT_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4];
/** Colour classes of the functions (repeating after eight). */
const COLOURS = 8;

/** The panel's state from its URL parameters: knot vector, degree k, Bernstein figure shown. */
export function basisState(params: URLSearchParams): { knots: number[]; k: number; bern: boolean } {
  let knots = DEFAULT_KNOTS;
  const text = params.get('knots');
  if (text) {
    try {
      knots = parseKnots(text);
    } catch {
      knots = DEFAULT_KNOTS;
    }
  }
  return {
    knots: [...knots],
    k: Math.min(5, Math.max(0, Number(params.get('k') ?? 3) | 0)),
    bern: params.get('bern') === '1',
  };
}

/** The interval [a, b] of knot values as TeX in the language's notation ("[0, 4]"; Czech "[0; 4]"). */
function domainTex(a: number, b: number): string {
  return t('theory.basis.interval', { a: texNumber(exactText(a)), b: texNumber(exactText(b)) });
}

/** The legend of n functions named `name` (one entry per colour while they fit, else one for all). */
function functionLegend(name: (i: number) => string, n: number, all: string): LegendEntry[] {
  if (n > COLOURS) return [{ cls: 'tp-c0', text: t('theory.basis.coloursRepeat', { all }), mark: 'line', sym: 'N' }];
  return Array.from({ length: n }, (_, i) => ({ cls: `tp-c${i % COLOURS} tp-solid`, text: name(i), mark: 'line', sym: 'N' }));
}

/**
 * N_i^k on the knot vector (Cox–de Boor on half-open spans), their sum, the domain shaded, the continuity at each
 * knot; sets the figure's world to the knots' range. Returns the continuity table.
 */
export function drawBasis(fig: Sketch, knots: readonly number[], k: number): KnotContinuity[] {
  const lo = knots[0], hi = knots[knots.length - 1];
  const padW = Math.max(0.25, (hi - lo) * 0.04);
  fig.world = [lo - padW, hi + padW, -0.3, 1.2];
  const m = knots.length - 1;
  const nFun = m - k;
  const domain = nFun > 0 && knots[k] < knots[m - k];
  fig.legend([
    ...functionLegend((i) => `N_${i}^${k}`, Math.max(0, nFun), `N_i^${k}`),
    ...(nFun > 0 ? [{ cls: 'tp-sum', text: 'Σ N_i^k', mark: 'line', sym: 'sum' } as const] : []),
    ...(domain ? [{ cls: 'tp-domain-key', text: t('theory.basis.domain'), mark: 'fill', sym: 'domain' } as const] : []),
  ]);
  fig.path([[lo - padW, 0], [hi + padW, 0]], 'tp-axis');
  fig.path([[lo - padW, 1], [hi + padW, 1]], 'tp-grid');
  if (domain) fig.symbol('domain', () => fig.rect(knots[k], -0.02, knots[m - k], 1.05, { class: 'tp-domain' }));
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
  fig.symbol('N', () => curves.forEach((c, i) => fig.path(c, `tp-c${i % COLOURS} tp-solid`, 'draw,thick')));
  if (nFun > 0) fig.symbol('sum', () => fig.path(sum, 'tp-sum', 'draw,dashed'));
  const cont = knotContinuity(knots, k);
  cont.forEach((c) => {
    fig.path([[c.knot, -0.03], [c.knot, 0.03]], 'tp-axis');
    fig.symbol('cont', () => fig.text(c.knot, 1.08, c.label, 'tp-label tp-cont', -8, 0));
    if (c.multiplicity > 1) fig.text(c.knot, -0.22, `×${c.multiplicity}`, 'tp-label tp-small', 6, 4);
  });
  return cont;
}

/** The Bernstein basis B_i^k on [0, 1] (the clamped B-splines of k + 1 points). */
export function drawBernstein(fig: Sketch, k: number): void {
  fig.legend(functionLegend((i) => `B_${i}^${k}`, k + 1, `B_i^${k}`));
  fig.path([[0, 0], [1, 0]], 'tp-axis');
  const b = new Float64Array(k + 1);
  const cs: Pt[][] = Array.from({ length: k + 1 }, () => []);
  for (let s = 0; s <= 100; s++) {
    bernsteinAll(k, s / 100, b);
    for (let i = 0; i <= k; i++) cs[i].push([s / 100, b[i]]);
  }
  cs.forEach((c, i) => fig.path(c, `tp-c${i % COLOURS} tp-solid`, 'draw,thick'));
}

export const basisPanel: Panel = {
  id: 'basis',
  get title() {
    return t('theory.basis.title');
  },
  mount(root, ctx) {
    let { knots, k, bern } = basisState(ctx.params);
    let selected = 0;

    const main = block(root, t('theory.basis.heading'));
    const fig = new Figure(main.fig, { ...BASIS_FIGURE, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(main.fig, 'ffd-basis', () => fig);
    const bwrap = htmlEl('div', {}, undefined, main.fig);
    prose(main.side, t('theory.basis.recursion'));
    prose(main.side, t('theory.basis.unity', { wDomain: t('theory.basis.onDomain'), wContinuity: t('theory.basis.continuity') }));
    const controls = htmlEl('div', { class: 'tp-controls' }, undefined, main.side);
    const degL = htmlEl('label', {}, t('theory.basis.degree') + ' ', controls);
    const deg = htmlEl('select', { 'aria-label': t('theory.basis.degree') }, undefined, degL);
    for (let d = 0; d <= 5; d++) htmlEl('option', { value: d }, String(d), deg);
    deg.value = String(k);
    deg.addEventListener('change', () => { k = Number(deg.value); redraw(); });
    const kL = htmlEl('label', {}, t('theory.basis.knots') + ' ', controls);
    const kin = htmlEl('input', { type: 'text', size: 30, 'aria-label': t('theory.basis.knotVector'), 'data-role': 'knots' }, undefined, kL);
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
    const bar = htmlEl('div', { class: 'tp-buttons' }, undefined, main.side);
    const btn = (label: string, f: () => void, data: string): void => {
      const b = htmlEl('button', { type: 'button', 'data-action': data }, label, bar);
      b.addEventListener('click', () => { f(); rebuildHandles(); redraw(); });
    };
    btn(t('theory.basis.uniform'), () => (knots = knotPreset('uniform', Math.max(knots.length, k + 2), k)), 'uniform');
    btn(t('theory.basis.clamped'), () => (knots = knotPreset('clamped', Math.max(knots.length, 2 * k + 2), k)), 'clamped');
    btn(t('theory.basis.nonuniform'), () => (knots = knotPreset('nonuniform', Math.min(12, Math.max(knots.length, k + 2)), k)), 'nonuniform');
    btn(t('theory.basis.multUp'), () => { knots.splice(selected, 0, knots[selected]); }, 'mult-up');
    btn(t('theory.basis.multDown'), () => {
      const v = knots[selected];
      if (knots.filter((x) => x === v).length > 1 && knots.length > 2) knots.splice(selected, 1);
    }, 'mult-down');
    btn(t('theory.basis.add'), () => knots.push(knots[knots.length - 1] + 1), 'add');
    btn(t('theory.basis.remove'), () => { if (knots.length > 2) knots.pop(); }, 'remove');
    const bl = htmlEl('label', {}, undefined, bar);
    const bcb = htmlEl('input', { type: 'checkbox', 'data-role': 'bernstein' }, undefined, bl);
    bcb.checked = bern;
    bl.append(' ' + t('theory.basis.bernsteinToggle'));
    bcb.addEventListener('change', () => { bern = bcb.checked; redraw(); });
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, main.side);
    let bfig: Figure | null = null;
    let bbox: HTMLElement | null = null;
    linkSymbols(root, () => [fig]);

    function rebuildHandles(): void {
      fig.clearHandles();
      knots.forEach((_, i) =>
        fig.addHandle({
          label: t('theory.basis.knotHandle', { index: i }),
          axis: 'x',
          cls: 'tp-knot',
          get: () => [knots[i], -0.13],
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
      kin.value = knots.map(exactText).join(', ');
      const cont = fig.draw((f) => drawBasis(f, knots, k));
      const m = knots.length - 1;
      const nFun = m - k;

      if (bern) {
        if (!bfig) {
          bbox = htmlEl('div', { class: 'tp-subfigure' }, undefined, bwrap);
          htmlEl('p', { class: 'tp-note' }, '', bbox);
          bfig = new Figure(bbox, { ...BERNSTEIN_FIGURE, presentation: ctx.presentation });
          const shown = bfig;
          exportButtons(bbox, 'ffd-bernstein', () => shown);
        }
        const caption = bbox?.firstElementChild;
        if (caption) caption.textContent = t('theory.basis.bernsteinCaption', { k, count: k + 1 });
        bfig.draw((f) => drawBernstein(f, k));
      } else if (bfig) {
        bbox?.remove();
        bfig = null;
        bbox = null;
      }

      readout.replaceChildren();
      const n = String.raw`$N_0^{${k}} … N_{${nFun - 1}}^{${k}}$`;
      const status = nFun > 0 && !(knots[k] < knots[m - k])
        ? t('theory.basis.emptyDomain', { count: nFun, functions: n, first: k, last: m - k })
        : nFun > 0
          ? t('theory.basis.functions', { count: nFun, functions: n, knots: t('theory.basis.knotCount', { count: m + 1 }), domain: domainTex(knots[k], knots[m - k]) })
          : t('theory.basis.tooFewKnots', { k, count: k + 2, has: m + 1 });
      prose(readout, status, 'tp-status').dataset.value = 'functions';
      const tbl = htmlEl('table', { class: 'tp-table', 'data-table': 'continuity' }, undefined, htmlEl('div', { class: 'tp-scroll' }, undefined, readout));
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, tbl));
      [t('theory.basis.colKnot'), 's', t('theory.basis.continuity')].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, tbl);
      for (const c of cont) {
        const r = htmlEl('tr', {}, undefined, tb);
        htmlEl('td', {}, local(exactText(c.knot)), r);
        htmlEl('td', {}, String(c.multiplicity), r);
        htmlEl('td', { 'data-label': c.label }, c.label, r);
      }
      auto = { degree: k, knots: [...knots], functions: Math.max(0, nFun), domain: nFun > 0 ? [knots[k], knots[m - k]] : null, continuity: cont.map((c) => ({ knot: c.knot, multiplicity: c.multiplicity, label: c.label })), selectedKnot: selected, bernstein: bern };
      ctx.save({ k: String(k), knots: knots.map(exactText).join(','), ...(bern ? { bern: '1' } : {}) });
    }
    rebuildHandles();
    redraw();
    return { unmount() {}, figures: () => (bfig ? [fig, bfig] : [fig]), automation: () => auto };
  },
};
