/**
 * The generated files of public/: the thesis presets as scene files (the text the page's Save scene writes) and the
 * sample OBJ models (the 3D section's built-ins and a low-poly bunny), as listed in src/ui/samples.ts, and the PNG
 * icons rasterised from the hand-drawn public/icons/icon.svg. `npm run public` writes them (build/write-public.ts);
 * tests/build/public-files.test.ts checks that the committed files equal these, so they never drift.
 */
import { serializeObj, serializeScene, uvSphere, type Mesh } from '../src/core';
import { presetById } from '../src/ui/state/presets';
import { MODEL_SAMPLES, SCENE_SAMPLES } from '../src/ui/samples';
import { builtinMesh } from '../src/ui/three-d/models';

/** The PNG icons of the web app manifest: public/icons/icon-<size>.png. */
export const ICON_SIZES = [192, 512] as const;
export const ICON_SVG = 'icons/icon.svg';
export const iconPng = (size: number): string => `icons/icon-${size}.png`;

/** A UV-sphere ellipsoid: radii r, turned by `lean` about y then `splay` about x, centred at c. Allocates it. */
function ellipsoid(c: readonly number[], r: readonly number[], lean = 0, splay = 0): Mesh {
  const mesh = uvSphere(1, 16, 8);
  const p = mesh.positions;
  const [cl, sl, cs, ss] = [Math.cos(lean), Math.sin(lean), Math.cos(splay), Math.sin(splay)];
  for (let v = 0; v < p.length; v += 3) {
    const x = p[v] * r[0], y = p[v + 1] * r[1], z = p[v + 2] * r[2];
    const [x1, z1] = [cl * x + sl * z, -sl * x + cl * z];
    const [y2, z2] = [cs * y - ss * z1, ss * y + cs * z1];
    p[v] = Math.round((x1 + c[0]) * 1e4) / 1e4;
    p[v + 1] = Math.round((y2 + c[1]) * 1e4) / 1e4;
    p[v + 2] = Math.round((z2 + c[2]) * 1e4) / 1e4;
  }
  return mesh;
}

/**
 * A low-poly bunny (z up, facing +x): body, head, two ears leaning back and out, and a tail, each a closed
 * ellipsoid of 16×8 segments (the parts overlap, as in a sculptor's blocking; the lattice deforms them together).
 */
export function bunny(): Mesh {
  const parts = [
    ellipsoid([0, 0, 0], [1, 0.72, 0.68]),
    ellipsoid([0.92, 0, 0.62], [0.48, 0.4, 0.4]),
    ellipsoid([0.78, 0.17, 1.22], [0.13, 0.08, 0.52], -0.35, -0.22),
    ellipsoid([0.78, -0.17, 1.22], [0.13, 0.08, 0.52], -0.35, 0.22),
    ellipsoid([-1, 0, 0.2], [0.2, 0.2, 0.2]),
  ];
  const positions = new Float64Array(parts.reduce((n, m) => n + m.positions.length, 0));
  const indices = new Uint32Array(parts.reduce((n, m) => n + m.indices.length, 0));
  let pv = 0, pi = 0;
  for (const m of parts) {
    positions.set(m.positions, pv);
    for (let k = 0; k < m.indices.length; k++) indices[pi + k] = m.indices[k] + pv / 3;
    pv += m.positions.length;
    pi += m.indices.length;
  }
  return { positions, indices };
}

/** Every generated text file of public/ (path under public/ → text). */
export function publicTextFiles(): Map<string, string> {
  const files = new Map<string, string>();
  for (const s of SCENE_SAMPLES) {
    const { lattice, name } = presetById(s.presetId)!.build();
    files.set(s.file, serializeScene(lattice, name));
  }
  for (const s of MODEL_SAMPLES) {
    const mesh = s.model === 'bunny' ? bunny() : builtinMesh(s.model);
    files.set(s.file, serializeObj(mesh, `FFD Lab sample model: ${s.label}`));
  }
  return files;
}
