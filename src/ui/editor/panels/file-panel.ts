/**
 * Files: save and open the scene (the scene JSON format; open also by dropping a file on the page), the
 * displacement table as LaTeX and CSV, and the link that reproduces the page.
 */
import { h } from '../../dom';
import type { Store } from '../../state/store';
import { button, section, selectField } from '../../forms/form';
import type { Panel, PanelContext } from './panel';

export interface FileActions {
  save(): void;
  open(): void;
  exportLatex(): void;
  exportCsv(): void;
  /** Further exports offered by the core's export functions when present: [label, action]. */
  more(): readonly (readonly [string, () => void])[];
}

export class FilePanel implements Panel {
  readonly root: HTMLElement;
  private readonly decimal;

  constructor(
    private readonly store: Store,
    actions: FileActions,
    /** The message line of the file actions (owned by editor/files.ts, which says what a refused file lacks). */
    message: HTMLElement,
  ) {
    this.decimal = selectField('Decimal separator', [['.', 'point (0.11)'], [',', 'comma (0,11, as the thesis)']], (v) =>
      store.setView((s) => (s.decimal = v as '.' | ',')),
      'decimal',
    );
    const extra = actions.more().map(([label, fn]) => button(label, fn));
    this.root = section(
      'Files',
      h(
        'div',
        { class: 'buttons' },
        button('Save scene (JSON)', actions.save, { testid: 'save-scene' }),
        button('Open scene…', actions.open, { testid: 'open-scene', title: 'or drop a .json file on the page' }),
      ),
      h(
        'div',
        { class: 'buttons' },
        button('Table → LaTeX', actions.exportLatex, { testid: 'export-latex' }),
        button('Table → CSV', actions.exportCsv, { testid: 'export-csv' }),
        ...extra,
      ),
      this.decimal.row,
      message,
    );
  }

  update(_ctx: PanelContext): void {
    this.decimal.input.value = this.store.view.decimal;
  }
}
