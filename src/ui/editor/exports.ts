/**
 * The editor's export actions: the displacement table (of the side the table shows) and the figure of the primary
 * pane as files (export/page-exports.ts makes them with the CLI's functions), or a message saying why there is none.
 */
import { download, errorText } from '../dom';
import { figureFile, tableFile, type ExportFile, type FigureKind, type TableKind } from './export/page-exports';
import type { TableData } from './export/table-text';
import type { FrameModel } from './compute/frame-model';
import type { Store } from '../state/store';

export interface ExportsHost {
  model(): FrameModel | null;
  gridError(): string | null;
  /** The displacement table as shown (null: none). */
  table(): (TableData & { label: string }) | null;
  say(text: string, kind?: 'info' | 'error'): void;
}

export class EditorExports {
  constructor(
    private readonly store: Store,
    private readonly host: ExportsHost,
  ) {}

  figure(kind: FigureKind): void {
    this.deliver(() => figureFile(kind, this.host.model(), this.store.name), kind);
  }

  table(kind: TableKind): void {
    const v = this.store.view;
    const side = v.mode === 'compare' && v.compare.table === 'right' ? 1 : 0;
    this.deliver(() => tableFile(kind, this.host.model(), this.host.table(), side, this.store.name, v.decimal), kind);
  }

  /** Downloads an export, or says why there is none. */
  private deliver(make: () => ExportFile | null, kind: string): void {
    try {
      const f = make();
      if (!f) {
        this.host.say(`Nothing to export: ${this.host.gridError() ?? 'no surface'}.`, 'error');
        return;
      }
      download(f.filename, f.text, f.mime);
      this.host.say(f.message);
    } catch (e) {
      this.host.say(`The ${kind} export failed: ${errorText(e)}`, 'error');
    }
  }
}
