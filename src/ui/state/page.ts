/**
 * The page state: what the page shows and how, apart from the scene and its view (which travel in the URL). The
 * store owns it; the body's classes and data attributes are written from it for CSS and tests (chrome/body-state.ts)
 * and never read back.
 */
export type Theme = 'light' | 'dark';

export interface PageState {
  theme: Theme;
  /** Presentation mode: large type, thick lines, the chrome folded away. */
  presentation: boolean;
  /** In presentation mode: the controls column is shown beside the figure (hidden by default). */
  controls: boolean;
  /** The section shown instead of the editor (e.g. 'theory', '3d'), or null for the editor. */
  section: string | null;
  /** What evaluates the dense grids. */
  backend: 'webgpu' | 'cpu';
  /** What draws the 2D panes. */
  renderer: 'webgpu' | 'canvas2d';
  /** The page is started: the first frame is drawn and the backend is known. */
  ready: boolean;
  /** Embedded (`embed=1` in the URL fragment): only the shown figure, with a link to the full page. */
  embed: boolean;
}

export function defaultPage(): PageState {
  return { theme: 'light', presentation: false, controls: false, section: null, backend: 'cpu', renderer: 'canvas2d', ready: false, embed: false };
}
