import { describe, expect, it } from 'vitest';
import {
  antiCentroid,
  collinearTriples,
  commonDenominator,
  fractionText,
  knotContinuity,
  knotPreset,
  minNormSingle,
  nurbsQuadratic,
  parseKnots,
  radiusError,
  sampleCubic,
  straightSpans,
  toFraction,
  type Pt,
} from '../../../src/ui/teaching/math';
import { tikzDocument } from '../../../src/ui/teaching/tikz';
import { timingCsv, timingLatex, timingSpread } from '../../../src/ui/teaching/timing-table';
import { basisRow, coxDeBoor, createLattice, linalg, skeleton, THESIS_SKELETON_EXAMPLE, THESIS_TIMING } from '../../../src/core';

const P: Pt[] = [[0, 0], [1, 2.5], [3, 2.5], [4, 0]];

describe('curves panel math', () => {
  it('Ferguson and Bézier start at P0; Ferguson ends at P2, Bézier at P3', () => {
    const f = sampleCubic('ferguson', P, 8);
    const b = sampleCubic('bezier', P, 8);
    expect(f[0]).toEqual([0, 0]);
    expect(f[8]).toEqual([3, 2.5]);
    expect(b[8]).toEqual([4, 0]);
  });
  it('Coons and the uniform B-spline on four points coincide and start at the anti-centroid', () => {
    const c = sampleCubic('coons', P, 16);
    const s = sampleCubic('bspline', P, 16);
    c.forEach((q, i) => {
      expect(q[0]).toBeCloseTo(s[i][0], 12);
      expect(q[1]).toBeCloseTo(s[i][1], 12);
    });
    const a = antiCentroid(P[0], P[1], P[2]);
    expect(c[0][0]).toBeCloseTo(a[0], 14);
    expect(c[0][1]).toBeCloseTo(a[1], 14);
    expect(a).toEqual([7 / 6, 12.5 / 6]);
  });
  it('straight-segment paradox: three collinear points give no straight span, four do', () => {
    const fig212: Pt[] = [[0, 0], [1, 2], [2, 1], [3, 1], [4, 1], [5, 2.4], [6, 0.3]];
    expect(collinearTriples(fig212)).toEqual([2]);
    expect(straightSpans(fig212)).toEqual([]);
    const fig213: Pt[] = [[0, 0], [1, 2], [2, 2.2], [3, 1], [4, 1], [5, 1], [6, 1]];
    expect(collinearTriples(fig213)).not.toContain(2);
    expect(straightSpans(fig213)).toEqual([3]);
    // and that span really is straight: every sample has y = 1
    for (const q of sampleCubic('coons', fig213.slice(3, 7), 10)) expect(q[1]).toBeCloseTo(1, 14);
  });
});

describe('basis panel math', () => {
  it('tripling a knot of a cubic gives C^0 there, C^2 elsewhere', () => {
    const c = knotContinuity([0, 1, 2, 3, 3, 3, 4, 5], 3);
    expect(c.find((x) => x.knot === 3)).toMatchObject({ multiplicity: 3, label: 'C^0' });
    expect(c.find((x) => x.knot === 1)?.label).toBe('C^2');
    expect(knotContinuity([0, 0, 0, 0, 0, 1], 3)[0].label).toBe('C^-1');
  });
  it('partition of unity on the domain [t_k, t_(m−k)]', () => {
    const knots = [0, 1, 2, 3, 4, 5, 6, 7, 8];
    const k = 3;
    for (const u of [3, 3.3, 4.5, 4.99]) {
      let s = 0;
      for (let i = 0; i < knots.length - k - 1; i++) s += coxDeBoor(knots, i, k, u);
      expect(s).toBeCloseTo(1, 14);
    }
    // the uniform cubic at its middle knot: 2/3
    expect(coxDeBoor(knots, 0, 3, 2)).toBeCloseTo(2 / 3, 15);
  });
  it('presets and knot parsing', () => {
    expect(knotPreset('uniform', 6, 3)).toEqual([0, 1, 2, 3, 4, 5]);
    expect(knotPreset('clamped', 10, 3)).toEqual([0, 0, 0, 0, 1, 2, 3, 3, 3, 3]);
    expect(parseKnots('0, 1 2;3')).toEqual([0, 1, 2, 3]);
    expect(() => parseKnots('0, 2, 1')).toThrow(/non-decreasing: 2 > 1 at index 2/);
    expect(() => parseKnots('0, x')).toThrow(/knots\[1\]/);
  });
});

describe('NURBS quarter circle', () => {
  it('C(0.5) = (√2/2, √2/2) and the radius error is at rounding level', () => {
    const pts: Pt[] = [[1, 0], [1, 1], [0, 1]];
    const w = [1, Math.SQRT1_2, 1];
    const h = nurbsQuadratic(pts, w, 0.5);
    expect(h[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(h[1]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(radiusError(pts, w, 2)).toBeLessThan(1e-14);
    expect(radiusError(pts, [1, 1, 1], 2)).toBeGreaterThan(0.01);
  });
});

describe('pseudoinverse panel math', () => {
  it('fractions of the thesis example: (BᵀB)⁻¹ = (1/77)[[13,−1],[−1,6]], A⁺ = (1/231)[…]', () => {
    const A = linalg.fromRows(THESIS_SKELETON_EXAMPLE.A.map((r) => [...r]));
    const sk = skeleton(A, { columns: [0, 2] });
    expect(commonDenominator(sk.BtBInv.data)).toBe(77);
    expect(Array.from(sk.BtBInv.data, (x) => fractionText(x * 77))).toEqual(['13', '-1', '-1', '6']);
    expect(commonDenominator(sk.Aplus.data)).toBe(231);
    expect(linalg.toRows(sk.Aplus).map((r) => r.map((x) => fractionText(x * 231)))).toEqual(THESIS_SKELETON_EXAMPLE.AplusTimes231.map((r) => r.map(String)));
    expect(fractionText(sk.CCtInv.data[0])).toBe('2/3');
  });
  it('toFraction refuses irrational values', () => {
    expect(toFraction(-43 / 231)).toEqual([-43, 231]);
    expect(toFraction(Math.SQRT2)).toBeNull();
    expect(fractionText(0)).toBe('0');
  });
  it('min-norm ΔP hits ΔQ, and ΔP + z hits it too with a larger norm (|ΔP+z|² = |ΔP|² + |z|²·(1+¼))', () => {
    const lat = createLattice({ size: [4, 4], degree: 3 });
    const b = basisRow(lat, [0.3, 0.6]);
    const r = minNormSingle(b, [0.3, 0.2], 5, 0.5);
    let x = 0, y = 0;
    for (let i = 0; i < b.length; i++) { x += b[i] * r.dP[i][0]; y += b[i] * r.dP[i][1]; }
    expect(x).toBeCloseTo(0.3, 14);
    expect(y).toBeCloseTo(0.2, 14);
    expect(Math.hypot(...r.residualOther)).toBeLessThan(1e-14);
    const z2 = r.z.reduce((s, v) => s + v * v, 0) * 1.25;
    expect(r.normOther ** 2).toBeCloseTo(r.normMin ** 2 + z2, 12);
    expect(r.normOther).toBeGreaterThan(r.normMin);
  });
});

describe('timing exports and TikZ', () => {
  const rows = THESIS_TIMING.map((t) => ({ density: t.density, points: t.points, thesisDeboorMs: t.deboorMs, thesisBernsteinMs: t.bernsteinMs, ours: { fast: timingSpread([3, 1, 2]) } }));
  it('timingSpread gives median, min and max', () => {
    expect(timingSpread([5, 1, 3, 2])).toEqual({ median: 2.5, min: 1, max: 5 });
  });
  it('CSV has one row per density with the thesis numbers', () => {
    const csv = timingCsv(rows, ['fast', 'gpu']).trim().split('\n');
    expect(csv[0]).toBe('density,points,thesis_deboor_ms,thesis_bernstein_ms,fast_median_ms,fast_min_ms,fast_max_ms,gpu_median_ms,gpu_min_ms,gpu_max_ms');
    expect(csv.slice(1)).toEqual(['1,16,5.64,0.56,2,1,3,,,', '2,49,14.7,3.54,2,1,3,,,', '4,169,40.3,11.7,2,1,3,,,', '8,625,275,54,2,1,3,,,']);
  });
  it('LaTeX is a booktabs tabular', () => {
    const tex = timingLatex(rows, ['fast']);
    expect(tex).toContain('\\toprule');
    expect(tex).toContain('8 & 625 & 275 & 54 & 2 \\\\');
  });
  it('TikZ paths, dots and labels in world coordinates', () => {
    const t = tikzDocument([
      { kind: 'path', pts: [[0, 0], [1, 0.5]], style: 'draw,->' },
      { kind: 'dot', pts: [[1, 1]], style: 'fill', r: 3 },
      { kind: 'text', pts: [[0, 1]], style: '', text: 'P_0' },
    ], [0, 8, 0, 4]);
    expect(t).toBe('\\begin{tikzpicture}[scale=1]\n  \\draw[->] (0,0) -- (1,0.5);\n  \\fill (1,1) circle (0.045);\n  \\node[above right] at (0,1) {P$_{0}$};\n\\end{tikzpicture}\n');
  });
});
