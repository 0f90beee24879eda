/**
 * The thesis's figures, one click away (thesis §3.3, §3.5; docs/thesis.md#figures-as-presets). Each preset is a scene plus the view it is
 * shown in. Control point [i;j] and displacements are the thesis's; the figures themselves are missing from the
 * thesis text, so densities are the ones the text names (figs. 3.11/3.12: 4 and 8; table 3.1: 2) or the
 * program's range (FFD1: 1..10, FFD2: 1..4).
 */
import { controlIndex, createLattice, type Lattice } from '../../core';
import { CATALOGUES, t, type MessageKey } from '../../i18n';
import { defaultView, type Mode, type ViewState } from './view';

export interface Preset {
  readonly id: string;
  /**
   * The scene's name: the English menu text, the same in every language (scene files and links carry it, and a scene
   * is recognised as this preset by it).
   */
  readonly name: string;
  /** Menu text, in the page's language. */
  readonly label: string;
  /** One sentence for the caption, in the page's language. */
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
  label: MessageKey,
  caption: MessageKey,
  size: readonly number[],
  moves: readonly Move[],
  mode: Mode,
  density: number,
  tweak: (v: ViewState) => void = () => {},
): Preset {
  const name = CATALOGUES.en[label] as string;
  return {
    id,
    name,
    get label() {
      return t(label);
    },
    get caption() {
      return t(caption);
    },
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
      return { lattice, name, view };
    },
  };
}

const M11: Move = [1, 1, 0.3, 0.4];
const M22: Move = [2, 2, 0.1, -0.2];
const M68: Move = [6, 8, 0.8, 0.6];
const M89: Move = [8, 9, -0.8, -0.9];
const M11B: Move = [1, 1, 0.9, 0.6];

export const PRESETS: readonly Preset[] = [
  preset('fig-3-2', 'state.preset.fig32', 'state.preset.fig32.caption', [4, 4], [], 'compare', 4),
  preset('fig-3-3', 'state.preset.fig33', 'state.preset.fig33.caption', [4, 4], [M11], 'compare', 4),
  preset(
    'fig-3-4',
    'state.preset.fig34',
    'state.preset.fig34.caption',
    [4, 4],
    [M11, M22],
    'compare',
    4,
  ),
  preset(
    'table-3-1',
    'state.preset.table31',
    'state.preset.table31.caption',
    [4, 4],
    [M11B],
    'compare',
    2,
  ),
  preset(
    'fig-3-6',
    'state.preset.fig36',
    'state.preset.fig36.caption',
    GENERAL_LATTICE_SIZE,
    [],
    'lattice',
    4,
  ),
  preset(
    'fig-3-7',
    'state.preset.fig37',
    'state.preset.fig37.caption',
    GENERAL_LATTICE_SIZE,
    [M68],
    'lattice',
    4,
    (v) => (v.method = 'deboor'),
  ),
  preset(
    'fig-3-8',
    'state.preset.fig38',
    'state.preset.fig38.caption',
    GENERAL_LATTICE_SIZE,
    [M68, M89],
    'lattice',
    4,
    (v) => (v.method = 'deboor'),
  ),
  preset(
    'fig-3-11',
    'state.preset.fig311',
    'state.preset.fig311.caption',
    [4, 4],
    [M11B],
    'compare',
    4,
    (v) => (v.layers.heat = 'difference'),
  ),
  preset(
    'fig-3-12',
    'state.preset.fig312',
    'state.preset.fig312.caption',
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
