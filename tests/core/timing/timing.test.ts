import { describe, expect, it } from 'vitest';
import { createLattice, median, THESIS_TIMING, thesisTimingComparison, timeEvaluation } from '../../../src/core';

/** A clock that advances by the next step on every read: timings become exact, known numbers. */
function fakeClock(steps: number[]) {
  let t = 0;
  let i = 0;
  return () => {
    const v = t;
    t += steps[i++ % steps.length];
    return v;
  };
}

describe('timing', () => {
  it('median of odd and even counts', () => {
    expect(median([5, 1, 3])).toBe(3);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(() => median([])).toThrow(/times must hold at least one measurement/);
  });
  it('timeEvaluation reports the runs, median, spread and throughput of the clock it is given', () => {
    const lat = createLattice({ size: [4, 4] });
    // Each run reads the clock twice: the step after the first read is the run's duration.
    const t = timeEvaluation(lat, 'fast', [100, 50], 5, fakeClock([2, 0, 4, 0, 1, 0, 8, 0, 3, 0]), { repeat: 1 });
    expect(t.times).toEqual([2, 4, 1, 8, 3]);
    expect(t.medianMs).toBe(3);
    expect(t.minMs).toBe(1);
    expect(t.maxMs).toBe(8);
    expect(t.points).toBe(5000);
    expect(t.mptsPerS).toBeCloseTo(5000 / 3 / 1000, 12);
    const r = timeEvaluation(lat, 'deboor', [4, 4], 2, fakeClock([10, 0]), { repeat: 5, f32: true });
    expect(r.times).toEqual([2, 2]);
    expect(r.f32).toBe(true);
  });
  it('minBatchMs doubles the repeat until one batch lasts that long, so a coarse clock does not time 0', () => {
    const lat = createLattice({ size: [4, 4] });
    // The real clock in 0.1 ms ticks, as a page's performance.now may tick: one evaluation of 16 points takes
    // microseconds, so most runs of one evaluation read 0.
    const coarse = () => Math.floor(performance.now() / 0.1) * 0.1;
    const plain = timeEvaluation(lat, 'fast', [4, 4], 9, coarse, { repeat: 1 });
    expect(plain.repeat).toBe(1);
    expect(plain.minMs).toBe(0);
    const calibrated = timeEvaluation(lat, 'fast', [4, 4], 3, coarse, { repeat: 1, minBatchMs: 2 });
    expect(calibrated.repeat).toBeGreaterThan(1);
    expect(Math.log2(calibrated.repeat) % 1).toBe(0); // doubled
    expect(calibrated.minMs).toBeGreaterThan(0);
    // A clock that stands still stops the calibration after 2¹² doublings' worth.
    expect(timeEvaluation(lat, 'fast', [4, 4], 1, () => 0, { repeat: 3, minBatchMs: 2 }).repeat).toBe(3 * 2 ** 12);
  });
  it('the thesis numbers of table 3.5 and the comparison layout', () => {
    expect(THESIS_TIMING.map((t) => [t.density, t.points, t.deboorMs, t.bernsteinMs])).toEqual([
      [1, 16, 5.64, 0.56],
      [2, 49, 14.7, 3.54],
      [4, 169, 40.3, 11.7],
      [8, 625, 275, 54],
    ]);
    const table = thesisTimingComparison(fakeClock([1, 0]), 3);
    expect(table.length).toBe(4);
    expect(table.map((row) => row.map((t) => t.method))).toEqual(new Array(4).fill(['deboor', 'bernstein', 'pointwise', 'fast']));
    expect(table.map((row) => row[0].points)).toEqual([16, 49, 169, 625]);
  });
  it('rejects a run count below one', () => {
    expect(() => timeEvaluation(createLattice({ size: [4, 4] }), 'fast', [4, 4], 0, () => 0)).toThrow(/runs must be an integer of at least 1 \(got 0\)/);
  });
});
