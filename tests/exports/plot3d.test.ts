/**
 * PLOT3D files FFD Lab writes, read with pyGeo's own reading lines (tests/exports/read-plot3d-pygeo.py, numpy under
 * Debian's /usr/bin/python3): pyGeo's coef[i][j][k] is FFD Lab's control point (i, j, k), exactly; and FFD Lab reads
 * the hand-made multi-block fixture as pyGeo does.
 */
import { readFileSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, it, vi } from 'vitest';
import { controlIndex, deformedControlPoints, readPlot3d, writePlot3d, type Lattice } from '../../src/core';
import { randomLattice } from '../util/random-lattice';
import { describeWithTool, run, VTK_PYTHON } from './tools';

vi.setConfig({ testTimeout: 120_000 });
const tmp = mkdtempSync(join(tmpdir(), 'ffd-plot3d-'));
const FIXTURE = join(__dirname, '../fixtures/lattice-files/wing-two-blocks.xyz');

interface PygeoBlock {
  sizes: number[];
  coef: number[][][][];
}

function pygeo(command: string, paths: string[]): PygeoBlock[][] {
  const r = run(command, [join(__dirname, 'read-plot3d-pygeo.py'), ...paths]);
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  return JSON.parse(r.stdout) as PygeoBlock[][];
}

function expectSame(block: PygeoBlock, lat: Lattice, points: Float64Array): void {
  expect(block.sizes).toEqual(lat.size);
  for (let i = 0; i < lat.size[0]; i++)
    for (let j = 0; j < lat.size[1]; j++)
      for (let k = 0; k < lat.size[2]; k++) {
        const idx = controlIndex(lat, i, j, k) * 3;
        expect(block.coef[i][j][k]).toEqual([points[idx], points[idx + 1], points[idx + 2]]);
      }
}

describeWithTool("pyGeo's PLOT3D reading lines", VTK_PYTHON, ['-c', 'import numpy; print("numpy " + numpy.__version__)'], (tool) => {
  it('read what FFD Lab writes (undeformed and deformed) as the same control points', () => {
    const lats = [1, 2, 3, 4].map((seed) => randomLattice(seed * 3571, { dim: 3, basis: 'bspline', maxSize: 5 }));
    const paths: string[] = [];
    for (const [n, lat] of lats.entries())
      for (const deformed of [false, true]) {
        paths.push(join(tmp, `l${n}-${deformed}.xyz`));
        writeFileSync(paths.at(-1)!, writePlot3d(lat, { deformed }));
      }
    const got = pygeo(tool.command, paths);
    for (const [n, lat] of lats.entries()) {
      expectSame(got[2 * n][0], lat, lat.base);
      expectSame(got[2 * n + 1][0], lat, deformedControlPoints(lat));
    }
  });

  it('read the hand-made multi-block fixture as FFD Lab does', () => {
    const [blocks] = pygeo(tool.command, [FIXTURE]);
    const mine = readPlot3d(readFileSync(FIXTURE, 'utf8'), 'wing-two-blocks.xyz');
    expect(blocks.length).toBe(mine.length);
    for (const [b, block] of blocks.entries()) expectSame(block, mine[b].lattice, mine[b].lattice.base);
  });
});
