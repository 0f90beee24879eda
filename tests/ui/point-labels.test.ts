/** The control points' labels [i;j] (src/ui/editor/overlay/point-labels.ts) and when they are shown (state/view.ts). */
import { describe, expect, it } from 'vitest';
import { labelAnchor, MAX_LABELLED, pointLabelText } from '../../src/ui/editor/overlay/point-labels';
import { defaultView, pointLabelsShown, viewFromObject } from '../../src/ui/state/view';

describe('point labels', () => {
  it('read [i;j] as the thesis prints them', () => {
    expect(pointLabelText(0, 0)).toBe('[0;0]');
    expect(pointLabelText(3, 12)).toBe('[3;12]');
  });

  it('start right of the point and sit above it (the text, above its baseline, never covers the circle)', () => {
    const [x, y] = labelAnchor(100, 50, 6, 12);
    expect(x).toBe(109); // 100 + radius 6 + gap 0.25·12
    expect(y).toBe(41); // 50 − 6 − 3
    expect(x).toBeGreaterThan(100 + 6);
    expect(y).toBeLessThan(50 - 6);
    // The gap grows with the figure's text (presentation mode).
    const [x2, y2] = labelAnchor(100, 50, 9, 24);
    expect([x2, y2]).toEqual([115, 35]);
    expect(MAX_LABELLED).toBe(400);
  });

  it('are on by default in Compare, off in Lattice and Direct, and the user choice wins in every mode', () => {
    const v = defaultView();
    expect(v.mode).toBe('compare');
    expect(pointLabelsShown(v)).toBe(true);
    v.mode = 'lattice';
    expect(pointLabelsShown(v)).toBe(false);
    v.mode = 'direct';
    expect(pointLabelsShown(v)).toBe(false);
    v.layers.labels = true;
    expect(pointLabelsShown(v)).toBe(true);
    v.mode = 'compare';
    v.layers.labels = false;
    expect(pointLabelsShown(v)).toBe(false);
  });

  it('travel in the view object of the URL; a non-boolean is refused naming the field', () => {
    expect(viewFromObject({ layers: { labels: true } }).layers.labels).toBe(true);
    expect(viewFromObject({}).layers.labels).toBeUndefined();
    expect(() => viewFromObject({ layers: { labels: 'yes' } })).toThrow(/view\.layers\.labels/);
  });
});
