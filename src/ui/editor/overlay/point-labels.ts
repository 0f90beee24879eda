/**
 * The control points' labels [i;j] in a pane's overlay, as the thesis's figures print them: in the figure's text
 * size, set off up and to the right of each point by its radius plus a gap so that the label never covers the
 * point, with a halo in the paper's colour so that lines under it do not hide it. A label is rewritten only when its
 * position, size or text changed. Lattices of more than MAX_LABELLED points get no labels (they would be a blur).
 */
import { s, setAttr } from '../../dom';

/** The most control points that get labels. */
export const MAX_LABELLED = 400;

/** The label of control point (i, j). */
export function pointLabelText(i: number, j: number): string {
  return `[${i};${j}]`;
}

/** Where a label's text starts (left end of its baseline), CSS px: up and to the right of the point. */
export function labelAnchor(sx: number, sy: number, radius: number, textPx: number): [number, number] {
  const gap = 0.25 * textPx;
  return [sx + radius + gap, sy - radius - gap];
}

export class PointLabels {
  readonly group = s('g', { class: 'point-labels', 'aria-hidden': 'true' });
  private texts: SVGTextElement[] = [];
  private written: string[] = [];
  private builtSize = '';

  /** Draws the labels of an ni × nj lattice at the screen positions sx, sy (text), or none when `on` is false. */
  update(on: boolean, ni: number, nj: number, sx: readonly string[], sy: readonly string[], radius: number, textPx: number): void {
    const show = on && ni * nj <= MAX_LABELLED;
    this.group.style.display = show ? '' : 'none';
    if (!show) return;
    if (`${ni}x${nj}` !== this.builtSize) {
      this.builtSize = `${ni}x${nj}`;
      this.texts = [];
      this.written = [];
      for (let i = 0; i < ni; i++)
        for (let j = 0; j < nj; j++) {
          const t = s('text', { class: 'point-label' });
          t.textContent = pointLabelText(i, j);
          this.texts.push(t);
        }
      this.group.replaceChildren(...this.texts);
    }
    setAttr(this.group, 'font-size', `${textPx}px`);
    for (let k = 0; k < this.texts.length; k++) {
      const key = `${sx[k]},${sy[k]},${radius},${textPx}`;
      if (this.written[k] === key) continue;
      this.written[k] = key;
      const [x, y] = labelAnchor(Number(sx[k]), Number(sy[k]), radius, textPx);
      setAttr(this.texts[k], 'x', x.toFixed(2));
      setAttr(this.texts[k], 'y', y.toFixed(2));
    }
  }
}
