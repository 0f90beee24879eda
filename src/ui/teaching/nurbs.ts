/** Panel 4: NURBS weights (thesis Def. 7) and the exact quarter circle. */
import { createBSplineCurve, curvePoint } from '../../core';
import { point, t as msg } from '../../i18n';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { fmt, fmtText, listSeparator, local, nurbsQuadratic, radiusError, type Pt } from './math';
import { block, num, readList, type Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';

const QUARTER: Pt[] = [[1, 0], [1, 1], [0, 1]];
const QW = [1, Math.SQRT1_2, 1];

export const NURBS_FIGURE: SketchOptions = { world: [-0.3, 1.5, -0.3, 1.4], width: 560, height: 520, get label() { return msg('theory.nurbs.figure'); }, equal: true };

/** The panel's state from its URL parameters: three control points, their weights, the marked parameter t. */
export function nurbsState(params: URLSearchParams): { pts: Pt[]; w: number[]; t: number } {
  const pv = readList(params, 'pts', QUARTER.flat(), 6).slice(0, 6);
  return {
    pts: [0, 1, 2].map((i) => [pv[2 * i], pv[2 * i + 1]] as Pt),
    w: readList(params, 'w', QW, 3).slice(0, 3),
    t: Math.min(1, Math.max(0, Number(params.get('at') ?? 0.5) || 0)),
  };
}

/** The quadratic NURBS curve of pts and w, the unit circle for comparison, C(t) marked. Returns C(t). */
export function drawNurbs(fig: Sketch, pts: readonly Pt[], w: readonly number[], t: number): Pt {
  const curve = createBSplineCurve({ dim: 2, degree: 2, points: pts.flat(), weights: w });
  const q = new Float64Array(2);
  const samp: Pt[] = [];
  for (let s = 0; s <= 100; s++) { curvePoint(curve, s / 100, q); samp.push([q[0], q[1]]); }
  curvePoint(curve, t, q);
  const at: Pt = [q[0], q[1]];
  fig.legend([
    { cls: 'tp-c0', text: 'C(t)', mark: 'line', sym: 'curve' },
    { cls: 'tp-grid2', text: msg('theory.nurbs.circle'), mark: 'line', sym: 'circle' },
    { cls: 'tp-poly', text: msg('theory.deboor.polygon'), mark: 'line', sym: 'P' },
    { cls: 'tp-c1', text: `C(${fmtText(t, 2)})`, mark: 'dot', sym: 'at' },
  ]);
  fig.path([[-0.3, 0], [1.5, 0]], 'tp-axis');
  fig.path([[0, -0.3], [0, 1.4]], 'tp-axis');
  const circle: Pt[] = Array.from({ length: 91 }, (_, i) => [Math.cos((i * Math.PI) / 180), Math.sin((i * Math.PI) / 180)]);
  fig.symbol('circle', () => fig.path(circle, 'tp-grid2', 'draw,gray'));
  fig.symbol('P', () => fig.path(pts, 'tp-poly', 'draw,dashed'));
  fig.symbol('curve', () => fig.path(samp, 'tp-c0', 'draw,thick'));
  fig.symbol('at', () => { fig.dot(at[0], at[1], 6, 'tp-dot tp-c1-fill'); fig.text(at[0], at[1], `C(${fmtText(t, 2)})`, 'tp-label', 8, 14); });
  const sep = listSeparator();
  pts.forEach((p, i) => fig.symbol('w P', () => fig.text(p[0], p[1], `P_${i}${sep}w_${i} = ${fmtText(w[i], 3)}`)));
  return at;
}

export const nurbsPanel: Panel = {
  id: 'nurbs',
  get title() {
    return msg('theory.nurbs.title');
  },
  mount(root, ctx) {
    const state = nurbsState(ctx.params);
    const { pts, w } = state;
    let t = state.t;

    const main = block(root, msg('theory.nurbs.heading'));
    const fig = new Figure(main.fig, { ...NURBS_FIGURE, step: 0.01, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(main.fig, 'ffd-nurbs', () => fig);
    prose(main.side, msg('theory.nurbs.weights'));
    const bar = htmlEl('div', { class: 'tp-buttons' }, undefined, main.side);
    const qb = htmlEl('button', { type: 'button', 'data-preset': 'quarter' }, msg('theory.nurbs.quarter'), bar);
    const ub = htmlEl('button', { type: 'button', 'data-preset': 'unit' }, msg('theory.nurbs.unit'), bar);
    const controls = htmlEl('div', { class: 'tp-controls' }, undefined, main.side);
    const sliders = w.map((_, i) => {
      const l = htmlEl('label', {}, `w${i} `, controls);
      const s = htmlEl('input', { type: 'range', min: 0.05, max: 4, step: 0.001, 'aria-label': msg('theory.nurbs.weight', { i }), 'data-role': `w${i}` }, undefined, l);
      const o = htmlEl('output', {}, '', l);
      s.addEventListener('input', () => { w[i] = Number(s.value); redraw(); });
      return { s, o };
    });
    const tl = htmlEl('label', {}, ' t ', controls);
    const ts = htmlEl('input', { type: 'range', min: 0, max: 1, step: 0.01, 'aria-label': msg('theory.nurbs.t'), 'data-role': 't' }, undefined, tl);
    ts.value = String(t);
    ts.addEventListener('input', () => { t = Number(ts.value); redraw(); });
    qb.addEventListener('click', () => { QUARTER.forEach((p, i) => (pts[i] = [...p] as Pt)); QW.forEach((x, i) => (w[i] = x)); t = 0.5; ts.value = '0.5'; redraw(); });
    ub.addEventListener('click', () => { w.fill(1); redraw(); });

    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, main.side);
    linkSymbols(root, () => [fig]);
    pts.forEach((_, i) => fig.addHandle({ label: `P${i}`, get: () => pts[i], set: (x, y) => (pts[i] = [x, y]) }));

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      sliders.forEach(({ s, o }, i) => { s.value = String(w[i]); o.textContent = fmtText(w[i], 4); });
      const at = fig.draw((f) => drawNurbs(f, pts, w, t));
      const half = nurbsQuadratic(pts, w, 0.5);
      const err = radiusError(pts, w, 2);
      readout.replaceChildren();
      const dl = htmlEl('dl', {}, undefined, readout);
      const item = (k: string, v: string, key: string): void => { htmlEl('dt', {}, k, dl); htmlEl('dd', { 'data-value': key }, v, dl); };
      item(`C(${fmtText(0.5)})`, point([half[0].toFixed(6), half[1].toFixed(6)]), 'half');
      item('√2/2', local(Math.SQRT1_2.toFixed(6)), 'sqrt');
      // C(t) at the marker, unless it is C(0.5) of the row above.
      if (t !== 0.5) item(`C(${fmtText(t, 2)})`, point([at[0].toFixed(6), at[1].toFixed(6)]), 'at');
      item(msg('theory.nurbs.radius'), local(err.toExponential(2)), 'radius-error');
      item(msg('theory.nurbs.isCircle'), msg(err < 1e-12 ? 'theory.nurbs.yes' : 'theory.nurbs.no'), 'circle');
      auto = { points: pts.map((p) => [...p]), weights: [...w], quarterCircleAtHalf: half, at: t, pointAt: at, radiusError: err };
      ctx.save({ pts: pts.flat().map(num).join(','), w: w.map((x) => String(+x.toFixed(6))).join(','), at: num(t) });
    }
    redraw();
    return { unmount() {}, figures: () => [fig], automation: () => auto };
  },
};
