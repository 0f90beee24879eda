/**
 * public/ (build/public-files.ts): the committed scene files are the thesis presets exactly, the sample models are
 * the core's primitives and the bunny, the icons are PNGs of the manifest's sizes — nothing there drifts from the code.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseObj, parseScene, sceneToObject, validateMesh } from '../../src/core';
import { PRESETS } from '../../src/ui/state/presets';
import { MODEL_SAMPLES, SCENE_SAMPLES } from '../../src/ui/samples';
import { ICON_SIZES, iconPng, publicTextFiles } from '../../build/public-files';

const PUBLIC = resolve(__dirname, '../../public');
const read = (path: string) => readFileSync(join(PUBLIC, path), 'utf8');

/** Width and height from a PNG's IHDR chunk (after the 8-byte signature and the chunk's length and type). */
function pngSize(bytes: Buffer): [number, number] {
  expect(bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  expect(bytes.subarray(12, 16).toString('latin1')).toBe('IHDR');
  return [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
}

describe('public/', () => {
  it('holds exactly the generated scene and model files, each equal to what build/public-files.ts writes (npm run public)', () => {
    const files = publicTextFiles();
    for (const [path, text] of files) expect(read(path), `public/${path} differs: run npm run public`).toBe(text);
    const committed = ['scenes', 'models'].flatMap((d) => readdirSync(join(PUBLIC, d)).map((f) => `${d}/${f}`));
    expect(committed.sort()).toEqual([...files.keys()].sort());
  });

  it('has one scene file per thesis preset, which opens as the preset (lattice and name)', () => {
    expect(SCENE_SAMPLES.map((s) => s.presetId)).toEqual(PRESETS.map((p) => p.id));
    for (const p of PRESETS) {
      const scene = parseScene(read(`scenes/${p.id}.json`));
      const built = p.build();
      expect(scene.name).toBe(built.name);
      expect(sceneToObject(scene.lattice, scene.name)).toEqual(sceneToObject(built.lattice, built.name));
    }
  });

  it('has sample models that read as closed triangle meshes of a few thousand triangles at most', () => {
    for (const s of MODEL_SAMPLES) {
      const mesh = parseObj(read(s.file), s.file);
      validateMesh(mesh, s.file);
      const triangles = mesh.indices.length / 3;
      expect(triangles, s.file).toBeGreaterThan(100);
      expect(triangles, s.file).toBeLessThanOrEqual(5000);
      // Closed: every edge is shared by exactly two triangles, once in each direction.
      const edges = new Map<string, number>();
      for (let t = 0; t < mesh.indices.length; t += 3)
        for (let e = 0; e < 3; e++) {
          const key = `${mesh.indices[t + e]},${mesh.indices[t + ((e + 1) % 3)]}`;
          edges.set(key, (edges.get(key) ?? 0) + 1);
        }
      for (const [key, n] of edges) {
        const [a, b] = key.split(',');
        expect(n, `${s.file} edge ${key}`).toBe(1);
        expect(edges.get(`${b},${a}`), `${s.file} edge ${key} has no twin`).toBe(1);
      }
    }
  });

  it('has the PNG icons at the sizes the manifest names, and the manifest lists them', () => {
    const manifest = JSON.parse(read('manifest.webmanifest')) as { icons: { src: string; sizes: string; type: string }[] };
    for (const size of ICON_SIZES) {
      expect(pngSize(readFileSync(join(PUBLIC, iconPng(size))))).toEqual([size, size]);
      expect(manifest.icons).toContainEqual(expect.objectContaining({ src: iconPng(size), sizes: `${size}x${size}`, type: 'image/png' }));
    }
  });
});
