// `ffd bench --degrees`' arithmetic (src/cli/bench-degrees.ts): the least-squares split of the medians into a
// per-point and a per-tap cost, and the store loop that the benchmark times beside the degrees.
import { describe, expect, it } from 'vitest';
import { FIT_DEGREES, fitDegreeRows, formatDegreeBench, storeLoop, type DegreeBenchRow } from '../../src/cli/bench-degrees';

function rows(dim: 2 | 3, time: (degree: number) => number): DegreeBenchRow[] {
  return [1, 2, 3, 4, 5].map((degree) => {
    const medianMs = time(degree);
    const vsCubic = time(3) / medianMs;
    return { dim, degree, grid: [4, 4], medianMs, mptsPerS: 1, vsCubic, perTapVsCubic: (vsCubic * (degree + 1)) / 4 };
  });
}

describe('fitDegreeRows', () => {
  it('recovers F and T from medians on a line time = F + T·(degree + 1), per dimension', () => {
    const all = [...rows(2, (d) => 0.8 + 0.45 * (d + 1)), ...rows(3, (d) => 2.5 + 1.25 * (d + 1))];
    const f2 = fitDegreeRows(all, 2);
    const f3 = fitDegreeRows(all, 3);
    expect(f2.fixedMs).toBeCloseTo(0.8, 12);
    expect(f2.perTapMs).toBeCloseTo(0.45, 12);
    expect(f3.fixedMs).toBeCloseTo(2.5, 12);
    expect(f3.perTapMs).toBeCloseTo(1.25, 12);
  });

  it('is the least-squares line of degrees 2–5 when the medians are off the line: residuals sum to 0 and are orthogonal to the taps', () => {
    const noise = [0.07, -0.11, 0.02, 0.09, -0.04];
    const all = rows(2, (d) => 1 + 0.5 * (d + 1) + noise[d - 1]);
    const { fixedMs, perTapMs } = fitDegreeRows(all, 2);
    const fitted = all.filter((r) => FIT_DEGREES.includes(r.degree));
    expect(fitted.map((r) => r.degree)).toEqual([2, 3, 4, 5]);
    const res = fitted.map((r) => r.medianMs - fixedMs - perTapMs * (r.degree + 1));
    expect(res.reduce((a, b) => a + b, 0)).toBeCloseTo(0, 12);
    expect(res.reduce((a, r, k) => a + r * (fitted[k].degree + 1), 0)).toBeCloseTo(0, 12);
  });

  it('leaves degree 1 out (it sums by forward differences): however far it is from the line, F and T stay', () => {
    for (const d1 of [0.2, 1.3, 9]) {
      const f = fitDegreeRows(rows(3, (d) => (d === 1 ? d1 : 2.5 + 1.25 * (d + 1))), 3);
      expect(f.fixedMs).toBeCloseTo(2.5, 12);
      expect(f.perTapMs).toBeCloseTo(1.25, 12);
    }
  });
});

describe('storeLoop', () => {
  for (const dim of [2, 3] as const)
    it(`${dim}D: writes exactly the points' numbers, a pass's index × scale and scale in turn, nothing after them`, () => {
      const points = 10;
      const out = new Float64Array(points * dim + 5).fill(-1);
      storeLoop(out, points, dim, 0.5);
      for (let pass = 0; pass < points * dim; pass += 2 * dim)
        for (let k = 0; k < 2 * dim; k++) expect(out[pass + k]).toBe(k % 2 === 0 ? pass * 0.5 : 0.5);
      expect(Array.from(out.subarray(points * dim))).toEqual([-1, -1, -1, -1, -1]);
    });

  it('leaves an odd last point alone', () => {
    const out = new Float64Array(3 * 2).fill(-1);
    storeLoop(out, 3, 2, 0.5);
    expect(Array.from(out)).toEqual([0, 0.5, 0, 0.5, -1, -1]);
  });
});

describe('formatDegreeBench', () => {
  it('prints, per dimension, the store loop and the factor degree 1 would need for 0.9 of cubic per tap', () => {
    // Cubic 4 ms, degree 1 2.5 ms, stores 1 ms: 0.9 per tap needs degree 1 at 4·2/(4·0.9) = 2.22 ms = 2.22× the stores.
    const all = [...rows(2, (d) => (d === 1 ? 2.5 : d + 1)), ...rows(3, (d) => (d === 1 ? 2.5 : d + 1))];
    const text = formatDegreeBench({ rows: all, stores: [{ dim: 2, medianMs: 1 }, { dim: 3, medianMs: 2 }] }, 3);
    expect(text).toContain('2D: a loop that only stores the same points takes 1.00 ms; degree 1 takes 2.50× that, and 0.9 of cubic per tap would take 2.22×');
    expect(text).toContain('3D: a loop that only stores the same points takes 2.00 ms; degree 1 takes 1.25× that, and 0.9 of cubic per tap would take 1.11×');
  });
});
