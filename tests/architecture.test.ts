/** The rules of docs/architecture.md: core ← gpu ← ui, core ← cli; only src/gpu imports WGSL; the shape of the code. */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '..');
function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}
function imports(file: string): string[] {
  const src = readFileSync(file, 'utf8');
  return [...src.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)].map((m) => m[1] ?? m[2]);
}
const layer = (file: string, spec: string) => {
  if (!spec.startsWith('.')) return spec;
  return relative(join(ROOT, 'src'), resolve(file, '..', spec)).split(/[\\/]/)[0];
};

describe('architecture', () => {
  it('src/core imports nothing outside src/core (no DOM, GPU, Node or UI code)', () => {
    const core = files(join(ROOT, 'src/core'));
    expect(core.length).toBeGreaterThan(10);
    for (const f of core) {
      for (const spec of imports(f)) {
        expect(spec.startsWith('.'), `${relative(ROOT, f)} imports package "${spec}"`).toBe(true);
        expect(layer(f, spec), `${relative(ROOT, f)} imports ${spec}`).toBe('core');
      }
      const src = readFileSync(f, 'utf8');
      expect(src, relative(ROOT, f)).not.toMatch(/\b(document|window|navigator|GPUDevice|GPUBuffer|process)\./);
    }
  });
  it('src/cli uses src/core, src/i18n and Node only (and esbuild where it bundles the worker threads\' code)', () => {
    for (const f of files(join(ROOT, 'src/cli')))
      for (const spec of imports(f)) {
        // The CLI runs through tsx, which worker threads do not inherit: thread-pool.ts bundles their code with
        // esbuild, tsx's own transpiler (docs/architecture.md, threads in the CLI). No other package is used.
        if (spec === 'esbuild' && relative(ROOT, f) === join('src', 'cli', 'thread-pool.ts')) continue;
        if (!spec.startsWith('.')) expect(spec, relative(ROOT, f)).toMatch(/^node:/);
        else expect(['core', 'i18n', 'cli']).toContain(layer(f, spec));
      }
  });
  it('src/i18n (the catalogues) uses src/core only: no DOM, no Node, usable by the page and the CLI alike', () => {
    const i18n = files(join(ROOT, 'src/i18n'));
    expect(i18n.length).toBeGreaterThan(3);
    for (const f of i18n) {
      for (const spec of imports(f)) {
        expect(spec.startsWith('.'), `${relative(ROOT, f)} imports package "${spec}"`).toBe(true);
        expect(['core', 'i18n']).toContain(layer(f, spec));
      }
      // A catalogue may quote an API in a message ("navigator.gpu is missing"): only the code is checked.
      if (!relative(ROOT, f).startsWith(join('src', 'i18n', 'messages')))
        expect(readFileSync(f, 'utf8'), relative(ROOT, f)).not.toMatch(/\b(document|window|navigator|process)\./);
    }
  });
  it('only src/gpu imports shaders (WGSL ?raw)', () => {
    for (const f of files(join(ROOT, 'src')))
      for (const spec of imports(f))
        if (spec.includes('.wgsl')) expect(relative(join(ROOT, 'src'), f).split(/[\\/]/)[0], relative(ROOT, f)).toBe('gpu');
  });
});

describe('the shape of the code', () => {
  it('no file under src/ is over 400 lines (one concept per file; a catalogue is one file per key family)', () => {
    const long = files(join(ROOT, 'src'))
      .map((f) => ({ f: relative(ROOT, f), n: readFileSync(f, 'utf8').split('\n').length }))
      .filter((x) => x.n > 400);
    expect(long).toEqual([]);
  });

  it('comments cite docs/ in this repository, never a file outside it', () => {
    const dirs = ['src', 'tests', 'e2e'].map((d) => join(ROOT, d));
    const all = (dir: string): string[] =>
      readdirSync(dir).flatMap((name) => {
        const p = join(dir, name);
        return statSync(p).isDirectory() ? (name.endsWith('-snapshots') ? [] : all(p)) : /\.(ts|mjs|css|wgsl)$/.test(name) ? [p] : [];
      });
    // (Written in pieces so that this file does not match itself.)
    const outside = new RegExp(['SPEC ' + '\u00a7', 'STYLE' + '\\.md', '\\.\\.' + '/shared', 'shared/' + '(ENVIRONMENT|SPEC|STYLE)'].join('|'));
    for (const f of dirs.flatMap(all)) expect(readFileSync(f, 'utf8'), relative(ROOT, f)).not.toMatch(outside);
  });

  it('the page never reads its state back from <body>: body attributes are written from the store only', () => {
    for (const f of files(join(ROOT, 'src/ui'))) {
      const src = readFileSync(f, 'utf8');
      expect(src, relative(ROOT, f)).not.toMatch(/document\.body\.(dataset\.\w+\s*(?:[!=]==?|\?\?|\)|;|,)|classList\.contains)/);
      expect(src, relative(ROOT, f)).not.toMatch(/MutationObserver/);
    }
  });
});

describe('the docs match the folders', () => {
  const dirs = (d: string): string[] => readdirSync(join(ROOT, d)).filter((n) => statSync(join(ROOT, d, n)).isDirectory());
  it('docs/architecture.md names every folder of src/, src/core, src/ui and src/ui/editor', () => {
    const doc = readFileSync(join(ROOT, 'docs/architecture.md'), 'utf8');
    for (const d of dirs('src')) expect(doc, `src/${d}`).toContain(`\`src/${d}\``);
    for (const parent of ['src/core', 'src/ui', 'src/ui/editor'])
      for (const d of dirs(parent)) expect(doc, `${parent}/${d}`).toMatch(new RegExp(`\`${d}/\``));
  });
  it("the README's layout section names every folder of src/ and src/ui", () => {
    const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
    const layout = readme.slice(readme.indexOf('## Layout'));
    expect(layout.length).toBeGreaterThan(100);
    for (const d of dirs('src')) expect(layout, `src/${d}`).toContain(`src/${d}/`);
    for (const d of dirs('src/ui')) expect(layout, `src/ui/${d}`).toMatch(new RegExp(`\\b${d}/`));
  });
});
