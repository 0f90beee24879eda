/**
 * The text of the theory figures: labels never overlap (placement and every panel's default figures), axes read
 * round numbers, knots print in short exact form and read back, formulas become MathML without inline styles.
 */
import { fc, test } from '@fast-check/vitest';
import temml from 'temml';
import { describe, expect, it } from 'vitest';
import { axisTicks, niceTicks, tickTexts } from '../../../src/ui/teaching/axes';
import { BASIS_FIGURE, basisState, drawBasis } from '../../../src/ui/teaching/basis';
import { BOEHM_FIGURE, drawBoehm } from '../../../src/ui/teaching/boehm';
import { CUBICS_FIGURE, curvesState, drawCubics } from '../../../src/ui/teaching/curves';
import { CURVE_FIGURE, deboorState, drawDeBoorCurve } from '../../../src/ui/teaching/deboor';
import { TEMML_OPTIONS } from '../../../src/ui/teaching/formula';
import { labelWidth, placeLabels, plainText, textRuns, type Box } from '../../../src/ui/teaching/labels';
import { exactText, parseKnots } from '../../../src/ui/teaching/math';
import { drawNurbs, NURBS_FIGURE, nurbsState } from '../../../src/ui/teaching/nurbs';
import { Sketch, type SketchOptions } from '../../../src/ui/teaching/sketch';

const overlap = (a: Box, b: Box): boolean => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

/** The estimated boxes of a finished sketch's labels (the placer's own measure). */
function labelBoxes(s: Sketch): Box[] {
  return s.nodes
    .filter((n) => n.tag === 'text' && String(n.attrs.class).includes('tp-label'))
    .map((n) => {
      const x = Number(n.attrs.x), y = Number(n.attrs.y), size = Number(n.attrs['font-size']);
      const w = n.runs ? n.runs.reduce((a, r) => a + r.dx + labelWidth([{ text: r.text, script: 'base' }], r.size), 0) : labelWidth(textRuns(String(n.text)), size);
      return { x0: x, x1: x + w, y0: y - size * 0.78, y1: y + size * 0.2 };
    });
}

function finished(options: SketchOptions, fontSize: number, paint: (s: Sketch) => unknown): Sketch {
  const s = new Sketch(options);
  s.fontSize = fontSize;
  paint(s);
  s.finish();
  return s;
}

describe('labels', () => {
  it('P_i^r reads as base, subscript, superscript; the plain text drops the marks', () => {
    expect(textRuns('P_3^1')).toEqual([{ text: 'P', script: 'base' }, { text: '3', script: 'sub' }, { text: '1', script: 'sup' }]);
    expect(textRuns('C^-1')).toEqual([{ text: 'C', script: 'base' }, { text: '-1', script: 'sup' }]);
    expect(plainText('(P_0+4P_1+P_2)/6')).toBe('(P0+4P1+P2)/6');
    expect(textRuns('S(u,v)')).toEqual([{ text: 'S(u,v)', script: 'base' }]);
  });
  test.prop([fc.array(fc.tuple(fc.double({ min: 100, max: 140, noNaN: true }), fc.double({ min: 100, max: 140, noNaN: true })), { minLength: 2, maxLength: 8 })], { seed: 14 })(
    'labels of points crowded together are placed apart, inside the figure',
    (points) => {
      const bounds = { x0: 0, y0: 0, x1: 400, y1: 300 };
      const placed = placeLabels(points.map(([ax, ay]) => ({ ax, ay, w: 30, h: 14, dx: 6, dy: -6 })), [], bounds, 4);
      for (let i = 0; i < placed.length; i++) {
        expect(placed[i].box.x0).toBeGreaterThanOrEqual(0);
        expect(placed[i].box.x1).toBeLessThanOrEqual(400);
        for (let j = i + 1; j < placed.length; j++) expect(overlap(placed[i].box, placed[j].box)).toBe(false);
      }
    },
  );
  it('the default figures and the crowded de Boor levels have no overlapping labels, at any text size', () => {
    const c = curvesState(new URLSearchParams());
    const d = deboorState(new URLSearchParams());
    const b = basisState(new URLSearchParams('knots=0,0,0,0,1,1.2,1.4,3,3,3,3'));
    const n = nurbsState(new URLSearchParams());
    for (const F of [10, 14, 20, 26]) {
      const sketches = [
        finished(CUBICS_FIGURE, F, (s) => drawCubics(s, c.pts, c.on)),
        finished(CURVE_FIGURE, F, (s) => drawDeBoorCurve(s, d.pts, 1.4)),
        finished(CURVE_FIGURE, F, (s) => drawDeBoorCurve(s, d.pts, 2.5)),
        finished(BOEHM_FIGURE, F, (s) => drawBoehm(s, d.pts, 1.4, 3)),
        finished(BASIS_FIGURE, F, (s) => drawBasis(s, b.knots, b.k)),
        finished(NURBS_FIGURE, F, (s) => drawNurbs(s, n.pts, n.w, n.t)),
      ];
      for (const s of sketches) {
        const boxes = labelBoxes(s);
        expect(boxes.length, s.label).toBeGreaterThanOrEqual(2);
        for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) expect(overlap(boxes[i], boxes[j]), `${s.label} at ${F}: labels ${i} and ${j}`).toBe(false);
      }
    }
  });
  it('every figure has numbered axes and a legend', () => {
    const d = deboorState(new URLSearchParams());
    const s = finished(CURVE_FIGURE, 14, (f) => drawDeBoorCurve(f, d.pts, 1.4));
    const ticks = s.nodes.filter((x) => x.attrs.class === 'tp-tick').map((x) => x.text);
    expect(ticks).toEqual(expect.arrayContaining(['0', '1', '2', '3']));
    expect(s.nodes.filter((x) => x.attrs.class === 'tp-legend').map((x) => x.text)).toEqual(['C(u)', 'control polygon Pi', 'level 1: Pi1', 'level 2: Pi2', 'level 3: Pi3']);
  });
});

describe('axes', () => {
  it('round ticks: 1, 2 or 5 × 10^k apart', () => {
    expect(niceTicks(0, 4, 5)).toEqual([0, 1, 2, 3, 4]);
    expect(niceTicks(-0.9, 4.9, 4)).toEqual([0, 2, 4]);
    expect(niceTicks(-0.3, 1.2, 6)).toEqual([0, 0.5, 1]);
    expect(niceTicks(-0.3, 1.2, 8)).toEqual([-0.2, 0, 0.2, 0.4, 0.6, 0.8, 1, 1.2]);
    expect(tickTexts([0, 0.25, 0.5], {})).toEqual(['0', '0.25', '0.5']);
    expect(tickTexts([-1, 0, 1], { format: (e) => `10^${e}` })).toEqual(['10^-1', '10^0', '10^1']);
    expect(axisTicks({ ticks: [0, 0.5, 1, 2] }, 0, 1.1, 5)).toEqual([0, 0.5, 1]);
    expect(axisTicks({}, 0, 1, 2)).toEqual([0, 0.5, 1]);
  });
});

describe('knots in short exact form', () => {
  it('fractions where the decimal is long, decimals where short; both read back exactly', () => {
    expect(exactText(-2 / 3)).toBe('-2/3');
    expect(exactText(1 / 3)).toBe('1/3');
    expect(exactText(0.25)).toBe('0.25');
    expect(exactText(-1.5)).toBe('-1.5');
    expect(exactText(-0)).toBe('0');
    expect(parseKnots('-2/3, 0, 1/3, 1')).toEqual([-2 / 3, 0, 1 / 3, 1]);
    expect(parseKnots('−1, 2')).toEqual([-1, 2]);
    expect(() => parseKnots('0, 1/0')).toThrow(/knots\[1\] must be a finite number or a fraction p\/q, got 1\/0/);
  });
  test.prop([fc.double({ min: -1e6, max: 1e6, noNaN: true })], { seed: 14 })('parseKnots reads exactText back to the same double', (x) => {
    expect(parseKnots(`${exactText(x)}, 1e7`)[0]).toBe(x === 0 ? 0 : x);
  });
});

describe('formulas', () => {
  it('Temml writes MathML (inline mode: its display mode writes a style attribute) with the symbols as classes and no inline style', () => {
    const out = temml.renderToString(String.raw`\sym{level}{P_i^r} = (1 - \alpha_i^r)\,P_{i-1}^{r-1} + \alpha_i^r\,P_i^{r-1},\qquad \alpha_i^r = \frac{u - t_i}{t_{i+p-r+1} - t_i}`, TEMML_OPTIONS);
    expect(out).toMatch(/^<math/);
    expect(out).toContain('class="tp-sym-level"');
    expect(out).not.toMatch(/style=/);
  });
});
