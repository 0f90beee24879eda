/** Panel 3: de Boor's algorithm step by step as repeated knot insertion (fig. 2.10, eqs. 2.25–2.29), curve and surface. */
import { createBSplineCurve, curvePoint, deBoorLevels, insertKnot, type BSplineCurve, type DeBoorScheme } from '../../core';
import { point, t } from '../../i18n';
import { boehmBlock, KNOTS } from './boehm';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { fmt, fmtText, local, type Pt } from './math';
import { block, num, readList, type Panel } from './panel';
import type { LegendEntry, Sketch, SketchOptions } from './sketch';
import { Stepper } from './stepper';

const DEFAULT = [0, 0, 1, 2, 2.5, 2.6, 4, 0.4, 5, 2.2, 6.5, 1];

const LEVEL_CLS = ['tp-c5', 'tp-c1', 'tp-c2', 'tp-c4'];

/** 4×4 bicubic net (Bézier) for the surface part; point (i, j) at NET[j][i]. */
const netPoint = (i: number, j: number): Pt => [i * 1.2 + j * 0.55 + (i === 1 && j === 2 ? 0.5 : 0), j * 0.75 + Math.sin(i * 1.3) * 0.35 + (i === 2 && j === 1 ? -0.4 : 0)];

export const CURVE_FIGURE: SketchOptions = { world: [-0.5, 7, -0.6, 3.2], width: 640, height: 400, get label() { return t('theory.deboor.figure'); }, equal: true };
export const SURFACE_FIGURE: SketchOptions = { world: [-0.3, 5.6, -0.8, 2.8], width: 640, height: 420, get label() { return t('theory.deboor.surfaceFigure'); }, equal: true };

/** The panel's state from its URL parameters: the curve's control points, u, the level shown, and the surface's (u, v). */
export function deboorState(params: URLSearchParams): { pts: Pt[]; u: number; step: number; su: number; v: number } {
  const p = readList(params, 'pts', DEFAULT, 12).slice(0, 12);
  return {
    pts: Array.from({ length: 6 }, (_, i) => [p[2 * i], p[2 * i + 1]] as Pt),
    u: Math.min(3, Math.max(0, Number(params.get('u') ?? 1.4) || 0)),
    step: params.has('step') ? Math.max(0, Number(params.get('step')) | 0) : Infinity,
    v: Math.min(1, Math.max(0, Number(params.get('v') ?? 0.4) || 0)),
    su: Math.min(1, Math.max(0, Number(params.get('su') ?? 0.6) || 0)),
  };
}

/** The 4×4 net of the surface figure, row j = net[j] (Bézier in both directions). */
export function deboorNet(): Pt[][] {
  return Array.from({ length: 4 }, (_, j) => Array.from({ length: 4 }, (_, i) => netPoint(i, j)));
}

/** de Boor's scheme of the cubic through p at t (knots KNOTS unless given). */
function scheme(p: readonly Pt[], t: number, knots: number[] = KNOTS): DeBoorScheme {
  return deBoorLevels(createBSplineCurve({ dim: 2, degree: 3, knots, points: p.flat() }), t);
}

function levelPts(s: DeBoorScheme): Pt[][] {
  return s.levels.map((l) => Array.from({ length: l.length / 2 }, (_, i) => [l[2 * i], l[2 * i + 1]] as Pt));
}

/** The legend of a scheme's levels 1 … h (level 0 is the control points). */
function levelLegend(h: number, upTo: number): LegendEntry[] {
  return Array.from({ length: Math.min(h, upTo) }, (_, r) => ({ cls: LEVEL_CLS[(r + 1) % 4], text: t('theory.deboor.levelLegend', { r: r + 1 }), mark: 'line', sym: `level${r + 1}` }));
}

/**
 * The curve, its control polygon and the levels 0 … upTo of de Boor's scheme at u (all by default), labelled
 * P_i^r. Returns the curve and the scheme.
 */
export function drawDeBoorCurve(fig: Sketch, pts: readonly Pt[], u: number, upTo = Infinity): { curve: BSplineCurve; scheme: DeBoorScheme; levels: Pt[][] } {
  const curve = createBSplineCurve({ dim: 2, degree: 3, knots: KNOTS, points: pts.flat() });
  const sch = scheme(pts, u);
  const L = levelPts(sch);
  fig.legend([
    { cls: 'tp-c0', text: 'C(u)', mark: 'line', sym: 'curve' },
    { cls: 'tp-poly', text: t('theory.deboor.polygon'), mark: 'line', sym: 'P' },
    ...levelLegend(L.length - 1, upTo),
  ]);
  const q = new Float64Array(2);
  const samp: Pt[] = [];
  for (let s = 0; s <= 150; s++) {
    curvePoint(curve, (3 * s) / 150, q);
    samp.push([q[0], q[1]]);
  }
  fig.symbol('P', () => fig.path(pts, 'tp-poly', 'draw,dashed'));
  fig.symbol('curve', () => fig.path(samp, 'tp-c0', 'draw,thick'));
  L.forEach((lv, r) => {
    if (r > upTo) return;
    const last = r === L.length - 1;
    fig.symbol(r === 0 ? 'P' : `level${r} level`, () => {
      if (r > 0 && lv.length > 1) fig.path(lv, LEVEL_CLS[r % 4], 'draw');
      lv.forEach((p) => fig.dot(p[0], p[1], last ? 6 : 4, `tp-dot ${LEVEL_CLS[r % 4]}-fill`));
    });
    if (last) fig.symbol('C', () => fig.dot(lv[0][0], lv[0][1], 7, 'tp-dot tp-c4-fill'));
  });
  pts.forEach((p, i) => fig.symbol('P', () => fig.text(p[0], p[1], `P_${i}`)));
  L.forEach((lv, r) => {
    if (r === 0 || r > upTo) return;
    lv.forEach((p, i) => fig.symbol(`level${r} level`, () => fig.text(p[0], p[1], `P_${sch.first + r + i}^${r}`, 'tp-label tp-small', 6, 14)));
  });
  return { curve, scheme: sch, levels: L };
}

/** The bicubic patch of the net: iso-lines, rows evaluated at u (Q_j), then the column at v (S). */
export function drawDeBoorSurface(fig: Sketch, net: readonly Pt[][], su: number, v: number): { rows: Pt[]; point: Pt } {
  fig.legend([
    { cls: 'tp-poly', text: t('theory.deboor.net'), mark: 'line' },
    { cls: 'tp-c1', text: t('theory.deboor.rowCurves'), mark: 'line', sym: 'row' },
    { cls: 'tp-c4', text: t('theory.deboor.rowPoints'), mark: 'line', sym: 'Q' },
    { cls: 'tp-c2', text: 'S(u,v)', mark: 'dot', sym: 'S' },
  ]);
  const bk = [0, 0, 0, 0, 1, 1, 1, 1];
  for (let j = 0; j < 4; j++) fig.path(net[j], 'tp-poly', 'draw,dashed');
  for (let i = 0; i < 4; i++) fig.path(net.map((r) => r[i]), 'tp-poly', 'draw,dashed');
  const rowsAt = (a: number): Pt[] => net.map((r) => { const l = scheme(r, a, bk).levels; const last = l[l.length - 1]; return [last[0], last[1]] as Pt; });
  const iso = (fix: 'u' | 'v', t: number): Pt[] => {
    const out: Pt[] = [];
    for (let s = 0; s <= 40; s++) {
      const a = fix === 'u' ? t : s / 40, b = fix === 'u' ? s / 40 : t;
      const l = scheme(rowsAt(a), b, bk).levels;
      const last = l[l.length - 1];
      out.push([last[0], last[1]]);
    }
    return out;
  };
  for (let g = 0; g <= 4; g++) {
    fig.path(iso('u', g / 4), 'tp-grid2', 'draw,gray');
    fig.path(iso('v', g / 4), 'tp-grid2', 'draw,gray');
  }
  const Q = rowsAt(su);
  fig.symbol('row', () => fig.path(iso('u', su), 'tp-c1', 'draw,thick,red'));
  fig.symbol('Q', () => {
    fig.path(Q, 'tp-c4', 'draw,orange');
    Q.forEach((p, j) => { fig.dot(p[0], p[1], 5, 'tp-dot tp-c4-fill'); fig.text(p[0], p[1], `Q_${j}`, 'tp-label tp-small', 6, 14); });
  });
  const col = levelPts(scheme(Q, v, bk));
  col.forEach((lv, r) => { if (r > 0 && lv.length > 1) fig.path(lv, LEVEL_CLS[r % 4], 'draw'); });
  const S = col[col.length - 1][0];
  fig.symbol('S', () => { fig.dot(S[0], S[1], 7, 'tp-dot tp-c2-fill'); fig.text(S[0], S[1], 'S(u,v)', 'tp-label', 8, -8); });
  return { rows: Q, point: S };
}

export const deboorPanel: Panel = {
  id: 'deboor',
  get title() {
    return t('theory.deboor.title');
  },
  mount(root, ctx) {
    const state = deboorState(ctx.params);
    const pts = state.pts;
    let { u, v, su } = state;
    const net = deboorNet();
    const levelCount = (): number => scheme(pts, u).levels.length - 1;

    const one = block(root, t('theory.deboor.heading'));
    const fig = new Figure(one.fig, { ...CURVE_FIGURE, step: 0.05, onChange: () => redraw(), presentation: ctx.presentation });
    const stepper = new Stepper(one.fig, {
      label: t('theory.deboor.levels'),
      group: t('theory.deboor.stepGroup'),
      last: levelCount,
      describe: (r) => t(r === 0 ? 'theory.deboor.level0' : r === levelCount() ? 'theory.deboor.levelPoint' : 'theory.deboor.levelR', { r, n: levelCount() }),
      show: () => redraw(),
    }, state.step);
    exportButtons(one.fig, 'ffd-deboor', () => fig);
    prose(one.side, t('theory.deboor.scheme'));
    const c = htmlEl('div', { class: 'tp-controls' }, undefined, one.side);
    const ul = htmlEl('label', {}, 'u = ', c);
    const us = htmlEl('input', { type: 'range', min: 0, max: 3, step: 0.01, 'aria-label': t('theory.deboor.u'), 'data-role': 'u' }, undefined, ul);
    const uo = htmlEl('output', {}, '', ul);
    us.value = String(u);
    us.addEventListener('input', () => { u = Number(us.value); stepper.sync(); redraw(); });
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, one.side);
    pts.forEach((_, i) => fig.addHandle({ label: `P${i}`, get: () => pts[i], set: (x, y) => (pts[i] = [x, y]) }));

    const boehm = boehmBlock(root, ctx, pts);

    const two = block(root, t('theory.deboor.surfaceHeading'));
    const fig2 = new Figure(two.fig, { ...SURFACE_FIGURE, step: 0.05, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(two.fig, 'ffd-deboor-surface', () => fig2);
    prose(two.side, t('theory.deboor.surface'));
    const c2 = htmlEl('div', { class: 'tp-controls' }, undefined, two.side);
    const sul = htmlEl('label', {}, 'u = ', c2);
    const sus = htmlEl('input', { type: 'range', min: 0, max: 1, step: 0.01, 'aria-label': t('theory.deboor.su'), 'data-role': 'su' }, undefined, sul);
    const vl = htmlEl('label', {}, ' v = ', c2);
    const vs = htmlEl('input', { type: 'range', min: 0, max: 1, step: 0.01, 'aria-label': t('theory.deboor.sv'), 'data-role': 'v' }, undefined, vl);
    sus.value = String(su);
    vs.value = String(v);
    sus.addEventListener('input', () => { su = Number(sus.value); redraw(); });
    vs.addEventListener('input', () => { v = Number(vs.value); redraw(); });
    const readout2 = htmlEl('div', { class: 'tp-readout' }, undefined, two.side);
    for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) fig2.addHandle({ label: `P${i},${j}`, get: () => net[j][i], set: (x, y) => (net[j][i] = [x, y]) });
    linkSymbols(root, () => [fig, fig2, boehm.figure]);

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      uo.textContent = fmtText(u, 2);
      const step = stepper.value;
      const { curve, scheme: sch, levels: L } = fig.draw((f) => drawDeBoorCurve(f, pts, u, step));
      readout.replaceChildren();
      htmlEl('p', {}, t('theory.deboor.span', { k: sch.span, next: sch.span + 1, s: sch.multiplicity, last: L.length - 1 }), readout);
      // Knot insertion view: inserting u (p − s) times makes C(u) a control point of the refined curve.
      const h = L.length - 1;
      const C = L[h][0];
      let insertGap = 0;
      if (h > 0) {
        const ins = insertKnot(curve, sch.u, h);
        insertGap = Infinity;
        for (let i = 0; i < ins.points.length; i += 2) insertGap = Math.min(insertGap, Math.hypot(ins.points[i] - C[0], ins.points[i + 1] - C[1]));
      }
      htmlEl('p', { 'data-value': 'insertion' }, h > 0 ? t('theory.deboor.insertion', { h, gap: local(insertGap.toExponential(1)) }) : t('theory.deboor.atKnot'), readout);
      const tbl = htmlEl('table', { class: 'tp-table', 'data-table': 'deboor' }, undefined, htmlEl('div', { class: 'tp-scroll' }, undefined, readout));
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, tbl));
      [t('theory.deboor.colLevel'), t('theory.deboor.colPoints')].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, tbl);
      L.forEach((lv, r) => {
        const tr = htmlEl('tr', { 'data-level': r, ...(r === step ? { class: 'tp-current' } : {}) }, undefined, tb);
        htmlEl('td', {}, String(r), tr);
        htmlEl('td', {}, lv.map((p, i) => `P${sch.first + r + i}^${r} = ${point([fmt(p[0], 4), fmt(p[1], 4)])}`).join('; '), tr);
      });
      boehm.redraw();

      const { rows: Q, point: S } = fig2.draw((f) => drawDeBoorSurface(f, net, su, v));
      readout2.replaceChildren();
      const t2 = htmlEl('table', { class: 'tp-table', 'data-table': 'surface' }, undefined, htmlEl('div', { class: 'tp-scroll' }, undefined, readout2));
      const h2 = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, t2));
      [t('theory.deboor.colStep'), t('theory.deboor.colResult')].forEach((h) => htmlEl('th', {}, h, h2));
      const b2 = htmlEl('tbody', {}, undefined, t2);
      Q.forEach((p, j) => { const tr = htmlEl('tr', {}, undefined, b2); htmlEl('td', {}, t('theory.deboor.rowAt', { j, u: fmtText(su, 2) }), tr); htmlEl('td', {}, `Q${j} = ${point([fmt(p[0], 4), fmt(p[1], 4)])}`, tr); });
      const tr = htmlEl('tr', {}, undefined, b2);
      htmlEl('td', {}, t('theory.deboor.columnAt', { v: fmtText(v, 2) }), tr);
      htmlEl('td', { 'data-value': 'surface-point' }, `S = ${point([fmt(S[0], 4), fmt(S[1], 4)])}`, tr);

      auto = {
        u, span: sch.span, multiplicity: sch.multiplicity, first: sch.first,
        levels: L.map((lv) => lv.map((p) => [p[0], p[1]])),
        point: L[L.length - 1][0],
        step,
        insertionGap: insertGap,
        surface: { u: su, v, rows: Q.map((p) => [...p]), point: [...S] },
      };
      ctx.save({ u: num(u), su: num(su), v: num(v), pts: pts.flat().map(num).join(','), ...(step < h ? { step: String(step) } : {}), ...boehm.params() });
    }
    redraw();
    return {
      unmount() { stepper.pause(); boehm.stop(); },
      figures: () => [fig, boehm.figure, fig2],
      automation: () => ({ ...auto, playing: stepper.playing, boehm: boehm.automation() }),
    };
  },
};
