/** Panel 6: one-to-one deformations — Theorem 17's 0.48 bound (sufficient) against the Jacobian (where a fold
 * really appears). */
import { controlIndex, createLattice, deformedControlPoints, displacementBound, evaluateGrid, jacobianAt, LEE_2D_BOUND, sampleJacobian, type Lattice } from '../../core';
import { t } from '../../i18n';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { fmt, fmtText, listSeparator, local, texNumber, type Pt } from './math';
import { block, readList, type Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';

const SIZE = 6;
const SAMPLES = 41;

/** The panel's lattice: uniform cubic SIZE×SIZE, with the displacements of the URL (control index, ΔP in spacings). */
export function oneToOneLattice(params: URLSearchParams): { lat: Lattice; H: number } {
  const lat: Lattice = createLattice({ size: [SIZE, SIZE], degree: 3, knots: 'uniform' });
  // Lattice spacing (the grid placement is affine, so one step along u gives it).
  const H = Math.abs(lat.base[controlIndex(lat, 1, 0) * 2] - lat.base[0]) || 1;
  const saved = readList(params, 'd', [], 3);
  for (let k = 0; k + 3 <= saved.length; k += 3) {
    const idx = saved[k] | 0;
    if (idx >= 0 && idx < SIZE * SIZE) { lat.displacements[2 * idx] = saved[k + 1] * H; lat.displacements[2 * idx + 1] = saved[k + 2] * H; }
  }
  return { lat, H };
}

/** The figure's world: the undeformed lattice with one spacing H around. */
export function oneToOneFigure(lat: Lattice, H: number): SketchOptions {
  const xs = lat.base.filter((_, k) => k % 2 === 0), ys = lat.base.filter((_, k) => k % 2 === 1);
  return { world: [Math.min(...xs) - H, Math.max(...xs) + H, Math.min(...ys) - H, Math.max(...ys) + H], width: 560, height: 540, label: t('theory.onetoone.figure'), equal: true };
}

/** The deformed surface's cells coloured by det J (folds red, on top), its grid, the control net, the 0.48 h boxes. */
export function drawOneToOne(fig: Sketch, lat: Lattice, H: number): void {
  fig.legend([
    { cls: 'tp-jac', text: t('theory.onetoone.jac'), mark: 'fill', sym: 'jac' },
    { cls: 'tp-fold', text: t('theory.onetoone.foldKey'), mark: 'fill', sym: 'fold' },
    { cls: 'tp-boundbox', text: t('theory.onetoone.box', { bound: LEE_2D_BOUND }), mark: 'line', sym: 'bound' },
    { cls: 'tp-poly', text: t('theory.onetoone.net'), mark: 'line', sym: 'P' },
  ]);
  const pos = evaluateGrid(lat, [SAMPLES, SAMPLES]);
  const P = (i: number, j: number): Pt => [pos[2 * (i * SAMPLES + j)], pos[2 * (i * SAMPLES + j) + 1]];
  const dets: number[] = [];
  let scale = 0;
  for (let i = 0; i < SAMPLES - 1; i++)
    for (let j = 0; j < SAMPLES - 1; j++) {
      const d = jacobianAt(lat, [(i + 0.5) / (SAMPLES - 1), (j + 0.5) / (SAMPLES - 1)]).det;
      dets.push(d);
      scale = Math.max(scale, Math.abs(d));
    }
  for (const pass of [0, 1])
    for (let i = 0; i < SAMPLES - 1; i++)
      for (let j = 0; j < SAMPLES - 1; j++) {
        const d = dets[i * (SAMPLES - 1) + j];
        if ((d <= 0) !== (pass === 1)) continue; // folded cells last, on top
        const quad = [P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)];
        const opacity = d > 0 ? 0.1 + 0.5 * (1 - Math.min(1, d / scale)) : undefined;
        fig.symbol(d <= 0 ? 'fold' : 'jac', () => fig.path(quad, d <= 0 ? 'tp-fold' : 'tp-jac', 'fill', true, opacity));
      }
  for (let g = 0; g < SAMPLES; g += 5) {
    fig.path(Array.from({ length: SAMPLES }, (_, j) => P(g, j)), 'tp-grid2', 'draw,gray');
    fig.path(Array.from({ length: SAMPLES }, (_, i) => P(i, g)), 'tp-grid2', 'draw,gray');
  }
  const dp = deformedControlPoints(lat);
  for (let i = 0; i < SIZE; i++) fig.symbol('P', () => {
    fig.path(Array.from({ length: SIZE }, (_, j) => [dp[2 * (i * SIZE + j)], dp[2 * (i * SIZE + j) + 1]] as Pt), 'tp-poly', 'draw,dashed');
    fig.path(Array.from({ length: SIZE }, (_, j) => [dp[2 * (j * SIZE + i)], dp[2 * (j * SIZE + i) + 1]] as Pt), 'tp-poly', 'draw,dashed');
  });
  // The 0.48 h box around each moved point's rest position.
  for (let k = 0; k < SIZE * SIZE; k++)
    if (lat.displacements[2 * k] || lat.displacements[2 * k + 1]) {
      const x = lat.base[2 * k], y = lat.base[2 * k + 1], b = LEE_2D_BOUND * H;
      fig.symbol('bound', () => fig.path([[x - b, y - b], [x + b, y - b], [x + b, y + b], [x - b, y + b]], 'tp-boundbox', 'draw,dotted', true));
    }
}

export const oneToOnePanel: Panel = {
  id: 'onetoone',
  get title() {
    return t('theory.onetoone.title');
  },
  mount(root, ctx) {
    const { lat, H } = oneToOneLattice(ctx.params);

    const main = block(root, t('theory.onetoone.heading'));
    const fig = new Figure(main.fig, { ...oneToOneFigure(lat, H), step: H / 20, onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(main.fig, 'ffd-onetoone', () => fig);
    prose(main.side, t('theory.onetoone.bound', { size: SIZE, h: texNumber(fmt(H, 3)), limit: texNumber(String(LEE_2D_BOUND)), wFold: t('theory.onetoone.foldWord') }));
    const bar = htmlEl('div', { class: 'tp-buttons' }, undefined, main.side);
    const mk = (label: string, data: string, f: () => void): void => { const b = htmlEl('button', { type: 'button', 'data-preset': data }, label, bar); b.addEventListener('click', () => { f(); redraw(); }); };
    const set = (i: number, j: number, dx: number, dy: number): void => { const o = controlIndex(lat, i, j) * 2; lat.displacements[o] = dx * H; lat.displacements[o + 1] = dy * H; };
    mk(t('theory.onetoone.reset'), 'reset', () => lat.displacements.fill(0));
    mk(t('theory.onetoone.within'), 'within', () => { lat.displacements.fill(0); set(2, 2, 0.45, 0.45); });
    mk(t('theory.onetoone.flagged'), 'flagged', () => { lat.displacements.fill(0); set(2, 2, 1.0, 0); });
    mk(t('theory.onetoone.fold'), 'fold', () => { lat.displacements.fill(0); set(2, 2, 2.2, 0); set(3, 2, -1.2, 0); });

    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, main.side);
    linkSymbols(root, () => [fig]);
    for (let i = 0; i < SIZE; i++)
      for (let j = 0; j < SIZE; j++) {
        const o = controlIndex(lat, i, j) * 2;
        fig.addHandle({
          label: `P[${i};${j}]`,
          get: () => [lat.base[o] + lat.displacements[o], lat.base[o + 1] + lat.displacements[o + 1]],
          set: (x, y) => { lat.displacements[o] = x - lat.base[o]; lat.displacements[o + 1] = y - lat.base[o + 1]; },
        });
      }

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      const bound = displacementBound(lat);
      const sj = sampleJacobian(lat, { density: 8 });
      fig.draw((f) => drawOneToOne(f, lat, H));
      const flagged = bound.holds === false;
      const folded = sj.foldedSamples > 0;
      readout.replaceChildren();
      const dl = htmlEl('dl', {}, undefined, readout);
      const item = (k: string, v: string, key: string, cls = ''): void => { htmlEl('dt', {}, k, dl); htmlEl('dd', { 'data-value': key, class: cls }, v, dl); };
      item('max |ΔP|∞ / h', fmtText(bound.maxDisplacement.value, 4), 'max');
      item(t('theory.onetoone.theorem', { bound: LEE_2D_BOUND }), t(flagged ? 'theory.onetoone.exceeded' : 'theory.onetoone.holds'), 'flag', flagged ? 'tp-warn' : 'tp-ok');
      item(t('theory.onetoone.det'), t('theory.onetoone.range', { min: local(sj.min.toExponential(2)), max: local(sj.max.toExponential(2)) }), 'det');
      const first = sj.locations[0]?.params.map((x) => fmtText(x, 2)).join(listSeparator()) ?? '';
      item(t('theory.onetoone.foldItem'), folded ? t('theory.onetoone.folded', { count: sj.foldedSamples, samples: sj.samples, at: first }) : t('theory.onetoone.noFold'), 'fold', folded ? 'tp-bad' : 'tp-ok');
      item(t('theory.onetoone.verdict'), t(flagged && !folded ? 'theory.onetoone.notNecessary' : folded ? 'theory.onetoone.realFold' : 'theory.onetoone.inBound'), 'verdict');
      const moved: number[] = [];
      for (let k = 0; k < SIZE * SIZE; k++) if (lat.displacements[2 * k] || lat.displacements[2 * k + 1]) moved.push(k, +(lat.displacements[2 * k] / H).toFixed(4), +(lat.displacements[2 * k + 1] / H).toFixed(4));
      auto = { maxDisplacement: bound.maxDisplacement.value, bound: LEE_2D_BOUND, flagged, boundHolds: bound.holds, folded, foldedSamples: sj.foldedSamples, detMin: sj.min, detMax: sj.max, moved };
      ctx.save(moved.length ? { d: moved.join(',') } : {});
    }
    redraw();
    return { unmount() {}, figures: () => [fig], automation: () => auto };
  },
};
