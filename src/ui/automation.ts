/**
 * `window.ffdLab`: what Playwright (and a lecturer in the console) can read and do. Published from the store and
 * the editor, never read from the DOM. Every getter returns copies; the surface, counts and table getters first
 * draw any change still waiting for its frame, so they never read a stale frame.
 */
import { controlCount, sceneToObject } from '../core';
import type { App } from './app';
import type { SideResult } from './editor/compute/frame-model';
import type { FrameInfo } from './editor/frame-loop';
import type { Mode } from './state/view';

export interface FfdLabAutomation {
  /** Resolves once the first frame is drawn and the backend is known; rejects when the page failed to start. */
  readonly ready: Promise<void>;
  lattice(): {
    size: number[];
    degree: number[];
    basis: string;
    knots: number[][];
    weights: number[] | null;
    base: number[];
    displacements: number[];
  };
  /** Deformed surface points of the primary (left) pane, flat (a * counts[1] + b) * 2, f64 CPU reference. */
  surface(): number[];
  /**
   * Every pane's surface (Compare mode: left, right); null for a side that cannot evaluate. The values of a grid on
   * the GPU are asked for here and read back: null (surface(): []) until they arrive, then the GPU's f32 numbers.
   */
  surfaces(): (number[] | null)[];
  /** Every pane's surface as drawn (the morph applied: ghost + t·displacement); null for a side that cannot evaluate. */
  shownSurfaces(): (number[] | null)[];
  /** The morph's t (1: deformed, 0: undeformed). */
  morph(): number;
  /** Sets the morph's t (a view value; the lattice does not change). */
  setMorph(t: number): void;
  /** Grid counts of the surfaces. */
  counts(): number[];
  backend(): { webgpu: boolean; adapter: string | null; active: 'webgpu' | 'cpu'; reason: string | null };
  /** What draws the canvas: 'webgpu', or 'canvas2d' with the reason. */
  renderer(): { active: 'webgpu' | 'canvas2d'; reason: string | null };
  /** As if the driver lost the GPU device: resolves once the page has rebuilt it or fallen back to the CPU. */
  loseGpu(): Promise<void>;
  /** A pane's canvas pixels as drawn now (RGBA bytes, device pixels), whichever renderer draws it. */
  canvasPixels(pane?: 'left' | 'right'): { width: number; height: number; data: Uint8ClampedArray };
  /** 'canvas2d' draws with the Canvas2D fallback even when WebGPU could; 'auto' (default) prefers WebGPU. Resolves once the panes use it. */
  setRenderer(mode: 'auto' | 'canvas2d'): Promise<void>;
  /** Mode, density, evaluator, layers, direct handles and selection. */
  state(): Record<string, unknown>;
  /** The scene object in the scene file format. */
  scene(): Record<string, unknown>;
  /** Replaces the scene from scene JSON text; throws (and keeps the scene) when it is invalid. */
  setScene(text: string): void;
  setMode(mode: Mode): void;
  preset(id: string): void;
  /** Rows of the displacement table as shown (cells "dx;dy"). */
  table(): string[][];
  /** The URL fragment once it holds the current state. */
  url(): Promise<string>;
  /** Resolves after the next drawn frame. */
  nextFrame(): Promise<FrameInfo>;
  /** Input event → frame-end latencies recorded so far (ms); `clear` empties the list. */
  latency(clear?: boolean): number[];
  /** The live-region text last announced. */
  announced(): string;
  /** The shown section's id and automation surface ({id: null} for the editor). */
  section(): Record<string, unknown>;
  /** Shows a section by id, or the editor (null). */
  showSection(id: string | null): void;
}

declare global {
  interface Window {
    ffdLab: FfdLabAutomation;
  }
}

/** A side's surface as a plain array (null without one); a grid on the GPU has its CPU copy asked for. */
function samples(side: SideResult): number[] | null {
  if (!side.surface) side.resident?.requestCopy();
  return side.surface ? Array.from(side.surface) : null;
}

/** The automation surface of `app()` (null until the page is built; calls then throw "not ready"). */
export function automation(app: () => App | null, ready: Promise<void>): FfdLabAutomation {
  const need = (): App => {
    const a = app();
    if (!a) throw new Error('FFD Lab is not ready yet (await window.ffdLab.ready)');
    return a;
  };
  /** The app with every change so far drawn: what reads of the model use. */
  const drawn = (): App => {
    const a = need();
    a.editor.loop.flush();
    return a;
  };
  return {
    ready,
    lattice: () => {
      const l = need().store.lattice;
      return {
        size: [...l.size],
        degree: [...l.degree],
        basis: l.basis,
        knots: l.knots.map((k) => Array.from(k)),
        weights: l.weights ? Array.from(l.weights) : null,
        base: Array.from(l.base),
        displacements: Array.from(l.displacements),
      };
    },
    surface: () => {
      const s = drawn().editor.model?.sides[0];
      return (s && samples(s)) ?? [];
    },
    surfaces: () => (drawn().editor.model?.sides ?? []).map(samples),
    shownSurfaces: () => (drawn().editor.layout.shown?.sides ?? []).map(samples),
    morph: () => need().store.morph,
    setMorph: (t) => need().store.setMorph(t),
    counts: () => [...(drawn().editor.model?.counts ?? [])],
    backend: () => {
      const b = app()?.backend.state;
      return { webgpu: b?.adapter != null, adapter: b?.adapter ?? null, active: b?.active ?? 'cpu', reason: b?.reason ?? null };
    },
    renderer: () => ({ ...need().editor.layout.renderState }),
    canvasPixels: (pane = 'left') => need().editor.canvasPixels(pane),
    loseGpu: () => need().loseGpu(),
    setRenderer: async (mode) => {
      const e = need().editor;
      e.layout.renderers.set(mode);
      await e.rendererSettled();
    },
    state: () => {
      const a = need();
      const st = a.store;
      const v = st.view;
      return {
        mode: v.mode,
        density: v.density,
        method: v.method,
        compare: { ...v.compare },
        layers: { ...v.layers },
        decimal: v.decimal,
        guard: v.direct.guard,
        handles: v.direct.handles.map((hd) => ({ ...hd })),
        selected: st.selected,
        selectedHandles: [...st.selectedHandles],
        undo: st.undoDepth,
        controlPoints: controlCount(st.lattice),
        theme: st.page.theme,
        presentation: st.page.presentation,
      };
    },
    scene: () => sceneToObject(need().store.lattice, need().store.name),
    setScene: (text) => need().editor.files.setSceneText(text),
    setMode: (m) => need().editor.setMode(m),
    preset: (id) => need().editor.loadPreset(id),
    table: () => need().editor.tableCells(),
    url: async () => {
      await need().url.settled();
      return location.hash;
    },
    nextFrame: () => need().editor.loop.nextFrame(),
    latency: (clear = false) => {
      const loop = need().editor.loop;
      const s = loop.latencySamples();
      if (clear) loop.clearLatency();
      return s;
    },
    announced: () => need().announcer.text,
    section: () => need().sections.automation(),
    showSection: (id) => need().sections.show(id),
  };
}
