/** TikZ text for a recorded figure (pure: no DOM), in the figure's world coordinates. */
import { latexLabel } from '../../core';
import { fmt } from './math';

export interface TikzItem {
  kind: 'path' | 'dot' | 'text';
  pts: [number, number][];
  /** TikZ options, e.g. 'draw', 'draw,->', 'fill'. */
  style: string;
  closed?: boolean;
  r?: number;
  /** A label in the figures' notation (`P_i^r`: scripts typeset as math, see the core's latexLabel), above right of pts[0]: the lower left corner of the place the figure gave it. */
  text?: string;
}

const n = (x: number): string => fmt(x, 4);

/**
 * A `tikzpicture` scaled so the world rectangle is 8 cm wide. Paths become `\draw (x,y) -- …;`, dots
 * `\fill (x,y) circle (…);`, labels `\node`.
 */
export function tikzDocument(items: readonly TikzItem[], world: readonly [number, number, number, number]): string {
  const scale = 8 / (world[1] - world[0] || 1);
  const lines = [`\\begin{tikzpicture}[scale=${n(scale)}]`];
  for (const it of items) {
    if (it.kind === 'path') {
      if (it.pts.length < 2) continue;
      const [cmd, ...opts] = it.style.split(',');
      const o = opts.length ? `[${opts.join(',')}]` : '';
      lines.push(`  \\${cmd === 'fill' ? 'fill' : 'draw'}${o} ${it.pts.map((p) => `(${n(p[0])},${n(p[1])})`).join(' -- ')}${it.closed ? ' -- cycle' : ''};`);
    } else if (it.kind === 'dot') {
      const [x, y] = it.pts[0];
      lines.push(`  \\fill (${n(x)},${n(y)}) circle (${n((it.r ?? 3) * 0.015 / scale)});`);
    } else {
      const [x, y] = it.pts[0];
      lines.push(`  \\node[above right] at (${n(x)},${n(y)}) {${latexLabel(it.text ?? '')}};`);
    }
  }
  lines.push('\\end{tikzpicture}');
  return lines.join('\n') + '\n';
}
