/** The CLI's formats come from the core's format table: --format and --mesh-format checks, the help, the bundle. */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { bundleFileNames, cylinder, exportFormat, exportMesh, formatIds, MESH_FORMATS, VALUE_FORMATS } from '../../src/core';
import { ffd } from '../util/ffd';

describe('the CLI takes its formats from the table', () => {
  it('ffd eval refuses an unknown --format naming the value, grid and figure formats', () => {
    const r = ffd(['eval', '--format', 'xml']);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`ffd: --format must be one of ${formatIds(['values', 'grid', 'figure']).join(', ')} (got "xml")\n`);
  });
  it('ffd export control refuses an unknown --format naming the value formats', () => {
    const r = ffd(['export', 'control', '--format', 'svg']);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`ffd: --format must be one of ${VALUE_FORMATS.join(', ')} (got "svg")\n`);
  });
  it('ffd map refuses an unknown --mesh-format naming the mesh formats', () => {
    const file = join(mkdtempSync(join(tmpdir(), 'ffd-formats-')), 'bar.obj');
    writeFileSync(file, exportMesh(cylinder(0.25, 2, 6, 4), 'obj'));
    const r = ffd(['map', '--size', '3x3x3', '--mesh', file, '--mesh-format', 'ply']);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`ffd: --mesh-format must be one of ${MESH_FORMATS.join(', ')} (got "ply")\n`);
  });
  it('ffd help lists every format ffd eval writes, with its description', () => {
    const r = ffd(['help']);
    expect(r.code).toBe(0);
    for (const id of formatIds(['values', 'grid', 'figure'])) expect(r.out).toContain(`${id.padEnd(16)}${exportFormat(id).description}`);
    for (const name of bundleFileNames(2)) expect(r.out).toContain(name);
  });
});
