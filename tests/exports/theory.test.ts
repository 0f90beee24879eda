/**
 * Every figure of every Theory panel, drawn from the panel's state without a page (the panels' own draw
 * functions on a Sketch), exports TikZ that pdflatex compiles and SVG that rsvg-convert renders at its size.
 * States: each panel's defaults, plus the ones whose labels stress the exports (multiple knots: C^0 and C^-1,
 * the Bernstein sub-figure's "t ∈ [0,1]", P_i^r at every level and step, Boehm's steps, folds, measured timings).
 */
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import { createLattice, deformedControlPoints } from '../../src/core';
import { BASIS_FIGURE, BERNSTEIN_FIGURE, basisState, drawBasis, drawBernstein } from '../../src/ui/teaching/basis';
import { CUBICS_FIGURE, PARADOX_FIGURE, curvesState, drawCubics, drawParadox } from '../../src/ui/teaching/curves';
import { BOEHM_FIGURE, drawBoehm } from '../../src/ui/teaching/boehm';
import { CURVE_FIGURE, SURFACE_FIGURE, deboorNet, deboorState, drawDeBoorCurve, drawDeBoorSurface } from '../../src/ui/teaching/deboor';
import { NURBS_FIGURE, drawNurbs, nurbsState } from '../../src/ui/teaching/nurbs';
import { drawOneToOne, oneToOneFigure, oneToOneLattice } from '../../src/ui/teaching/onetoone';
import { theoryPanels } from '../../src/ui/teaching/panels';
import { drawMinNorm, minNormFigure, minNormProblem, pinvState } from '../../src/ui/teaching/pinv';
import { Sketch, sketchSvg, type SketchOptions } from '../../src/ui/teaching/sketch';
import { TIMING_FIGURE, drawTiming, timingRows } from '../../src/ui/teaching/timing';
import { describeWithTool, latexCompiler, renderSvg } from './tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-theory-'));

interface NamedSketch {
  readonly name: string;
  readonly sketch: Sketch;
}

function draw(name: string, options: SketchOptions, paint: (s: Sketch) => unknown): NamedSketch {
  const sketch = new Sketch(options);
  paint(sketch);
  sketch.finish();
  return { name, sketch };
}

const q = (text: string) => new URLSearchParams(text);

/** Each panel's figures (export file names as the page gives them), in the states listed in the module comment. */
const FIGURES: Record<string, () => NamedSketch[]> = {
  curves: () => {
    const s = curvesState(q(''));
    const paradox = curvesState(q('pp=0,0,1,2,2,1,3,1,4,1,5,2.4,6,0.3'));
    return [
      draw('ffd-curves', CUBICS_FIGURE, (f) => drawCubics(f, s.pts, s.on)),
      draw('ffd-paradox', PARADOX_FIGURE, (f) => drawParadox(f, s.pp)),
      draw('ffd-paradox-2.12', PARADOX_FIGURE, (f) => drawParadox(f, paradox.pp)),
    ];
  },
  basis: () =>
    ['', 'k=3&knots=0,1,2,3,3,3,4,5', 'k=1&knots=0,1,2,3,3,3,4,5', 'k=5&knots=0,0,0,0,0,0,1,1,1,1,1,1'].flatMap((p) => {
      const s = basisState(q(p));
      return [draw(`ffd-basis-${s.k}`, BASIS_FIGURE, (f) => drawBasis(f, s.knots, s.k)), draw(`ffd-bernstein-${s.k}`, BERNSTEIN_FIGURE, (f) => drawBernstein(f, s.k))];
    }),
  deboor: () =>
    ['', 'u=2', 'u=3&su=1&v=0', 'step=1'].flatMap((p) => {
      const s = deboorState(q(p));
      return [
        draw('ffd-deboor', CURVE_FIGURE, (f) => drawDeBoorCurve(f, s.pts, s.u, s.step)),
        draw('ffd-deboor-surface', SURFACE_FIGURE, (f) => drawDeBoorSurface(f, deboorNet(), s.su, s.v)),
        ...[0, 1, 3].map((step) => draw('ffd-boehm', BOEHM_FIGURE, (f) => drawBoehm(f, s.pts, 1.4, step))),
      ];
    }),
  nurbs: () =>
    ['', 'w=1,1,1&at=0.25'].map((p) => {
      const s = nurbsState(q(p));
      return draw('ffd-nurbs', NURBS_FIGURE, (f) => drawNurbs(f, s.pts, s.w, s.t));
    }),
  pinv: () => {
    const lattice = createLattice({ size: [4, 4] });
    lattice.displacements[10] = 0.9;
    lattice.displacements[11] = 0.6;
    const base = deformedControlPoints(lattice);
    return ['', 'uv=0.2,0.9&dq=-0.4,0.1&z=3'].map((p) => {
      const s = pinvState(q(p));
      return draw('ffd-minnorm', minNormFigure(base), (f) => drawMinNorm(f, lattice, base, minNormProblem(lattice, base, s.uv, s.dQ, s.zj), s.dQ));
    });
  },
  onetoone: () =>
    ['', 'd=14,0.45,0.45', 'd=14,2.2,0,20,-1.2,0'].map((p) => {
      const { lat, H } = oneToOneLattice(q(p));
      return draw('ffd-onetoone', oneToOneFigure(lat, H), (f) => drawOneToOne(f, lat, H));
    }),
  timing: () => {
    const rows = timingRows();
    const measured = timingRows();
    measured.forEach((r, i) => {
      r.ours = { deboor: { median: 2 ** i, min: 2 ** i / 2, max: 2 ** i * 1.5 }, bernstein: { median: 0.3 * 2 ** i, min: 0.2, max: 4 }, fast: { median: 0.004 * (i + 1), min: 0.003, max: 0.01 }, gpu: null };
    });
    return [
      draw('ffd-timing-chart', TIMING_FIGURE, (f) => drawTiming(f, rows, ['deboor', 'bernstein', 'fast'])),
      draw('ffd-timing-chart', TIMING_FIGURE, (f) => drawTiming(f, measured, ['deboor', 'bernstein', 'fast', 'gpu'])),
    ];
  },
};

it('the figures above cover every Theory panel, and every panel has figures', () => {
  expect(Object.keys(FIGURES).sort()).toEqual(theoryPanels.map((p) => p.id).sort());
  for (const id of Object.keys(FIGURES)) expect(FIGURES[id]().length, id).toBeGreaterThan(0);
});

describeWithTool('pdflatex compiles every Theory figure exported as TikZ', 'pdflatex', ['--version'], (tool) => {
  const compile = latexCompiler(tool, tmp);
  for (const panel of theoryPanels)
    it(`${panel.id}: each figure's TikZ (labels with scripts and math signs typeset in math mode)`, () => {
      for (const { name, sketch } of FIGURES[panel.id]()) {
        const tikz = sketch.toTikz();
        expect(tikz, name).toMatch(/^\\begin\{tikzpicture\}/);
        compile(tikz, ['tikz']);
      }
    });
});

describeWithTool('rsvg-convert renders every Theory figure exported as SVG', 'rsvg-convert', ['--version'], (tool) => {
  for (const panel of theoryPanels)
    it(`${panel.id}: each figure's SVG at the figure's size`, () => {
      FIGURES[panel.id]().forEach(({ name, sketch }, i) => {
        const svg = sketchSvg(sketch, [], () => ({ style: 'fill:none;stroke:#1d2430' }), '#ffffff');
        expect(renderSvg(tool, tmp, svg, `${panel.id}-${i}`), name).toEqual([sketch.width, sketch.height]);
      });
    });
});
