/**
 * Keyboard input. On a focused control point: arrows nudge by 0.01 (the thesis's step), Shift+arrows by 0.1,
 * Enter opens the numeric entry, Delete resets the point, Escape leaves the point. On a focused surface handle
 * (Direct mode): arrows move the surface point (the lattice follows), P pins or unpins, Delete removes it.
 * Anywhere: Ctrl+Z undo, Ctrl+Shift+Z / Ctrl+Y redo, Escape cancels a drag. Every nudge is one undo step.
 */
import { nudgeControl, NUDGE_STEP, NUDGE_STEP_LARGE, resetPoint } from '../edit/control-ops';
import { nudgeHandles, removeHandles, togglePins } from '../edit/direct-ops';
import type { InteractionHost } from './host';
import type { PointerInput } from './pointer';
import { t } from '../../../i18n';

const ARROWS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

export class KeyboardInput {
  constructor(
    private readonly host: InteractionHost,
    private readonly pointer: PointerInput,
    private readonly openEntry: () => void,
  ) {
    document.addEventListener('keydown', (e) => this.global(e));
  }

  /** Keys on control point k's handle. */
  controlKey(k: number, e: KeyboardEvent): void {
    const store = this.host.store;
    const dir = ARROWS[e.key];
    if (dir && !e.ctrlKey && !e.metaKey && !e.altKey) {
      e.preventDefault();
      if (store.view.mode === 'direct') return;
      const step = e.shiftKey ? NUDGE_STEP_LARGE : NUDGE_STEP;
      this.host.input(e.timeStamp);
      store.select(k);
      store.edit(() => nudgeControl(store.lattice, k, dir[0] * step, dir[1] * step));
      this.host.announcer.say(this.host.describeControl(k));
    } else if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      store.select(k);
      this.openEntry();
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      if (store.view.mode === 'direct') return;
      resetPoint(store, k);
      this.host.announcer.say(t('editor.key.reset', { point: this.host.describeControl(k) }));
    } else if (e.key === 'Escape') {
      if (this.pointer.dragging) return;
      e.preventDefault();
      store.select(null);
      this.host.focusPlot();
      this.host.announcer.say(t('editor.key.noPoint'));
    }
  }

  /** Keys on surface handle k (Direct mode). */
  handleKey(k: number, e: KeyboardEvent): void {
    const store = this.host.store;
    if (store.view.mode !== 'direct') return;
    const dir = ARROWS[e.key];
    const sel = store.selectedHandles.includes(k) ? store.selectedHandles : [k];
    if (dir && !e.ctrlKey && !e.metaKey && !e.altKey) {
      e.preventDefault();
      const step = e.shiftKey ? NUDGE_STEP_LARGE : NUDGE_STEP;
      this.host.input(e.timeStamp);
      if (!store.selectedHandles.includes(k)) store.selectHandles([k]);
      nudgeHandles(store, sel, dir[0] * step, dir[1] * step);
      this.host.announcer.say(this.host.describeHandle(k));
    } else if (e.key === 'p' || e.key === 'P') {
      e.preventDefault();
      togglePins(store, sel);
      this.host.announcer.say(this.host.describeHandle(k));
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      removeHandles(store, sel);
      // The focus moves on to the surface point that now has the first removed number (or the last one), which
      // becomes the selection; with none left, to the plot.
      const left = store.view.direct.handles.length;
      const next = Math.min(Math.min(...sel), left - 1);
      const removed = t('editor.key.removed', { count: sel.length });
      if (next >= 0) {
        store.selectHandles([next]);
        this.host.focusHandle(next);
        this.host.announcer.say(t('editor.key.removedNext', { removed, next: this.host.describeHandle(next) }));
      } else {
        this.host.focusPlot();
        this.host.announcer.say(t('editor.key.removedLast', { removed }));
      }
    } else if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      store.selectHandles(e.shiftKey ? [...new Set([...store.selectedHandles, k])] : [k]);
      this.openEntry();
    } else if (e.key === 'Escape') {
      if (this.pointer.dragging) return;
      e.preventDefault();
      store.selectHandles([]);
      this.host.focusPlot();
      this.host.announcer.say(t('editor.key.noSurfacePoint'));
    }
  }

  private global(e: KeyboardEvent): void {
    const target = e.target as HTMLElement | null;
    // Ctrl+Z in a text field undoes the typing; a numeric field counts as text only while it holds typed,
    // uncommitted text (forms/form.ts), so after Enter the same keys undo the model and the field follows.
    const numeric = !!target && target.tagName === 'INPUT' && !!target.dataset.number;
    const texty = !!target && (target.tagName === 'TEXTAREA' || (target.tagName === 'INPUT' && (target as HTMLInputElement).type === 'text' && (!numeric || !!target.dataset.editing)));
    const mod = e.ctrlKey || e.metaKey;
    const store = this.host.store;
    // A section (theory, 3D) has its own keys; the editor's undo must not change the hidden lattice.
    if (store.page.section !== null) return;
    if (e.key === 'Escape' && this.pointer.cancel()) {
      e.preventDefault();
      return;
    }
    if (!mod || texty) return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) {
      e.preventDefault();
      if (!store.canUndo) return this.host.announcer.say(t('editor.key.nothingToUndo'));
      store.undo();
      this.host.announcer.say(t(store.canUndo ? 'editor.key.undone' : 'editor.key.undoneLast'));
    } else if ((key === 'z' && e.shiftKey) || key === 'y') {
      e.preventDefault();
      if (!store.canRedo) return this.host.announcer.say(t('editor.key.nothingToRedo'));
      store.redo();
      this.host.announcer.say(t(store.canRedo ? 'editor.key.redone' : 'editor.key.redoneLast'));
    }
  }
}
