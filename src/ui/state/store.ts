/**
 * The page's one source of truth: the scene (lattice + name), the view state, the transient selection, and the
 * undo history as snapshots of the model (lattice, name, direct-manipulation handles). One gesture — a drag, a
 * nudge, a typed value, a preset — is one undo step.
 */
import { cloneLattice, sceneToObject, type Lattice } from '../../core';
import { t } from '../../i18n';
import { defaultPage, type PageState } from './page';
import { cloneView, type DirectHandle, type ViewState } from './view';

/**
 * What changed: `structure` = a new lattice object (size, basis, knots …), `values` = displacements or weights,
 * `view` = the view state (URL-borne), `page` = the page state (theme, presentation, shown section, backend),
 * `morph` = the morph's t (a view value that only redraws).
 */
export type Change = 'structure' | 'values' | 'view' | 'selection' | 'history' | 'page' | 'morph';

interface Snapshot {
  lattice: Lattice;
  name: string | undefined;
  handles: DirectHandle[];
}

export const UNDO_LIMIT = 100;

export type Listener = (changes: ReadonlySet<Change>) => void;

export class Store {
  private lat: Lattice;
  private sceneName: string | undefined;
  private viewState: ViewState;
  private pageState: PageState = defaultPage();
  private undoStack: Snapshot[] = [];
  private redoStack: Snapshot[] = [];
  private pending: Snapshot | null = null;
  private listeners: Listener[] = [];
  private queued = new Set<Change>();
  private batchDepth = 0;

  /** Selected control point (flat index) or null. */
  selected: number | null = null;
  /** Control point under the pointer (hover feedback) or null. */
  hover: number | null = null;
  /** Selected direct-manipulation handles (indices into view.direct.handles). */
  selectedHandles: number[] = [];
  hoverHandle: number | null = null;
  private morphT = 1;

  constructor(lattice: Lattice, name: string | undefined, view: ViewState) {
    this.lat = lattice;
    this.sceneName = name;
    this.viewState = view;
  }

  get lattice(): Lattice {
    return this.lat;
  }
  get name(): string | undefined {
    return this.sceneName;
  }
  get view(): Readonly<ViewState> {
    return this.viewState;
  }
  /** Theme, presentation, the shown section, what computes and draws: not part of the scene, not undoable. */
  get page(): Readonly<PageState> {
    return this.pageState;
  }
  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }
  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }
  get undoDepth(): number {
    return this.undoStack.length;
  }
  get inGesture(): boolean {
    return this.pending !== null;
  }

  subscribe(fn: Listener): () => void {
    this.listeners.push(fn);
    return () => {
      this.listeners = this.listeners.filter((l) => l !== fn);
    };
  }

  /** Groups several changes into one notification. */
  batch(fn: () => void): void {
    this.batchDepth++;
    try {
      fn();
    } finally {
      this.batchDepth--;
      this.flush();
    }
  }

  notify(...changes: Change[]): void {
    for (const c of changes) this.queued.add(c);
    this.flush();
  }

  private flush(): void {
    if (this.batchDepth > 0 || this.queued.size === 0) return;
    const changes = this.queued;
    this.queued = new Set();
    for (const l of this.listeners) l(changes);
  }

  private snapshot(): Snapshot {
    return { lattice: cloneLattice(this.lat), name: this.sceneName, handles: this.viewState.direct.handles.map((x) => ({ ...x })) };
  }

  private restore(s: Snapshot): void {
    this.lat = cloneLattice(s.lattice);
    this.sceneName = s.name;
    this.viewState.direct.handles = s.handles.map((x) => ({ ...x }));
    const n = this.lat.base.length / this.lat.dim;
    if (this.selected !== null && this.selected >= n) this.selected = null;
    this.selectedHandles = this.selectedHandles.filter((i) => i < s.handles.length);
    this.notify('structure', 'values', 'view', 'selection', 'history');
  }

  private pushUndo(s: Snapshot): void {
    this.undoStack.push(s);
    if (this.undoStack.length > UNDO_LIMIT) this.undoStack.shift();
    this.redoStack = [];
  }

  /** Starts a gesture (drag, typed edit): the model as it is now becomes the undo step when the gesture ends. */
  begin(): void {
    if (this.pending === null) this.pending = this.snapshot();
  }

  /** Ends the gesture; records one undo step if the model changed. Returns whether it did. */
  commit(): boolean {
    const before = this.pending;
    this.pending = null;
    if (!before || sameModel(before, this.snapshot())) return false;
    this.pushUndo(before);
    this.notify('history');
    return true;
  }

  /** Ends the gesture by putting the model back as it was at begin() (Escape during a drag). */
  cancel(): void {
    const before = this.pending;
    this.pending = null;
    if (before) this.restore(before);
  }

  /** One complete undoable edit of the model. `fn` may mutate the lattice's displacements/weights in place. */
  edit(fn: () => void, changes: Change[] = ['values']): void {
    const outer = this.pending !== null;
    if (!outer) this.begin();
    const before = this.pending!;
    this.batch(() => {
      fn();
      // An edit that changes nothing (a value typed again) tells no one: the scene is still, e.g., the preset.
      if (outer || !sameModel(before, this.snapshot())) this.notify(...changes);
    });
    if (!outer) this.commit();
  }

  /** Marks in-place changes made during a gesture (no undo step until commit()). */
  touched(changes: Change[] = ['values']): void {
    this.notify(...changes);
  }

  /** Replaces the lattice (new size, basis, a loaded file, a preset) as one undo step. */
  replaceLattice(lattice: Lattice, name?: string | null): void {
    this.edit(() => {
      this.lat = lattice;
      if (name !== undefined) this.sceneName = name ?? undefined;
      const n = lattice.base.length / lattice.dim;
      if (this.selected !== null && this.selected >= n) this.selected = null;
    }, ['structure', 'values', 'selection']);
  }

  /** Replaces the direct-manipulation handles as part of the current edit or gesture. */
  setHandles(handles: DirectHandle[]): void {
    this.viewState.direct.handles = handles;
    this.selectedHandles = this.selectedHandles.filter((i) => i < handles.length);
    this.notify('view');
  }

  /** The morph's t: the surface is drawn with the displacements scaled by t (1: deformed, 0: undeformed). */
  get morph(): number {
    return this.morphT;
  }

  /** Sets the morph's t (a view value: the lattice does not change, no undo step). */
  setMorph(value: number): void {
    if (!(value >= 0 && value <= 1)) throw new RangeError(t('state.morph.range', { t: value }));
    if (value === this.morphT) return;
    this.morphT = value;
    this.notify('morph');
  }

  /** Changes view settings (not an undo step). */
  setView(fn: (v: ViewState) => void): void {
    fn(this.viewState);
    this.notify('view');
  }

  /** Changes the page state (notifies `page` only when a value changed). */
  setPage(patch: Partial<PageState>): void {
    const next = { ...this.pageState, ...patch };
    const keys = Object.keys(patch) as (keyof PageState)[];
    if (keys.every((k) => next[k] === this.pageState[k])) return;
    this.pageState = next;
    this.notify('page');
  }

  /** Opens a scene without an undo step and clears the history (the page opening on a link). */
  load(lattice: Lattice, name: string | undefined, view: ViewState): void {
    this.lat = lattice;
    this.sceneName = name;
    this.viewState = cloneView(view);
    this.undoStack = [];
    this.redoStack = [];
    this.pending = null;
    this.selected = null;
    this.selectedHandles = [];
    this.notify('structure', 'values', 'view', 'selection', 'history');
  }

  /** Replaces the whole view (URL load). */
  replaceView(v: ViewState): void {
    this.viewState = cloneView(v);
    this.selectedHandles = [];
    this.notify('view', 'selection');
  }

  select(index: number | null): void {
    if (this.selected === index) return;
    this.selected = index;
    this.notify('selection');
  }

  setHover(index: number | null, handle: number | null = null): void {
    if (this.hover === index && this.hoverHandle === handle) return;
    this.hover = index;
    this.hoverHandle = handle;
    this.notify('selection');
  }

  selectHandles(indices: number[]): void {
    this.selectedHandles = indices;
    this.notify('selection');
  }

  undo(): void {
    if (this.pending) this.commit();
    const s = this.undoStack.pop();
    if (!s) return;
    this.redoStack.push(this.snapshot());
    this.restore(s);
  }

  redo(): void {
    if (this.pending) this.commit();
    const s = this.redoStack.pop();
    if (!s) return;
    this.undoStack.push(this.snapshot());
    this.restore(s);
  }
}

function sameModel(a: Snapshot, b: Snapshot): boolean {
  if (a.name !== b.name) return false;
  if (a.handles.length !== b.handles.length) return false;
  for (let i = 0; i < a.handles.length; i++) {
    const x = a.handles[i];
    const y = b.handles[i];
    if (x.u !== y.u || x.v !== y.v || x.pinned !== y.pinned) return false;
  }
  const la = a.lattice;
  const lb = b.lattice;
  if (la.base.length !== lb.base.length) return false;
  for (let i = 0; i < la.displacements.length; i++) if (la.displacements[i] !== lb.displacements[i]) return false;
  return JSON.stringify(sceneToObject(la)) === JSON.stringify(sceneToObject(lb));
}
