/**
 * The geometry both 2D renderers draw (src/ui/editor/render/geometry.ts): the stroked grid segments are exactly the
 * polylines of the strided rows and columns, the heat mesh carries the texture coordinates heat-texture.ts
 * promises, arrows point from the undeformed to the deformed sample with the head at the tip.
 */
import { describe, expect, it } from 'vitest';
import { displacementArrows, dotIndices, dotShape, gridSegments, heatMesh, pictureTex } from '../../src/ui/editor/render/geometry';
import { strideIndices } from '../../src/ui/editor/render/pane-scene';

describe('gridSegments', () => {
  it('joins neighbours along every u-line and v-line of a small grid', () => {
    // 3 × 2 grid (a = 0..2, b = 0..1): 3 u-lines of 1 segment, 2 v-lines of 2 segments.
    expect(Array.from(gridSegments(3, 2, 65))).toEqual([0, 1, 2, 3, 4, 5, 0, 2, 2, 4, 1, 3, 3, 5]);
  });

  it('strokes only the strided lines on dense grids, each line with all its samples', () => {
    const nu = 201;
    const nv = 150;
    const segs = gridSegments(nu, nv, 65);
    const rows = strideIndices(nu, 65);
    const cols = strideIndices(nv, 65);
    expect(rows.length).toBeLessThanOrEqual(65);
    expect(rows[rows.length - 1]).toBe(nu - 1);
    expect(segs.length / 2).toBe(rows.length * (nv - 1) + cols.length * (nu - 1));
    const rowSet = new Set(rows);
    const colSet = new Set(cols);
    const seen = new Set<string>();
    for (let s = 0; s < segs.length; s += 2) {
      const [p, q] = [segs[s], segs[s + 1]];
      const [a0, b0, a1, b1] = [Math.floor(p / nv), p % nv, Math.floor(q / nv), q % nv];
      // Neighbours along one axis, on a strided line of the other.
      if (a0 === a1) {
        if (b1 - b0 !== 1 || !rowSet.has(a0)) expect.unreachable(`segment ${p}-${q} is not on a strided u-line`);
      } else {
        if (a1 - a0 !== 1 || b1 !== b0 || !colSet.has(b0)) expect.unreachable(`segment ${p}-${q} is not on a strided v-line`);
      }
      seen.add(`${p}-${q}`);
    }
    expect(seen.size).toBe(segs.length / 2);
  });

  it('has no segments on a single row or column', () => {
    expect(gridSegments(1, 1, 65).length).toBe(0);
    expect(Array.from(gridSegments(1, 3, 65))).toEqual([0, 1, 1, 2]);
  });
});

describe('heatMesh', () => {
  it('takes every sample of a small grid with the heat texture coordinates (pixel centres, v up)', () => {
    const nu = 3;
    const nv = 2;
    const surface = Float64Array.from({ length: nu * nv * 2 }, (_, i) => i * 0.5);
    const m = heatMesh(surface, nu, nv, 3, 2);
    expect([m.mu, m.mv]).toEqual([3, 2]);
    expect(Array.from(m.positions)).toEqual(Array.from(surface));
    // sample (a, b) → (a/(nu−1)·(W−1) + 0.5, (H−1) − b/(nv−1)·(H−1) + 0.5)
    expect(Array.from(m.tex)).toEqual([0.5, 1.5, 0.5, 0.5, 1.5, 1.5, 1.5, 0.5, 2.5, 1.5, 2.5, 0.5]);
  });

  it('subsamples dense grids to at most 49 vertices per axis, keeping the corners', () => {
    const nu = 257;
    const nv = 129;
    const surface = new Float64Array(nu * nv * 2);
    for (let a = 0; a < nu; a++)
      for (let b = 0; b < nv; b++) {
        surface[(a * nv + b) * 2] = a;
        surface[(a * nv + b) * 2 + 1] = b;
      }
    const m = heatMesh(surface, nu, nv, 256, 129);
    expect(m.mu).toBeLessThanOrEqual(49);
    expect(m.mv).toBeLessThanOrEqual(49);
    const last = (m.mu * m.mv - 1) * 2;
    expect([m.positions[0], m.positions[1], m.positions[last], m.positions[last + 1]]).toEqual([0, 0, nu - 1, nv - 1]);
    expect([m.tex[last], m.tex[last + 1]]).toEqual([255.5, 0.5]);
  });
});

describe('pictureTex', () => {
  it('maps the mesh corners to the image corners, v up', () => {
    const out = new Float64Array(2);
    pictureTex(0, 0, 33, 33, 640, 480, out);
    expect(Array.from(out)).toEqual([0, 480]);
    pictureTex(32, 32, 33, 33, 640, 480, out);
    expect(Array.from(out)).toEqual([640, 0]);
  });
});

describe('displacementArrows', () => {
  it('draws an arrow from each moved sample to its new place, none for samples that did not move', () => {
    // 2 × 1 grid in screen pixels: sample 0 moves 20 px right, sample 1 stays.
    const from = [0, 0, 50, 50];
    const to = [20, 0, 50, 50];
    const a = displacementArrows(from, to, 2, 1, 5);
    expect(a.count).toBe(1);
    // Shaft from the start to just before the head (0.8 of the head length back from the tip).
    expect(Array.from(a.shafts)).toEqual([0, 0, 16, 0]);
    // Head: the tip and two corners 5 px back, ±2.5 px to the sides.
    expect(Array.from(a.heads)).toEqual([20, 0, 15, 2.5, 15, -2.5]);
  });

  it('keeps the head at most half the arrow', () => {
    const a = displacementArrows([0, 0], [4, 0], 1, 1, 5);
    expect(a.heads[2]).toBe(2);
  });
});

describe('dotIndices', () => {
  it('draws every sample of a small grid in both dotted styles and none for lines', () => {
    expect(Array.from(dotIndices(3, 2, 'points'))).toEqual([0, 1, 2, 3, 4, 5]);
    expect(Array.from(dotIndices(3, 2, 'both'))).toEqual([0, 1, 2, 3, 4, 5]);
    expect(dotIndices(3, 2, 'lines').length).toBe(0);
  });

  it('puts the dots of style "both" where the drawn grid lines cross on dense grids', () => {
    const nu = 189;
    const nv = 150;
    const dots = dotIndices(nu, nv, 'both');
    const rows = strideIndices(nu, 65);
    const cols = strideIndices(nv, 65);
    expect(dots.length).toBe(rows.length * cols.length);
    const crossings = new Set(rows.flatMap((a) => cols.map((b) => a * nv + b)));
    for (const i of dots) if (!crossings.has(i)) expect.unreachable(`dot ${i} is not on a crossing of drawn lines`);
    // The corners are always among them.
    expect([dots[0], dots[dots.length - 1]]).toEqual([0, nu * nv - 1]);
  });

  it('keeps every sample of style "points" up to 201 per axis, then an even subset', () => {
    expect(dotIndices(201, 201, 'points').length).toBe(201 * 201);
    const dense = dotIndices(1024, 1024, 'points');
    expect(dense.length).toBeLessThanOrEqual(201 * 201);
    expect(dense.length).toBe(strideIndices(1024, 201).length ** 2);
  });

  it('draws thousands of dots as squares, fewer as discs', () => {
    expect(dotShape(4000)).toBe('disc');
    expect(dotShape(4001)).toBe('square');
  });
});
