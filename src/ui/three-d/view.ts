/**
 * The 3D mode: a mesh inside a parallelepiped lattice, deformed through the page's evaluator (deformation.ts), drawn
 * with the page's renderer choice (frame.ts), moved by pointer and keyboard (input.ts) and set up in the side panel
 * (panel.ts). This module composes them, owns the section's state (the model, the lattice's shape, the wireframe),
 * its URL state, exports and automation surface.
 */
import { reasonText } from '../renderer-choice';
import { exportFileName, exportFormat, exportMesh, latticeFileFormat, MAX_INPUT_BYTES, serializeScene, type ExportFormatId, type Mesh, type MeshFormat } from '../../core';
import { t, type MessageKey } from '../../i18n';
import { download, errorText, h } from '../dom';
import type { MountedSection, SectionHost } from '../sections/section';
import { triadAxes } from './axis-triad';
import { viewMatrix } from './camera';
import { Deformation } from './deformation';
import { ThreeDFrame } from './frame';
import { ThreeDInput } from './input';
import { builtinMesh, isBuiltinModel, readModelFile, spokenModelName, tooBigText, type BuiltinModel } from './models';
import { latticeFileName } from '../../i18n/lattice-file-names';
import { ThreeDPanel } from './panel';
import { DEFAULT_SHAPE, fitLattice, Scene3D, type LatticeShape } from './scene3d';
import { decodeState, encodeState } from './state';
import { defaultDirectOptions, manipOptionsOf, type DirectSolveOptions } from '../state/direct-options';
import './three-d.css';

/** The basis's name in an announcement (the shape's basis id in English, its name in other languages). */
const SPOKEN_BASIS: Record<LatticeShape['basis'], MessageKey> = {
  bspline: 'three.basis.spoken.bspline',
  bernstein: 'three.basis.spoken.bernstein',
  nurbs: 'three.basis.spoken.nurbs',
};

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
        state.note = t('three.note.file');
      state.model = id;
      state.wireframe = st.wireframe;
      state.direct = st.direct ?? defaultDirectOptions();
      const l = st.lattice;
      state.shape = { size: [...l.size] as [number, number, number], basis: l.basis, knots: l.knotKind === 'uniform' ? 'uniform' : 'clamped', degree: Math.max(...l.degree) };
      return { scene: new Scene3D(builtinMesh(id), l), state };
    } catch (e) {
      state.note = t('three.note.unreadable', { reason: errorText(e) });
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
    return t('three.index', { i: Math.floor(i / (m * n)), j: Math.floor(i / n) % m, k: i % n });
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
  const setMorph = (morph: number) => {
    if (!(morph >= 0 && morph <= 1)) throw new RangeError(t('three.morph.range', { t: morph }));
    state.morph = morph;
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
      host.announce(t('three.announce.lattice', { size: next.size.join('×'), basis: t(SPOKEN_BASIS[next.basis]) }));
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
    if (f.kind === 'scene') return [exportFileName(`${base()}-lattice`, id), serializeScene(scene.lattice, t('three.export.sceneName', { model: base() })), f.mime];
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
      host.announce(t('three.announce.model', { name: spokenModelName(id) }));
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
        panel.fileError.textContent = t('three.latticeFile.failed', { format: latticeFileName(f.id), reason: errorText(e) });
        host.announce(panel.fileError.textContent);
      }
    },
    png: { picture: (scale) => frame.picturePng(scale), stem: () => `${base()}-view` },
    morph: { get: () => state.morph, set: setMorph },
    resetView: () => {
      frame.resetView();
      host.announce(t('three.announce.viewReset'));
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
      const m = t(deformation.backend === 'pending' ? 'three.status.deforming' : deformation.backend === 'webgpu' ? 'three.status.gpu' : 'three.status.cpu');
      const r = render.active === 'webgpu' ? t('three.status.webgpu') : render.reason ? t('three.status.canvasWhy', { reason: reasonText(render.reason) }) : t('three.status.canvas');
      const counts = `${t('three.status.vertices', { count: scene.mesh.positions.length / 3 })}, ${t('three.status.triangles', { count: scene.mesh.indices.length / 3 })}`;
      const parts = [counts, m, r];
      if (!host.evaluator()) parts.push(t('three.status.detecting'));
      panel.setStatus(scene.directError ? t('three.status.directRefused', { reason: scene.directError }) : mappingNote || parts.join(' · '));
      container.dataset.renderer = render.active;
      container.dataset.meshBackend = deformation.backend;
      container.classList.toggle('presentation', host.presentation());
    },
  }, t('three.view.label'));
  frame.view.append(h('div', { class: 'ffd3d-hint' }, t('three.view.hint')));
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
      if (f.size > MAX_INPUT_BYTES) throw new Error(tooBigText(f.name, f.size));
      const mesh = readModelFile(f.name, new Uint8Array(await f.arrayBuffer()));
      state.fileName = f.name;
      panel.fileError.textContent = '';
      state.note = '';
      setMesh(mesh, 'file');
      host.announce(t('three.announce.loaded', { name: f.name, count: mesh.positions.length / 3 }));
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
