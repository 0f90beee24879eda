/**
 * The editor's export actions: the displacement table (of the side the table shows) in any value format and the
 * figure of the primary pane in any figure format, as files (export/page-exports.ts makes them with the CLI's
 * functions), or a message saying why there is none; and the plot panes as a PNG picture.
 */
import type { FigureFormat, ValueFormat } from '../../core';
import { download, errorText } from '../dom';
import type { PngExportSource } from '../png-export-control';
import type { Store } from '../state/store';
import type { FrameModel } from './compute/frame-model';
import { figureFile, tableFile, type ExportFile } from './export/page-exports';
import { t } from '../../i18n';

export interface ExportsHost {
  model(): FrameModel | null;
  gridError(): string | null;
  say(text: string, kind?: 'info' | 'error'): void;
  /** The plot panes as drawn now, as a PNG at `scale` (see picture.ts). */
  picture(scale: number): Promise<Blob>;
}

export class EditorExports {
  constructor(
    private readonly store: Store,
    private readonly host: ExportsHost,
  ) {}

  figure(id: FigureFormat): void {
    this.deliver(() => figureFile(id, this.host.model(), this.store.name), id);
  }

  /** What the PNG export control of the Files panel pictures: the plot panes. */
  get png(): PngExportSource {
    return { picture: (scale) => this.host.picture(scale), stem: () => `${this.store.name || 'ffd'}-${this.store.view.mode}` };
  }

  table(id: ValueFormat): void {
    const v = this.store.view;
    const side = v.mode === 'compare' && v.compare.table === 'right' ? 1 : 0;
    this.deliver(() => tableFile(id, this.host.model(), side, this.store.name, v.decimal), id);
  }

  /** Downloads an export, or says why there is none. */
  private deliver(make: () => ExportFile | null, id: string): void {
    try {
      const f = make();
      if (!f) {
        this.host.say(t('editor.export.nothing', { why: this.host.gridError() ?? t('editor.noSurface') }), 'error');
        return;
      }
      download(f.filename, f.text, f.mime);
      this.host.say(f.message);
    } catch (e) {
      this.host.say(t('editor.export.failed', { format: id, error: errorText(e) }), 'error');
    }
  }
}
