/** Panel 1: one 4-point polygon read as Ferguson, Bézier, Coons and uniform B-spline (figs. 2.1–2.3), and the
 * straight-segment paradox of figs. 2.12/2.13. */
import { exportButtons, Figure, htmlEl } from './figure';
import { antiCentroid, collinearTriples, fmt, sampleCubic, straightSpans, type CubicKind, type Pt } from './math';
import { num, readList, type Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';

const KINDS: { kind: CubicKind; name: string; cls: string; tikz: string }[] = [
  { kind: 'ferguson', name: 'Ferguson', cls: 'tp-c0', tikz: 'draw,thick,blue' },
  { kind: 'bezier', name: 'Bézier', cls: 'tp-c1', tikz: 'draw,thick,red' },
  { kind: 'coons', name: 'Coons', cls: 'tp-c2', tikz: 'draw,thick,green!50!black' },
  { kind: 'bspline', name: 'uniform B-spline', cls: 'tp-c3', tikz: 'draw,thick,violet,dashed' },
];

const DEFAULT = [0, 0, 1, 2.5, 3, 2.5, 4, 0];
/** Fig. 2.12: P2, P3, P4 on a line, no straight piece. */
const PARADOX_12 = [0, 0, 1, 2, 2, 1, 3, 1, 4, 1, 5, 2.4, 6, 0.3];
/** Fig. 2.13: P2, P3, P4 not on a line, but P3 … P6 are: span 3 is straight. */
const PARADOX_13 = [0, 0, 1, 2, 2, 2.2, 3, 1, 4, 1, 5, 1, 6, 1];

const toPts = (v: number[]): Pt[] => Array.from({ length: v.length / 2 }, (_, i) => [v[2 * i], v[2 * i + 1]] as Pt);

export const CUBICS_FIGURE: SketchOptions = { world: [-0.6, 4.6, -0.9, 3.3], width: 560, height: 420, label: 'Four cubics of one control polygon' };
export const PARADOX_FIGURE: SketchOptions = { world: [-0.5, 6.5, -0.6, 3], width: 560, height: 300, label: 'Straight-segment paradox' };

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
  fig.path(pts, 'tp-poly', 'draw,dashed');
  const starts: Record<string, Pt> = {};
  for (const k of KINDS) {
    if (!on.has(k.kind)) continue;
    const s = sampleCubic(k.kind, pts);
    starts[k.kind] = s[0];
    fig.path(s, k.cls, k.tikz);
  }
  if (on.has('ferguson')) {
    fig.arrow(pts[0], pts[1], 'tp-c0 tp-vec');
    fig.arrow(pts[2], pts[3], 'tp-c0 tp-vec');
  }
  if (on.has('coons') || on.has('bspline')) {
    const a = antiCentroid(pts[0], pts[1], pts[2]);
    const e = antiCentroid(pts[1], pts[2], pts[3]);
    fig.path([pts[0], pts[2]], 'tp-aux', 'draw,dotted');
    fig.path([pts[1], pts[3]], 'tp-aux', 'draw,dotted');
    fig.dot(a[0], a[1], 5, 'tp-dot tp-c2-fill');
    fig.dot(e[0], e[1], 5, 'tp-dot tp-c2-fill');
    fig.text(a[0], a[1], '(P0+4P1+P2)/6', 'tp-label tp-small', 8, 16);
    fig.text(e[0], e[1], '(P1+4P2+P3)/6', 'tp-label tp-small', 8, 16);
  }
  pts.forEach((p, i) => fig.text(p[0], p[1], `P${i}`));
  return starts;
}

/** The uniform cubic B-spline over pp span by span, straight spans and collinear triples marked. */
export function drawParadox(fig: Sketch, pp: readonly Pt[]): { spans: number[]; triples: number[] } {
  fig.path(pp, 'tp-poly', 'draw,dashed');
  const spans = straightSpans(pp, 1e-3);
  const triples = collinearTriples(pp, 1e-3);
  for (let j = 0; j + 3 < pp.length; j++) {
    const seg = sampleCubic('coons', pp.slice(j, j + 4), 32);
    if (spans.includes(j)) fig.path(seg, 'tp-hl', 'draw,line width=3pt,orange');
    fig.path(seg, 'tp-c3', 'draw,thick');
  }
  for (const j of triples) fig.path([pp[j], pp[j + 2]], 'tp-c4', 'draw,orange');
  pp.forEach((p, i) => fig.text(p[0], p[1], `P${i}`));
  return { spans, triples };
}

export const curvesPanel: Panel = {
  id: 'curves',
  title: 'Curves',
  mount(root, ctx) {
    const state = curvesState(ctx.params);
    const { pts, on } = state;
    let pp = state.pp;

    htmlEl('h2', {}, 'One polygon, four curves', root);
    htmlEl('p', { class: 'tp-note' }, 'The same four points P0…P3 read as a Ferguson cubic (P0, P2 end points; P0→P1, P2→P3 tangent vectors), a Bézier cubic (control polygon, the curve interpolates P0 and P3), a Coons cubic and a uniform cubic B-spline (the curve starts at the anti-centroid (P0+4P1+P2)/6 and ends at (P1+4P2+P3)/6). With four points and uniform knots the B-spline has a single span and is the Coons cubic (dashed over it).', root);
    const toggles = htmlEl('fieldset', { class: 'tp-toggles' }, undefined, root);
    htmlEl('legend', {}, 'Show', toggles);
    for (const k of KINDS) {
      const lab = htmlEl('label', { class: k.cls + '-key' }, undefined, toggles);
      const cb = htmlEl('input', { type: 'checkbox', 'data-kind': k.kind }, undefined, lab);
      cb.checked = on.has(k.kind);
      cb.addEventListener('change', () => {
        if (cb.checked) on.add(k.kind);
        else on.delete(k.kind);
        redraw();
      });
      lab.append(' ' + k.name);
    }
    const row = htmlEl('div', { class: 'tp-row' }, undefined, root);
    const left = htmlEl('div', {}, undefined, row);
    const fig = new Figure(left, { ...CUBICS_FIGURE, step: 0.05, onChange: () => redraw() });
    exportButtons(left, 'ffd-curves', () => fig);
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, row);

    htmlEl('h2', {}, 'The straight-segment paradox (figs. 2.12, 2.13)', root);
    htmlEl('p', { class: 'tp-note' }, 'A uniform cubic B-spline on seven points. Span j is the image of P_j…P_(j+3): it is straight exactly when those FOUR points are collinear. Three collinear points (fig. 2.12) give no straight piece; in fig. 2.13 P2, P3, P4 are not on a line, yet the curve is straight between the anti-centroids of P3…P6.', root);
    const presets = htmlEl('div', { class: 'tp-buttons' }, undefined, root);
    const b12 = htmlEl('button', { type: 'button', 'data-preset': '2.12' }, 'Fig. 2.12: P2, P3, P4 collinear', presets);
    const b13 = htmlEl('button', { type: 'button', 'data-preset': '2.13' }, 'Fig. 2.13: straight span, P2 P3 P4 not collinear', presets);
    const row2 = htmlEl('div', { class: 'tp-row' }, undefined, root);
    const left2 = htmlEl('div', {}, undefined, row2);
    const fig2 = new Figure(left2, { ...PARADOX_FIGURE, step: 0.05, onChange: () => redraw() });
    exportButtons(left2, 'ffd-paradox', () => fig2);
    const readout2 = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, row2);
    b12.addEventListener('click', () => { pp = toPts(PARADOX_12); redraw(); });
    b13.addEventListener('click', () => { pp = toPts(PARADOX_13); redraw(); });

    pts.forEach((_, i) => fig.addHandle({ label: `P${i}`, get: () => pts[i], set: (x, y) => (pts[i] = [x, y]) }));
    for (let i = 0; i < 7; i++) fig2.addHandle({ label: `P${i}`, get: () => pp[i], set: (x, y) => (pp[i] = [x, y]) });

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      ctx.presentation();
      const starts = fig.draw((f) => drawCubics(f, pts, on));
      const { spans, triples } = fig2.draw((f) => drawParadox(f, pp));

      readout.replaceChildren();
      const dl = htmlEl('dl', {}, undefined, readout);
      const item = (k: string, v: string): void => {
        htmlEl('dt', {}, k, dl);
        htmlEl('dd', {}, v, dl);
      };
      pts.forEach((p, i) => item(`P${i}`, `(${fmt(p[0])}, ${fmt(p[1])})`));
      for (const k of KINDS) if (starts[k.kind]) item(`${k.name} starts at`, `(${fmt(starts[k.kind][0])}, ${fmt(starts[k.kind][1])})`);
      if (on.has('ferguson')) item('Ferguson tangents', `Q′(0) = P1 − P0 = (${fmt(pts[1][0] - pts[0][0])}, ${fmt(pts[1][1] - pts[0][1])}), Q′(1) = P3 − P2`);
      readout2.replaceChildren();
      const d2 = htmlEl('dl', {}, undefined, readout2);
      htmlEl('dt', {}, 'collinear triples', d2);
      htmlEl('dd', { 'data-value': 'triples' }, triples.length ? triples.map((j) => `P${j} P${j + 1} P${j + 2}`).join('; ') : 'none', d2);
      htmlEl('dt', {}, 'straight spans', d2);
      htmlEl('dd', { 'data-value': 'spans' }, spans.length ? spans.map((j) => `span ${j} (P${j}…P${j + 3})`).join('; ') : 'none', d2);

      auto = { points: pts.map((p) => [...p]), shown: [...on], starts, paradoxPoints: pp.map((p) => [...p]), straightSpans: spans, collinearTriples: triples };
      ctx.save({ pts: pts.flat().map(num).join(','), pp: pp.flat().map(num).join(','), show: [...on].join(',') });
    }
    redraw();
    return { unmount() {}, automation: () => auto };
  },
};
