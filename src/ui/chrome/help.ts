/**
 * Help: a modal dialog (the native <dialog>: focus trapped, Escape closes, focus returns) that lists what each mode
 * does and every keyboard shortcut. The Help button and the `?` key open it (not while typing in a field).
 */
import { h } from '../dom';

const MODES: readonly (readonly [string, string])[] = [
  ['Compare (FFD1)', "Two methods side by side on the thesis's 4×4 lattice — de Boor and Bernstein by default — with the density h = 1…10, the live displacement table and how far the methods differ."],
  ['Lattice (FFD2)', 'Any lattice: size, degree per axis, clamped, uniform or custom knots, NURBS weights, grid or Greville placement. Drag the red control points; large grids are evaluated on the GPU where WebGPU works.'],
  ['Direct (FFD3)', 'Drag any point of the deformed surface: the lattice follows by the minimum-norm pseudoinverse. Hold several points (P pins one); the guard stops a drag at the largest step proven fold-free; watch the det J fold warnings.'],
  ['3D', 'A model inside a 3D lattice: orbit, pan and zoom; drag control points (hold X, Y or Z for an axis) or grab the surface; the Choi–Lee bound and det J say whether the model folds.'],
  ['Theory', "The thesis's chapter 2 as live figures: curves, basis functions, de Boor step by step, NURBS, the pseudoinverse, one-to-one deformations and the timing tables."],
];

const KEYS: readonly (readonly [string, string])[] = [
  ['Tab / Shift+Tab', 'move through the control points (and the surface points in Direct mode)'],
  ['Arrow keys', 'move the focused point by 0.01 (the thesis’s step); with Shift by 0.1'],
  ['Enter', 'type the focused point’s coordinates; Escape leaves the field'],
  ['Delete', 'reset the focused control point; in Direct mode remove the surface point'],
  ['P', 'Direct mode: pin or unpin the focused surface point'],
  ['Escape', 'cancel a drag; leave the point'],
  ['Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y', 'undo / redo (one drag, nudge or typed value is one step)'],
  ['Alt while dragging', 'free positions (without it drags snap to 0.01)'],
  ['3D: drag, right-drag, wheel', 'orbit, pan, zoom; X, Y or Z held: drag along that axis; Page Up/Down: nudge along z'],
  ['3D: 0 or Home', 'reset the view to the initial camera (also the Reset view button)'],
  ['?', 'this help'],
];

export class Help {
  readonly dialog: HTMLDialogElement;

  constructor() {
    const close = h('button', { type: 'button', class: 'help-close' }, 'Close');
    close.dataset.testid = 'help-close';
    close.addEventListener('click', () => this.dialog.close());
    const title = h('h2', { id: 'help-title' }, 'FFD Lab — help');
    const modes = h('dl', { class: 'help-modes' });
    for (const [name, text] of MODES) modes.append(h('dt', {}, name), h('dd', {}, text));
    const keys = h('table', { class: 'help-keys' }, h('caption', {}, 'Keyboard'), h('tbody', {}, ...KEYS.map(([k, v]) => h('tr', {}, h('th', { scope: 'row' }, h('kbd', {}, k)), h('td', {}, v)))));
    this.dialog = h(
      'dialog',
      { class: 'help', 'aria-labelledby': 'help-title' },
      h('div', { class: 'help-head' }, title, close),
      h('h3', {}, 'Modes'),
      modes,
      keys,
      h('p', { class: 'hint' }, 'Present: full screen, large type and thick lines for a projector (Controls shows the panel). Copy link: a link that reproduces this exact page.'),
    );
    this.dialog.dataset.testid = 'help-dialog';
    document.body.append(this.dialog);
    document.addEventListener('keydown', (e) => {
      if (e.key !== '?' || e.ctrlKey || e.metaKey || e.altKey) return;
      const t = e.target as HTMLElement | null;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
      e.preventDefault();
      this.open();
    });
  }

  open(): void {
    if (!this.dialog.open) this.dialog.showModal();
  }
}
