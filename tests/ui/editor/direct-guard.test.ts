/** The Direct mode guard (src/ui/editor/edit/direct-ops.ts, panels/direct-panel.ts): ΔQ scaled as a whole. */
import { describe, expect, it } from 'vitest';
import { createLattice, evaluateAtNormalised } from '../../../src/core';
import { addHandle, applyDirectDrag, beginDirectDrag, guardScale } from '../../../src/ui/editor/edit/direct-ops';
import { guardText } from '../../../src/ui/editor/panels/direct-panel';
import { Store } from '../../../src/ui/state/store';
import { defaultView } from '../../../src/ui/state/view';

describe('the 0.48 guard of a Direct drag', () => {
  it('scales the whole drag vector to the box edge: factor 0.64 for (0.75, 0.56)', () => {
    expect(guardScale(0.75, 0.56, 0.48, 0.48)).toBeCloseTo(0.64, 15);
    expect(guardScale(0.3, -0.2, 0.48, 0.48)).toBe(1);
    expect(guardScale(-0.2, -0.96, 0.48, 0.48)).toBe(0.5);
    expect(guardScale(0, 0, 0.48, 0.48)).toBe(1);
  });

  it('moves the held point along the cursor direction: (0.75, 0.56) gives ΔQ = (0.48, 0.3584), not (0.48, 0.48)', () => {
    const s = new Store(createLattice({ size: [4, 4] }), undefined, defaultView());
    expect(s.view.direct.guard).toBe(true);
    const k = addHandle(s, 0.5, 0.5);
    const before = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    const drag = beginDirectDrag(s, [k]);
    applyDirectDrag(s, drag, 0.75, 0.56);
    expect(drag.clipped).toBe(true);
    expect(drag.scale).toBeCloseTo(0.64, 15);
    expect(drag.delta[0]).toBeCloseTo(0.48, 15);
    expect(drag.delta[1]).toBeCloseTo(0.3584, 15);
    const after = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    const dq = [after[0] - before[0], after[1] - before[1]];
    expect(dq[0]).toBeCloseTo(0.48, 12);
    expect(dq[1]).toBeCloseTo(0.3584, 12);
    expect(dq[1] / dq[0]).toBeCloseTo(0.56 / 0.75, 12);
    // Guard off: the drag vector itself.
    s.setView((v) => (v.direct.guard = false));
    applyDirectDrag(s, drag, 0.75, 0.56);
    expect([drag.clipped, drag.scale, ...drag.delta]).toEqual([false, 1, 0.75, 0.56]);
  });

  it('says where the one-to-one bound applies and what decides where it does not', () => {
    expect(guardText(true, false)).toBe(
      "Each drag moves the surface by at most ±0.48 lattice steps per axis (ΔQ), shortened as a whole so it keeps the cursor's direction. The one-to-one bound on ΔP applies to uniform cubic B-spline lattices only; on this one the guard is the thesis's step limit, and det J (the fold check below) says whether the map stays one-to-one.",
    );
    expect(guardText(true, true)).toContain('On this lattice the one-to-one bound below also applies, to the control displacements ΔP.');
    expect(guardText(false, false)).toMatch(/^Guard off: a drag may move the surface by more than ±0\.48 \(ΔQ\)\. The one-to-one bound on ΔP applies to uniform cubic/);
  });
});
