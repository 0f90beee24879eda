/**
 * The lattice figure as a standalone SVG document (pure string building): the page's figure — undeformed
 * lattice, surface grid, control polygon, dashed control displacements, control points, tick labels — with the
 * styles written as attributes (no stylesheet), so any viewer, Inkscape or a browser shows it the same.
 * Equal axis scale, y up, the page's margins. 2D figures only. FigureTextOptions: `labels.pointAt` is the control
 * points' tooltip, `decimal` the separator of the tick labels and tooltips (the geometry keeps '.').
 */
import { FfdError } from '../errors';
import { FIGURE_COLOURS, figureBounds, figureText, gridLines, movedControlPoints, niceTicks, validateFigure, type FigureData, type FigureTextOptions } from './export-figure';
import { formatFixed } from './number-format';
import { singleLine } from './export-text';

export interface SvgFigureOptions extends FigureTextOptions {
  /** Pixels. Default 800 × 600. */
  readonly width?: number;
  readonly height?: number;
  /** Title: the SVG's <title> and a caption line above the plot (escaped). */
  readonly title?: string;
  /** Background fill; 'none' for transparent. Default white. */
  readonly background?: string;
}

/** Text for XML character data and attribute values: & < > " ' escaped, control characters removed. */
export function escapeXml(text: string): string {
  return singleLine(String(text)).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

const MARGIN = { left: 44, right: 20, top: 20, bottom: 36 };
const POINT_RADIUS = 5;

/** The standalone SVG text of the figure. Throws FfdError for a 3D figure or a bad size. Allocates. */
export function exportSvgFigure(fig: FigureData, options: SvgFigureOptions = {}): string {
  validateFigure(fig, 2);
  const w = options.width ?? 800;
  const h = options.height ?? 600;
  for (const [name, v] of [['width', w], ['height', h]] as const)
    if (!Number.isInteger(v) || v < 16 || v > 16384) throw new FfdError(name, v, 'must be an integer from 16 to 16384 (pixels)');
  const background = options.background ?? '#ffffff';
  if (!/^(none|#[0-9a-fA-F]{3}|#[0-9a-fA-F]{6}|[a-z]{3,20})$/.test(background))
    throw new FfdError('background', background, 'must be a #rgb/#rrggbb colour, a colour name or none');
  const { labels, decimal } = figureText(options);

  const top = MARGIN.top + (options.title !== undefined ? 18 : 0);
  const box = figureBounds(fig);
  const bw = box.max[0] - box.min[0];
  const bh = box.max[1] - box.min[1];
  const availW = Math.max(1, w - MARGIN.left - MARGIN.right);
  const availH = Math.max(1, h - top - MARGIN.bottom);
  const scale = Math.min(availW / bw, availH / bh);
  const ox = MARGIN.left + (availW - bw * scale) / 2 - box.min[0] * scale;
  const oy = top + (availH - bh * scale) / 2 + box.max[1] * scale;
  const px = (x: number) => formatFixed(ox + x * scale, 2);
  const py = (y: number) => formatFixed(oy - y * scale, 2);

  const path = (cls: string, p: ArrayLike<number>, counts: readonly number[], stroke: string, width: number) => {
    let d = '';
    for (const line of gridLines(counts))
      line.forEach((i, t) => {
        d += `${t === 0 ? 'M' : 'L'}${px(p[i * 2])} ${py(p[i * 2 + 1])}`;
      });
    return `<path class="${cls}" fill="none" stroke="${stroke}" stroke-width="${width}" stroke-linejoin="round" d="${d}"/>`;
  };

  const out: string[] = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`,
  ];
  if (options.title !== undefined) out.push(`<title>${escapeXml(options.title)}</title>`);
  if (background !== 'none') out.push(`<rect width="${w}" height="${h}" fill="${background}"/>`);
  if (options.title !== undefined)
    out.push(`<text x="${formatFixed(w / 2, 2)}" y="${MARGIN.top + 6}" text-anchor="middle" font-family="sans-serif" font-size="14" fill="#222">${escapeXml(options.title)}</text>`);

  const ticks: string[] = [];
  const bottom = formatFixed(Number(py(box.min[1])) + 18, 2);
  const left = formatFixed(Number(px(box.min[0])) - 12, 2);
  for (const x of niceTicks(box.min[0], box.max[0])) ticks.push(`<text x="${px(x)}" y="${bottom}" text-anchor="middle">${formatFixed(x, 6, true, decimal)}</text>`);
  for (const y of niceTicks(box.min[1], box.max[1]))
    ticks.push(`<text x="${left}" y="${py(y)}" text-anchor="end" dominant-baseline="middle">${formatFixed(y, 6, true, decimal)}</text>`);
  out.push(`<g class="axes" fill="${FIGURE_COLOURS.muted}" font-family="sans-serif" font-size="12">`, ...ticks, '</g>');

  out.push(
    path('undeformed-grid', fig.base, fig.size, FIGURE_COLOURS.reference, 1),
    path('surface-grid', fig.surface, fig.counts, FIGURE_COLOURS.surface, 1.25),
    path('control-polygon', fig.control, fig.size, FIGURE_COLOURS.control, 1.5),
  );
  out.push(`<g class="control-displacement" stroke="${FIGURE_COLOURS.control}" stroke-width="1" stroke-dasharray="3 3">`);
  for (const i of movedControlPoints(fig))
    out.push(`<line x1="${px(fig.base[i * 2])}" y1="${py(fig.base[i * 2 + 1])}" x2="${px(fig.control[i * 2])}" y2="${py(fig.control[i * 2 + 1])}"/>`);
  out.push('</g>');
  out.push(`<g class="control-points" fill="#ffffff" stroke="${FIGURE_COLOURS.control}" stroke-width="2">`);
  const nj = fig.size[1];
  for (let i = 0; i < fig.control.length / 2; i++) {
    const cx = fig.control[i * 2];
    const cy = fig.control[i * 2 + 1];
    const label = labels.pointAt
      .replace('{index}', `[${Math.floor(i / nj)};${i % nj}]`)
      .replace('{x}', formatFixed(cx, 3, true, decimal))
      .replace('{y}', formatFixed(cy, 3, true, decimal));
    out.push(`<circle cx="${px(cx)}" cy="${py(cy)}" r="${POINT_RADIUS}"><title>${escapeXml(label)}</title></circle>`);
  }
  out.push('</g>', '</svg>');
  return out.join('\n') + '\n';
}
