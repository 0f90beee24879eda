/**
 * FFD Lab page entry: builds the editor (app.ts), picks the backend (WebGPU through src/gpu, else the CPU) and
 * publishes `window.ffdLab`, the automation surface tests and curious lecturers use from the console.
 */
import './style.css';
import { controlCount, sceneToObject } from '../core';
import { App, type FrameInfo } from './app';
import { connectBackend } from './gpu-bridge';
import type { Section } from './sections/section';
import { theorySection } from './sections/theory';
import { threeDSection } from './sections/three-d';
import type { Mode } from './state/view';

/** The sections beside the editor (sections/section.ts), in tab order after the editor's three modes. */
const SECTIONS: readonly Section[] = [threeDSection, theorySection];

/**
 * What Playwright (and a lecturer in the console) can read and do. Every getter returns copies; the surface, counts
 * and table getters first draw any change still waiting for its frame, so they never read a stale frame.
 */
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
  /** Every pane's surface (Compare mode: left, right); null for a side that cannot evaluate. */
  surfaces(): (number[] | null)[];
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

let app: App | null = null;

const need = (): App => {
  if (!app) throw new Error('FFD Lab is not ready yet (await window.ffdLab.ready)');
  return app;
};
/** The app with every change so far drawn: what reads of the model and the table use. */
const drawn = (): App => {
  const a = need();
  a.flush();
  return a;
};

window.ffdLab = {
  ready: start(),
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
  surface: () => Array.from(drawn().frameModel?.sides[0]?.surface ?? []),
  surfaces: () => (drawn().frameModel?.sides ?? []).map((s) => (s.surface ? Array.from(s.surface) : null)),
  counts: () => [...(drawn().frameModel?.counts ?? [])],
  backend: () => {
    const b = app?.backendState;
    return { webgpu: b?.adapter != null, adapter: b?.adapter ?? null, active: b?.active ?? 'cpu', reason: b?.reason ?? null };
  },
  renderer: () => ({ ...need().renderState }),
  canvasPixels: (pane = 'left') => need().canvasPixels(pane),
  loseGpu: () => need().loseGpu(),
  setRenderer: async (mode) => {
    const a = need();
    a.renderers.set(mode);
    await a.rendererSettled();
  },
  state: () => {
    const a = need();
    const v = a.store.view;
    return {
      mode: v.mode,
      density: v.density,
      method: v.method,
      compare: { ...v.compare },
      layers: { ...v.layers },
      decimal: v.decimal,
      guard: v.direct.guard,
      handles: v.direct.handles.map((hd) => ({ ...hd })),
      selected: a.store.selected,
      selectedHandles: [...a.store.selectedHandles],
      undo: a.store.undoDepth,
      controlPoints: controlCount(a.store.lattice),
      theme: document.body.dataset.theme,
      presentation: document.body.classList.contains('presentation'),
    };
  },
  scene: () => sceneToObject(need().store.lattice, need().store.name),
  setScene: (text) => need().setSceneText(text),
  setMode: (m) => need().setMode(m),
  preset: (id) => need().loadPreset(id),
  table: () => drawn().tableText(),
  url: async () => {
    await need().urlSettled();
    return location.hash;
  },
  nextFrame: () => need().nextFrame(),
  latency: (clear = false) => {
    const s = need().latencySamples();
    if (clear) need().clearLatency();
    return s;
  },
  announced: () => need().announcer.text,
  section: () => need().sections.automation(),
  showSection: (id) => need().sections.show(id),
};

async function start(): Promise<void> {
  try {
    app = new App();
    for (const s of SECTIONS) app.registerSection(s);
    const backend = connectBackend(app);
    await app.start();
    await backend;
    await app.rendererSettled();
    document.body.dataset.backend = app.backendState.active;
    document.body.dataset.ready = 'true';
  } catch (e) {
    const status = document.getElementById('status');
    if (status) {
      status.textContent = `The page could not start: ${e instanceof Error ? e.message : String(e)}`;
      status.classList.add('error');
    }
    throw e;
  }
}
