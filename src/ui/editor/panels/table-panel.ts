/**
 * The live displacement table of the surface points in the layout of the thesis's tables 3.1/3.2: one row per
 * u-sample a, one column per v-sample b, cells "dx;dy" rounded to 2 decimals. In Compare mode the cells whose
 * rounded text differs between the two methods are marked.
 */
import { h } from '../../dom';
import { t } from '../../../i18n';
import { tableCell, type TableData } from '../export/table-text';
import { hasSurface, type FrameModel } from '../compute/frame-model';
import type { Store } from '../../state/store';
import { selectField } from '../../forms/form';
import type { Panel, PanelContext } from './panel';

/** Larger tables are not put in the page (export them). */
export const MAX_TABLE_AXIS = 41;

/** The table the page shows now — of the side Compare mode's table selector names — (null without a surface). */
export function shownTable(store: Store, frame: FrameModel | null): (TableData & { label: string }) | null {
  if (!frame) return null;
  const v = store.view;
  const idx = v.mode === 'compare' && v.compare.table === 'right' ? 1 : 0;
  const side = frame.sides[idx] ?? frame.sides[0];
  if (!side.surface || !side.displacement) return null;
  return { counts: frame.counts, deformed: side.surface, displacement: side.displacement, label: side.label };
}

/** The cells the table shows ("dx;dy" per row a, column b), or none when it is too large to show. */
export function shownCells(store: Store, frame: FrameModel | null): string[][] {
  const d = shownTable(store, frame);
  if (!d) return [];
  const [nu, nv] = d.counts;
  if (nu > MAX_TABLE_AXIS || nv > MAX_TABLE_AXIS) return [];
  const decimal = store.view.decimal;
  return Array.from({ length: nu }, (_, a) => Array.from({ length: nv }, (_, b) => tableCell(d, a, b, decimal)));
}

export class TablePanel implements Panel {
  readonly root: HTMLElement;
  private readonly table = h('table', { class: 'displacement-table' });
  private readonly caption = h('caption');
  private readonly note = h('p', { class: 'hint' });
  private readonly side;
  private shape = '';
  private cells: HTMLTableCellElement[] = [];

  constructor(private readonly store: Store) {
    this.table.dataset.testid = 'displacement-table';
    this.side = selectField(t('editor.table.of'), [['left', t('editor.table.left')], ['right', t('editor.table.right')]], (v) =>
      store.setView((s) => (s.compare.table = v as 'left' | 'right')),
      'table-side',
    );
    this.root = h(
      'details',
      { class: 'table-section', open: true },
      h('summary', {}, h('h2', { class: 'panel-title' }, t('editor.table.title'))),
      h('div', { class: 'table-tools' }, this.side.row, this.note),
      h('div', { class: 'table-scroll', tabindex: '0', 'aria-label': t('editor.table.scroll') }, this.table),
    );
  }

  update(ctx: PanelContext): void {
    const compare = this.store.view.mode === 'compare';
    this.side.row.hidden = !compare;
    this.side.input.value = this.store.view.compare.table;
    const d = shownTable(this.store, ctx.frame);
    const f = ctx.frame;
    // Too large to show is known from the counts alone: a grid on the GPU (always larger) is not read back for it.
    const [nu, nv] = f?.counts ?? [0, 0];
    if (f && hasSurface(f.sides[compare && this.store.view.compare.table === 'right' ? 1 : 0] ?? f.sides[0]) && (nu > MAX_TABLE_AXIS || nv > MAX_TABLE_AXIS)) {
      this.note.textContent = t('editor.table.tooMany', { nu, nv });
      this.table.replaceChildren();
      this.shape = '';
      return;
    }
    if (!d || !f) {
      this.note.textContent = ctx.gridError ?? t('editor.table.noSurface');
      this.table.replaceChildren();
      this.shape = '';
      return;
    }
    const decimal = this.store.view.decimal;
    const shape = `${nu}x${nv}`;
    if (shape !== this.shape) this.build(nu, nv);
    this.shape = shape;
    this.caption.textContent = t('editor.table.caption', { nu, nv, side: d.label, lastRow: nu - 1, lastColumn: nv - 1 });
    const other = compare ? f.sides[this.store.view.compare.table === 'right' ? 0 : 1] : null;
    const od: TableData | null = other?.surface && other.displacement ? { counts: d.counts, deformed: other.surface, displacement: other.displacement } : null;
    let differ = 0;
    for (let a = 0; a < nu; a++)
      for (let b = 0; b < nv; b++) {
        const td = this.cells[a * nv + b];
        const text = tableCell(d, a, b, decimal);
        if (td.textContent !== text) td.textContent = text;
        const diff = od !== null && tableCell(od, a, b, decimal) !== text;
        if (diff) differ++;
        td.classList.toggle('differs', diff);
      }
    this.note.textContent = od
      ? differ === 0
        ? t('editor.table.same', { cells: nu * nv })
        : t('editor.table.differ', { count: differ })
      : t('editor.table.rounding');
  }

  private build(nu: number, nv: number): void {
    const head = h('tr', {}, h('th', { scope: 'col', class: 'corner' }, 'a \\ b'));
    for (let b = 0; b < nv; b++) head.append(h('th', { scope: 'col' }, String(b)));
    const body = h('tbody');
    this.cells = [];
    for (let a = 0; a < nu; a++) {
      const tr = h('tr', {}, h('th', { scope: 'row' }, String(a)));
      for (let b = 0; b < nv; b++) {
        const td = h('td');
        this.cells.push(td);
        tr.append(td);
      }
      body.append(tr);
    }
    this.table.replaceChildren(this.caption, h('thead', {}, head), body);
  }
}
