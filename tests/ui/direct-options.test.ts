import { describe, expect, it } from 'vitest';
import { createLattice } from '../../src/core';
import { decodeState, encodeState } from '../../src/ui/three-d/state';
import {
  defaultDirectOptions,
  describeDirectOptions,
  directOptionsFromObject,
  directOptionsToObject,
  manipOptionsOf,
} from '../../src/ui/state/direct-options';
import { defaultView, viewFromObject, viewToObject } from '../../src/ui/state/view';

describe('the Direct solve options of the page', () => {
  it('defaults add nothing to the URL nor to the core options; choices map to ManipOptions', () => {
    expect(directOptionsToObject(defaultDirectOptions())).toEqual({});
    expect(manipOptionsOf(defaultDirectOptions())).toEqual({});
    expect(viewToObject(defaultView()).direct).toEqual({ guard: true, handles: [] });
    const o = { energy: 'bending', symmetry: 'x', continuity: '1', lock: 'y' } as const;
    expect(manipOptionsOf(o)).toEqual({ energy: { kind: 'bending' }, symmetry: { axis: 'x' }, continuity: 1, lock: 'y' });
    expect(describeDirectOptions(o)).toMatch(/bending energy.*mirrored.*C¹.*along y only/);
  });

  it('travel in the 2D view (URL) and the 3D state, and refuse unknown values naming the field', () => {
    const v = defaultView();
    v.direct.solve = { energy: 'membrane', symmetry: 'y', continuity: '2', lock: 'none' };
    const back = viewFromObject(JSON.parse(JSON.stringify(viewToObject(v))));
    expect(back.direct.solve).toEqual(v.direct.solve);
    expect(() => viewFromObject({ direct: { symmetry: 'z' } })).toThrow(/view\.direct\.symmetry must be one of none, x, y/);
    expect(() => directOptionsFromObject({ energy: 'plate' }, 'f', 3)).toThrow(/f\.energy must be one of norm, membrane, bending/);

    const lattice = createLattice({ dim: 3, size: [4, 4, 4] });
    const direct = { energy: 'bending', symmetry: 'z', continuity: '0', lock: 'x' } as const;
    const text = encodeState({ model: 'sphere', wireframe: false, lattice, direct });
    expect(decodeState(text).direct).toEqual(direct);
    expect(encodeState({ model: 'sphere', wireframe: false, lattice, direct: defaultDirectOptions() })).not.toMatch(/do=/);
    expect(() => decodeState(text.replace(/do=[^&]*/, 'do=%7B%22lock%22%3A%22w%22%7D'))).toThrow(/3D state do\.lock must be one of/);
  });
});
