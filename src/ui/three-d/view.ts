/**
 * The 3D mode (issue 8): a mesh inside a parallelepiped lattice, deformed through the page's evaluator (WebGPU
 * point mapping when active), drawn by WebGPU with depth and lighting or by the Canvas2D fallback, with the
 * lattice in an SVG overlay, an orbit camera, 3D dragging (view plane, or an axis with X/Y/Z held), direct
 * manipulation on the surface, warnings, exports and URL state.
 */
import {
  controlMultiIndex,
  mapPoints as mapPointsCpu,
  meshBounds,
  serializeAsciiStl,
  serializeBinaryStl,
  serializeObj,
  serializeScene,
  vertexNormals,
  type BasisKind,
  type Mesh,
} from '../../core';
import { controlPointLabel3d } from '../overlay/labels';
import { readNumberText, steppedValue } from '../panels/number-text';
import type { SectionHost, MountedSection } from '../sections/section';
import { eye, fitCamera, orbit, pan, projectPoints, screenRay, viewDirection, viewProjection, zoom, type OrbitCamera, type Ray, type Viewport } from './camera';
import { dragDelta, type Axis } from './drag';
import { builtinMesh, BUILTIN_MODELS, isBuiltinModel, readModelFile, type BuiltinModel } from './models';
import { LatticeOverlay } from './overlay';
import { pickMesh, pickScreenPoint, pointOnTriangle } from './pick';
import { CanvasMeshRenderer } from './render-canvas';
import { GpuMeshRenderer } from './render-gpu';
import { DEFAULT_SHAPE, fitLattice, Scene3D, type LatticeShape, type Warnings } from './scene3d';
import { decodeState, encodeState } from './state';
import './three-d.css';

type Renderer = GpuMeshRenderer | CanvasMeshRenderer;
type Drag =
  | { kind: 'orbit' | 'pan'; x: number; y: number; cam: OrbitCamera }
  | { kind: 'points'; ray: Ray; anchor: number[] }
  | { kind: 'direct'; ray: Ray; anchor: number[]; at: [number, number, number] };

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

function download(name: string, data: string | Uint8Array, type: string): void {
  const blob = new Blob([data as BlobPart], { type });
  const a = el('a', { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}

const fmt = (x: number) => (Math.abs(x) < 5e-13 ? '0' : String(Number(x.toPrecision(6))));
/** The 3D lattice's size per axis and degree (checked in applyShape; the arrow keys step within them). */
const SIZE_RULE = { min: 2, max: 12 } as const;
const DEGREE_RULE = { min: 1, max: 5 } as const;
/** The number typed into a field, or a RangeError naming the field, the rule and the text. */
function typed(field: string, input: HTMLInputElement): number {
  const r = readNumberText(field, input.value);
  if (!r.ok) throw new RangeError(r.message);
  return r.value;
}

export function mountThreeD(host: SectionHost): MountedSection {
  const root = host.root;
  let model: BuiltinModel | 'file' = 'sphere';
  let fileName = '';
  let wireframe = false;
  let shape: LatticeShape = { ...DEFAULT_SHAPE, size: [...DEFAULT_SHAPE.size] };
  let note = '';

  let scene: Scene3D;
  const saved = host.readState();
  let restored = false;
  if (saved) {
    try {
      const st = decodeState(saved);
      const mesh = builtinMesh(st.model === 'file' ? 'sphere' : st.model);
      model = st.model === 'file' ? 'sphere' : st.model;
      if (st.model === 'file') note = 'This link was made with a model file of its own, which a link cannot carry: the sphere stands in; load the file again (the lattice is refitted).';
      wireframe = st.wireframe;
      scene = new Scene3D(mesh, st.lattice);
      shape = { size: [...st.lattice.size] as [number, number, number], basis: st.lattice.basis, knots: st.lattice.knotKind === 'uniform' ? 'uniform' : 'clamped', degree: Math.max(...st.lattice.degree) };
      restored = true;
    } catch (e) {
      note = `The link's 3D state could not be read (${(e as Error).message}); the default scene is shown.`;
    }
  }
  if (!restored) {
    const mesh = builtinMesh('sphere');
    scene = new Scene3D(mesh, fitLattice(mesh, shape));
  }
  let camera: OrbitCamera = fitCamera(meshBounds(scene!.controlPoints()));

  // ---- DOM ----
  const view = el('div', { class: 'ffd3d-view', 'data-testid': '3d-view', tabindex: '0', 'aria-label': '3D view: drag to orbit, right-drag to pan, wheel to zoom; drag a control point to move it (hold X, Y or Z for an axis); arrow keys nudge the selection, Page Up/Down along z; Tab reaches each control point' });
  let canvas = el('canvas', { 'data-testid': '3d-canvas' });
  view.append(canvas);
  const overlay = new LatticeOverlay(view);
  const hint = el('div', { class: 'ffd3d-hint' }, 'drag: orbit · right/shift-drag: pan · wheel: zoom · X/Y/Z held: axis drag · Tab: points · arrows, PgUp/PgDn: nudge');
  view.append(hint);

  const modelSelect = el('select', { 'data-testid': '3d-model', 'aria-label': 'Model' });
  for (const m of BUILTIN_MODELS) modelSelect.append(el('option', { value: m.id }, m.label));
  modelSelect.append(el('option', { value: 'file', disabled: '' }, 'Your file'));
  const fileInput = el('input', { type: 'file', accept: '.obj,.stl', 'data-testid': '3d-file', 'aria-label': 'Load an OBJ or STL file' });
  const fileError = el('p', { class: 'ffd3d-error', 'data-testid': '3d-file-error', role: 'alert' });
  const noteEl = el('p', { class: 'ffd3d-error', 'data-testid': '3d-note' });

  // Text inputs read by readNumberText (as the editor's fields): type="number" would hide refused text from the message.
  const numberInput = (attrs: Record<string, string>) => el('input', { type: 'text', inputmode: 'decimal', spellcheck: 'false', autocomplete: 'off', ...attrs });
  const sizeInputs = [0, 1, 2].map((a) => numberInput({ 'data-testid': `3d-size-${'uvw'[a]}`, 'aria-label': `Control points along ${'uvw'[a]}` }));
  const basisSelect = el('select', { 'data-testid': '3d-basis', 'aria-label': 'Basis' });
  for (const b of ['bspline', 'bernstein', 'nurbs']) basisSelect.append(el('option', { value: b }, b === 'bspline' ? 'B-spline' : b === 'bernstein' ? 'Bernstein (Sederberg–Parry)' : 'NURBS'));
  const knotSelect = el('select', { 'data-testid': '3d-knots', 'aria-label': 'Knots' });
  knotSelect.append(el('option', { value: 'clamped' }, 'clamped'), el('option', { value: 'uniform' }, 'uniform (3D bound applies at degree 3)'));
  const degreeInput = numberInput({ 'data-testid': '3d-degree', 'aria-label': 'Degree' });
  const shapeError = el('p', { class: 'ffd3d-error', 'data-testid': '3d-shape-error' });

  const toolPoints = el('input', { type: 'radio', name: 'ffd3d-tool', value: 'points', checked: '', 'data-testid': '3d-tool-points' });
  const toolDirect = el('input', { type: 'radio', name: 'ffd3d-tool', value: 'direct', 'data-testid': '3d-tool-direct' });
  const wireBox = el('input', { type: 'checkbox', 'data-testid': '3d-wireframe' });

  const selLabel = el('div', { 'data-testid': '3d-selection' });
  const coordInputs = [0, 1, 2].map((c) => numberInput({ inputmode: 'text', 'data-testid': `3d-coord-${'xyz'[c]}`, 'aria-label': `Selected point ${'xyz'[c]}` }));
  const weightInput = numberInput({ 'data-testid': '3d-weight', 'aria-label': 'Weight of the selected point' });
  const weightRow = el('div', { class: 'ffd3d-row' }, el('label', {}, 'weight ', weightInput));
  const coordError = el('p', { class: 'ffd3d-error', 'data-testid': '3d-coord-error' });
  const undoBtn = el('button', { type: 'button', 'data-testid': '3d-undo' }, 'Undo');
  const redoBtn = el('button', { type: 'button', 'data-testid': '3d-redo' }, 'Redo');
  const resetBtn = el('button', { type: 'button', 'data-testid': '3d-reset' }, 'Reset lattice');

  const warnBound = el('p', { class: 'ffd3d-warn', 'data-testid': '3d-bound' });
  const warnDet = el('p', { class: 'ffd3d-warn', 'data-testid': '3d-detj' });
  const exportObj = el('button', { type: 'button', 'data-testid': '3d-export-obj' }, 'OBJ');
  const exportStl = el('button', { type: 'button', 'data-testid': '3d-export-stl' }, 'STL (binary)');
  const exportStlA = el('button', { type: 'button', 'data-testid': '3d-export-stl-ascii' }, 'STL (ASCII)');
  const exportScene = el('button', { type: 'button', 'data-testid': '3d-export-scene' }, 'Lattice (scene JSON)');
  const status = el('p', { class: 'ffd3d-status', 'data-testid': '3d-status' });

  const panel = el('aside', { class: 'ffd3d-panel' },
    el('fieldset', {}, el('legend', {}, 'Model'), el('div', { class: 'ffd3d-row' }, modelSelect), el('div', { class: 'ffd3d-row' }, fileInput), fileError, noteEl),
    el('fieldset', {}, el('legend', {}, 'Lattice'),
      el('div', { class: 'ffd3d-row' }, ...sizeInputs.map((i, a) => el('label', {}, 'uvw'[a], i))),
      el('div', { class: 'ffd3d-row' }, el('label', {}, 'basis ', basisSelect)),
      el('div', { class: 'ffd3d-row' }, el('label', {}, 'knots ', knotSelect)),
      el('div', { class: 'ffd3d-row' }, el('label', {}, 'degree ', degreeInput)), shapeError),
    el('fieldset', {}, el('legend', {}, 'Tool'),
      el('div', { class: 'ffd3d-row' }, el('label', {}, toolPoints, 'Control points'), el('label', {}, toolDirect, 'Direct (grab the surface)')),
      el('div', { class: 'ffd3d-row' }, el('label', {}, wireBox, 'Wireframe'))),
    el('fieldset', {}, el('legend', {}, 'Selection'), selLabel,
      el('div', { class: 'ffd3d-row' }, ...coordInputs.map((i, c) => el('label', {}, 'xyz'[c], i))), weightRow, coordError,
      el('div', { class: 'ffd3d-row' }, undoBtn, redoBtn, resetBtn)),
    el('fieldset', {}, el('legend', {}, 'Injectivity'), warnBound, warnDet),
    el('fieldset', {}, el('legend', {}, 'Export'), el('div', { class: 'ffd3d-row' }, exportObj, exportStl, exportStlA, exportScene)),
    status,
  );
  const container = el('div', { class: 'ffd3d', 'data-testid': 'section-3d' }, view, panel);
  root.append(container);

  // ---- state ----
  let renderer: Renderer = new CanvasMeshRenderer(canvas);
  let gpuRenderFailed: string | null = null;
  let rendererGeneration = -1;
  let deformed: Float64Array = scene!.mesh.positions.slice();
  let normals: Float32Array = vertexNormals(scene!.mesh);
  let bounds = meshBounds(deformed);
  let meshBackend: 'webgpu' | 'cpu' | 'pending' = 'pending';
  let warnings: Warnings = scene!.warnings();
  let drag: Drag | null = null;
  let axisHeld: Axis | null = null;
  let frameId = 0;
  let deformRunning = false;
  let deformDirty = true;
  let topologyChanged = true;
  let destroyed = false;
  const idleWaiters: (() => void)[] = [];

  function frameBounds(): Float64Array {
    return meshBounds(scene.controlPoints());
  }
  function viewport(): Viewport {
    const r = view.getBoundingClientRect();
    return { width: Math.max(1, r.width), height: Math.max(1, r.height) };
  }

  function syncPanel(): void {
    modelSelect.value = model;
    sizeInputs.forEach((i, a) => (i.value = String(shape.size[a])));
    basisSelect.value = shape.basis;
    degreeInput.value = String(shape.degree);
    degreeInput.disabled = shape.basis === 'bernstein';
    knotSelect.value = shape.knots;
    knotSelect.disabled = shape.basis === 'bernstein';
    wireBox.checked = wireframe;
    noteEl.textContent = note;
    syncSelection();
  }

  function syncSelection(): void {
    const s = scene.selected;
    undoBtn.disabled = !scene.canUndo;
    redoBtn.disabled = !scene.canRedo;
    if (s.length === 0) selLabel.textContent = 'No point selected (click a handle; shift-click adds)';
    else if (s.length === 1) selLabel.textContent = `Point [${scene.lattice.size.length === 3 ? idxText(s[0]) : s[0]}]`;
    else selLabel.textContent = `${s.length} points selected (moved together)`;
    const one = s.length === 1;
    coordInputs.forEach((inp, c) => {
      inp.disabled = !one;
      if (document.activeElement !== inp) inp.value = one ? fmt(scene.controlPoint(s[0])[c]) : '';
    });
    weightRow.style.display = scene.lattice.weights ? '' : 'none';
    weightInput.disabled = !one;
    if (document.activeElement !== weightInput) weightInput.value = one && scene.lattice.weights ? fmt(scene.lattice.weights[s[0]]) : '';
  }
  const idxText = (i: number) => {
    const [, m, n] = scene.lattice.size;
    return `${Math.floor(i / (m * n))},${Math.floor(i / n) % m},${i % n}`;
  };

  function syncWarnings(): void {
    const b = warnings.bound;
    if (!b.applicable) {
      warnBound.textContent = `Displacement bound: not applicable — ${b.reason}. Largest |ΔP|∞ = ${fmt(b.max)} spacing.`;
      warnBound.className = 'ffd3d-warn';
    } else {
      warnBound.textContent = b.holds
        ? `Largest |ΔP|∞ = ${fmt(b.max)} < ${fmt(b.bound!)} of the spacing (Choi–Lee): one-to-one.`
        : `Warning: largest |ΔP|∞ = ${fmt(b.max)} ≥ ${fmt(b.bound!)} of the spacing (Choi–Lee bound): injectivity is not guaranteed.`;
      warnBound.className = `ffd3d-warn ${b.holds ? 'ok' : 'bad'}`;
    }
    const d = warnings.detJ;
    warnDet.textContent = d.folded > 0
      ? `Warning: det J ≤ 0 at ${d.folded} of ${d.samples} samples of the lattice volume (min ${fmt(d.min)}): the model folds.`
      : `det J on the lattice volume: min ${fmt(d.min)}, max ${fmt(d.max)} (${d.samples} samples), no fold.`;
    warnDet.className = `ffd3d-warn ${d.folded > 0 ? 'bad' : 'ok'}`;
  }

  function syncStatus(): void {
    const ev = host.evaluator();
    const rend = renderer.kind === 'webgpu' ? 'WebGPU render' : `Canvas2D fallback render${gpuRenderFailed ? ` (${gpuRenderFailed})` : ''}`;
    const m = meshBackend === 'pending' ? 'deforming…' : `mesh deformed on ${meshBackend === 'webgpu' ? 'the GPU (WebGPU point mapping)' : 'the CPU'}`;
    status.textContent = `${scene.mesh.positions.length / 3} vertices, ${scene.mesh.indices.length / 3} triangles · ${m} · ${rend}${ev ? '' : ' · detecting the backend'}`;
    container.dataset.renderer = renderer.kind;
    container.dataset.meshBackend = meshBackend;
  }

  function writeState(): void {
    host.writeState(encodeState({ model: model === 'file' ? 'file' : model, wireframe, lattice: scene.lattice }));
  }

  // ---- renderer ----
  function ensureRenderer(): void {
    const ev = host.evaluator();
    const gpu = ev?.gpu;
    if (gpu && gpu.usable && !gpuRenderFailed && (renderer.kind !== 'webgpu' || rendererGeneration !== gpu.generation)) {
      try {
        const c = el('canvas', { 'data-testid': '3d-canvas' });
        const r = new GpuMeshRenderer(gpu.gpu, c, (reason) => { gpuRenderFailed = reason; requestFrame(); });
        renderer.destroy();
        canvas.replaceWith(c);
        canvas = c;
        renderer = r;
        rendererGeneration = gpu.generation;
        topologyChanged = true;
        renderer.setMesh(deformed, normals, scene.mesh.indices);
        topologyChanged = false;
      } catch (e) {
        gpuRenderFailed = (e as Error).message;
      }
    } else if (renderer.kind === 'webgpu' && (!gpu || !gpu.usable || gpuRenderFailed !== null)) {
      renderer.destroy();
      const c = el('canvas', { 'data-testid': '3d-canvas' });
      canvas.replaceWith(c);
      canvas = c;
      renderer = new CanvasMeshRenderer(c);
      renderer.setMesh(deformed, normals, scene.mesh.indices);
    }
  }

  function requestFrame(): void {
    if (!frameId && !destroyed) frameId = requestAnimationFrame(drawFrame);
  }

  function drawFrame(): void {
    frameId = 0;
    const ev = host.evaluator();
    if (ev !== lastEvaluator) {
      lastEvaluator = ev;
      requestDeform();
    }
    ensureRenderer();
    const vp = viewport();
    const dpr = window.devicePixelRatio || 1;
    const vpm = viewProjection(camera, vp);
    try {
      renderer.draw(vpm as Float32Array, eye(camera), wireframe, vp.width * dpr, vp.height * dpr, dpr);
    } catch (e) {
      if (renderer.kind === 'webgpu') {
        gpuRenderFailed = (e as Error).message;
        requestFrame();
      }
    }
    const cps = scene.controlPoints();
    const screen = new Float64Array((cps.length / 3) * 2);
    const depth = new Float64Array(cps.length / 3);
    projectPoints(vpm, vp, cps, screen, depth);
    lastScreen = screen;
    lastDepth = depth;
    overlay.draw(scene.lattice, cps, screen, depth, scene.selected, host.presentation(), vp.width, vp.height);
    container.classList.toggle('presentation', host.presentation());
    syncStatus();
    if (!deformRunning && !deformDirty) idleWaiters.splice(0).forEach((f) => f());
  }
  let lastEvaluator = host.evaluator();
  let lastScreen = new Float64Array(0);
  let lastDepth = new Float64Array(0);

  // ---- deformation ----
  function requestDeform(): void {
    deformDirty = true;
    if (!deformRunning) {
      deformRunning = true;
      void runDeform();
    }
  }

  async function runDeform(): Promise<void> {
    while (deformDirty && !destroyed) {
      deformDirty = false;
      const lattice = scene.lattice;
      const mesh = scene.mesh;
      const ev = host.evaluator();
      let pts: Float64Array;
      let backend: 'webgpu' | 'cpu';
      try {
        if (ev) {
          const r = await ev.mapPoints(lattice, mesh.positions);
          backend = ev.backend;
          pts = Float64Array.from(r.points);
        } else {
          pts = mapPointsCpu(lattice, mesh.positions).points;
          backend = 'cpu';
        }
      } catch (e) {
        pts = mapPointsCpu(lattice, mesh.positions).points;
        backend = 'cpu';
        status.textContent = `GPU mapping failed (${(e as Error).message}); the CPU was used`;
      }
      if (destroyed) return;
      if (mesh !== scene.mesh) {
        deformDirty = true;
        continue;
      }
      deformed = pts;
      meshBackend = backend;
      normals = vertexNormals({ positions: deformed, indices: mesh.indices });
      bounds = meshBounds(deformed);
      if (topologyChanged) renderer.resetTopology();
      topologyChanged = false;
      renderer.setMesh(deformed, normals, mesh.indices);
      requestFrame();
    }
    deformRunning = false;
    requestFrame();
  }

  /** Something in the lattice changed (a move in progress: `final` false; a finished edit: true). */
  function changed(final: boolean): void {
    requestDeform();
    syncSelection();
    if (final) {
      warnings = scene.warnings();
      syncWarnings();
      writeState();
    }
  }

  function setMesh(mesh: Mesh, id: BuiltinModel | 'file', keepLattice = false): void {
    scene.mesh = mesh;
    model = id;
    if (!keepLattice) scene.replaceLattice(fitLattice(mesh, shape));
    deformed = mesh.positions.slice();
    normals = vertexNormals(mesh);
    topologyChanged = true;
    renderer.resetTopology();
    renderer.setMesh(deformed, normals, mesh.indices);
    camera = fitCamera(frameBounds(), camera.yaw, camera.pitch);
    syncPanel();
    changed(true);
  }

  function applyShape(): void {
    const basis = basisSelect.value as BasisKind;
    try {
      const size = sizeInputs.map((i, a) => typed(`size along ${'uvw'[a]}`, i)) as [number, number, number];
      const degree = basis === 'bernstein' ? shape.degree : typed('degree', degreeInput);
      for (let a = 0; a < 3; a++)
        if (!Number.isInteger(size[a]) || size[a] < SIZE_RULE.min || size[a] > SIZE_RULE.max) throw new RangeError(`size along ${'uvw'[a]} must be an integer from ${SIZE_RULE.min} to ${SIZE_RULE.max} (got ${sizeInputs[a].value})`);
      if (basis !== 'bernstein' && (!Number.isInteger(degree) || degree < DEGREE_RULE.min || degree > DEGREE_RULE.max)) throw new RangeError(`degree must be an integer from ${DEGREE_RULE.min} to ${DEGREE_RULE.max} (got ${degreeInput.value})`);
      const next: LatticeShape = { size, basis, knots: knotSelect.value === 'uniform' ? 'uniform' : 'clamped', degree: basis === 'bernstein' ? shape.degree : degree };
      const l = fitLattice(scene.mesh, next);
      shape = next;
      scene.replaceLattice(l);
      shapeError.textContent = '';
      syncPanel();
      changed(true);
      host.announce(`Lattice ${size.join('×')}, ${basis}`);
    } catch (e) {
      shapeError.textContent = (e as Error).message;
    }
  }

  // ---- events ----
  const local = (e: { clientX: number; clientY: number }) => {
    const r = view.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  };

  function onPointerDown(e: PointerEvent): void {
    view.focus({ preventScroll: true });
    const p = local(e);
    const vp = viewport();
    let hit = overlay.indexOf(e.target);
    if (hit < 0 && e.button === 0 && toolPoints.checked) hit = pickScreenPoint(lastScreen, lastDepth, p.x, p.y, host.presentation() ? 10 : 7);
    if (hit >= 0 && e.button === 0) {
      const additive = e.shiftKey || e.ctrlKey || e.metaKey;
      if (additive || !scene.selected.includes(hit)) scene.select(hit, additive);
      if (!scene.selected.includes(hit)) {
        syncSelection();
        requestFrame();
        return;
      }
      // The pressed point's handle takes the focus, so the keyboard goes on from it (arrows, Enter, Tab).
      overlay.focus(hit);
      scene.begin();
      drag = { kind: 'points', ray: screenRay(camera, vp, p.x, p.y), anchor: scene.controlPoint(hit) };
      host.announce(scene.selected.length > 1 ? `${scene.selected.length} points selected` : `Point ${idxText(hit)} selected`);
    } else if (e.button === 0 && toolDirect.checked && !e.shiftKey) {
      const ray = screenRay(camera, vp, p.x, p.y);
      const h = pickMesh(ray, deformed, scene.mesh.indices);
      const at = h ? scene.parametersOf(pointOnTriangle(scene.mesh.positions, scene.mesh.indices, h.triangle, h.b)) : null;
      if (h && at) {
        scene.begin();
        drag = { kind: 'direct', ray, anchor: h.point, at };
      } else drag = { kind: 'orbit', x: e.clientX, y: e.clientY, cam: camera };
    } else {
      drag = { kind: e.button === 0 && !e.shiftKey ? 'orbit' : 'pan', x: e.clientX, y: e.clientY, cam: camera };
    }
    view.setPointerCapture(e.pointerId);
    e.preventDefault();
    syncSelection();
    requestFrame();
  }

  let moved = false;
  function onPointerMove(e: PointerEvent): void {
    if (!drag) return;
    moved = true;
    const p = local(e);
    const vp = viewport();
    if (drag.kind === 'orbit') camera = orbit(drag.cam, e.clientX - drag.x, e.clientY - drag.y);
    else if (drag.kind === 'pan') camera = pan(drag.cam, vp, e.clientX - drag.x, e.clientY - drag.y);
    else if (drag.kind === 'points' || drag.kind === 'direct') {
      const d = dragDelta(drag.ray, screenRay(camera, vp, p.x, p.y), drag.anchor, viewDirection(camera), axisHeld);
      if (drag.kind === 'points') scene.moveSelectedFromStart(d);
      else scene.directFromStart(drag.at, d);
      changed(false);
    }
    requestFrame();
  }

  function onPointerUp(e: PointerEvent): void {
    if (!drag) return;
    if ((drag.kind === 'orbit') && !moved && !e.shiftKey) {
      scene.select(-1, false);
      syncSelection();
    }
    if (drag.kind === 'points' || drag.kind === 'direct') {
      scene.commit();
      changed(true);
    }
    drag = null;
    moved = false;
    if (view.hasPointerCapture(e.pointerId)) view.releasePointerCapture(e.pointerId);
    requestFrame();
  }

  function onWheel(e: WheelEvent): void {
    e.preventDefault();
    camera = zoom(camera, Math.exp(e.deltaY * 0.0015));
    requestFrame();
  }

  const axisOfKey = (k: string): Axis | null => (k === 'x' || k === 'X' ? 0 : k === 'y' || k === 'Y' ? 1 : k === 'z' || k === 'Z' ? 2 : null);
  function onKeyDown(e: KeyboardEvent): void {
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    const a = axisOfKey(e.key);
    if (a !== null && !e.ctrlKey && !e.metaKey) {
      axisHeld = a;
      return;
    }
    if ((e.ctrlKey || e.metaKey) && (e.key === 'z' || e.key === 'Z')) {
      e.preventDefault();
      if (e.shiftKey ? scene.redo() : scene.undo()) changed(true);
      return;
    }
    if ((e.ctrlKey || e.metaKey) && (e.key === 'y' || e.key === 'Y')) {
      e.preventDefault();
      if (scene.redo()) changed(true);
      return;
    }
    const onHandle = overlay.handleIndexOf(t);
    if (t !== view && onHandle < 0) return;
    if (onHandle >= 0 && e.key === 'Enter') {
      // Enter on a point opens its numeric entry (as in the 2D editor).
      e.preventDefault();
      if (coordInputs[0].disabled) host.announce(`${scene.selected.length} points selected: arrows move them together; select one to type its coordinates`);
      coordInputs[0].focus();
      coordInputs[0].select();
      return;
    }
    const step = nudgeStep() * (e.shiftKey ? 10 : 1);
    const d: Record<string, [number, number, number]> = {
      ArrowLeft: [-step, 0, 0], ArrowRight: [step, 0, 0], ArrowDown: [0, -step, 0], ArrowUp: [0, step, 0], PageDown: [0, 0, -step], PageUp: [0, 0, step],
    };
    if (d[e.key] && scene.selected.length) {
      e.preventDefault();
      scene.nudge(d[e.key]);
      changed(true);
      requestFrame();
      if (onHandle >= 0) host.announce(describe(onHandle));
    } else if (e.key === 'Escape') {
      scene.select(-1, false);
      syncSelection();
      requestFrame();
      if (onHandle >= 0) view.focus({ preventScroll: true });
    }
  }
  function onKeyUp(e: KeyboardEvent): void {
    if (axisOfKey(e.key) === axisHeld) axisHeld = null;
  }
  const onBlur = () => (axisHeld = null);
  /** The spoken name of control point a, as its handle's label. */
  const describe = (a: number): string => {
    const p = scene.controlPoint(a);
    return controlPointLabel3d(controlMultiIndex(scene.lattice, a), p[0], p[1], p[2]);
  };
  // A handle that takes the keyboard focus (Tab) selects its point, unless it is already part of the selection
  // (shift-clicked points stay selected together); the focus ring follows on the next frame.
  view.addEventListener('focusin', (e) => {
    const a = overlay.handleIndexOf(e.target);
    if (a >= 0 && !scene.selected.includes(a)) {
      scene.select(a, false);
      syncSelection();
    }
    requestFrame();
  });
  view.addEventListener('focusout', () => requestFrame());
  /** 1 % of the frame's largest axis. */
  function nudgeStep(): number {
    const a = scene.lattice.frame.axes;
    return 0.01 * Math.max(Math.hypot(a[0], a[1], a[2]), Math.hypot(a[3], a[4], a[5]), Math.hypot(a[6], a[7], a[8]));
  }

  view.addEventListener('pointerdown', onPointerDown);
  view.addEventListener('pointermove', onPointerMove);
  view.addEventListener('pointerup', onPointerUp);
  view.addEventListener('pointercancel', onPointerUp);
  view.addEventListener('wheel', onWheel, { passive: false });
  view.addEventListener('contextmenu', (e) => e.preventDefault());
  window.addEventListener('keydown', onKeyDown);
  window.addEventListener('keyup', onKeyUp);
  window.addEventListener('blur', onBlur);
  const resize = new ResizeObserver(() => requestFrame());
  resize.observe(view);

  modelSelect.addEventListener('change', () => {
    if (isBuiltinModel(modelSelect.value)) {
      note = '';
      fileError.textContent = '';
      setMesh(builtinMesh(modelSelect.value), modelSelect.value);
      host.announce(`Model: ${modelSelect.value}`);
    }
  });
  fileInput.addEventListener('change', async () => {
    const f = fileInput.files?.[0];
    if (!f) return;
    try {
      if (f.size > 64 * 1024 * 1024) throw new Error(`${f.name}: ${(f.size / 2 ** 20).toFixed(1)} MiB is more than the 64 MiB this page reads`);
      const mesh = readModelFile(f.name, new Uint8Array(await f.arrayBuffer()));
      fileName = f.name;
      fileError.textContent = '';
      note = '';
      setMesh(mesh, 'file');
      host.announce(`Loaded ${f.name}: ${mesh.positions.length / 3} vertices`);
    } catch (e) {
      fileError.textContent = (e as Error).message;
      host.announce((e as Error).message);
    }
    fileInput.value = '';
  });
  for (const i of [...sizeInputs, degreeInput]) {
    i.addEventListener('change', applyShape);
    // ArrowUp/ArrowDown step the whole numbers, as a number field's spinner would.
    i.addEventListener('keydown', (e) => {
      if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
      const v = steppedValue(i.value, 1, e.key === 'ArrowUp' ? 1 : -1, false, i === degreeInput ? DEGREE_RULE : SIZE_RULE);
      if (v === null) return;
      e.preventDefault();
      i.value = String(v);
      applyShape();
    });
  }
  basisSelect.addEventListener('change', applyShape);
  knotSelect.addEventListener('change', applyShape);
  wireBox.addEventListener('change', () => {
    wireframe = wireBox.checked;
    writeState();
    requestFrame();
  });
  coordInputs.forEach((inp, c) =>
    inp.addEventListener('change', () => {
      if (scene.selected.length !== 1) return;
      try {
        scene.setCoordinate(scene.selected[0], c, typed(`coordinate ${'xyz'[c]}`, inp));
        coordError.textContent = '';
        changed(true);
        requestFrame();
      } catch (e) {
        coordError.textContent = (e as Error).message;
      }
    }),
  );
  // Escape in the numeric entry gives the typed text up (the field shows the point again, so leaving it commits
  // nothing) and goes back to the selected point's handle.
  for (const inp of [...coordInputs, weightInput])
    inp.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape' || scene.selected.length === 0) return;
      e.preventDefault();
      const a = scene.selected[0];
      const c = coordInputs.indexOf(inp);
      inp.value = c >= 0 ? fmt(scene.controlPoint(a)[c]) : scene.lattice.weights ? fmt(scene.lattice.weights[a]) : '';
      coordError.textContent = '';
      overlay.focus(a);
    });
  weightInput.addEventListener('change', () => {
    if (scene.selected.length !== 1) return;
    try {
      scene.setWeight(scene.selected[0], typed('weight', weightInput));
      coordError.textContent = '';
      changed(true);
    } catch (e) {
      coordError.textContent = (e as Error).message;
    }
  });
  undoBtn.addEventListener('click', () => scene.undo() && (changed(true), requestFrame()));
  redoBtn.addEventListener('click', () => scene.redo() && (changed(true), requestFrame()));
  resetBtn.addEventListener('click', () => {
    scene.resetDisplacements();
    changed(true);
    requestFrame();
  });
  const base = () => (model === 'file' ? fileName.replace(/\.[^.]*$/, '') || 'model' : model);
  const deformedMesh = (): Mesh => ({ positions: deformed, indices: scene.mesh.indices });
  exportObj.addEventListener('click', () => download(`${base()}-deformed.obj`, serializeObj(deformedMesh()), 'model/obj'));
  exportStl.addEventListener('click', () => download(`${base()}-deformed.stl`, serializeBinaryStl(deformedMesh()), 'model/stl'));
  exportStlA.addEventListener('click', () => download(`${base()}-deformed-ascii.stl`, serializeAsciiStl(deformedMesh()), 'model/stl'));
  exportScene.addEventListener('click', () => download(`${base()}-lattice.json`, serializeScene(scene.lattice, `3D lattice for ${base()}`), 'application/json'));

  syncPanel();
  syncWarnings();
  requestDeform();
  requestFrame();

  return {
    unmount() {
      destroyed = true;
      if (frameId) cancelAnimationFrame(frameId);
      view.removeEventListener('pointerdown', onPointerDown);
      window.removeEventListener('keydown', onKeyDown);
      window.removeEventListener('keyup', onKeyUp);
      window.removeEventListener('blur', onBlur);
      resize.disconnect();
      renderer.destroy();
      overlay.destroy();
      container.remove();
    },
    automation() {
      const b = warnings.bound;
      return {
        model: model === 'file' ? `file:${fileName}` : model,
        vertices: scene.mesh.positions.length / 3,
        triangles: scene.mesh.indices.length / 3,
        bounds: Array.from(bounds),
        size: [...scene.lattice.size],
        basis: scene.lattice.basis,
        degree: [...scene.lattice.degree],
        selected: [...scene.selected],
        backend: meshBackend,
        renderer: renderer.kind,
        bound: { applicable: b.applicable, bound: b.bound, max: b.max, holds: b.holds },
        detJ: { ...warnings.detJ },
        /** The deformed vertices as drawn (flat xyz). */
        positions: () => Array.from(deformed),
        undeformed: () => Array.from(scene.mesh.positions),
        scene: () => serializeScene(scene.lattice),
        /** Page (client) coordinates of control point i's handle. */
        handle: (i: number) => {
          const r = view.getBoundingClientRect();
          return [r.left + lastScreen[2 * i], r.top + lastScreen[2 * i + 1]];
        },
        /** Resolves when the mesh matches the lattice and a frame has been drawn. */
        settled: () => new Promise<void>((res) => { idleWaiters.push(res); requestFrame(); }),
        state: () => encodeState({ model, wireframe, lattice: scene.lattice }),
      };
    },
  };
}
