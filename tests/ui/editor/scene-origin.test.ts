/** Where the scene came from (src/ui/editor/scene-origin.ts): a loaded preset, "(edited)" after an edit, not after Undo. */
import { describe, expect, it } from 'vitest';
import { createLattice } from '../../../src/core';
import { nudgeControl } from '../../../src/ui/editor/edit/control-ops';
import { SceneOrigin } from '../../../src/ui/editor/scene-origin';
import { Store } from '../../../src/ui/state/store';
import { defaultView } from '../../../src/ui/state/view';

function setup() {
  const s = new Store(createLattice({ size: [4, 4] }), undefined, defaultView());
  const o = new SceneOrigin(s, null);
  s.subscribe((c) => o.changed(c));
  return { s, o };
}

describe('SceneOrigin', () => {
  it('a loaded preset reads "(edited)" after an edit and loses it after Undo back to the scene as loaded', () => {
    const { s, o } = setup();
    expect(o.label()).toBeNull();
    o.load('fig-3-4');
    expect(o.label()).toBe('Fig. 3.4 — plus [2;2] by (0.1, −0.2)');
    expect(o.caption(null, 4)).toMatch(/^\[1;1\] moved by \(0\.3, 0\.4\), then \[2;2\] by \(0\.1, −0\.2\) to \(2\.1, 1\.8\) \(thesis fig\. 3\.4\)\. 4×4 B-spline/);
    s.edit(() => nudgeControl(s.lattice, 0, 0.01, 0));
    expect(o.state?.edited).toBe(true);
    expect(o.label()).toBe('Fig. 3.4 — plus [2;2] by (0.1, −0.2) (edited)');
    expect(o.caption(null, 4)).toMatch(/^Fig\. 3\.4 — plus \[2;2\] by \(0\.1, −0\.2\) \(edited\)\. 4×4 B-spline/);
    s.edit(() => nudgeControl(s.lattice, 0, 0.01, 0));
    s.undo();
    expect(o.state?.edited).toBe(true);
    s.undo();
    expect(o.state).toEqual({ preset: expect.objectContaining({ id: 'fig-3-4' }), edited: false });
    expect(o.label()).toBe('Fig. 3.4 — plus [2;2] by (0.1, −0.2)');
    s.redo();
    expect(o.label()).toMatch(/\(edited\)$/);
  });

  it('changed() reports when "(edited)" flips, once', () => {
    const s = new Store(createLattice({ size: [4, 4] }), undefined, defaultView());
    const o = new SceneOrigin(s, null);
    const flips: boolean[] = [];
    s.subscribe((c) => flips.push(o.changed(c)));
    o.load('fig-3-3');
    flips.length = 0;
    const steps: [boolean | undefined, number][] = [];
    for (const step of [
      () => s.edit(() => nudgeControl(s.lattice, 5, 0, 0.1)),
      () => s.edit(() => nudgeControl(s.lattice, 5, 0, 0.1)),
      () => s.undo(),
      () => s.undo(),
    ]) {
      flips.length = 0;
      step();
      steps.push([o.state?.edited, flips.filter(Boolean).length]);
    }
    expect(steps).toEqual([[true, 1], [true, 0], [true, 0], [false, 1]]);
  });
});
