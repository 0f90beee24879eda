/**
 * The `ffd` command: `npm run --silent ffd -- <command> [options]` (runs with tsx, no build step).
 * Errors print one line on stderr and exit with status 2; nothing prints a stack trace.
 */
import { FfdError, serializeScene } from '../core';
import { CliError, parseArgs, type FlagSpec } from './args';
import { BENCH_FLAGS, runBench } from './bench';
import { CHECK_FLAGS, runCheck } from './check';
import { EVAL_FLAGS, gridFromArgs, runEval } from './eval';
import { EXPORT_FLAGS, runExport } from './export';
import { INVERSE_FLAGS, runInverse } from './inverse';
import { MAP_FLAGS, runMap } from './map';
import { SCENE_FLAGS, sceneFromArgs } from './scene-options';

const HELP = `ffd — FFD Lab on the command line (free-form deformation: Bernstein, B-spline, NURBS)

Usage: npm run --silent ffd -- <command> [options]

Commands:
  eval    evaluate the deformed surface on a dense grid
          --density H (default 2: (size−1)·H+1 samples per axis) | --grid N[xM[xK]]
          --output positions|displacements   --digits N   --decimal point|comma
          --method deboor|bernstein|fast|pointwise (default fast)
          --format csv|json|text|table (default csv; table: the thesis's tables 3.1/3.2, cells dx;dy)
                   latex|latex-tabular|latex-booktabs  the table in LaTeX (thesis equation*+array, tabular,
                                     booktabs); --title TEXT caption, --label KEY \\label
                   pmatrix|bmatrix   one point per matrix row    matlab  S = [ … ]; (--name NAME)
                   gnuplot|tikz|svg  the figure: lattice + surface (--title TEXT)
          gnuplot: a self-contained script on stdout that sets no terminal unless --terminal png|svg|wxt;
                   --out DIR writes DIR/figure.gp + DIR/figure.dat instead (run gnuplot in DIR)
  export  control --format FMT   the control points in a value format above (--output positions|displacements)
          all --out DIR          every export at once: surface.csv/.txt/.m, table*.tex, control.csv/.m/.tex,
                                 figure.gp + figure.dat (--terminal, default png), figure.tex (TikZ), figure.svg
  map     deform points: --points FILE.csv (lines x,y[,z]; "-" = standard input); prints x,y,X,Y
          or a mesh through a 3D lattice: --mesh FILE.obj|FILE.stl [--fit MARGIN] [--out FILE.obj|FILE.stl]
          [--mesh-format obj|stl|stl-ascii] (default: OBJ on standard output)
  scene   print the scene (JSON) built from the options, e.g. to save and edit it
  bench   time the evaluators: --lattice 25x25 --grid 2048 --runs 7 --degree 3 --json
          --thesis: tables 3.3–3.5 re-run (4×4 lattice, densities 1, 2, 4, 8) beside the thesis's 2017 numbers
  inverse direct manipulation (min-norm ΔP = B⁺ΔQ, thesis eq. 3.14 on any lattice); prints the new scene,
          a report (rank, residual, max |ΔP|, limit) on stderr
          --at U,V[,W] --by DX,DY[,DZ]   a point at normalised parameters moves by a vector (repeatable, in pairs)
          --point X,Y[,Z] --to X,Y[,Z]   a point of the deformed domain moves to a target (repeatable, in pairs)
          --pin border|boundary|I,J[,K];…   control points that must not move
          --limit L (spacing units, e.g. 0.48)  --scale-to-limit  --strict (exit 2 unless every request is met)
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
  npm run --silent ffd -- bench
`;

const COMMANDS: Record<string, Record<string, FlagSpec>> = {
  eval: { ...SCENE_FLAGS, ...EVAL_FLAGS },
  map: { ...SCENE_FLAGS, ...MAP_FLAGS },
  export: { ...SCENE_FLAGS, ...EXPORT_FLAGS },
  scene: { ...SCENE_FLAGS },
  bench: BENCH_FLAGS,
  inverse: { ...SCENE_FLAGS, ...INVERSE_FLAGS },
  check: { ...SCENE_FLAGS, ...CHECK_FLAGS },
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
  if (args.positional.length > 0 && command !== 'export') throw new CliError(`unexpected argument "${args.positional[0]}" for "ffd ${command}"`);
  if (command === 'bench') runBench(args);
  else {
    const { lattice, name } = sceneFromArgs(args);
    if (command === 'eval') runEval(lattice, args);
    else if (command === 'map') runMap(lattice, args);
    else if (command === 'export') runExport(lattice, args, gridFromArgs);
    else if (command === 'inverse') runInverse(lattice, args, name);
    else if (command === 'check') runCheck(lattice, args);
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
