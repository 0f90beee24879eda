/**
 * The editor's files: save the scene (the scene JSON of the ffd command) or its lattice in another FFD tool's
 * format, open one (file picker or a file dropped on the page; a bad file is refused with the field it fails on and
 * the current scene stays; another tool's lattice file through lattice-file-open.ts), and the picture the
 * deformable-picture layer warps (it stays on this computer).
 */
import { EDITOR_SCENE_LIMITS, latticeFileFormat, MAX_INPUT_BYTES, parseScene, serializeScene, type Lattice, type LatticeFileId } from '../../core';
import { download, errorText, h } from '../dom';
import { t } from '../../i18n';
import { latticeFileName } from '../../i18n/lattice-file-names';
import { fileStem } from './export/page-exports';
import { latticeFileAccept, LatticeFileOpener } from './lattice-file-open';
import { messageLine, showMessage } from '../forms/form';
import type { Store } from '../state/store';
import type { MeshTexture } from './render/textured-mesh';

export interface FilesHost {
  /** A transient message in the status line. */
  say(text: string, kind?: 'info' | 'error'): void;
  announce(text: string): void;
  /** A picture for the deformable-picture layer was read. */
  picture(picture: { texture: MeshTexture; name: string }): void;
  /** A 3D lattice from another tool's file: shown in the 3D tab. */
  threeD(lattice: Lattice, name: string): void;
}

export class Files {
  /** What the last file action refused (shown in the Files panel). */
  readonly message = messageLine('file-message');
  /** Another FFD tool's lattice files: the block chooser lives in the Files panel. */
  readonly lattice: LatticeFileOpener;
  private readonly sceneInput: HTMLInputElement;
  private readonly imageInput: HTMLInputElement;

  constructor(
    private readonly store: Store,
    private readonly host: FilesHost,
  ) {
    this.lattice = new LatticeFileOpener({
      open2d: (text) => this.setSceneText(text),
      open3d: (lattice, name) => host.threeD(lattice, name),
      opened: (text) => {
        showMessage(this.message, null);
        host.say(text);
        host.announce(text);
      },
      refused: (text) => {
        showMessage(this.message, text);
        host.say(text, 'error');
      },
    });
    this.sceneInput = pickerInput('scene-file', `.json,application/json,${latticeFileAccept()}`, (f) => void this.openScene(f));
    this.imageInput = pickerInput('image-file', 'image/*', (f) => void this.openImage(f));
    document.body.append(this.sceneInput, this.imageInput);
    this.installDrop();
  }

  /** Opens the browser's file picker for a scene. */
  chooseScene(): void {
    this.sceneInput.click();
  }
  chooseImage(): void {
    this.imageInput.click();
  }

  save(): void {
    const st = this.store;
    download(`${fileStem(st.name)}.json`, serializeScene(st.lattice, st.name), 'application/json');
    this.host.say(t('editor.files.saved'));
  }

  /** Downloads the lattice in another FFD tool's format (refusals, e.g. a lattice the format cannot hold, shown). */
  saveLattice(id: LatticeFileId, deformed: boolean): void {
    const st = this.store;
    const format = latticeFileFormat(id);
    try {
      const text = format.write(st.lattice, { deformed, name: st.name });
      download(`${fileStem(st.name)}${format.extensions[0]}`, text, 'text/plain');
      showMessage(this.message, null);
      this.host.say(t(deformed ? 'editor.files.latticeSavedDeformed' : 'editor.files.latticeSaved', { format: latticeFileName(format.id) }));
    } catch (e) {
      const text = t('editor.files.latticeNotSaved', { format: latticeFileName(format.id), error: errorText(e) });
      showMessage(this.message, text);
      this.host.say(text, 'error');
    }
  }

  /** Replaces the scene from scene JSON (throws FfdError on a bad one, keeping the current scene). */
  setSceneText(text: string): void {
    // dim 2, at most 64 control points per axis and degree 5: checked on the raw fields, before any allocation.
    const scene = parseScene(text, EDITOR_SCENE_LIMITS);
    this.store.batch(() => {
      this.store.replaceLattice(scene.lattice, scene.name ?? null);
      this.store.setHandles([]);
    });
  }

  async openScene(file: File): Promise<void> {
    const format = this.lattice.formatOf(file);
    if (format) return this.lattice.open(file, format);
    try {
      if (file.size > MAX_INPUT_BYTES) throw new Error(t('editor.files.sceneTooLarge', { name: file.name, bytes: file.size, mib: MAX_INPUT_BYTES / 2 ** 20 }));
      this.setSceneText(await file.text());
      showMessage(this.message, null);
      this.host.say(t('editor.files.opened', { name: file.name }));
      this.host.announce(t('editor.files.openedSaid', { name: file.name }));
    } catch (e) {
      const text = t('editor.files.notOpened', { what: file.name, error: errorText(e) });
      showMessage(this.message, text);
      this.host.say(text, 'error');
    }
  }

  async openImage(file: File): Promise<void> {
    try {
      const bmp = await createImageBitmap(file);
      this.host.picture({ texture: { image: bmp, width: bmp.width, height: bmp.height }, name: t('editor.files.pictureName', { name: file.name, width: bmp.width, height: bmp.height }) });
      this.store.setView((v) => (v.layers.picture = true));
      this.host.say(t('editor.files.picture', { name: file.name }));
    } catch (e) {
      const text = t('editor.files.notImage', { name: file.name, error: errorText(e) });
      showMessage(this.message, text);
      this.host.say(text, 'error');
    }
  }

  /** A file dropped anywhere on the page: a picture for the picture layer, anything else as a scene. */
  private installDrop(): void {
    const body = document.body;
    let depth = 0;
    body.addEventListener('dragenter', (e) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      depth++;
      body.classList.add('dropping');
    });
    body.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) body.classList.remove('dropping');
    });
    body.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
    });
    body.addEventListener('drop', (e) => {
      depth = 0;
      body.classList.remove('dropping');
      const f = e.dataTransfer?.files?.[0];
      if (!f) return;
      e.preventDefault();
      if (f.type.startsWith('image/')) void this.openImage(f);
      else void this.openScene(f);
    });
  }
}

/** A hidden file input that hands the chosen file on (and forgets it, so the same file can be chosen again). */
function pickerInput(testid: string, accept: string, chosen: (f: File) => void): HTMLInputElement {
  const input = h('input', { type: 'file', accept, hidden: true });
  input.dataset.testid = testid;
  input.addEventListener('change', () => {
    const f = input.files?.[0];
    if (f) chosen(f);
    input.value = '';
  });
  return input;
}
