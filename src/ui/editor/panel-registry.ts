/**
 * The editor's panels as data: each entry says where the panel goes, in which modes it is shown (and updated), and
 * whether presentation mode folds it away. Adding a panel is adding one entry here.
 */
import { ComparePanel } from './panels/compare-panel';
import { DirectPanel } from './panels/direct-panel';
import { FilePanel } from './panels/file-panel';
import { LatticePanel } from './panels/lattice-panel';
import { LayersPanel } from './panels/layers-panel';
import type { Panel } from './panels/panel';
import { PointPanel } from './panels/point-panel';
import { ShowPanel } from './panels/show-panel';
import { TablePanel } from './panels/table-panel';
import type { Mode } from '../state/view';
import type { Store } from '../state/store';
import type { EditorExports } from './exports';
import type { Files } from './files';
import type { EditorInteraction } from './interaction';
import { t } from '../../i18n';

/** What a panel is built with. */
export interface PanelDeps {
  readonly store: Store;
  readonly interaction: EditorInteraction;
  readonly files: Files;
  readonly exports: EditorExports;
  announce(text: string): void;
  /** The picture layer: what it shows, and going back to the built-in picture. */
  readonly picture: { name(): string; useSample(): void };
  /** The thesis's FFD3 input: move the surface point at world (x, y) by (dx, dy); an error text or null. */
  directByNumbers(x: number, y: number, dx: number, dy: number): string | null;
}

export interface PanelEntry {
  readonly id: string;
  /** 'side': the controls column; 'below': under the plot (the table). */
  readonly slot: 'side' | 'below';
  /** The modes that show the panel (every mode when absent). */
  readonly modes?: readonly Mode[];
  /** Presentation mode folds the panel away (it opens again as it was). */
  readonly foldInPresentation?: boolean;
  create(deps: PanelDeps): Panel;
}

export const PANELS: readonly PanelEntry[] = [
  { id: 'compare', slot: 'side', modes: ['compare'], create: (d) => new ComparePanel(d.store) },
  { id: 'lattice', slot: 'side', modes: ['lattice'], create: (d) => new LatticePanel(d.store) },
  {
    id: 'direct',
    slot: 'side',
    modes: ['direct'],
    create: (d) =>
      new DirectPanel(
        d.store,
        () => d.store.setView((v) => (v.layers.heat = 'jacobian')),
        (x, y, dx, dy) => d.directByNumbers(x, y, dx, dy),
      ),
  },
  {
    id: 'point',
    slot: 'side',
    create: (d) =>
      new PointPanel(
        d.store,
        (k) => d.announce(d.interaction.describeControl(k)),
        () => d.interaction.refocusSelection(),
      ),
  },
  { id: 'show', slot: 'side', create: (d) => new ShowPanel(d.store) },
  {
    id: 'layers',
    slot: 'side',
    foldInPresentation: true,
    create: (d) =>
      new LayersPanel(
        d.store,
        () => t('editor.layers.pictureInfo', { name: d.picture.name() }),
        () => d.files.chooseImage(),
        () => d.picture.useSample(),
      ),
  },
  {
    id: 'file',
    slot: 'side',
    foldInPresentation: true,
    create: (d) =>
      new FilePanel(
        d.store,
        {
          save: () => d.files.save(),
          open: () => d.files.chooseScene(),
          table: (id) => d.exports.table(id),
          figure: (id) => d.exports.figure(id),
          lattice: (id, deformed) => d.files.saveLattice(id, deformed),
          png: d.exports.png,
        },
        d.files.message,
        d.files.lattice.root,
      ),
  },
  { id: 'table', slot: 'below', foldInPresentation: true, create: (d) => new TablePanel(d.store) },
];

/** Whether the entry's panel is shown in mode `m`. */
export function shownIn(entry: PanelEntry, m: Mode): boolean {
  return entry.modes === undefined || entry.modes.includes(m);
}
