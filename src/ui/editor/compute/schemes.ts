/**
 * The evaluation schemes Compare mode puts side by side (thesis FFD1: de Boor | Bernstein). A scheme is an
 * evaluator applied either to the scene's lattice as it is, or to the same control points read with another basis
 * (Bézier of degree size − 1, or the uniform cubic B-spline of Lee et al.), so both sides always show the same
 * control lattice.
 */
import { createLattice, FfdError, isBezierLattice, MAX_DEGREE, type Lattice, type Method } from '../../../core';
import { CATALOGUES, language, render, t, type Language, type MessageKey } from '../../../i18n';

export type SchemeId = 'deboor' | 'bernstein' | 'fast' | 'pointwise' | 'bezier' | 'uniform-cubic';

export interface Scheme {
  readonly id: SchemeId;
  /** Short name for the pane title and the selector, in the page's language. */
  readonly label: string;
  /** One line for the pane caption, in the page's language. */
  readonly detail: string;
  readonly method: Method;
  /** The lattice this scheme evaluates (the scene's own, or the same control points with another basis). */
  lattice(scene: Lattice): Lattice;
  /** The short name in `lang` (English for the titles of machine files). */
  name(lang: Language): string;
  /** How the scheme reads this scene when not as it is ("as a Bézier lattice of degree 9×11"), for the pane title. */
  reading?(scene: Lattice, lang?: Language): string | null;
}

/** A scheme whose name and caption are catalogue messages, read in the page's language when shown (never at load). */
function scheme(id: SchemeId, labelKey: MessageKey, detailKey: MessageKey, method: Method, lattice: (scene: Lattice) => Lattice, reading?: Scheme['reading']): Scheme {
  return {
    id,
    get label() {
      return t(labelKey);
    },
    get detail() {
      return t(detailKey);
    },
    name: (lang) => render(lang, CATALOGUES[lang][labelKey]),
    method,
    lattice,
    reading,
  };
}

function sameLattice(scene: Lattice): Lattice {
  return scene;
}

/** The control points of `scene` read with other basis options (same base points and displacements). */
function reread(scene: Lattice, options: { basis: 'bernstein' | 'bspline'; degree?: number[]; knots: 'clamped' | 'uniform' }): Lattice {
  if (scene.dim !== 2) throw new FfdError('scheme', 'dim', 'is 2D only');
  if (scene.weights) throw new FfdError('basis', 'nurbs', 'must be polynomial to be read with another basis (the weights would be dropped)');
  return createLattice({
    size: scene.size,
    basis: options.basis,
    degree: options.degree,
    knots: options.knots,
    frame: { origin: scene.frame.origin, axes: [scene.frame.axes.subarray(0, 2), scene.frame.axes.subarray(2, 4)] },
    points: scene.base,
    displacements: scene.displacements,
  });
}

/**
 * The control points of `scene` as one Bézier patch of degree size − 1 per axis (a NURBS scene keeps its weights:
 * a rational Bézier patch). Allocates, unless the scene is a Bézier lattice already (then it is returned). A
 * degree above the core's MAX_DEGREE is refused with the ways forward.
 */
function asBezier(scene: Lattice): Lattice {
  if (isBezierLattice(scene)) return scene;
  const over = scene.size.findIndex((n) => n - 1 > MAX_DEGREE);
  if (over >= 0)
    throw new FfdError(
      'Bernstein side',
      scene.size.join('×'),
      `reads the control points as one Bézier patch of degree size − 1, at most ${MAX_DEGREE} per axis (size ${scene.size[over]} along ${'uv'[over]}); pick de Boor or separable for this side, or a size of at most ${MAX_DEGREE + 1} per axis`,
    );
  if (!scene.weights) return reread(scene, { basis: 'bernstein', knots: 'clamped' });
  return createLattice({
    size: scene.size,
    basis: 'nurbs',
    degree: scene.size.map((n) => n - 1),
    knots: 'clamped',
    frame: { origin: scene.frame.origin, axes: [scene.frame.axes.subarray(0, 2), scene.frame.axes.subarray(2, 4)] },
    points: scene.base,
    displacements: scene.displacements,
    weights: scene.weights,
  });
}

/** "as a Bézier lattice of degree 9×11" when asBezier rereads the scene; null when it is a Bézier lattice. */
function bezierReading(scene: Lattice, lang: Language = language()): string | null {
  if (isBezierLattice(scene) || scene.size.some((n) => n - 1 > MAX_DEGREE)) return null;
  return render(lang, CATALOGUES[lang]['editor.scheme.bezierReading'], { degree: scene.size.map((n) => n - 1).join('×') });
}

export const SCHEMES: readonly Scheme[] = [
  scheme('deboor', 'editor.scheme.deboor', 'editor.scheme.deboor.detail', 'deboor', sameLattice),
  scheme('bernstein', 'editor.scheme.bernstein', 'editor.scheme.bernstein.detail', 'bernstein', asBezier, bezierReading),
  scheme('fast', 'editor.scheme.fast', 'editor.scheme.fast.detail', 'fast', sameLattice),
  scheme('pointwise', 'editor.scheme.pointwise', 'editor.scheme.pointwise.detail', 'pointwise', sameLattice),
  scheme('bezier', 'editor.scheme.bezier', 'editor.scheme.bezier.detail', 'bernstein', asBezier),
  scheme('uniform-cubic', 'editor.scheme.uniformCubic', 'editor.scheme.uniformCubic.detail', 'fast', (l) => reread(l, { basis: 'bspline', degree: [3, 3], knots: 'uniform' })),
];

export const SCHEME_IDS: readonly SchemeId[] = SCHEMES.map((s) => s.id);

export function schemeById(id: SchemeId): Scheme {
  const s = SCHEMES.find((x) => x.id === id);
  if (!s) throw new FfdError('scheme', id, `must be one of ${SCHEME_IDS.join(', ')}`);
  return s;
}
