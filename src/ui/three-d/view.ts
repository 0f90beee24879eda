/**
 * The 3D mode: a mesh inside a parallelepiped lattice, deformed through the page's evaluator (deformation.ts), drawn
 * with the page's renderer choice (frame.ts), moved by pointer and keyboard (input.ts) and set up in the side panel
 * (panel.ts). This module composes them, owns the section's state (the model, the lattice's shape, the wireframe),
 * its URL state, exports and automation surface.
 */
import { exportFileName, exportFormat, exportMesh, latticeFileFormat, MAX_INPUT_BYTES, serializeScene, type ExportFormatId, type Mesh, type MeshFormat } from '../../core';
import { download, errorText, h } from '../dom';
import type { MountedSection, SectionHost } from '../sections/section';
import { triadAxes } from './axis-triad';
import { viewMatrix } from './camera';
import { Deformation } from './deformation';
import { ThreeDFrame } from './frame';
import { ThreeDInput } from './input';
import { builtinMesh, isBuiltinModel, readModelFile, type BuiltinModel } from './models';
import { ThreeDPanel } from './panel';
import { DEFAULT_SHAPE, fitLattice, Scene3D, type LatticeShape } from './scene3d';
import { decodeState, encodeState } from './state';
import { defaultDirectOptions, manipOptionsOf, type DirectSolveOptions } from '../state/direct-options';
import './three-d.css';

const VIEW_LABEL =
  '3D view: drag to orbit, right-drag to pan, wheel to zoom; drag a control point to move it (hold X, Y or Z for an axis); arrow keys nudge the selection, Page Up/Down along z; 0 or Home resets the view; Tab reaches each control point';
const HINT = 'drag: orbit · right/shift-drag: pan · wheel: zoom · 0/Home: reset view · X/Y/Z held: axis drag · Tab: points · arrows, PgUp/PgDn: nudge';

/** The section's state: what the URL carries, and what it cannot (a file's name). */
interface ThreeDState {
  model: BuiltinModel | 'file';
  fileName: string;
  wireframe: boolean;
  shape: LatticeShape;
  /** Why the scene is not what the link asked for (shown in the panel), or ''. */
  note: string;
  /** The morph's t: the view draws the displacements scaled by t (1: deformed; the lattice does not change). */
  morph: number;
  /** The Direct tool's solve options (energy, mirror, continuity, lock). */
  direct: DirectSolveOptions;
}

/** The scene of the link's state, or the default one (with a note saying why). */
function restore(saved: string | null): { scene: Scene3D; state: ThreeDState } {
  const state: ThreeDState = { model: 'sphere', fileName: '', wireframe: false, shape: { ...DEFAULT_SHAPE, size: [...DEFAULT_SHAPE.size] }, note: '', morph: 1, direct: defaultDirectOptions() };
  if (saved) {
    try {
      const st = decodeState(saved);
      const id = st.model === 'file' ? 'sphere' : st.model;
      if (st.model === 'file')
        state.note = 'This link was made with a model file of its own, which a link cannot carry: the sphere stands in; load the file again (the lattice is refitted).';
      state.model = id;
      state.wireframe = st.wireframe;
      state.direct = st.direct ?? defaultDirectOptions();
      const l = st.lattice;
      state.shape = { size: [...l.size] as [number, number, number], basis: l.basis, knots: l.knotKind === 'uniform' ? 'uniform' : 'clamped', degree: Math.max(...l.degree) };
      return { scene: new Scene3D(builtinMesh(id), l), state };
    } catch (e) {
      state.note = `The link's 3D state could not be read (${errorText(e)}); the default scene is shown.`;
    }
  }
  const mesh = builtinMesh('sphere');
  return { scene: new Scene3D(mesh, fitLattice(mesh, state.shape)), state };
}

export function mountThreeD(host: SectionHost): MountedSection {
  const { scene, state } = restore(host.readState());
  let warnings = scene.warnings();
  let mappingNote = '';

  const indexText = (i: number) => {
    const [, m, n] = scene.lattice.size;
    return `${Math.floor(i / (m * n))},${Math.floor(i / n) % m},${i % n}`;
  };
  const writeState = () => host.writeState(encodeState({ model: state.model, wireframe: state.wireframe, lattice: scene.lattice, direct: state.direct }));
  /** The lattice changed (a move in progress: `final` false; a finished edit: true). */
  const changed = (final: boolean) => {
    // An edit shows the lattice as it is: the morph ends at the deformed mesh (drags act on t = 1).
    if (state.morph !== 1) setMorph(1);
    deformation.request();
    panel.syncSelection(scene, indexText);
    if (final) {
      warnings = scene.warnings();
      panel.syncWarnings(warnings);
      writeState();
    }
    frame.request();
  };
  const setMorph = (t: number) => {
    if (!(t >= 0 && t <= 1)) throw new RangeError(`morph t must be a number from 0 to 1, got ${t}`);
    state.morph = t;
    frame.upload(false);
    frame.request();
    panel.syncMorph();
  };
  const setMesh = (mesh: Mesh, id: BuiltinModel | 'file') => {
    scene.mesh = mesh;
    state.model = id;
    scene.replaceLattice(fitLattice(mesh, state.shape));
    deformation.meshChanged(mesh);
    frame.upload(true);
    frame.refit();
    panel.sync(state.model, state.shape, state.wireframe, state.note);
    changed(true);
  };
  /** Applies the panel's shape fields; returns the refusal (also shown in the panel) or null. */
  const applyShape = (): string | null => {
    try {
      const next = panel.shape(state.shape);
      scene.replaceLattice(fitLattice(scene.mesh, next));
      state.shape = next;
      panel.shapeRefused(null);
      panel.sync(state.model, state.shape, state.wireframe, state.note);
      changed(true);
      host.announce(`Lattice ${next.size.join('×')}, ${next.basis}`);
      return null;
    } catch (e) {
      panel.shapeRefused(errorText(e));
      return errorText(e);
    }
  };
  const edited = (edit: () => void): string | null => {
    if (scene.selected.length !== 1) return null;
    try {
      edit();
    } catch (e) {
      return errorText(e);
    }
    changed(true);
    return null;
  };
  const base = () => (state.model === 'file' ? state.fileName.replace(/\.[^.]*$/, '') || 'model' : state.model);
  /** The file of a 3D export: the deformed mesh in a mesh format, or the lattice as a scene. */
  const exportFile = (id: ExportFormatId): [string, string | Uint8Array, string] => {
    const f = exportFormat(id);
    if (f.kind === 'scene') return [exportFileName(`${base()}-lattice`, id), serializeScene(scene.lattice, `3D lattice for ${base()}`), f.mime];
    const mesh = { positions: deformation.positions, indices: scene.mesh.indices };
    const stem = `${base()}-deformed${id === 'stl-ascii' ? '-ascii' : ''}`;
    return [exportFileName(stem, id), exportMesh(mesh, id as MeshFormat), f.mime];
  };

  const panel = new ThreeDPanel({
    model: (id) => {
      if (!isBuiltinModel(id)) return;
      state.note = '';
      panel.fileError.textContent = '';
      setMesh(builtinMesh(id), id);
      host.announce(`Model: ${id}`);
    },
    file: (f) => void openFile(f),
    shape: applyShape,
    wireframe: (on) => {
      state.wireframe = on;
      writeState();
      frame.request();
    },
    directOptions: (patch) => {
      Object.assign(state.direct, patch);
      scene.directOptions = manipOptionsOf(state.direct);
      panel.syncDirect(state.direct);
      writeState();
    },
    coordinate: (c, v) => edited(() => scene.setCoordinate(scene.selected[0], c, v)),
    weight: (v) => edited(() => scene.setWeight(scene.selected[0], v)),
    leaveEntry: () => {
      const a = scene.selected[0];
      panel.coordRefused(null);
      panel.syncSelection(scene, indexText);
      if (a !== undefined) frame.overlay.focus(a);
    },
    undo: () => scene.undo() && changed(true),
    redo: () => scene.redo() && changed(true),
    reset: () => {
      scene.resetDisplacements();
      changed(true);
    },
    download: (id) => download(...exportFile(id)),
    latticeFile: (id) => {
      const f = latticeFileFormat(id);
      try {
        download(`${base()}-lattice${f.extensions[0]}`, f.write(scene.lattice, { deformed: true, name: base() }), 'text/plain');
        panel.fileError.textContent = '';
      } catch (e) {
        panel.fileError.textContent = `The lattice was not saved as ${f.label}: ${errorText(e)}.`;
        host.announce(panel.fileError.textContent);
      }
    },
    png: { picture: (scale) => frame.picturePng(scale), stem: () => `${base()}-view` },
    morph: { get: () => state.morph, set: setMorph },
    resetView: () => {
      frame.resetView();
      host.announce('view reset');
    },
  });
  const deformation = new Deformation(scene, {
    evaluator: () => host.evaluator(),
    deformed: (newMesh) => {
      mappingNote = '';
      frame.upload(newMesh);
      frame.request();
    },
    finished: () => frame.request(),
    failed: (message) => (mappingNote = message),
  });
  const frame = new ThreeDFrame(scene, deformation, {
    evaluator: () => host.evaluator(),
    presentation: () => host.presentation(),
    wireframe: () => state.wireframe,
    morph: () => state.morph,
    evaluatorChanged: () => deformation.request(),
    drawn: (render) => {
      const m = deformation.backend === 'pending' ? 'deforming…' : `mesh deformed on ${deformation.backend === 'webgpu' ? 'the GPU (WebGPU point mapping)' : 'the CPU'}`;
      const r = render.active === 'webgpu' ? 'WebGPU render' : `Canvas2D fallback render${render.reason ? ` (${render.reason})` : ''}`;
      const counts = `${scene.mesh.positions.length / 3} vertices, ${scene.mesh.indices.length / 3} triangles`;
      panel.setStatus(scene.directError ? `Direct drag refused: ${scene.directError}` : mappingNote || `${counts} · ${m} · ${r}${host.evaluator() ? '' : ' · detecting the backend'}`);
      container.dataset.renderer = render.active;
      container.dataset.meshBackend = deformation.backend;
      container.classList.toggle('presentation', host.presentation());
    },
  }, VIEW_LABEL);
  frame.view.append(h('div', { class: 'ffd3d-hint' }, HINT));
  const input = new ThreeDInput(scene, frame, deformation, {
    announce: (t) => host.announce(t),
    presentation: () => host.presentation(),
    pointsTool: () => panel.pointsTool,
    changed,
    selectionChanged: () => panel.syncSelection(scene, indexText),
    openEntry: () => panel.focusEntry(),
    indexText,
  });
  const container = h('div', { class: 'ffd3d' }, frame.view, panel.root);
  container.dataset.testid = 'section-3d';
  host.root.append(container);
  const stopFollowing = host.onPresentationChange(() => frame.request());

  async function openFile(f: File): Promise<void> {
    try {
      if (f.size > MAX_INPUT_BYTES) throw new Error(`${f.name}: ${(f.size / 2 ** 20).toFixed(1)} MiB is more than the ${MAX_INPUT_BYTES / 2 ** 20} MiB this page reads`);
      const mesh = readModelFile(f.name, new Uint8Array(await f.arrayBuffer()));
      state.fileName = f.name;
      panel.fileError.textContent = '';
      state.note = '';
      setMesh(mesh, 'file');
      host.announce(`Loaded ${f.name}: ${mesh.positions.length / 3} vertices`);
    } catch (e) {
      panel.fileError.textContent = errorText(e);
      host.announce(errorText(e));
    }
  }

  panel.sync(state.model, state.shape, state.wireframe, state.note);
  panel.syncSelection(scene, indexText);
  panel.syncWarnings(warnings);
  scene.directOptions = manipOptionsOf(state.direct);
  panel.syncDirect(state.direct);
  deformation.request();
  frame.request();

  return {
    unmount() {
      stopFollowing();
      panel.destroy();
      deformation.stop();
      input.destroy();
      frame.destroy();
      container.remove();
    },
    automation() {
      const b = warnings.bound;
      return {
        model: state.model === 'file' ? `file:${state.fileName}` : state.model,
        vertices: scene.mesh.positions.length / 3,
        triangles: scene.mesh.indices.length / 3,
        bounds: Array.from(deformation.bounds),
        size: [...scene.lattice.size],
        basis: scene.lattice.basis,
        degree: [...scene.lattice.degree],
        selected: [...scene.selected],
        backend: deformation.backend,
        renderer: frame.renderer.kind,
        bound: { applicable: b.applicable, bound: b.bound, max: b.max, holds: b.holds },
        detJ: { ...warnings.detJ },
        /** The Direct guard's report of the last drag step: the fraction applied and the test that proved it. */
        fold: warnings.fold && { fraction: warnings.fold.fraction, status: warnings.fold.status, test: warnings.fold.test },
        /** The deformed vertices (flat xyz). */
        positions: () => Array.from(deformation.positions),
        /** The vertices as drawn now (the morph applied). */
        shownPositions: () => Array.from(frame.shownPositions()),
        morph: () => state.morph,
        setMorph,
        undeformed: () => Array.from(scene.mesh.positions),
        scene: () => serializeScene(scene.lattice),
        /** The orbit camera now (target, distance, yaw, pitch, fovY). */
        camera: () => ({ ...frame.camera, target: [...frame.camera.target] }),
        /** Screen directions (dx, dy, y down) of the axis indicator's x, y and z, as drawn. */
        triad: () => triadAxes(viewMatrix(frame.camera)),
        /** Page (client) coordinates of control point i's handle. */
        handle: (i: number) => {
          const r = frame.view.getBoundingClientRect();
          return [r.left + frame.screen[2 * i], r.top + frame.screen[2 * i + 1]];
        },
        /** Resolves when the mesh matches the lattice, the renderer is settled and a frame has been drawn. */
        settled: () => frame.whenSettled(),
        state: () => encodeState({ model: state.model, wireframe: state.wireframe, lattice: scene.lattice, direct: state.direct }),
      };
    },
  };
}
