/**
 * Files: save and open the scene (the scene JSON format; open also by dropping a file on the page), the
 * displacement table in every value format and the figure in every figure format of the core's format table
 * (the thesis's two, LaTeX and CSV, one click away), the decimal separator of the table's files, and the thesis
 * figures as scene files to download (samples.ts), and the plot panes as a PNG picture at 1×, 2× or 4×. Other FFD
 * tools' lattice files (the core's LATTICE_FILE_FORMATS) open like scenes, with their blocks listed when there are
 * several, and the lattice is saved in those of them that hold a 2D lattice.
 */
import { EXPORT_FORMATS, LATTICE_FILE_FORMATS, type FigureFormat, type LatticeFileId, type ValueFormat } from '../../../core';
import { h } from '../../dom';
import { t } from '../../../i18n';
import { latticeFileName } from '../../../i18n/lattice-file-names';
import { formatName, quickDescription, type QuickTableFormat } from '../export/format-names';
import { pngExportControl, type PngExportSource } from '../../png-export-control';
import { button, checkField, section, selectField } from '../../forms/form';
import { sampleLinks } from '../../sample-links';
import { SCENE_SAMPLES } from '../../samples';
import type { Store } from '../../state/store';
import type { Panel, PanelContext } from './panel';

export interface FileActions {
  save(): void;
  open(): void;
  table(id: ValueFormat): void;
  figure(id: FigureFormat): void;
  /** The lattice in another FFD tool's format, undeformed or deformed. */
  lattice(id: LatticeFileId, deformed: boolean): void;
  /** The plot panes as a PNG (the control's source). */
  readonly png: PngExportSource;
}

/** The table exports with a button of their own (the thesis's FFD1 offers these two). */
const QUICK: readonly QuickTableFormat[] = ['latex', 'csv'];

export class FilePanel implements Panel {
  readonly root: HTMLElement;
  private readonly decimal;

  constructor(
    private readonly store: Store,
    actions: FileActions,
    /** The message line of the file actions (owned by editor/files.ts, which says what a refused file lacks). */
    message: HTMLElement,
    /** The block chooser of a lattice file with several blocks (editor/lattice-file-open.ts). */
    blocks: HTMLElement,
  ) {
    this.decimal = selectField(t('editor.file.decimal'), [['.', t('editor.file.decimal.point')], [',', t('editor.file.decimal.comma')]], (v) =>
      store.setView((s) => (s.decimal = v as '.' | ',')),
      'decimal',
    );
    const values = EXPORT_FORMATS.filter((f) => f.kind === 'values');
    const figures = EXPORT_FORMATS.filter((f) => f.kind === 'figure');
    const quick = QUICK.map((id) => {
      const f = values.find((x) => x.id === id)!;
      return button(t('editor.file.quickTable', { format: formatName(f) }), () => actions.table(id), { testid: `export-${id}`, title: quickDescription(id) });
    });
    const tableFormat = selectField(t('editor.file.tableAs'), values.map((f) => [f.id, `${formatName(f)} (${f.extension})`] as const), () => undefined, 'table-format');
    const figureFormat = selectField(t('editor.file.figureAs'), figures.map((f) => [f.id, `${formatName(f)} (${f.extension})`] as const), () => undefined, 'figure-format');
    const latticeFormats = LATTICE_FILE_FORMATS.filter((f) => f.dims.includes(2));
    const latticeFormat = selectField(t('editor.file.latticeAs'), latticeFormats.map((f) => [f.id, latticeFileName(f.id)] as const), () => undefined, 'lattice-format');
    const deformed = checkField(t('editor.file.deformed'), () => undefined, 'lattice-deformed');
    this.root = section(
      t('editor.file.title'),
      h(
        'div',
        { class: 'buttons' },
        button(t('editor.file.save'), actions.save, { testid: 'save-scene' }),
        button(t('editor.file.open'), actions.open, {
          testid: 'open-scene',
          title: t('editor.file.open.title', { formats: LATTICE_FILE_FORMATS.filter((f) => f.read).map((f) => latticeFileName(f.id)).join(', ') }),
        }),
      ),
      blocks,
      h('div', { class: 'buttons' }, ...quick),
      h(
        'div',
        { class: 'row2' },
        tableFormat.row,
        button(t('editor.file.exportTable'), () => actions.table(tableFormat.input.value as ValueFormat), { testid: 'export-table' }),
        figureFormat.row,
        button(t('editor.file.exportFigure'), () => actions.figure(figureFormat.input.value as FigureFormat), { testid: 'export-figure' }),
        latticeFormat.row,
        button(t('editor.file.exportLattice'), () => actions.lattice(latticeFormat.input.value as LatticeFileId, deformed.input.checked), { testid: 'export-lattice' }),
      ),
      deformed.row,
      pngExportControl('export-png', t('editor.file.plotPanes'), actions.png),
      this.decimal.row,
      message,
      sampleLinks(t('editor.file.samples'), SCENE_SAMPLES, 'samples-scenes'),
    );
  }

  update(_ctx: PanelContext): void {
    this.decimal.input.value = this.store.view.decimal;
  }
}
