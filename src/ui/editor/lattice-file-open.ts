/**
 * Opening another FFD tool's lattice file on the page (the core's LATTICE_FILE_FORMATS; docs/formats.md#lattice-files):
 * the file's size is checked before it is read, its blocks are listed in a select when there are several (the first
 * is opened, choosing another opens it), and each block goes where its dimension belongs — a 2D lattice into the
 * editor, a 3D lattice into the 3D tab — through the same limits as a scene file there (EDITOR_SCENE_LIMITS,
 * PAGE_3D_SCENE_LIMITS). A refusal is shown as the Files panel shows a refused scene, and the current scene stays.
 */
import {
  LATTICE_FILE_FORMATS,
  latticeFormatForFile,
  MAX_INPUT_BYTES,
  PAGE_3D_SCENE_LIMITS,
  parseScene,
  serializeScene,
  type Lattice,
  type LatticeBlock,
  type LatticeFileFormat,
} from '../../core';
import { errorText, h } from '../dom';
import { t } from '../../i18n';
import { selectField } from '../forms/form';

export interface LatticeFileHost {
  /** Opens a 2D lattice's scene text in the editor (throws FfdError, keeping the scene, when it does not fit). */
  open2d(sceneText: string): void;
  /** Shows a 3D lattice (within the 3D tab's limits) in the 3D tab. */
  open3d(lattice: Lattice, name: string): void;
  /** Shows what was opened ('' clears), or why a file was refused. */
  opened(text: string): void;
  refused(text: string): void;
}

/** The extensions the file picker accepts for lattice files ('.prm,.su2'). */
export function latticeFileAccept(): string {
  return LATTICE_FILE_FORMATS.filter((f) => f.read).flatMap((f) => f.extensions).join(',');
}

export class LatticeFileOpener {
  /** The block chooser (hidden unless the last file had several blocks). */
  readonly root: HTMLElement;
  private readonly chooser;
  private blocks: LatticeBlock[] = [];
  private fileName = '';

  constructor(private readonly host: LatticeFileHost) {
    this.chooser = selectField(t('editor.latticeFile.block'), [], (v) => this.openBlock(Number(v)), 'lattice-block');
    this.root = h('div', { class: 'lattice-blocks', hidden: true }, this.chooser.row);
    this.root.dataset.testid = 'lattice-blocks';
  }

  /** The format of a file by its name, or null (then it is a scene file). */
  formatOf(file: File): LatticeFileFormat | null {
    return latticeFormatForFile(file.name);
  }

  async open(file: File, format: LatticeFileFormat): Promise<void> {
    try {
      if (file.size > MAX_INPUT_BYTES) throw new Error(t('editor.latticeFile.tooLarge', { name: file.name, bytes: file.size, mib: MAX_INPUT_BYTES / 2 ** 20 }));
      const blocks = format.read!(await file.text(), file.name);
      this.blocks = blocks;
      this.fileName = file.name;
      const input = this.chooser.input;
      input.replaceChildren(...blocks.map((b, i) => h('option', { value: String(i) }, describe(b, i))));
      this.root.hidden = blocks.length < 2;
      this.openBlock(0);
    } catch (e) {
      this.host.refused(t('editor.files.notOpened', { what: file.name, error: errorText(e) }));
    }
  }

  private openBlock(index: number): void {
    const block = this.blocks[index];
    if (!block) return;
    const blockOf = { file: this.fileName, n: index + 1, count: this.blocks.length, name: block.name };
    const what = this.blocks.length > 1 ? t(block.name ? 'editor.latticeFile.blockOfNamed' : 'editor.latticeFile.blockOf', blockOf) : this.fileName;
    try {
      const name = block.name || this.fileName;
      const text = serializeScene(block.lattice, name);
      if (block.lattice.dim === 2) this.host.open2d(text);
      else this.host.open3d(parseScene(text, PAGE_3D_SCENE_LIMITS).lattice, name);
      this.chooser.input.value = String(index);
      this.host.opened(t(block.lattice.dim === 3 ? 'editor.latticeFile.opened3d' : 'editor.files.opened', { name: what }));
    } catch (e) {
      this.host.refused(t('editor.files.notOpened', { what, error: errorText(e) }));
    }
  }
}

function describe(b: LatticeBlock, i: number): string {
  const l = b.lattice;
  return `${i + 1}: ${b.name || t('editor.latticeFile.unnamed')} — ${l.dim}D ${l.size.join('×')} ${l.basis}`;
}
