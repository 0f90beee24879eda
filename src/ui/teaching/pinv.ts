/** Panel 5: the pseudoinverse — the worked example of §2.2.4 step by step, Penrose conditions, and the
 * min-norm direct-manipulation solution on the editor's lattice. */
import { basisRow, deformedControlPoints, linalg, penroseResiduals, pinv, skeleton, THESIS_SKELETON_EXAMPLE, type Lattice, type Matrix } from '../../core';
import { point, t } from '../../i18n';
import { errorMessage } from '../../i18n/errors';
import { exportButtons, Figure, htmlEl } from './figure';
import { linkSymbols, prose } from './formula';
import { commonDenominator, fmt, fmtText, fractionText, listSeparator, local, minNormSingle, type Pt } from './math';
import { block, num, readNumbers, type Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';

/**
 * A matrix as an HTML table of fractions, optionally with a common factor 1/d in front: `name` is what the page calls
 * it (a formula), `key` its data-matrix attribute.
 */
function matrixTable(parent: HTMLElement, m: Matrix, { name, key, factor = false }: { name: string; key: string; factor?: boolean }): void {
  const box = htmlEl('div', { class: 'tp-matrix', 'data-matrix': key }, undefined, parent);
  const d = factor ? commonDenominator(m.data) : null;
  htmlEl('span', { class: 'tp-mname' }, d && d > 1 ? `${name} = (1/${d}) ·` : `${name} =`, box);
  const t = htmlEl('table', {}, undefined, box);
  for (let i = 0; i < m.rows; i++) {
    const tr = htmlEl('tr', {}, undefined, t);
    for (let j = 0; j < m.cols; j++) {
      const x = m.data[i * m.cols + j];
      htmlEl('td', { 'data-value': String(x) }, local(d && d > 1 ? fractionText(x * d) : fractionText(x)), tr);
    }
  }
}

/** The panel's state from its URL parameters: A (3×3, row-major), the point's (u, v), ΔQ, and z's control point (−1: automatic). */
export function pinvState(params: URLSearchParams): { a: number[]; uv: Pt; dQ: Pt; zj: number } {
  return {
    a: readNumbers(params, 'A', THESIS_SKELETON_EXAMPLE.A.flat()),
    uv: readNumbers(params, 'uv', [0.5, 0.5]) as Pt,
    dQ: readNumbers(params, 'dq', [0.3, 0.2]) as Pt,
    zj: params.has('z') ? Number(params.get('z')) | 0 : -1,
  };
}

/**
 * The min-norm figure's world: the control points (base, x y pairs) with a quarter of their extent around; the
 * handle's keyboard step is 4 % of that margin.
 */
export function minNormFigure(base: Float64Array): SketchOptions & { step: number } {
  let xs = [Infinity, -Infinity], ys = [Infinity, -Infinity];
  for (let i = 0; i < base.length; i += 2) { xs = [Math.min(xs[0], base[i]), Math.max(xs[1], base[i])]; ys = [Math.min(ys[0], base[i + 1]), Math.max(ys[1], base[i + 1])]; }
  const pad = Math.max(xs[1] - xs[0], ys[1] - ys[0]) * 0.25 || 1;
  return { world: [xs[0] - pad, xs[1] + pad, ys[0] - pad, ys[1] + pad], width: 580, height: 520, label: t('theory.pinv.figure'), equal: true, step: 0.01 * pad * 4 };
}

/** F(u, v) = Σ b_i P_i over the control points base (x y pairs). */
function pointOf(b: Float64Array, base: Float64Array): Pt {
  let x = 0, y = 0;
  for (let i = 0; i < b.length; i++) { x += b[i] * base[2 * i]; y += b[i] * base[2 * i + 1]; }
  return [x, y];
}

/**
 * One constraint on the lattice whose control points are base: the basis row b at uv, the control point z starts
 * from (zj < 0: the one with the largest basis value; clamped to the last), the min-norm solution and F(u, v).
 */
export function minNormProblem(lattice: Lattice, base: Float64Array, uv: Pt, dQ: Pt, zj: number): { b: Float64Array; zj: number; mn: ReturnType<typeof minNormSingle>; F: Pt } {
  const b = basisRow(lattice, uv);
  const n = b.length;
  let j = zj;
  if (j < 0) { j = 0; for (let i = 1; i < n; i++) if (b[i] > b[j]) j = i; }
  if (j >= n) j = n - 1;
  const mn = minNormSingle(b, dQ, j, 0.6 * Math.hypot(dQ[0], dQ[1]) / Math.max(1e-9, 1 - b[j] * mn0(b, j)));
  return { b, zj: j, mn, F: pointOf(b, base) };
}

/** The lattice, the min-norm ΔP (green), ΔP + z (orange) and the point's move ΔQ. */
export function drawMinNorm(fig: Sketch, lattice: Lattice, base: Float64Array, problem: ReturnType<typeof minNormProblem>, dQ: Pt): void {
  const { b, mn, F } = problem;
  const n = b.length;
  const [nu, nv] = lattice.size;
  fig.legend([
    { cls: 'tp-c2', text: t('theory.pinv.minNorm'), mark: 'arrow', sym: 'dP' },
    { cls: 'tp-c4', text: 'ΔP + z', mark: 'arrow', sym: 'z' },
    { cls: 'tp-c1', text: 'ΔQ', mark: 'arrow', sym: 'dQ' },
    { cls: 'tp-dot', text: 'F(u,v)', mark: 'dot', sym: 'F' },
    { cls: 'tp-poly', text: t('theory.pinv.lattice'), mark: 'line' },
  ]);
  for (let i = 0; i < nu; i++) fig.path(Array.from({ length: nv }, (_, j) => [base[2 * (i * nv + j)], base[2 * (i * nv + j) + 1]] as Pt), 'tp-poly', 'draw,dashed');
  for (let j = 0; j < nv; j++) fig.path(Array.from({ length: nu }, (_, i) => [base[2 * (i * nv + j)], base[2 * (i * nv + j) + 1]] as Pt), 'tp-poly', 'draw,dashed');
  for (let i = 0; i < n; i++) {
    const P: Pt = [base[2 * i], base[2 * i + 1]];
    if (Math.abs(b[i]) > 1e-12) fig.symbol('dP', () => fig.arrow(P, [P[0] + mn.dP[i][0], P[1] + mn.dP[i][1]], 'tp-c2'));
  }
  for (let i = 0; i < n; i++) {
    const P: Pt = [base[2 * i], base[2 * i + 1]];
    if (Math.abs(mn.z[i]) > 1e-12) fig.symbol('z', () => fig.arrow(P, [P[0] + mn.other[i][0], P[1] + mn.other[i][1]], 'tp-c4 tp-dashed'));
  }
  fig.symbol('F', () => { fig.dot(F[0], F[1], 5, 'tp-dot'); fig.text(F[0], F[1], 'F(u,v)'); });
  fig.symbol('dQ', () => fig.arrow(F, [F[0] + dQ[0], F[1] + dQ[1]], 'tp-c1'));
}

export const pinvPanel: Panel = {
  id: 'pinv',
  get title() {
    return t('theory.pinv.title');
  },
  mount(root, ctx) {
    const A0 = THESIS_SKELETON_EXAMPLE.A.flat();
    const state = pinvState(ctx.params);
    const a = state.a;
    let { uv, dQ } = state;
    /** Control point the comparison direction z starts from; −1: the one with the largest basis value. */
    let zj = state.zj;

    htmlEl('h2', {}, t('theory.pinv.heading'), root);
    prose(root, t('theory.pinv.skeleton'));
    const inputs = htmlEl('div', { class: 'tp-ainput' }, undefined, root);
    htmlEl('span', {}, 'A = ', inputs);
    const grid = htmlEl('div', { class: 'tp-agrid', role: 'group', 'aria-label': t('theory.pinv.matrix') }, undefined, inputs);
    const cells = a.map((x, k) => {
      const inp = htmlEl('input', { type: 'number', step: 1, value: x, 'aria-label': t('theory.pinv.cell', { row: (k / 3 | 0) + 1, col: (k % 3) + 1 }), 'data-cell': k }, undefined, grid);
      inp.addEventListener('change', () => { const v = Number(inp.value); if (Number.isFinite(v)) { a[k] = v; redraw(); } });
      return inp;
    });
    const reset = htmlEl('button', { type: 'button', 'data-action': 'thesis' }, t('theory.pinv.thesis'), inputs);
    reset.addEventListener('click', () => { A0.forEach((x, k) => { a[k] = x; cells[k].value = String(x); }); redraw(); });
    const steps = htmlEl('div', { class: 'tp-steps' }, undefined, root);
    const pen = htmlEl('div', { class: 'tp-readout tp-scroll' }, undefined, root);

    const dm = block(root, t('theory.pinv.dmHeading'));
    const lattice: Lattice = ctx.host.editorLattice();
    const base = deformedControlPoints(lattice);
    const fig = new Figure(dm.fig, { ...minNormFigure(base), onChange: () => redraw(), presentation: ctx.presentation });
    exportButtons(dm.fig, 'ffd-minnorm', () => fig);
    prose(dm.side, t('theory.pinv.direct'));
    const dmc = htmlEl('div', { class: 'tp-controls' }, undefined, dm.side);
    const zl = htmlEl('label', {}, t('theory.pinv.zFrom') + ' ', dmc);
    const zs = htmlEl('input', { type: 'number', min: 0, step: 1, value: Math.max(0, zj), class: 'tp-index', 'aria-label': t('theory.pinv.zIndex'), 'data-role': 'z' }, undefined, zl);
    zs.addEventListener('change', () => { zj = Math.max(0, Number(zs.value) | 0); redraw(); });
    const readout = htmlEl('div', { class: 'tp-readout', 'aria-live': 'polite' }, undefined, dm.side);
    linkSymbols(root, () => [fig]);
    const pointAt = (): Pt => pointOf(basisRow(lattice, uv), base);
    fig.addHandle({ label: t('theory.pinv.target'), cls: 'tp-target', get: () => { const p = pointAt(); return [p[0] + dQ[0], p[1] + dQ[1]]; }, set: (x, y) => { const p = pointAt(); dQ = [x - p[0], y - p[1]]; } });
    const ul = htmlEl('label', {}, ' u ', dmc);
    const us = htmlEl('input', { type: 'range', min: 0, max: 1, step: 0.01, value: uv[0], 'aria-label': t('theory.pinv.u'), 'data-role': 'u' }, undefined, ul);
    const vl = htmlEl('label', {}, ' v ', dmc);
    const vs = htmlEl('input', { type: 'range', min: 0, max: 1, step: 0.01, value: uv[1], 'aria-label': t('theory.pinv.v'), 'data-role': 'v' }, undefined, vl);
    us.addEventListener('input', () => { uv = [Number(us.value), uv[1]]; redraw(); });
    vs.addEventListener('input', () => { uv = [uv[0], Number(vs.value)]; redraw(); });

    let auto: Record<string, unknown> = {};
    function redraw(): void {
      steps.replaceChildren();
      pen.replaceChildren();
      const A = linalg.matrix(3, 3, a);
      let sk: ReturnType<typeof skeleton> | null = null;
      let note = '';
      try {
        const isThesis = a.every((x, k) => x === A0[k]);
        sk = skeleton(A, isThesis ? { columns: [0, 2] } : {});
        if (isThesis) note = t('theory.pinv.pivotsThesis');
        else note = t('theory.pinv.pivots', { columns: sk.pivots.map((p) => 's' + (p + 1)).join(', '), rank: sk.rank });
      } catch (e) {
        note = errorMessage(e);
      }
      htmlEl('p', {}, note, steps);
      const grid2 = htmlEl('div', { class: 'tp-matrices' }, undefined, steps);
      matrixTable(grid2, A, { name: 'A', key: 'A' });
      let aplus: Matrix = pinv(A);
      if (sk && sk.rank > 0) {
        matrixTable(grid2, sk.B, { name: 'B', key: 'B' });
        matrixTable(grid2, sk.C, { name: 'C', key: 'C' });
        matrixTable(grid2, sk.CCt, { name: 'CCᵀ', key: 'CCt' });
        matrixTable(grid2, sk.CCtInv, { name: '(CCᵀ)⁻¹', key: 'CCtInv', factor: true });
        matrixTable(grid2, sk.BtB, { name: 'BᵀB', key: 'BtB' });
        matrixTable(grid2, sk.BtBInv, { name: '(BᵀB)⁻¹', key: 'BtBInv', factor: true });
        matrixTable(grid2, sk.Cplus, { name: 'C⁺', key: 'Cplus', factor: true });
        matrixTable(grid2, sk.Bplus, { name: 'B⁺', key: 'Bplus', factor: true });
        matrixTable(grid2, sk.Aplus, { name: 'A⁺ = C⁺B⁺', key: 'Aplus', factor: true });
        aplus = sk.Aplus;
      }
      const r = penroseResiduals(A, aplus);
      const svdP = pinv(A);
      const diff = linalg.maxAbsDiff(svdP, aplus);
      const tbl = htmlEl('table', { class: 'tp-table', 'data-table': 'penrose' }, undefined, pen);
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, tbl));
      [t('theory.pinv.colCondition'), t('theory.pinv.colResidual'), ''].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, tbl);
      const conds: [string, number][] = [['A A⁺ A = A', r.axa], ['A⁺ A A⁺ = A⁺', r.xax], ['(A A⁺)ᵀ = A A⁺', r.axSymmetric], ['(A⁺ A)ᵀ = A⁺ A', r.xaSymmetric], [t('theory.pinv.svd'), diff]];
      for (const [name, v] of conds) {
        const tr = htmlEl('tr', {}, undefined, tb);
        htmlEl('td', {}, name, tr);
        htmlEl('td', {}, local(v.toExponential(1)), tr);
        htmlEl('td', { class: v < 1e-9 ? 'tp-ok' : 'tp-bad' }, v < 1e-9 ? '✓' : '✗', tr);
      }

      // Direct manipulation with one constraint.
      const problem = minNormProblem(lattice, base, uv, dQ, zj);
      const { b, mn } = problem;
      const n = b.length;
      if (zj < 0) zs.value = String(problem.zj);
      zj = problem.zj;
      fig.draw((f) => drawMinNorm(f, lattice, base, problem, dQ));
      readout.replaceChildren();
      const support = Array.from(b, (x, i) => [i, x] as [number, number]).filter(([, x]) => x > 1e-12);
      const dl = htmlEl('dl', {}, undefined, readout);
      const item = (k: string, v: string, { key }: { key: string }): void => { htmlEl('dt', {}, k, dl); htmlEl('dd', { 'data-value': key }, v, dl); };
      const sep = listSeparator();
      item('(u, v), ΔQ', `${point([fmt(uv[0], 2), fmt(uv[1], 2)])}, ${point([fmt(dQ[0]), fmt(dQ[1])])}`, { key: 'dq' });
      item(t('theory.pinv.row', { n }), support.map(([i, x]) => `b${i} = ${fmtText(x, 4)}`).join(sep), { key: 'B' });
      item(t('theory.pinv.rowPlus'), support.map(([i]) => fmtText(mn.bplus[i], 4)).join(sep), { key: 'Bplus' });
      item(t('theory.pinv.minNormItem'), support.map(([i]) => `ΔP${i} = ${point([fmt(mn.dP[i][0], 4), fmt(mn.dP[i][1], 4)])}`).join('; '), { key: 'dP' });
      item(t('theory.pinv.normMin'), local(mn.normMin.toFixed(6)), { key: 'norm-min' });
      item(t('theory.pinv.other', { zj }), t('theory.pinv.otherValue', { norm: local(mn.normOther.toFixed(6)), residual: point([mn.residualOther[0].toExponential(1), mn.residualOther[1].toExponential(1)]) }), { key: 'norm-other' });
      item(t('theory.pinv.why'), t('theory.pinv.because'), { key: 'why' });
      auto = {
        pinv: sk ? linalg.toRows(sk.Aplus) : linalg.toRows(svdP),
        pinvTimes231: linalg.toRows(aplus).map((r) => r.map((x) => Math.round(x * 231 * 1e9) / 1e9)),
        skeleton: sk ? { B: linalg.toRows(sk.B), C: linalg.toRows(sk.C), pivots: sk.pivots } : null,
        penrose: r,
        direct: { uv: [...uv], dQ: [...dQ], row: Array.from(b), bplus: mn.bplus, dP: mn.dP, normMin: mn.normMin, other: mn.other, normOther: mn.normOther, zFrom: zj },
      };
      ctx.save({ A: a.map(num).join(','), uv: uv.map(num).join(','), dq: dQ.map(num).join(','), z: String(zj) });
    }
    redraw();
    return { unmount() {}, figures: () => [fig], automation: () => auto };
  },
};

/** b_j / |b|² (the (j, j) entry of B⁺B is b_j² / |b|²). */
function mn0(b: Float64Array, j: number): number {
  let s = 0;
  for (let i = 0; i < b.length; i++) s += b[i] * b[i];
  return b[j] / s;
}
