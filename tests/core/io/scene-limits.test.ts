/** A caller's stricter scene limits (the page's editors): checked on the raw fields, before anything is built. */
import { describe, expect, it } from 'vitest';
import { EDITOR_SCENE_LIMITS, FfdError, PAGE_3D_SCENE_LIMITS, parseScene, sceneFromObject } from '../../../src/core';

const doc = (extra: Record<string, unknown>) => ({ format: 'ffd-lab-scene', version: 1, dim: 2, size: [4, 4], ...extra });
/** A point list that throws when anything reads it: the limits must refuse before. */
const untouchable = new Proxy([], { get: () => { throw new Error('the point list was read'); } });

describe('scene limits', () => {
  it('a 1000×1000 scene is refused for the page\'s editor before its point lists are read', () => {
    const big = doc({ size: [1000, 1000], displacements: untouchable, points: untouchable });
    expect(() => sceneFromObject(big, EDITOR_SCENE_LIMITS)).toThrow(/^scene\.size\[0\] must be at most 64 for the page's 2D editor \(got 1000\)$/);
    expect(() => sceneFromObject(doc({ size: [4, 65] }), { maxSizePerAxis: 64 })).toThrow(/^scene\.size\[1\] must be at most 64 \(got 65\)$/);
    expect(() => parseScene(JSON.stringify(doc({ size: [100, 4] })), EDITOR_SCENE_LIMITS)).toThrow(FfdError);
    expect(sceneFromObject(doc({ size: [64, 64] }), EDITOR_SCENE_LIMITS).lattice.size).toEqual([64, 64]);
    expect(sceneFromObject(doc({ size: [1000, 1000] })).lattice.size).toEqual([1000, 1000]);
  });
  it('dim, the degree given and the degree a missing field implies', () => {
    expect(() => sceneFromObject(doc({ dim: 3, size: [4, 4, 4] }), EDITOR_SCENE_LIMITS)).toThrow(/^scene\.dim must be 2 for the page's 2D editor \(got 3\)$/);
    expect(() => sceneFromObject(doc({ degree: [3, 7], size: [8, 8] }), EDITOR_SCENE_LIMITS)).toThrow(/^scene\.degree\[1\] must be at most 5 for the page's 2D editor \(got 7\)$/);
    expect(() => sceneFromObject(doc({ degree: 6, size: [8, 8] }), { maxDegree: 5 })).toThrow(/^scene\.degree\[0\] must be at most 5 \(got 6\)$/);
    expect(() => sceneFromObject(doc({ size: [8, 8] }), { maxDegree: 2 })).toThrow(
      /^scene\.degree\[0\] \(implied by scene\.size\[0\]\) must be at most 2 \(got 3\)$/,
    );
    // The editor builds Bernstein lattices of any size it allows (degree = size − 1): only the size limit applies.
    expect(sceneFromObject(doc({ basis: 'bernstein', size: [8, 4] }), EDITOR_SCENE_LIMITS).lattice.degree).toEqual([7, 3]);
    expect(() => sceneFromObject(doc({ basis: 'bernstein', size: [65, 4] }), EDITOR_SCENE_LIMITS)).toThrow(/^scene\.size\[0\] must be at most 64 for the page's 2D editor \(got 65\)$/);
  });
  it("the 3D section's limits", () => {
    const d3 = { format: 'ffd-lab-scene', version: 1, dim: 3, size: [4, 13, 4] };
    expect(() => sceneFromObject(d3, PAGE_3D_SCENE_LIMITS)).toThrow(/^scene\.size\[1\] must be at most 12 for the page's 3D section \(got 13\)$/);
    expect(() => sceneFromObject(doc({}), PAGE_3D_SCENE_LIMITS)).toThrow(/^scene\.dim must be 3 for the page's 3D section \(got 2\)$/);
    expect(sceneFromObject({ ...d3, size: [12, 12, 12] }, PAGE_3D_SCENE_LIMITS).lattice.size).toEqual([12, 12, 12]);
  });
});
