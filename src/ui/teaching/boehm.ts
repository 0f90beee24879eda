/**
 * The de Boor panel's knot-insertion block: Boehm's algorithm step by step (thesis eqs. 2.25–2.29; The NURBS
 * Book A5.1). Step j shows the control polygon after inserting ū j times: each insertion cuts the corners of the
 * polygon before it, the curve stays the same, and after p − s insertions C(ū) is a control point.
 */
import { createBSplineCurve, curvePoint, insertKnot, knotMultiplicity, type BSplineCurve } from '../../core';
import { point, t } from '../../i18n';
import { exportButtons, Figure, htmlEl } from './figure';
import { prose } from './formula';
import { exactText, fmt, fmtText, listSeparator, local, type Pt } from './math';
import { block, num, type PanelContext } from './panel';
import type { Sketch, SketchOptions } from './sketch';
import { Stepper } from './stepper';

const P = 3;
/** The knot vector of the de Boor panel's cubic (and of the curve this block inserts into). */
export const KNOTS = [0, 0, 0, 0, 1, 2, 3, 3, 3, 3];
export const BOEHM_FIGURE: SketchOptions = { world: [-0.5, 7, -0.6, 3.2], width: 640, height: 400, get label() { return t('theory.boehm.figure'); }, equal: true };

/** One insertion of ū into a curve: the knots before it, the indices of the new points and their α_i. */
export interface Insertion {
  readonly knots: number[];
  readonly first: number;
  readonly alphas: number[];
}

/** The cubic of `pts` (knots KNOTS) after 0, 1, … p − s insertions of ū, s the multiplicity of ū in KNOTS. */
export function boehmCurves(pts: readonly Pt[], ubar: number): BSplineCurve[] {
  const c0 = createBSplineCurve({ dim: 2, degree: P, knots: KNOTS, points: pts.flat() });
  const out = [c0];
  for (let j = 1; j <= P - knotMultiplicity(KNOTS, ubar); j++) out.push(insertKnot(c0, ubar, j));
  return out;
}

/**
 * The insertion of ū into `curve` (Boehm): span k (t_k ≤ ū < t_(k+1)), multiplicity s of ū, and
 * α_i = (ū − t_i)/(t_(i+p) − t_i) for the new points Q_i, i = k − p + 1 … k − s.
 */
export function insertion(curve: BSplineCurve, ubar: number): Insertion {
  const T = Array.from(curve.knots);
  let k = P;
  while (T[k + 1] <= ubar) k++;
  const s = knotMultiplicity(T, ubar);
  const alphas: number[] = [];
  for (let i = k - P + 1; i <= k - s; i++) alphas.push((ubar - T[i]) / (T[i + P] - T[i]));
  return { knots: T, first: k - P + 1, alphas };
}

const pointsOf = (c: BSplineCurve): Pt[] => Array.from({ length: c.points.length / 2 }, (_, i) => [c.points[2 * i], c.points[2 * i + 1]] as Pt);

/** Step `step` of inserting ū: the curve, the original polygon, the polygon before and after this insertion, C(ū). */
export function drawBoehm(fig: Sketch, pts: readonly Pt[], ubar: number, step: number): { curve: BSplineCurve; last: Insertion | null } {
  const curves = boehmCurves(pts, ubar);
  const j = Math.min(step, curves.length - 1);
  fig.legend([
    { cls: 'tp-c0', text: t('theory.boehm.unchanged'), mark: 'line', sym: 'curve' },
    { cls: 'tp-poly', text: t('theory.deboor.polygon'), mark: 'line', sym: 'P' },
    ...(j > 0 ? [{ cls: 'tp-c1', text: t('theory.boehm.before'), mark: 'line' } as const, { cls: 'tp-c2', text: t('theory.boehm.after', { count: j }), mark: 'line', sym: 'Q' } as const] : []),
    { cls: 'tp-c4', text: 'C(ū)', mark: 'dot', sym: 'C' },
  ]);
  const q = new Float64Array(2);
  const samp: Pt[] = [];
  for (let s = 0; s <= 150; s++) {
    curvePoint(curves[0], (3 * s) / 150, q);
    samp.push([q[0], q[1]]);
  }
  fig.symbol('P', () => fig.path(pts, 'tp-poly', 'draw,dashed'));
  fig.symbol('curve', () => fig.path(samp, 'tp-c0', 'draw,thick'));
  const last = j > 0 ? insertion(curves[j - 1], ubar) : null;
  if (last) {
    fig.path(pointsOf(curves[j - 1]), 'tp-c1 tp-faint', 'draw,red');
    const now = pointsOf(curves[j]);
    fig.symbol('Q', () => {
      fig.path(now, 'tp-c2', 'draw,thick');
      now.forEach((p, i) => {
        const isNew = i >= last.first && i < last.first + last.alphas.length;
        fig.dot(p[0], p[1], isNew ? 5 : 3, 'tp-dot tp-c2-fill');
        if (isNew) fig.text(p[0], p[1], `Q_${i}`, 'tp-label tp-small', 6, 14);
      });
    });
  }
  curvePoint(curves[0], ubar, q);
  fig.symbol('C', () => { fig.dot(q[0], q[1], 6, 'tp-dot tp-c4-fill'); fig.text(q[0], q[1], 'C(ū)', 'tp-label', 8, -8); });
  return { curve: curves[j], last };
}

/** The block in the de Boor panel: figure, ū slider, step-through, the knot vector and the α_i of the step. */
export function boehmBlock(root: HTMLElement, ctx: PanelContext, pts: Pt[]): { figure: Figure; redraw(): void; automation(): Record<string, unknown>; params(): Record<string, string>; stop(): void } {
  let ubar = Math.min(2.95, Math.max(0.05, Number(ctx.params.get('bu') ?? 1.4) || 1.4));
  const steps = (): number => P - knotMultiplicity(KNOTS, ubar);
  const b = block(root, t('theory.boehm.heading'));
  const figure = new Figure(b.fig, { ...BOEHM_FIGURE, presentation: ctx.presentation });
  const stepper = new Stepper(b.fig, {
    label: t('theory.boehm.insertions'),
    group: t('theory.boehm.stepGroup'),
    role: 'boehm-',
    last: steps,
    describe: (j) => t(j === 0 ? 'theory.boehm.step0' : j === steps() ? 'theory.boehm.stepLast' : 'theory.boehm.step', { count: j, n: steps(), u: fmtText(ubar, 2) }),
    show: () => redraw(),
  }, Math.max(0, Number(ctx.params.get('bs') ?? 1) | 0));
  exportButtons(b.fig, 'ffd-boehm', () => figure);
  prose(b.side, t('theory.boehm.insert'));
  const c = htmlEl('div', { class: 'tp-controls' }, undefined, b.side);
  const ul = htmlEl('label', {}, 'ū = ', c);
  const us = htmlEl('input', { type: 'range', min: 0.05, max: 2.95, step: 0.05, 'aria-label': t('theory.boehm.u'), 'data-role': 'boehm-u' }, undefined, ul);
  const uo = htmlEl('output', {}, '', ul);
  us.value = String(ubar);
  us.addEventListener('input', () => { ubar = Number(us.value); stepper.sync(); redraw(); ctx.save({ ...params() }); });
  const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, b.side);

  let auto: Record<string, unknown> = {};
  function params(): Record<string, string> {
    return { bu: num(ubar), bs: String(stepper.value) };
  }
  function redraw(): void {
    uo.textContent = fmtText(ubar, 2);
    const { curve, last } = figure.draw((f) => drawBoehm(f, pts, ubar, stepper.value));
    const c0 = boehmCurves(pts, ubar)[0];
    let gap = 0;
    const a = new Float64Array(2), z = new Float64Array(2);
    for (let s = 0; s <= 60; s++) {
      curvePoint(c0, (3 * s) / 60, a);
      curvePoint(curve, (3 * s) / 60, z);
      gap = Math.max(gap, Math.hypot(a[0] - z[0], a[1] - z[1]));
    }
    readout.replaceChildren();
    const kv = htmlEl('p', { 'data-value': 'boehm-knots' }, 't = (', readout);
    const before = knotMultiplicity(KNOTS, ubar);
    let seen = 0;
    const sep = listSeparator();
    Array.from(curve.knots).forEach((knot, i) => {
      if (i) kv.append(sep);
      if (knot === ubar && seen++ >= before) htmlEl('strong', {}, local(exactText(knot)), kv);
      else kv.append(local(exactText(knot)));
    });
    kv.append(')');
    if (last) {
      const tbl = htmlEl('table', { class: 'tp-table', 'data-table': 'boehm' }, undefined, htmlEl('div', { class: 'tp-scroll' }, undefined, readout));
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, tbl));
      [t('theory.boehm.colNew'), 'α_i', 'Q_i'].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, tbl);
      last.alphas.forEach((al, k) => {
        const i = last.first + k;
        const tr = htmlEl('tr', {}, undefined, tb);
        htmlEl('td', {}, `Q${i}`, tr);
        htmlEl('td', { class: 'tp-num' }, fmtText(al, 4), tr);
        htmlEl('td', {}, point([fmt(curve.points[2 * i], 4), fmt(curve.points[2 * i + 1], 4)]), tr);
      });
    }
    htmlEl('p', { 'data-value': 'boehm-gap' }, t('theory.boehm.gap', { gap: local(gap.toExponential(1)) }), readout);
    auto = { u: ubar, step: stepper.value, steps: steps(), knots: Array.from(curve.knots), points: pointsOf(curve), alphas: last?.alphas ?? [], gap };
  }
  return { figure, redraw, automation: () => ({ ...auto, playing: stepper.playing }), params, stop: () => stepper.pause() };
}
