/**
 * Sections: the parts of the page beside the lattice editor (the theory panels, the 3D mode). The page shows one
 * at a time; a tab in the toolbar switches, and the URL fragment says which: `#view=<id>&t=<section state>`
 * (the editor's own state stays in `s=`). A section owns the element it is given and everything inside it.
 */
import type { Lattice } from '../../core';
import type { AutoEvaluator } from '../../gpu';

export interface SectionHost {
  /** The element the section draws into; empty when mount is called, emptied again after unmount. */
  readonly root: HTMLElement;
  /** A copy of the editor's current 2D lattice (so a panel can start from what the lecturer built). */
  editorLattice(): Lattice;
  /** The section's own URL state (the `t=` value), or null when the link has none. */
  readState(): string | null;
  /** Replaces the section's URL state (debounced by the host; use a compact string, e.g. URLSearchParams text). */
  writeState(state: string): void;
  /** Speaks a short text through the page's aria-live region. */
  announce(text: string): void;
  /** The page's evaluator (WebGPU when active, else the CPU); null while the backend is being detected. */
  evaluator(): AutoEvaluator | null;
  /** Whether presentation mode (large type, thick lines) is on; sections read it on every draw. */
  presentation(): boolean;
  /** Calls `fn` whenever presentation mode is switched; returns the function that stops it. */
  onPresentationChange(fn: (on: boolean) => void): () => void;
}

export interface MountedSection {
  /** Called when the user leaves the section: stop animation frames, listeners, GPU work. */
  unmount(): void;
  /** The automation surface of the section (merged into window.ffdLab.section()). */
  automation?(): Record<string, unknown>;
}

export interface Section {
  /** URL id: lower case, e.g. 'theory', '3d'. */
  readonly id: string;
  /**
   * Tab label, in the page's language: a getter that calls t() (sections are defined at module level, before the
   * language is set).
   */
  readonly title: string;
  mount(host: SectionHost): MountedSection;
}
