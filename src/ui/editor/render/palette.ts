/**
 * Colours and line weights of the drawing, read from the page's CSS custom properties so that the canvas follows
 * the theme (light, dark) and presentation mode exactly like the SVG overlay does.
 */

export interface Palette {
  surface: string;
  surfaceB: string;
  ghost: string;
  control: string;
  vector: string;
  paper: string;
  ink: string;
  /** Multiplies every line width and point size (presentation mode: thicker lines). */
  lineScale: number;
}

export function readPalette(from: Element = document.body): Palette {
  const cs = getComputedStyle(from);
  const v = (name: string, fallback: string) => cs.getPropertyValue(name).trim() || fallback;
  const scale = Number.parseFloat(v('--line-scale', '1'));
  return {
    surface: v('--surface', '#1f6fb2'),
    surfaceB: v('--surface-b', '#7a4fb5'),
    ghost: v('--ghost', '#c9ced6'),
    control: v('--control', '#c0392b'),
    vector: v('--vector', '#2a8f4a'),
    paper: v('--plot-paper', '#ffffff'),
    ink: v('--ink', '#1d2430'),
    lineScale: Number.isFinite(scale) && scale > 0 ? scale : 1,
  };
}
