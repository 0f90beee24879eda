/**
 * The 3D mode's URL state (the `t=` value): URLSearchParams text with `m` the model (a built-in id or `file`),
 * `wf=1` for the wireframe, `s` the lattice as a scene object (the scene file format without `format`, `version`
 * and `displacements`) and `d` the non-zero displacements, sparse: `index:dx,dy,dz` joined by `;`, and `do` the
 * Direct tool's solve options that differ from the defaults (JSON, state/direct-options.ts). DOM-free.
 */
import { PAGE_3D_SCENE_LIMITS, SCENE_FORMAT, SCENE_VERSION, sceneFromObject, sceneToObject, type Lattice } from '../../core';
import { t } from '../../i18n';
import { isBuiltinModel, type BuiltinModel } from './models';
import { defaultDirectOptions, directOptionsFromObject, directOptionsToObject, type DirectSolveOptions } from '../state/direct-options';

export interface ThreeDState {
  model: BuiltinModel | 'file';
  wireframe: boolean;
  lattice: Lattice;
  /** The Direct tool's solve options (absent: the defaults). */
  direct?: DirectSolveOptions;
}

export function encodeState(s: ThreeDState): string {
  const doc = sceneToObject(s.lattice);
  delete doc.format;
  delete doc.version;
  delete doc.displacements;
  const p = new URLSearchParams();
  p.set('m', s.model);
  if (s.wireframe) p.set('wf', '1');
  p.set('s', JSON.stringify(doc));
  const d = s.lattice.displacements;
  const parts: string[] = [];
  for (let i = 0; i < d.length / 3; i++)
    if (d[3 * i] !== 0 || d[3 * i + 1] !== 0 || d[3 * i + 2] !== 0) parts.push(`${i}:${d[3 * i]},${d[3 * i + 1]},${d[3 * i + 2]}`);
  if (parts.length) p.set('d', parts.join(';'));
  const opts = s.direct ? directOptionsToObject(s.direct) : {};
  if (Object.keys(opts).length) p.set('do', JSON.stringify(opts));
  return p.toString();
}

/** Decodes encodeState's text; throws an Error naming what is wrong (unknown model, bad scene, not 3D). */
export function decodeState(text: string): ThreeDState {
  const p = new URLSearchParams(text);
  const model = p.get('m') ?? 'sphere';
  if (model !== 'file' && !isBuiltinModel(model)) throw new RangeError(t('three.state.model', { model }));
  const s = p.get('s');
  if (s === null) throw new RangeError(t('three.state.noLattice'));
  let doc: unknown;
  try {
    doc = JSON.parse(s);
  } catch {
    throw new RangeError(t('three.state.latticeJson'));
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc)) throw new RangeError(t('three.state.latticeObject'));
  const { lattice } = sceneFromObject({ format: SCENE_FORMAT, version: SCENE_VERSION, ...(doc as Record<string, unknown>) }, PAGE_3D_SCENE_LIMITS);
  if (lattice.dim !== 3) throw new RangeError(t('three.state.not3d', { dim: lattice.dim }));
  const d = p.get('d');
  if (d) {
    const n = lattice.displacements.length / 3;
    for (const part of d.split(';')) {
      const m = /^(\d+):([^,]+),([^,]+),([^,]+)$/.exec(part);
      if (!m) throw new RangeError(t('three.state.displacement', { part: part.slice(0, 40) }));
      const i = Number(m[1]);
      if (i >= n) throw new RangeError(t('three.state.displacementIndex', { index: i, count: n }));
      for (let c = 0; c < 3; c++) {
        const v = Number(m[c + 2]);
        if (!Number.isFinite(v)) throw new RangeError(t('three.state.displacementValue', { index: i, axis: 'xyz'[c], value: m[c + 2] }));
        lattice.displacements[3 * i + c] = v;
      }
    }
  }
  let direct = defaultDirectOptions();
  const dopt = p.get('do');
  if (dopt !== null) {
    let o: unknown;
    try {
      o = JSON.parse(dopt);
    } catch {
      throw new RangeError(t('three.state.directJson'));
    }
    if (typeof o !== 'object' || o === null || Array.isArray(o)) throw new RangeError(t('three.state.directObject'));
    direct = directOptionsFromObject(o as Record<string, unknown>, t('three.state.directField'), 3);
  }
  return { model, wireframe: p.get('wf') === '1', lattice, direct };
}
