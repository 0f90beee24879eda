/**
 * The thesis's figures, one click away (thesis §3.3, §3.5; docs/thesis.md#figures-as-presets). Each preset is a scene plus the view it is
 * shown in. Control point [i;j] and displacements are the thesis's; the figures themselves are missing from the
 * thesis text, so densities are the ones the text names (figs. 3.11/3.12: 4 and 8; table 3.1: 2) or the
 * program's range (FFD1: 1..10, FFD2: 1..4).
 */
import { controlIndex, createLattice, type Lattice } from '../../core';
import { defaultView, type Mode, type ViewState } from './view';

export interface Preset {
  readonly id: string;
  /** Menu text. */
  readonly label: string;
  /** One sentence for the caption. */
  readonly caption: string;
  build(): { lattice: Lattice; name: string; view: ViewState };
}

type Move = readonly [i: number, j: number, dx: number, dy: number];

/**
 * The general lattice of figs. 3.6–3.8. The thesis text does not give its size (the figures are missing); the
 * moved points [6;8] and [8;9] need at least 9×10. FFD Lab uses 10×12, the lattice of the `ffd` examples.
 */
export const GENERAL_LATTICE_SIZE = [10, 12] as const;

function preset(
  id: string,
  label: string,
  caption: string,
  size: readonly number[],
  moves: readonly Move[],
  mode: Mode,
  density: number,
  tweak: (v: ViewState) => void = () => {},
): Preset {
  return {
    id,
    label,
    caption,
    build() {
      const lattice = createLattice({ size });
      for (const [i, j, dx, dy] of moves) {
        const o = controlIndex(lattice, i, j) * 2;
        lattice.displacements[o] += dx;
        lattice.displacements[o + 1] += dy;
      }
      const view = defaultView();
      view.mode = mode;
      view.density = density;
      tweak(view);
      return { lattice, name: label, view };
    },
  };
}

const M11: Move = [1, 1, 0.3, 0.4];
const M22: Move = [2, 2, 0.1, -0.2];
const M68: Move = [6, 8, 0.8, 0.6];
const M89: Move = [8, 9, -0.8, -0.9];
const M11B: Move = [1, 1, 0.9, 0.6];

export const PRESETS: readonly Preset[] = [
  preset('fig-3-2', 'Fig. 3.2 — undeformed 4×4', 'The undeformed 4×4 lattice and its surface (thesis fig. 3.2).', [4, 4], [], 'compare', 4),
  preset('fig-3-3', 'Fig. 3.3 — [1;1] by (0.3, 0.4)', 'Control point [1;1] moved by (0.3, 0.4) to (1.3, 1.4) (thesis fig. 3.3).', [4, 4], [M11], 'compare', 4),
  preset(
    'fig-3-4',
    'Fig. 3.4 — plus [2;2] by (0.1, −0.2)',
    '[1;1] moved by (0.3, 0.4), then [2;2] by (0.1, −0.2) to (2.1, 1.8) (thesis fig. 3.4).',
    [4, 4],
    [M11, M22],
    'compare',
    4,
  ),
  preset(
    'table-3-1',
    'Table 3.1/3.2 — [1;1] by (0.9, 0.6), density 2',
    'The thesis tables 3.1 (de Boor) and 3.2 (Bernstein): [1;1] moved by (0.9, 0.6), 7×7 surface points.',
    [4, 4],
    [M11B],
    'compare',
    2,
  ),
  preset(
    'fig-3-6',
    'Fig. 3.6 — undeformed general lattice',
    'A general lattice, undeformed: with clamped knots and control points on the integer grid the surface points bunch at the border (thesis figs. 3.6, 3.9).',
    GENERAL_LATTICE_SIZE,
    [],
    'lattice',
    4,
  ),
  preset(
    'fig-3-7',
    'Fig. 3.7 — general lattice, [6;8] by (0.8, 0.6)',
    'General lattice (10×12, cubic, clamped, de Boor), control point [6;8] moved by (0.8, 0.6) (thesis fig. 3.7).',
    GENERAL_LATTICE_SIZE,
    [M68],
    'lattice',
    4,
    (v) => (v.method = 'deboor'),
  ),
  preset(
    'fig-3-8',
    'Fig. 3.8 — plus [8;9] by (−0.8, −0.9)',
    'General lattice (10×12), [6;8] moved by (0.8, 0.6) and [8;9] by (−0.8, −0.9) (thesis fig. 3.8).',
    GENERAL_LATTICE_SIZE,
    [M68, M89],
    'lattice',
    4,
    (v) => (v.method = 'deboor'),
  ),
  preset(
    'fig-3-11',
    'Fig. 3.11 — [1;1] by (0.9, 0.6), density 4',
    'de Boor (left) and Bernstein (right) agree: [1;1] moved by (0.9, 0.6), density 4 (thesis fig. 3.11).',
    [4, 4],
    [M11B],
    'compare',
    4,
    (v) => (v.layers.heat = 'difference'),
  ),
  preset(
    'fig-3-12',
    'Fig. 3.12 — the same, density 8',
    'de Boor (left) and Bernstein (right), [1;1] moved by (0.9, 0.6), density 8: 25×25 surface points (thesis fig. 3.12).',
    [4, 4],
    [M11B],
    'compare',
    8,
    (v) => (v.layers.heat = 'difference'),
  ),
];

/** The page opens on fig. 3.3, the thesis's first deformed example. */
export const DEFAULT_PRESET_ID = 'fig-3-3';

export function presetById(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
