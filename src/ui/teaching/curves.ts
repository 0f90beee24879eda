/** Panel 1: one 4-point polygon read as Ferguson, Bézier, Coons and uniform B-spline (figs. 2.1–2.3), and the
 * straight-segment paradox of figs. 2.12/2.13. */
import { point, t, type MessageKey } from '../../i18n';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { antiCentroid, collinearTriples, fmt, sampleCubic, straightSpans, type CubicKind, type Pt } from './math';
import { block, num, readList, type Panel } from './panel';
import type { LegendEntry, Sketch, SketchOptions } from './sketch';

const KINDS: { kind: CubicKind; name: MessageKey; cls: string; tikz: string }[] = [
  { kind: 'ferguson', name: 'theory.curves.ferguson', cls: 'tp-c0', tikz: 'draw,thick,blue' },
  { kind: 'bezier', name: 'theory.curves.bezier', cls: 'tp-c1', tikz: 'draw,thick,red' },
  { kind: 'coons', name: 'theory.curves.coons', cls: 'tp-c2', tikz: 'draw,thick,green!50!black' },
  { kind: 'bspline', name: 'theory.curves.bspline', cls: 'tp-c3', tikz: 'draw,thick,violet,dashed' },
];

const DEFAULT = [0, 0, 1, 2.5, 3, 2.5, 4, 0];
/** Fig. 2.12: P2, P3, P4 on a line, no straight piece. */
const PARADOX_12 = [0, 0, 1, 2, 2, 1, 3, 1, 4, 1, 5, 2.4, 6, 0.3];
/** Fig. 2.13: P2, P3, P4 not on a line, but P3 … P6 are: span 3 is straight. */
const PARADOX_13 = [0, 0, 1, 2, 2, 2.2, 3, 1, 4, 1, 5, 1, 6, 1];

const toPts = (v: number[]): Pt[] => Array.from({ length: v.length / 2 }, (_, i) => [v[2 * i], v[2 * i + 1]] as Pt);

export const CUBICS_FIGURE: SketchOptions = { world: [-0.6, 4.6, -0.9, 3.3], width: 600, height: 470, get label() { return t('theory.curves.figure'); }, equal: true };
export const PARADOX_FIGURE: SketchOptions = { world: [-0.5, 6.5, -0.6, 3], width: 640, height: 360, get label() { return t('theory.curves.paradoxFigure'); }, equal: true };
/** The legend entry of the control polygon (its text in the language in effect). */
const polygonEntry = (): LegendEntry => ({ cls: 'tp-poly', text: t('theory.curves.polygon'), mark: 'line', sym: 'polygon' });

/** The panel's state from its URL parameters (defaults where absent or malformed). */
export function curvesState(params: URLSearchParams): { pts: Pt[]; pp: Pt[]; on: Set<CubicKind> } {
  let pts = toPts(readList(params, 'pts', DEFAULT, 8).slice(0, 8));
  if (pts.length !== 4) pts = toPts(DEFAULT);
  const pp = toPts(readList(params, 'pp', PARADOX_13, 14).slice(0, 14));
  const on = new Set<CubicKind>((params.get('show') ?? 'ferguson,bezier,coons,bspline').split(',').filter((k): k is CubicKind => KINDS.some((q) => q.kind === k)));
  return { pts, pp, on };
}

/** The four cubics of the polygon pts (those in `on`), their construction, labels; returns each curve's start. */
export function drawCubics(fig: Sketch, pts: readonly Pt[], on: ReadonlySet<CubicKind>): Record<string, Pt> {
  const aux = on.has('coons') || on.has('bspline');
  fig.legend([
    ...KINDS.filter((k) => on.has(k.kind)).map((k): LegendEntry => ({ cls: k.cls, text: t(k.name), mark: 'line', sym: k.kind })),
    ...(on.has('ferguson') ? [{ cls: 'tp-c7', text: t('theory.curves.tangents'), mark: 'arrow', sym: 'tangent' } as const] : []),
    ...(aux ? [{ cls: 'tp-c4', text: t('theory.curves.antiCentroids'), mark: 'dot', sym: 'anti' } as const] : []),
    polygonEntry(),
  ]);
  fig.symbol('polygon', () => fig.path(pts, 'tp-poly', 'draw,dashed'));
  const starts: Record<string, Pt> = {};
  for (const k of KINDS) {
    if (!on.has(k.kind)) continue;
    const s = sampleCubic(k.kind, pts);
    starts[k.kind] = s[0];
    fig.symbol(k.kind, () => fig.path(s, k.cls, k.tikz));
  }
  if (on.has('ferguson'))
    fig.symbol('tangent', () => {
      fig.arrow(pts[0], pts[1], 'tp-c7 tp-vec');
      fig.arrow(pts[2], pts[3], 'tp-c7 tp-vec');
    });
  if (aux) {
    const a = antiCentroid(pts[0], pts[1], pts[2]);
    const e = antiCentroid(pts[1], pts[2], pts[3]);
    fig.path([pts[0], pts[2]], 'tp-aux', 'draw,dotted');
    fig.path([pts[1], pts[3]], 'tp-aux', 'draw,dotted');
    fig.symbol('anti', () => {
      fig.dot(a[0], a[1], 5, 'tp-dot tp-c4-fill');
      fig.dot(e[0], e[1], 5, 'tp-dot tp-c4-fill');
      fig.text(a[0], a[1], '(P_0+4P_1+P_2)/6', 'tp-label tp-small', 8, 16);
      fig.text(e[0], e[1], '(P_1+4P_2+P_3)/6', 'tp-label tp-small', 8, 16);
    });
  }
  pts.forEach((p, i) => fig.symbol(`P${i}`, () => fig.text(p[0], p[1], `P_${i}`)));
  return starts;
}

/** The uniform cubic B-spline over pp span by span, straight spans and collinear triples marked. */
export function drawParadox(fig: Sketch, pp: readonly Pt[]): { spans: number[]; triples: number[] } {
  fig.legend([
    { cls: 'tp-c3', text: t('theory.curves.uniformCubic'), mark: 'line', sym: 'spline' },
    { cls: 'tp-hl', text: t('theory.curves.straightSpan'), mark: 'line', sym: 'straight' },
    { cls: 'tp-c4', text: t('theory.curves.collinearTriple'), mark: 'line', sym: 'triple' },
    polygonEntry(),
  ]);
  fig.symbol('polygon', () => fig.path(pp, 'tp-poly', 'draw,dashed'));
  const spans = straightSpans(pp, 1e-3);
  const triples = collinearTriples(pp, 1e-3);
  for (let j = 0; j + 3 < pp.length; j++) {
    const seg = sampleCubic('coons', pp.slice(j, j + 4), 32);
    if (spans.includes(j)) fig.symbol('straight', () => fig.path(seg, 'tp-hl', 'draw,line width=3pt,orange'));
    fig.symbol('spline', () => fig.path(seg, 'tp-c3', 'draw,thick'));
  }
  fig.symbol('triple', () => { for (const j of triples) fig.path([pp[j], pp[j + 2]], 'tp-c4', 'draw,orange'); });
  pp.forEach((p, i) => fig.text(p[0], p[1], `P_${i}`));
  return { spans, triples };
}

export const curvesPanel: Panel = {
  id: 'curves',
  get title() {
    return t('theory.curves.title');
  },
  mount(root, ctx) {
    const state = curvesState(ctx.params);
    const { pts, on } = state;
    let pp = state.pp;

    const one = block(root, t('theory.curves.heading'));
    const fig = new Figure(one.fig, { ...CUBICS_FIGURE, step: 0.05, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(one.fig, 'ffd-curves', () => fig);
    prose(one.side, t('theory.curves.fourWays'));
    prose(one.side, t('theory.curves.antiCentroid', { wDashed: t('theory.curves.dashed') }));
    const toggles = htmlEl('fieldset', { class: 'tp-toggles' }, undefined, one.side);
    htmlEl('legend', {}, t('theory.curves.show'), toggles);
    for (const k of KINDS) {
      const lab = htmlEl('label', {}, undefined, toggles);
      const cb = htmlEl('input', { type: 'checkbox', 'data-kind': k.kind }, undefined, lab);
      cb.checked = on.has(k.kind);
      cb.addEventListener('change', () => {
        if (cb.checked) on.add(k.kind);
        else on.delete(k.kind);
        redraw();
      });
      lab.append(' ' + t(k.name));
    }
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, one.side);

    const two = block(root, t('theory.curves.paradoxHeading'));
    const fig2 = new Figure(two.fig, { ...PARADOX_FIGURE, step: 0.05, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(two.fig, 'ffd-paradox', () => fig2);
    prose(two.side, t('theory.curves.paradox', { wStraight: t('theory.curves.straight') }));
    const presets = htmlEl('div', { class: 'tp-buttons' }, undefined, two.side);
    const b12 = htmlEl('button', { type: 'button', 'data-preset': '2.12' }, t('theory.curves.preset12'), presets);
    const b13 = htmlEl('button', { type: 'button', 'data-preset': '2.13' }, t('theory.curves.preset13'), presets);
    const readout2 = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, two.side);
    b12.addEventListener('click', () => { pp = toPts(PARADOX_12); redraw(); });
    b13.addEventListener('click', () => { pp = toPts(PARADOX_13); redraw(); });
    linkSymbols(root, () => [fig, fig2]);

    pts.forEach((_, i) => fig.addHandle({ label: `P${i}`, get: () => pts[i], set: (x, y) => (pts[i] = [x, y]) }));
    for (let i = 0; i < 7; i++) fig2.addHandle({ label: `P${i}`, get: () => pp[i], set: (x, y) => (pp[i] = [x, y]) });

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      const starts = fig.draw((f) => drawCubics(f, pts, on));
      const { spans, triples } = fig2.draw((f) => drawParadox(f, pp));

      readout.replaceChildren();
      const dl = htmlEl('dl', {}, undefined, readout);
      const item = (k: string, v: string): void => {
        htmlEl('dt', {}, k, dl);
        htmlEl('dd', {}, v, dl);
      };
      pts.forEach((p, i) => item(`P${i}`, point([fmt(p[0]), fmt(p[1])])));
      for (const k of KINDS) if (starts[k.kind]) item(t('theory.curves.startsAt', { name: t(k.name) }), point([fmt(starts[k.kind][0]), fmt(starts[k.kind][1])]));
      if (on.has('ferguson')) item(t('theory.curves.tangents'), `Q′(0) = P1 − P0 = ${point([fmt(pts[1][0] - pts[0][0]), fmt(pts[1][1] - pts[0][1])])}, Q′(1) = P3 − P2`);
      readout2.replaceChildren();
      const d2 = htmlEl('dl', {}, undefined, readout2);
      htmlEl('dt', {}, t('theory.curves.triples'), d2);
      htmlEl('dd', { 'data-value': 'triples' }, triples.length ? triples.map((j) => `P${j} P${j + 1} P${j + 2}`).join('; ') : t('theory.curves.none'), d2);
      htmlEl('dt', {}, t('theory.curves.spans'), d2);
      htmlEl('dd', { 'data-value': 'spans' }, spans.length ? spans.map((j) => t('theory.curves.span', { j, from: `P${j}`, to: `P${j + 3}` })).join('; ') : t('theory.curves.none'), d2);

      auto = { points: pts.map((p) => [...p]), shown: [...on], starts, paradoxPoints: pp.map((p) => [...p]), straightSpans: spans, collinearTriples: triples };
      ctx.save({ pts: pts.flat().map(num).join(','), pp: pp.flat().map(num).join(','), show: [...on].join(',') });
    }
    redraw();
    return { unmount() {}, figures: () => [fig, fig2], automation: () => auto };
  },
};
