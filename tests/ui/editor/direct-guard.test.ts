/**
 * The Direct mode guard (src/ui/editor/edit/direct-ops.ts, panels/direct-panel.ts, panels/fold-guard-text.ts): the
 * largest fraction of the drag proven fold-free, the whole ΔP scaled so the drag keeps its direction.
 */
import { describe, expect, it } from 'vitest';
import { certifyJacobian, createLattice, evaluateAtNormalised } from '../../../src/core';
import { addHandle, applyDirectDrag, beginDirectDrag } from '../../../src/ui/editor/edit/direct-ops';
import { guardText } from '../../../src/ui/editor/panels/direct-panel';
import { dragPercent, foldGuardText } from '../../../src/ui/editor/panels/fold-guard-text';
import { Store } from '../../../src/ui/state/store';
import { defaultView } from '../../../src/ui/state/view';

describe('the fold-free guard of a Direct drag', () => {
  it('on the 4×4 Bézier lattice a drag of the centre by 2 that would fold stops at the proven 62 %, towards the cursor', () => {
    const s = new Store(createLattice({ size: [4, 4] }), undefined, defaultView());
    expect(s.view.direct.guard).toBe(true);
    const k = addHandle(s, 0.5, 0.5);
    const before = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    const drag = beginDirectDrag(s, [k]);
    applyDirectDrag(s, drag, 2, 0);
    const f = drag.result!.fold!;
    expect([f.status, f.test]).toEqual(['stopped', 'certified-det-j']);
    expect(drag.clipped).toBe(true);
    expect(drag.scale).toBe(f.fraction);
    expect(drag.scale).toBeGreaterThan(0.6);
    expect(drag.scale).toBeLessThan(0.63);
    expect(drag.delta).toEqual([2 * drag.scale, 0]);
    const after = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    expect(after[0] - before[0]).toBeCloseTo(2 * drag.scale, 12);
    expect(after[1] - before[1]).toBeCloseTo(0, 12);
    expect(certifyJacobian(s.lattice).verdict).toBe('proven-injective-locally');
    expect(foldGuardText(f)).toBe(`stopped at ${dragPercent(f.fraction)} of the drag: certified fold-free (Bernstein det J); beyond it the surface folds`);
    expect(dragPercent(f.fraction)).toBe('62.3 %');
    // Guard off: the drag vector itself, folded.
    s.setView((v) => (v.direct.guard = false));
    applyDirectDrag(s, drag, 2, 0);
    expect([drag.clipped, drag.scale, ...drag.delta, drag.result!.fold]).toEqual([false, 1, 2, 0, null]);
    expect(certifyJacobian(s.lattice).verdict).toBe('folded');
  });

  it('a drag that does not fold is applied whole and keeps the cursor direction: (0.75, 0.56) moves the point by (0.75, 0.56)', () => {
    const s = new Store(createLattice({ size: [4, 4] }), undefined, defaultView());
    const k = addHandle(s, 0.5, 0.5);
    const before = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    const drag = beginDirectDrag(s, [k]);
    applyDirectDrag(s, drag, 0.75, 0.56);
    expect([drag.clipped, drag.scale, ...drag.delta]).toEqual([false, 1, 0.75, 0.56]);
    expect(foldGuardText(drag.result!.fold!)).toBe('the whole drag: certified fold-free (Bernstein det J)');
    const after = evaluateAtNormalised(s.lattice, [0.5, 0.5]);
    expect(after[0] - before[0]).toBeCloseTo(0.75, 12);
    expect(after[1] - before[1]).toBeCloseTo(0.56, 12);
  });

  it('on a uniform cubic lattice the 0.48 bound proves a small drag (no certificate); a long one is certified', () => {
    const s = new Store(createLattice({ size: [6, 6], basis: 'bspline', knots: 'uniform', frame: { origin: [0, 0], axes: [[5, 0], [0, 5]] } }), undefined, defaultView());
    const k = addHandle(s, 0.5, 0.5);
    const drag = beginDirectDrag(s, [k]);
    applyDirectDrag(s, drag, 0.2, 0.1);
    expect(foldGuardText(drag.result!.fold!)).toBe('the whole drag: fold-free by the 0.48 bound (Theorem 17)');
    expect(drag.result!.fold!.certifications).toBe(0);
    applyDirectDrag(s, drag, 1.5, 0);
    expect(drag.result!.fold!.test).toBe('certified-det-j');
    expect(drag.scale).toBeLessThan(1);
    expect(certifyJacobian(s.lattice).verdict).toBe('proven-injective-locally');
  });

  it('a lattice folded before the drag is held still, and the panel says why', () => {
    const l = createLattice({ size: [4, 4], displacements: Array.from({ length: 16 }, (_, i) => (i === 5 ? [8, 0] : [0, 0])) });
    const s = new Store(l, undefined, defaultView());
    const k = addHandle(s, 0.8, 0.2);
    const start = Float64Array.from(s.lattice.displacements);
    const drag = beginDirectDrag(s, [k]);
    applyDirectDrag(s, drag, 0.1, 0);
    expect(drag.result!.fold!.status).toBe('start-not-proven');
    expect(Array.from(s.lattice.displacements)).toEqual(Array.from(start));
    expect(foldGuardText(drag.result!.fold!)).toMatch(/^held still: the lattice is not certified fold-free before this drag \(folded\)/);
  });

  it('says which test the guard uses on this lattice', () => {
    expect(guardText(true, false)).toBe(
      "Each drag stops before the map folds, at the largest step proven by the certified Bernstein-form det J test (the 0.48 bound on ΔP applies to uniform cubic B-spline lattices only, not to this one); the step is shortened as a whole so it keeps the cursor's direction.",
    );
    expect(guardText(true, true)).toContain('proven by the 0.48 bound on the control displacements ΔP below where it holds, else by the certified Bernstein-form det J test');
    expect(guardText(false, false)).toMatch(/^Guard off: a drag moves the surface as far as asked, fold or not/);
  });
});
