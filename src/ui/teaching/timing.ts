/** Panel 7: tables 3.3–3.5 re-run live with performance.now(): de Boor vs Bernstein vs fast vs GPU. */
import { gridCounts, THESIS_TIMING, thesisTimingLattice, timeEvaluation, type Method } from '../../core';
import { num, t, type MessageKey } from '../../i18n';
import { errorMessage } from '../../i18n/errors';
import { downloadAs, exportButtons, Figure, htmlEl } from './figure';
import { prose } from './formula';
import type { Panel } from './panel';
import type { Sketch, SketchOptions } from './sketch';
import { local } from './math';
import { methodName, msText, timingCsv, timingLatex, timingSpread, type TimingRow } from './timing-table';

const CPU_METHODS: Method[] = ['deboor', 'bernstein', 'fast'];
const LARGE_DENSITY = 64;
/**
 * Shortest batch of evaluations timed as one run, ms: the page's clock may tick in 0.1 ms steps (performance.now
 * is coarsened where the page is not cross-origin isolated), and the fast evaluator's 625-point grid takes a few
 * microseconds, so a batch of 32 of them timed 0.
 */
const MIN_BATCH_MS = 2;
const COLORS: Record<string, string> = { thesis_deboor: 'tp-bar-t0', thesis_bernstein: 'tp-bar-t1', deboor: 'tp-bar0', bernstein: 'tp-bar1', fast: 'tp-bar2', gpu: 'tp-bar3' };

export const TIMING_FIGURE: SketchOptions = { world: [0, 5, -3, 3], width: 760, height: 380, get label() { return t('theory.timing.figure'); } };
const SERIES_NAME: Record<string, MessageKey> = { thesis_deboor: 'theory.timing.thesisDeboor', thesis_bernstein: 'theory.timing.thesisBernstein' };


/** The rows before any run: the thesis's densities with its 2017 numbers, and the large grid. */
export function timingRows(): TimingRow[] {
  const lat = thesisTimingLattice();
  return [
    ...THESIS_TIMING.map((t) => ({ density: t.density, points: t.points, thesisDeboorMs: t.deboorMs, thesisBernsteinMs: t.bernsteinMs, ours: {} })),
    { density: LARGE_DENSITY, points: gridCounts(lat, LARGE_DENSITY).reduce((a, b) => a * b, 1), thesisDeboorMs: null, thesisBernsteinMs: null, ours: {} },
  ];
}

/** The bar chart of the rows, log10 ms: the thesis's two columns, then each method's median with its min–max whisker. */
export function drawTiming(fig: Sketch, rows: readonly TimingRow[], methods: readonly string[]): void {
  const series = ['thesis_deboor', 'thesis_bernstein', ...methods];
  const vals = rows.flatMap((r) => [r.thesisDeboorMs, r.thesisBernsteinMs, ...methods.map((m) => r.ours[m]?.median ?? null)]).filter((x): x is number => x !== null && x > 0);
  const lo = Math.floor(Math.log10(Math.min(...vals, 1))), hi = Math.ceil(Math.log10(Math.max(...vals, 1)));
  fig.world = [0, rows.length, lo - 0.1, hi + 0.2];
  fig.yAxis = { title: t('theory.timing.yAxis'), ticks: Array.from({ length: hi - lo + 1 }, (_, i) => lo + i), format: (e) => `10^${e}` };
  fig.xAxis = { title: t('theory.timing.xAxis'), ticks: rows.map((_, i) => i + 0.5), format: (v) => `H = ${rows[Math.floor(v)].density}` };
  fig.legend(series.map((s) => ({ cls: COLORS[s], text: s in SERIES_NAME ? t(SERIES_NAME[s]) : methodName(s), mark: 'fill' })));
  const w = 0.8 / series.length;
  rows.forEach((r, gi) => {
    series.forEach((s, si) => {
      const v = s === 'thesis_deboor' ? r.thesisDeboorMs : s === 'thesis_bernstein' ? r.thesisBernsteinMs : r.ours[s]?.median ?? null;
      if (v === null || !(v > 0)) return;
      const x0 = gi + 0.1 + si * w, y = Math.log10(v);
      fig.path([[x0, lo - 0.1], [x0 + w * 0.9, lo - 0.1], [x0 + w * 0.9, y], [x0, y]], COLORS[s], 'fill', true);
      const o = s.startsWith('thesis') ? null : r.ours[s];
      if (o && o.min > 0) fig.path([[x0 + w * 0.45, Math.log10(o.min)], [x0 + w * 0.45, Math.log10(o.max)]], 'tp-whisker');
    });
  });
}

export const timingPanel: Panel = {
  id: 'timing',
  get title() {
    return t('theory.timing.title');
  },
  mount(root, ctx) {
    let runs = Math.min(101, Math.max(3, Number(ctx.params.get('runs') ?? 15) | 0));
    const lat = thesisTimingLattice();
    const rows = timingRows();
    let status = t('theory.timing.notRun');
    let cancelled = false;
    let ev = ctx.host.evaluator();
    let gpuOn = false;
    let methods: string[] = [...CPU_METHODS];

    htmlEl('h2', {}, t('theory.timing.heading'), root);
    prose(root, t('theory.timing.setup', { large: LARGE_DENSITY }));
    const gpuNote = htmlEl('p', { class: 'tp-note tp-warn', 'data-role': 'gpu-note' }, '', root);
    function noteBackend(): void {
    ev = ctx.host.evaluator();
    gpuOn = ev?.backend === 'webgpu' && ev.gpu !== null;
    methods = [...CPU_METHODS, ...(gpuOn ? ['gpu'] : [])];
    if (gpuOn) {
      const a = ev!.adapter;
      const sw = !!a && (a.software || /swiftshader|llvmpipe/i.test(`${a.vendor} ${a.architecture} ${a.description}`));
      const adapter = a ? [a.vendor, a.architecture, a.device, a.description].filter(Boolean).join(' ') : t('theory.timing.thisAdapter');
      gpuNote.textContent = t('theory.timing.gpuOn', { adapter }) + ' ' + t(sw ? 'theory.timing.swiftshader' : 'theory.timing.kernelOnly');
    } else gpuNote.textContent = t('theory.timing.noGpu', { backend: ev ? ev.backend : t('theory.timing.notReady'), reason: ev?.reason ? ` (${ev.reason})` : '' });
    }
    noteBackend();
    const c = htmlEl('div', { class: 'tp-controls' }, undefined, root);
    const rl = htmlEl('label', {}, t('theory.timing.runs') + ' ', c);
    const ri = htmlEl('input', { type: 'number', min: 3, max: 101, value: runs, 'aria-label': t('theory.timing.runsLabel'), 'data-role': 'runs' }, undefined, rl);
    ri.addEventListener('change', () => { runs = Math.min(101, Math.max(3, Number(ri.value) | 0)); ctx.save({ runs: String(runs) }); });
    const go = htmlEl('button', { type: 'button', 'data-action': 'run' }, t('theory.timing.run'), c);
    const st = htmlEl('output', { 'data-role': 'status', 'aria-live': 'polite' }, status, c);
    const ex = htmlEl('div', { class: 'tp-buttons' }, undefined, root);
    const csvB = htmlEl('button', { type: 'button', 'data-action': 'csv' }, t('theory.figure.export', { format: 'CSV' }), ex);
    const texB = htmlEl('button', { type: 'button', 'data-action': 'latex' }, t('theory.figure.export', { format: 'LaTeX' }), ex);
    csvB.addEventListener('click', () => downloadAs('ffd-timing', 'csv', timingCsv(rows, methods)));
    texB.addEventListener('click', () => downloadAs('ffd-timing', 'latex-booktabs', timingLatex(rows, methods)));
    const tableBox = htmlEl('div', { class: 'tp-scroll' }, undefined, root);
    const figBox = htmlEl('div', { class: 'tp-fig tp-wide' }, undefined, root);
    const fig = new Figure(figBox, { ...TIMING_FIGURE, presentation: ctx.presentation });
    exportButtons(figBox, 'ffd-timing-chart', () => fig);

    const cell = (x: number | null | undefined): string => (x === null || x === undefined ? '—' : local(msText(x)));
    function render(): void {
      st.textContent = status;
      tableBox.replaceChildren();
      const table = htmlEl('table', { class: 'tp-table', 'data-table': 'timing' }, undefined, tableBox);
      const hr = htmlEl('tr', {}, undefined, htmlEl('thead', {}, undefined, table));
      ['H', t('theory.timing.points'), t('theory.timing.colThesisDeboor'), t('theory.timing.colThesisBernstein'), ...methods.map((m) => t('theory.timing.colMethod', { method: methodName(m) }))].forEach((h) => htmlEl('th', {}, h, hr));
      const tb = htmlEl('tbody', {}, undefined, table);
      for (const r of rows) {
        const tr = htmlEl('tr', { 'data-density': r.density }, undefined, tb);
        htmlEl('td', { class: 'tp-num' }, String(r.density), tr);
        htmlEl('td', { class: 'tp-num' }, num(r.points), tr);
        htmlEl('td', { 'data-col': 'thesis-deboor', class: 'tp-num' }, cell(r.thesisDeboorMs), tr);
        htmlEl('td', { 'data-col': 'thesis-bernstein', class: 'tp-num' }, cell(r.thesisBernsteinMs), tr);
        for (const m of methods) {
          const o = r.ours[m];
          htmlEl('td', { 'data-col': m, class: 'tp-num' }, o ? `${cell(o.median)} (${cell(o.min)}–${cell(o.max)})` : '—', tr);
        }
      }
      fig.draw((f) => drawTiming(f, rows, methods));
    }

    const tick = (): Promise<void> => new Promise((r) => setTimeout(r, 0));
    async function runAll(): Promise<void> {
      go.disabled = true;
      noteBackend();
      const now = (): number => performance.now();
      for (const r of rows) {
        const counts = gridCounts(lat, r.density);
        const repeat = Math.max(1, Math.round(20000 / r.points));
        for (const m of CPU_METHODS) {
          if (cancelled) return;
          status = `H = ${r.density}: ${methodName(m)}…`;
          render();
          await tick();
          const tm = timeEvaluation(lat, m, counts, r.density >= LARGE_DENSITY ? Math.min(runs, 7) : runs, now, { repeat, minBatchMs: MIN_BATCH_MS });
          r.ours[m] = timingSpread(tm.times);
        }
        if (gpuOn && ev?.gpu) {
          status = `H = ${r.density}: ${methodName('gpu')}…`;
          render();
          try {
            const times: number[] = [];
            for (let k = 0; k < Math.min(runs, 7); k++) times.push((await ev.gpu.timeGrid(lat, counts, { repeats: 10 })).kernelMs);
            r.ours.gpu = timingSpread(times);
          } catch (e) {
            status = t('theory.timing.gpuFailed', { reason: errorMessage(e) });
          }
        }
      }
      status = t('theory.timing.done', { count: runs });
      go.disabled = false;
      render();
      ctx.host.announce(t('theory.timing.finished'));
    }
    go.addEventListener('click', () => void runAll());
    render();
    // The evaluator may still be detecting the backend at mount: look again until it answers.
    const poll = window.setInterval(() => {
      if (ctx.host.evaluator() && !ev) { noteBackend(); render(); }
      if (ev) window.clearInterval(poll);
    }, 300);
    return {
      unmount() { cancelled = true; window.clearInterval(poll); },
      figures: () => [fig],
      automation: () => ({ status, runs, methods, backend: ev?.backend ?? null, timing: rows.map((r) => ({ density: r.density, points: r.points, thesisDeboorMs: r.thesisDeboorMs, thesisBernsteinMs: r.thesisBernsteinMs, ours: { ...r.ours } })) }),
    };
  },
};
