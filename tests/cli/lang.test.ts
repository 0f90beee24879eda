/**
 * The language of `ffd` (src/cli/lang.ts): `--lang cs|en` anywhere on the line, else LC_ALL, LC_MESSAGES, LANG in
 * POSIX's order; the messages differ, the flags, values and error keys do not; the tables take the decimal comma in
 * Czech, the machine formats stay as they are.
 */
import { describe, expect, it } from 'vitest';
import { exportFormat, FIGURE_LABELS, LATTICE_FILE_FORMATS } from '../../src/core';
import { CATALOGUES } from '../../src/i18n';
import { ffd } from '../util/ffd';

const CZECH = { LANG: 'cs_CZ.UTF-8' };
const TABLE = ['eval', '--move', '1,1=0.9,0.6', '--output', 'displacements', '--format', 'table'];

/** The first line of `ffd help` in the language the environment and flags pick. */
const helpTitle = (args: string[], env: Record<string, string> = {}) => ffd([...args, 'help'], undefined, env).out.split('\n')[0];
const EN_TITLE = 'ffd — FFD Lab on the command line (free-form deformation: Bernstein, B-spline, NURBS)';
const CS_TITLE = 'ffd — FFD Lab na příkazové řádce (free-form deformace: Bernstein, B-spline, NURBS)';

describe('ffd --lang cs|en and the locale', () => {
  it('--lang cs prints the help in Czech', () => {
    const r = ffd(['--lang', 'cs', 'help']);
    expect(r.code).toBe(0);
    const lines = r.out.split('\n');
    expect(lines[0]).toBe(CS_TITLE);
    expect(lines).toContain('Použití: npm run --silent ffd -- <příkaz> [volby]');
    expect(lines).toContain('  eval    vyhodnotí deformovanou plochu na husté mřížce vzorků');
    expect(lines).toContain('  --move I,J[,K]=DX,DY[,DZ]    posune řídicí bod (opakovatelné)');
    expect(lines).toContain('  --lang cs|en                 jazyk nápovědy a zpráv (výchozí: LC_ALL, LC_MESSAGES nebo LANG, jinak angličtina)');
    expect(lines).toContain('            table           tabulky 3.1/3.2 z práce: řádek pro každý vzorek první osy, buňky dx;dy (--decimal comma)');
  });

  it('the English help names --lang; the flag works after the command too and in the --lang=cs form', () => {
    expect(ffd(['help']).out.split('\n')).toContain(
      '  --lang cs|en                 language of the help and messages (default: LC_ALL, LC_MESSAGES or LANG, else English)',
    );
    expect(helpTitle(['--lang=cs'])).toBe(CS_TITLE);
    expect(ffd(['eval', '--basis', 'x', '--lang', 'cs']).err).toBe('ffd: --basis musí být jedno z: bernstein, bspline, nurbs (zadáno "x")\n');
  });

  it('LANG=cs_CZ.UTF-8 picks Czech; --lang en overrides it', () => {
    expect(helpTitle([], CZECH)).toBe(CS_TITLE);
    expect(helpTitle(['--lang', 'en'], CZECH)).toBe(EN_TITLE);
  });

  it('the first locale variable set decides: LC_ALL, then LC_MESSAGES, then LANG; C and unknown languages are English', () => {
    expect(helpTitle([], { LC_ALL: 'en_US.UTF-8', LANG: 'cs_CZ.UTF-8' })).toBe(EN_TITLE);
    expect(helpTitle([], { LC_ALL: 'C', LANG: 'cs_CZ.UTF-8' })).toBe(EN_TITLE);
    expect(helpTitle([], { LC_ALL: 'cs_CZ.UTF-8', LANG: 'en_GB.UTF-8' })).toBe(CS_TITLE);
    expect(helpTitle([], { LC_MESSAGES: 'cs_CZ', LANG: 'en_GB.UTF-8' })).toBe(CS_TITLE);
    expect(helpTitle([], { LC_ALL: '', LC_MESSAGES: '', LANG: 'cs_CZ.UTF-8' })).toBe(CS_TITLE);
    expect(helpTitle([], { LANG: 'de_DE.UTF-8' })).toBe(EN_TITLE);
    expect(helpTitle([], { LANG: 'POSIX' })).toBe(EN_TITLE);
  });

  it('--lang de is refused with one line naming the flag, the value and the rule, exit 2 (in the locale\'s language)', () => {
    const r = ffd(['--lang', 'de', 'help']);
    expect(r.code).toBe(2);
    expect(r.out).toBe('');
    expect(r.err).toBe('ffd: --lang must be one of en, cs (got "de")\n');
    const cs = ffd(['eval', '--lang', 'de'], undefined, CZECH);
    expect(cs.code).toBe(2);
    expect(cs.err).toBe('ffd: --lang musí být jedno z: en, cs (zadáno "de")\n');
    expect(ffd(['--lang']).err).toBe('ffd: option --lang needs a value\n');
    expect(ffd(['--lang', 'cs', '--lang', 'en', 'help']).err).toBe('ffd: option --lang given more than once\n');
    expect(ffd(['--lang', 'cs', '--lang', 'en', 'help'], undefined, CZECH).err).toBe('ffd: volba --lang je zadána víckrát\n');
  });

  it('a CliError in Czech names the same flag and value as in English', () => {
    for (const [args, flag, value] of [
      [['eval', '--basis', 'spline'], '--basis', '"spline"'],
      [['eval', '--grid', '0'], '--grid', '0'],
      [['eval', '--move', '1,1=0x10,0'], '--move', '"0x10,0"'],
      [['inverse', '--at', '0.5,2', '--by', '0,0'], '--at 0.5,2', '2'],
    ] as [string[], string, string][]) {
      const en = ffd(args);
      const cs = ffd(['--lang', 'cs', ...args]);
      expect(en.code).toBe(2);
      expect(cs.code).toBe(2);
      for (const r of [en, cs]) {
        expect(r.err.startsWith(`ffd: ${flag}`)).toBe(true);
        expect(r.err).toContain(value);
        expect(r.err.split('\n')).toHaveLength(2);
      }
      expect(cs.err).not.toBe(en.err);
    }
    expect(ffd(['--lang', 'cs', 'eval', '--grid', '0']).err).toBe('ffd: --grid: počty musí být od 1 do 65\u202f536 (zadáno 0)\n');
    expect(ffd(['--lang', 'cs', 'frob']).err).toBe(
      'ffd: neznámý příkaz "frob" (příkazy: eval, map, export, scene, bench, import, inverse, check, sensitivity; viz "ffd help")\n',
    );
  });

  it('an FfdError keeps its field and value in Czech: "ffd: ", the same key, exit 2', () => {
    const en = ffd(['eval', '--size', '1x1']);
    const cs = ffd(['--lang', 'cs', 'eval', '--size', '1x1']);
    expect(en.code).toBe(2);
    expect(cs.code).toBe(2);
    expect(en.err).toMatch(/^ffd: size\[u\] .* \(got 1\)\n$/);
    expect(cs.err).toMatch(/^ffd: size\[u\] .* \(zadáno 1\)\n$/);
  });

  it('LANG=cs_CZ.UTF-8: thesis table 3.1 with the decimal comma, as the thesis prints it; --decimal point overrides', () => {
    const r = ffd(TABLE, undefined, CZECH);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    expect(r.out).toBe(
      [
        '0;0\t0;0\t0;0\t0;0\t0;0\t0;0\t0;0',
        '0;0\t0,11;0,07\t0,14;0,09\t0,12;0,08\t0,07;0,05\t0,02;0,01\t0;0',
        '0;0\t0,14;0,09\t0,18;0,12\t0,15;0,1\t0,09;0,06\t0,03;0,02\t0;0',
        '0;0\t0,12;0,08\t0,15;0,1\t0,13;0,08\t0,08;0,05\t0,02;0,02\t0;0',
        '0;0\t0,07;0,05\t0,09;0,06\t0,08;0,05\t0,04;0,03\t0,01;0,01\t0;0',
        '0;0\t0,02;0,01\t0,03;0,02\t0,02;0,02\t0,01;0,01\t0;0\t0;0',
        '0;0\t0;0\t0;0\t0;0\t0;0\t0;0\t0;0',
        '',
      ].join('\n'),
    );
    expect(r.out).toBe(ffd([...TABLE, '--decimal', 'comma']).out);
    expect(ffd([...TABLE, '--decimal', 'point'], undefined, CZECH).out).toBe(ffd(TABLE).out);
    expect(ffd([...TABLE.slice(0, -1), 'latex'], undefined, CZECH).out).toContain('0{,}11;0{,}07');
  });

  it('the machine formats stay language-neutral in Czech: CSV, JSON, Matlab, VTK and the scene are the same bytes', () => {
    const scene = ['--move', '1,1=0.3,0.4', '--density', '1'];
    for (const args of [
      ['eval', ...scene],
      ['eval', ...scene, '--format', 'json'],
      ['eval', ...scene, '--format', 'matlab'],
      ['eval', ...scene, '--format', 'vtk'],
      ['export', 'control', ...scene.slice(0, 2), '--format', 'csv'],
      ['scene', ...scene.slice(0, 2)],
    ]) {
      const cs = ffd(args, undefined, CZECH);
      expect(cs.code, args.join(' ')).toBe(0);
      expect(cs.out, args.join(' ')).toBe(ffd(args).out);
    }
  });

  it('the reports on stderr are Czech, with plural forms and numbers in Czech notation', () => {
    const r = ffd(['--lang', 'cs', 'inverse', '--at', '0.5,0.5', '--by', '0.3,0.2']);
    expect(r.code).toBe(0);
    const lines = r.err.split('\n');
    expect(lines[0]).toBe('ffd inverse: 1 podmínka, 16 volných řídicích bodů v dosahu (upevněno: 0), hodnost 1');
    expect(lines[1]).toMatch(/^ {2}\[0\] --at \[0,5; 0,5\] --by \[0,3; 0,2\]: reziduum \d/);
    expect(r.err).toContain('(všechny podmínky splněny)');
    expect(r.out).toBe(ffd(['inverse', '--at', '0.5,0.5', '--by', '0.3,0.2']).out);
  });
});

describe("the CLI's English words are the library's", () => {
  const en = CATALOGUES.en as Record<string, unknown>;
  it('the help describes each format as the format table does, each lattice file format as its registry entry', () => {
    const key = (id: string) => `cli.format.${id.replace(/-(\w)/g, (_, c: string) => c.toUpperCase())}`;
    for (const id of ['csv', 'json', 'text', 'table', 'latex', 'latex-tabular', 'latex-booktabs', 'pmatrix', 'bmatrix', 'matlab', 'vts', 'vtk', 'gnuplot', 'tikz', 'svg'])
      expect(en[key(id)], id).toBe(exportFormat(id).description);
    for (const f of LATTICE_FILE_FORMATS) expect(en[`latticeFile.${f.id}`], f.id).toBe(f.label);
  });
  it('the figure words in English are the core defaults (FIGURE_LABELS)', () => {
    for (const [k, v] of Object.entries(FIGURE_LABELS)) expect(en[`figure.${k}`], k).toBe(v);
  });
});
