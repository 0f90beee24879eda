/**
 * The 3D mode's side panel, built with the page's form helpers (forms/form.ts): the model (built-in or a file),
 * the lattice's shape, the tool, the selected point's coordinates and weight, the view (the morph), the injectivity
 * warnings, the exports and the status. It shows the view's state (sync*) and sends the user's intents back; it holds no state of its own.
 */
import { EXPORT_FORMATS, LATTICE_FILE_FORMATS, PAGE_3D_MAX_SIZE_PER_AXIS, type ExportFormatId, type LatticeFileId, type MeshFormat } from '../../core';
import { language, localiseNumberText, t } from '../../i18n';
import { h } from '../dom';
import { foldGuardText } from '../editor/panels/fold-guard-text';
import { button, checkField, messageLine, numberField, section, selectField, showMessage, showValue, type NumberField } from '../forms/form';
import { pngExportControl, type PngExportSource } from '../png-export-control';
import { MorphControl, type MorphTarget } from '../morph-control';
import { sampleLinks } from '../sample-links';
import { MODEL_SAMPLES } from '../samples';
import type { Scene3D, Warnings } from './scene3d';
import { boundText } from '../../i18n/errors';
import { latticeFileName } from '../../i18n/lattice-file-names';
import { exportText } from './export-names';
import { BUILTIN_MODELS, type BuiltinModel } from './models';
import type { LatticeShape } from './scene3d';
import { DirectOptionsFields } from '../forms/direct-options-fields';
import type { DirectSolveOptions } from '../state/direct-options';

/** The 3D lattice's size per axis and degree (checked when applied; the arrow keys step within them). */
export const SIZE_RULE = { min: 2, max: PAGE_3D_MAX_SIZE_PER_AXIS } as const;
export const DEGREE_RULE = { min: 1, max: 5 } as const;

export interface ThreeDIntents {
  /** A built-in model was chosen. */
  model(id: BuiltinModel): void;
  /** A model file was chosen. */
  file(f: File): void;
  /** The lattice's shape fields changed (read them with panel.shape()); returns the refusal or null. */
  shape(): string | null;
  wireframe(on: boolean): void;
  /** A Direct solve option was chosen (energy, mirror, continuity, lock). */
  directOptions(patch: Partial<DirectSolveOptions>): void;
  /** Coordinate c of the selected point was typed; returns a refusal or null. */
  coordinate(c: number, value: number): string | null;
  weight(value: number): string | null;
  /** Escape in a coordinate field: back to the selected point's handle. */
  leaveEntry(): void;
  undo(): void;
  redo(): void;
  reset(): void;
  /** An export of THREE_D_EXPORTS (its format id). */
  download(id: ExportFormatId): void;
  /** The deformed lattice in another FFD tool's format (LATTICE_FILE_FORMATS of 3D lattices). */
  latticeFile(id: LatticeFileId): void;
  /** The view as a PNG (the control's source). */
  readonly png: PngExportSource;
  /** The morph's t (the control's target). */
  readonly morph: MorphTarget;
  /** Back to the initial camera. */
  resetView(): void;
}

/** The 3D exports: the deformed mesh in every mesh format of the core's table, and the lattice as a scene (export-names.ts names each). */
export const THREE_D_EXPORTS = EXPORT_FORMATS.filter((f) => f.kind === 'mesh' || f.kind === 'scene');

/** A coordinate or a weight as its field holds it: six significant digits, JavaScript's notation. */
const fmt = (x: number) => (Math.abs(x) < 5e-13 ? '0' : String(Number(x.toPrecision(6))));
/** The same number in the text of the panel, in the language's notation (decimal comma in Czech). */
const fmtText = (x: number) => localiseNumberText(fmt(x), language());

export class ThreeDPanel {
  readonly root: HTMLElement;
  readonly fileError = messageLine('3d-file-error');
  private readonly modelSelect;
  private readonly fileInput: HTMLInputElement;
  private readonly note = h('p', { class: 'ffd3d-error' });
  private readonly shapeError = messageLine('3d-shape-error');
  private readonly sizes: NumberField[];
  private readonly basis;
  private readonly knots;
  private readonly degree: NumberField;
  private readonly toolPoints: HTMLInputElement;
  private readonly wire;
  private readonly selection = h('div');
  private readonly coordError = messageLine('3d-coord-error');
  readonly coords: NumberField[];
  private readonly weight: NumberField;
  private readonly undoBtn: HTMLButtonElement;
  private readonly redoBtn: HTMLButtonElement;
  private readonly warnBound = h('p', { class: 'ffd3d-warn' });
  private readonly warnDet = h('p', { class: 'ffd3d-warn' });
  /** The Direct guard's verdict on the last drag (hidden until a Direct drag). */
  private readonly warnFold = h('p', { class: 'ffd3d-warn' });
  private readonly status = h('p', { class: 'ffd3d-status' });
  private readonly morph: MorphControl;
  private readonly direct: DirectOptionsFields;

  constructor(intents: ThreeDIntents) {
    this.note.dataset.testid = '3d-note';
    this.selection.dataset.testid = '3d-selection';
    this.warnBound.dataset.testid = '3d-bound';
    this.warnDet.dataset.testid = '3d-detj';
    this.warnFold.dataset.testid = '3d-fold';
    this.warnFold.hidden = true;
    this.status.dataset.testid = '3d-status';
    this.modelSelect = selectField(t('three.model'), BUILTIN_MODELS.map((m) => [m.id, t(m.name)] as const), (v) => intents.model(v as BuiltinModel), '3d-model');
    this.modelSelect.input.append(h('option', { value: 'file', disabled: true }, t('three.model.file')));
    this.fileInput = h('input', { type: 'file', accept: '.obj,.stl', 'aria-label': t('three.file.load') });
    this.fileInput.dataset.testid = '3d-file';
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) intents.file(f);
      this.fileInput.value = '';
    });
    const shapeChanged = () => intents.shape();
    this.sizes = [0, 1, 2].map((a) =>
      numberField(t('three.size', { axis: 'uvw'[a] }), { ...SIZE_RULE, integer: true, step: 1, testid: `3d-size-${'uvw'[a]}`, message: this.shapeError }, shapeChanged),
    );
    this.basis = selectField(t('three.basis'), [['bspline', t('three.basis.bspline')], ['bernstein', t('three.basis.bernstein')], ['nurbs', t('three.basis.nurbs')]], () => void shapeChanged(), '3d-basis');
    this.knots = selectField(t('three.knots'), [['clamped', t('knotKind.clamped')], ['uniform', t('three.knots.uniformOption')]], () => void shapeChanged(), '3d-knots');
    this.degree = numberField(t('three.degree'), { ...DEGREE_RULE, integer: true, step: 1, testid: '3d-degree', message: this.shapeError }, shapeChanged);
    this.toolPoints = h('input', { type: 'radio', name: 'ffd3d-tool', value: 'points', checked: true });
    this.toolPoints.dataset.testid = '3d-tool-points';
    const toolDirect = h('input', { type: 'radio', name: 'ffd3d-tool', value: 'direct' });
    toolDirect.dataset.testid = '3d-tool-direct';
    this.wire = checkField(t('three.wireframe'), (on) => intents.wireframe(on), '3d-wireframe');
    this.direct = new DirectOptionsFields(3, '3d-direct-', (patch) => intents.directOptions(patch));
    this.coords = [0, 1, 2].map((c) =>
      numberField('xyz'[c], { testid: `3d-coord-${'xyz'[c]}`, message: this.coordError }, (v) => intents.coordinate(c, v)),
    );
    this.weight = numberField(t('three.weight'), { min: 0.01, max: 100, step: 0.1, testid: '3d-weight', message: this.coordError }, (v) => intents.weight(v));
    for (const f of [...this.coords, this.weight])
      f.input.addEventListener('keydown', (e) => {
        if (e.key !== 'Escape') return;
        e.preventDefault();
        intents.leaveEntry();
      });
    this.undoBtn = button(t('three.undo'), () => intents.undo(), { testid: '3d-undo' });
    this.redoBtn = button(t('three.redo'), () => intents.redo(), { testid: '3d-redo' });
    const row = (...c: (Node | string)[]) => h('div', { class: 'ffd3d-row' }, ...c);
    this.morph = new MorphControl(intents.morph, '3d-', t('three.morph.what'));
    this.root = h(
      'aside',
      { class: 'ffd3d-panel side', 'aria-label': t('three.panel.label') },
      section(t('three.model'), this.modelSelect.row, row(this.fileInput), sampleLinks(t('three.samples'), MODEL_SAMPLES, '3d-samples'), this.fileError, this.note),
      section(t('three.section.lattice'), row(...this.sizes.map((f) => f.row)), this.basis.row, this.knots.row, this.degree.row, this.shapeError),
      section(
        t('three.section.tool'),
        row(h('label', {}, this.toolPoints, t('three.tool.points')), h('label', {}, toolDirect, t('three.tool.direct'))),
        this.wire.row,
      ),
      section(
        t('three.section.selection'),
        this.selection,
        row(...this.coords.map((f) => f.row)),
        this.weight.row,
        this.coordError,
        row(this.undoBtn, this.redoBtn, button(t('three.resetLattice'), () => intents.reset(), { testid: '3d-reset' })),
      ),
      section(t('three.section.view'), row(button(t('three.resetView'), () => intents.resetView(), { testid: '3d-reset-view', title: t('three.resetView.title') })), this.morph.root),
      section(t('three.section.injectivity'), this.warnBound, this.warnDet, this.warnFold),
      section(
        t('three.section.export'),
        row(
          ...THREE_D_EXPORTS.map((f) => {
            const text = exportText(f.id as MeshFormat | 'scene');
            return button(text.label, () => intents.download(f.id), { testid: `3d-export-${f.id}`, title: text.description });
          }),
        ),
        row(
          ...LATTICE_FILE_FORMATS.filter((f) => f.dims.includes(3)).map((f) =>
            button(t('three.export.lattice', { format: latticeFileName(f.id) }), () => intents.latticeFile(f.id), { testid: `3d-export-lattice-${f.id}`, title: t('three.export.lattice.title', { format: latticeFileName(f.id) }) }),
          ),
        ),
        pngExportControl('3d-export-png', t('three.png.what'), intents.png),
      ),
      section(t('three.section.direct'), this.direct.root),
      this.status,
    );
  }

  /** Whether the control-point tool (not Direct) is chosen. */
  get pointsTool(): boolean {
    return this.toolPoints.checked;
  }

  /** The shape the fields say, or a RangeError naming the field, its rule and its text. */
  shape(current: LatticeShape): LatticeShape {
    const basis = this.basis.input.value as LatticeShape['basis'];
    const read = (f: NumberField) => {
      const v = f.read();
      if (v === null) throw new RangeError(this.shapeError.textContent ?? t('three.shape.refused'));
      return v;
    };
    const size = this.sizes.map(read) as [number, number, number];
    const degree = basis === 'bernstein' ? current.degree : read(this.degree);
    return { size, basis, knots: this.knots.input.value === 'uniform' ? 'uniform' : 'clamped', degree };
  }

  /** A refusal of the shape by the lattice itself (null clears it). */
  shapeRefused(text: string | null): void {
    showMessage(this.shapeError, text);
  }

  coordRefused(text: string | null): void {
    showMessage(this.coordError, text);
  }

  /** Moves the focus to the first coordinate field (Enter on a point). */
  focusEntry(): void {
    const input = this.coords[0].input;
    input.focus();
    input.select();
  }

  sync(model: BuiltinModel | 'file', shape: LatticeShape, wireframe: boolean, note: string): void {
    this.modelSelect.input.value = model;
    this.sizes.forEach((f, a) => showValue(f.input, String(shape.size[a])));
    this.basis.input.value = shape.basis;
    showValue(this.degree.input, String(shape.degree));
    this.degree.input.disabled = shape.basis === 'bernstein';
    this.knots.input.value = shape.knots;
    this.knots.input.disabled = shape.basis === 'bernstein';
    this.wire.input.checked = wireframe;
    this.note.textContent = note;
  }

  syncSelection(scene: Scene3D, indexText: (i: number) => string): void {
    const s = scene.selected;
    this.undoBtn.disabled = !scene.canUndo;
    this.redoBtn.disabled = !scene.canRedo;
    this.selection.textContent =
      s.length === 0
        ? t('three.selection.none')
        : s.length === 1
          ? t('three.selection.one', { index: indexText(s[0]) })
          : t('three.selection.many', { count: s.length });
    const one = s.length === 1;
    const owner = one ? String(s[0]) : '';
    this.coords.forEach((f, c) => {
      f.input.disabled = !one;
      showValue(f.input, one ? fmt(scene.controlPoint(s[0])[c]) : '', owner);
    });
    const w = scene.lattice.weights;
    this.weight.row.hidden = !w;
    this.weight.input.disabled = !one;
    showValue(this.weight.input, one && w ? fmt(w[s[0]]) : '', owner);
  }

  syncWarnings(warnings: Warnings): void {
    const b = warnings.bound;
    if (!b.applicable) {
      this.warnBound.textContent = t('three.bound.na', { reason: boundText(b.reason), max: fmtText(b.max) });
      this.warnBound.className = 'ffd3d-warn';
    } else {
      this.warnBound.textContent = b.holds
        ? t('three.bound.holds', { max: fmtText(b.max), bound: fmtText(b.bound!) })
        : t('three.bound.fails', { max: fmtText(b.max), bound: fmtText(b.bound!) });
      this.warnBound.className = `ffd3d-warn ${b.holds ? 'ok' : 'bad'}`;
    }
    const d = warnings.detJ;
    this.warnDet.textContent =
      d.folded > 0
        ? t('three.detj.folded', { count: d.folded, samples: d.samples, min: fmtText(d.min) })
        : t('three.detj.ok', { count: d.samples, min: fmtText(d.min), max: fmtText(d.max) });
    this.warnDet.className = `ffd3d-warn ${d.folded > 0 ? 'bad' : 'ok'}`;
    const f = warnings.fold;
    this.warnFold.hidden = f === null;
    if (f) {
      this.warnFold.textContent = t('three.fold', { text: foldGuardText(f) });
      this.warnFold.className = `ffd3d-warn ${f.status === 'full' ? 'ok' : 'bad'}`;
    }
  }

  /** The Direct tool's solve options, as the section's state holds them. */
  syncDirect(o: DirectSolveOptions): void {
    this.direct.sync(o);
  }

  syncMorph(): void {
    this.morph.sync();
  }

  destroy(): void {
    this.morph.destroy();
  }

  setStatus(text: string): void {
    if (this.status.textContent !== text) this.status.textContent = text;
  }
}
