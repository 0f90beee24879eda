/**
 * The `ffd` command: `npm run --silent ffd -- <command> [options]` (runs with tsx, no build step).
 * Errors print one line on stderr and exit with status 2; nothing prints a stack trace.
 */
import { bundleFileNames, exportFileName, exportFormat, FfdError, LATTICE_FILE_FORMATS, MESH_FORMATS, serializeScene, type FormatOption } from '../core';
import { CliError, parseArgs, type FlagSpec } from './args';
import { BENCH_FLAGS, runBench } from './bench';
import { CHECK_FLAGS, runCheck } from './check';
import { EVAL_FLAGS, EVAL_FORMATS, gridFromArgs, runEval } from './eval';
import { EXPORT_FLAGS, runExport } from './export';
import { INVERSE_FLAGS, runInverse } from './inverse';
import { IMPORT_FLAGS, runImport } from './lattice-files';
import { MAP_FLAGS, runMap } from './map';
import { SCENE_FLAGS, sceneFromArgs } from './scene-options';
import { runSensitivity, SENSITIVITY_FLAGS } from './sensitivity';

/** Format flags shown beside a format in the help. */
const HELP_FLAGS: Partial<Record<FormatOption, string>> = { decimal: '--decimal comma', title: '--title', label: '--label', name: '--name', terminal: '--terminal' };

/** The text, wrapped at 118 columns, each line indented by `indent` spaces. */
function wrap(text: string, indent: number): string {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    if (line && indent + line.length + 1 + word.length > 118) {
      lines.push(line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  lines.push(line);
  return lines.map((l) => ' '.repeat(indent) + l).join('\n');
}

/** One help line per format `ffd eval` writes (the format table), with the flags that apply to it. */
function formatLines(): string {
  return EVAL_FORMATS.map((id) => {
    const f = exportFormat(id);
    const flags = f.options.flatMap((o) => HELP_FLAGS[o] ?? []);
    return `            ${id.padEnd(16)}${f.description}${flags.length ? ` (${flags.join(', ')})` : ''}`;
  }).join('\n');
}

const HELP = `ffd — FFD Lab on the command line (free-form deformation: Bernstein, B-spline, NURBS)

Usage: npm run --silent ffd -- <command> [options]

Commands:
  eval    evaluate the deformed surface on a dense grid
          --density H (default 2: (size−1)·H+1 samples per axis) | --grid N[xM[xK]]
          --output positions|displacements   --digits N   --decimal point|comma
          --method deboor|bernstein|fast|pointwise (default fast)
          --format FMT (default csv), one of:
${formatLines()}
          gnuplot: a self-contained script on stdout that sets no terminal unless --terminal png|svg|wxt;
                   --out DIR writes DIR/${exportFileName('figure', 'gnuplot')} + DIR/${exportFileName('figure', 'gnuplot-data')} instead (run gnuplot in DIR)
  export  control --format FMT   the control points in a value format above (--output positions|displacements)
          all --out DIR          every export at once (--terminal for the gnuplot script, default png):
${wrap(bundleFileNames(2).join(', ') + `; 3D lattices: all but ${bundleFileNames(2).filter((n) => !bundleFileNames(3).includes(n)).join(', ')}`, 33)}
  export  lattice --format ${LATTICE_FILE_FORMATS.map((f) => f.id).join('|')}   the lattice in another FFD tool's file:
${LATTICE_FILE_FORMATS.map((f) => `            ${f.id.padEnd(16)}${f.label}, ${f.dims.join('D/')}D`).join('\n')}
          [--deformed] (the deformed control points) [--out FILE [--force]] [--into MESH.su2] (su2: write the
          box into a mesh, every other byte kept; --name TAG picks the box, default the scene's name)
  import  FILE [--from ${LATTICE_FILE_FORMATS.filter((f) => f.read).map((f) => f.id).join('|')}] [--block K]   print the scene of another FFD tool's lattice
          file (format from the extension; several blocks are listed on stderr, K = number from 1 or name)
  map     deform points: --points FILE.csv (lines x,y[,z]; "-" = standard input); prints x,y,X,Y
          or a mesh through a 3D lattice: --mesh FILE.obj|FILE.stl [--fit MARGIN] [--out FILE.obj|FILE.stl]
          [--mesh-format ${MESH_FORMATS.join('|')}] (default: OBJ on standard output)
  scene   print the scene (JSON) built from the options, e.g. to save and edit it
  bench   time the evaluators: --lattice 25x25 --grid 2048 --runs 7 --degree 3 --json
          --thesis: tables 3.3–3.5 re-run (4×4 lattice, densities 1, 2, 4, 8) beside the thesis's 2017 numbers
          --csv [--grid N]: the CSV writer of "ffd eval" against a plain loop writing the same bytes (default 1024²)
          --degrees: the fast evaluator at degrees 1–5, 2D and 3D, against cubic
          --map: point mapping (1 M points; 6×6×6 cubic, 4×4×4 Bernstein, 5×5×5 NURBS) against a plain per-vertex loop
          --manip: median ms per direct-manipulation solve, plain and --no-fold (--lattice 16x16 --runs 15)
  inverse direct manipulation (min-norm ΔP = B⁺ΔQ, thesis eq. 3.14 on any lattice); prints the new scene,
          a report (rank, residual, max |ΔP|, limit) on stderr
          --at U,V[,W] --by DX,DY[,DZ]   a point at normalised parameters moves by a vector (repeatable, in pairs)
          --point X,Y[,Z] --to X,Y[,Z]   a point of the deformed domain moves to a target (repeatable, in pairs)
          --pin border|boundary|I,J[,K];…   control points that must not move
          --limit L (spacing units, e.g. 0.48)  --scale-to-limit  --strict (exit 2 unless every request is met)
          --energy norm|membrane|bending[:λ]   minimise ‖ΔP‖²_W: W = I, first or second differences + λI
          --symmetry x|y|z[=C] | X,Y[,Z]/NX,NY[,NZ]   mirror plane (axis = C, default the frame centre; or point/normal)
          --continuity 0|1|2 or u0=1,u1=0,…   pin the rings for C⁰/C¹/C² continuity with the space outside
          --lock x|y|z[,…]  --lock I,J[,K]=z   the axes control points may move along (all, or one point)
          --fix-barycentre FILE.csv   embedded points whose barycentre stays put
          --preserve-area FILE.csv (2D polygon) | --preserve-volume FILE.obj|FILE.stl (3D)   linearised
          --no-fold   apply only the largest step proven fold-free (certified det J); stderr gives the fraction
  sensitivity  dX/dP of embedded points as a sparse matrix (rows: points, columns: control points)
          --points FILE.csv (world points x,y[,z]; --parameters: normalised u,v[,w]) | --grid N[xM[xK]]
          --format mtx|csv|json (default: --out's extension, else mtx)   --weights: dX/dw instead (NURBS)
          --adjoint dIdX.csv (one row dI/dx,dI/dy[,dI/dz] per point): prints dI/dP per control point (+ dI/dw)
          --out FILE [--force]
  check   injectivity report (JSON): displacement bound (0.48 in 2D, Choi & Lee 1/K₃ ≈ 0.4033 in 3D; uniform
          cubic B-splines only), sampled det J (--density H, default 8), certified Bernstein-form verdict
          (--subdivisions N, default 8)

Scene options (every command but bench):
  --scene FILE.json            a scene file (format "ffd-lab-scene", version 1)
  --size 4x4[x4]               control points per axis (default 4x4, the thesis's FFD1 lattice)
  --degree 3[,3[,3]]           degree per axis (default min(3, size−1); bernstein: size−1)
  --basis bernstein|bspline|nurbs  --knots clamped|uniform  --placement grid|greville
  --move I,J[,K]=DX,DY[,DZ]    displace a control point (repeatable)
  --weight I,J[,K]=W           NURBS weight of a control point (repeatable)

Examples:
  npm run --silent ffd -- eval --move 1,1=0.9,0.6 --output displacements --format table   # thesis table 3.1
  npm run --silent ffd -- eval --size 10x12 --move 6,8=0.8,0.6 --density 4 > surface.csv
  npm run --silent ffd -- inverse --at 0.5,0.5 --by 0.3,0.2 --pin border > moved.json
  npm run --silent ffd -- check --scene moved.json
  npm run --silent ffd -- eval --move 1,1=0.9,0.6 --output displacements --format latex --decimal comma
  npm run --silent ffd -- eval --move 1,1=0.3,0.4 --density 4 --format gnuplot | gnuplot -e "set terminal pngcairo; set output 'f.png'" -
  npm run --silent ffd -- import wing.su2 --block WING > wing.json
  npm run --silent ffd -- export lattice --scene wing.json --format su2 --deformed --into mesh.su2 --out mesh_def.su2
  npm run --silent ffd -- bench
`;

const COMMANDS: Record<string, Record<string, FlagSpec>> = {
  eval: { ...SCENE_FLAGS, ...EVAL_FLAGS },
  map: { ...SCENE_FLAGS, ...MAP_FLAGS },
  export: { ...SCENE_FLAGS, ...EXPORT_FLAGS },
  scene: { ...SCENE_FLAGS },
  bench: BENCH_FLAGS,
  import: IMPORT_FLAGS,
  inverse: { ...SCENE_FLAGS, ...INVERSE_FLAGS },
  check: { ...SCENE_FLAGS, ...CHECK_FLAGS },
  sensitivity: { ...SCENE_FLAGS, ...SENSITIVITY_FLAGS },
};

export function main(argv: readonly string[]): number {
  const [command, ...rest] = argv;
  if (command === undefined || command === 'help' || command === '--help' || command === '-h') {
    process.stdout.write(HELP);
    return command === undefined ? 2 : 0;
  }
  const specs = COMMANDS[command];
  if (!specs) throw new CliError(`unknown command "${command}" (commands: ${Object.keys(COMMANDS).join(', ')}; see "ffd help")`);
  const args = parseArgs(rest, specs, command);
  if (args.positional.length > 0 && command !== 'export' && command !== 'import') throw new CliError(`unexpected argument "${args.positional[0]}" for "ffd ${command}"`);
  if (command === 'bench') runBench(args);
  else if (command === 'import') runImport(args);
  else {
    const { lattice, name } = sceneFromArgs(args);
    if (command === 'eval') runEval(lattice, args);
    else if (command === 'map') runMap(lattice, args);
    else if (command === 'export') runExport(lattice, args, gridFromArgs, name);
    else if (command === 'inverse') runInverse(lattice, args, name);
    else if (command === 'check') runCheck(lattice, args);
    else if (command === 'sensitivity') runSensitivity(lattice, args, name);
    else process.stdout.write(serializeScene(lattice, name));
  }
  return 0;
}

function run(): void {
  process.stdout.on('error', (e: NodeJS.ErrnoException) => {
    if (e.code === 'EPIPE') process.exit(0);
    throw e;
  });
  try {
    process.exitCode = main(process.argv.slice(2));
  } catch (e) {
    if (e instanceof CliError || e instanceof FfdError) {
      process.stderr.write(`ffd: ${e.message}\n`);
      process.exitCode = 2;
    } else {
      process.stderr.write(`ffd: internal error: ${(e as Error)?.message ?? String(e)}\n`);
      if (process.env.FFD_DEBUG) process.stderr.write(`${(e as Error)?.stack ?? ''}\n`);
      process.exitCode = 70;
    }
  }
}

const invokedDirectly = typeof process !== 'undefined' && /main\.[cm]?[jt]s$/.test(process.argv[1] ?? '');
if (invokedDirectly) run();
