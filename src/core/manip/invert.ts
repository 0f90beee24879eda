/**
 * Point inversion: the normalised parameters u ∈ [0, 1]^dim of a point X of the DEFORMED domain, F(u) = X, so
 * that a user can grab the deformed surface anywhere (the constraint then is "the point at u moves to X′").
 *
 * Robust start: the caller's guess, then the nearest samples of a coarse parameter grid (several are tried). Iteration: damped Newton on
 * the analytic Jacobian (check/jacobian.ts), i.e. Levenberg–Marquardt steps (JᵀJ + λI) δ = −Jᵀ(F(u) − X) with
 * λ = 0 (pure Newton) while it reduces ‖F − X‖, increased otherwise, each step projected back onto the box
 * [0, 1]^dim. Outcomes are reported, never guessed: `converged` (‖F(u) − X‖ ≤ tolerance), `outside` (the
 * closest point found lies on the boundary of the domain: X is most likely not in the deformed domain), or
 * `not-converged` (stuck in a local minimum, e.g. near a fold). Where the map folds, X can have several preimages;
 * the one reached from the nearest sample is returned.
 */
import { FfdError } from '../errors';
import { evaluateGrid } from '../lattice/evaluate';
import { evaluationControl, sampleAt } from '../lattice/grid';
import type { Lattice } from '../lattice/lattice';
import { evaluateJacobian } from '../check/jacobian';

export interface InvertOptions {
  /** Distance counted as a hit (default 1e-12·max(1, largest |coordinate| of the deformed control points)). */
  tolerance?: number;
  /** Iterations per start (default 60). */
  maxIterations?: number;
  /** Coarse grid samples per axis (default 2·(size − 1) + 1, at least 5). */
  samples?: number;
  /** How many of the nearest samples to start from (default 4). */
  starts?: number;
  /** A starting guess tried first (normalised parameters). */
  start?: ArrayLike<number>;
}

export type InvertStatus = 'converged' | 'outside' | 'not-converged';

export interface InvertResult {
  /** Best parameters found (normalised, in [0, 1]). */
  params: Float64Array;
  /** F(params). */
  point: Float64Array;
  /** ‖F(params) − X‖. */
  distance: number;
  /** Iterations over all starts. */
  iterations: number;
  converged: boolean;
  status: InvertStatus;
}

/**
 * Finds u with F(u) = X (see the module doc): from `start` first when given, then (only if that does not converge)
 * from the nearest samples of the coarse grid. Throws FfdError when X is not dim finite numbers or an option is
 * invalid. Allocates the result (and the coarse grid when it is needed); the iterations allocate nothing.
 */
export function invertPoint(lattice: Lattice, X: ArrayLike<number>, options: InvertOptions = {}): InvertResult {
  const dim = lattice.dim;
  if (!X || typeof X !== 'object' || X.length !== dim) throw new FfdError('point', X, `must be ${dim} coordinates`);
  for (let c = 0; c < dim; c++)
    if (typeof X[c] !== 'number' || !Number.isFinite(X[c])) throw new FfdError(`point[${c}]`, X[c], 'must be a finite number');
  const { ctrl, comps } = evaluationControl(lattice, 'deformed');
  let scale = 1;
  for (let i = 0; i < lattice.base.length; i++) scale = Math.max(scale, Math.abs(lattice.base[i] + lattice.displacements[i]));
  const tol = options.tolerance ?? 1e-12 * scale;
  if (!(tol > 0) || !Number.isFinite(tol)) throw new FfdError('tolerance', tol, 'must be a positive number');
  const maxIt = options.maxIterations ?? 60;
  if (!Number.isInteger(maxIt) || maxIt < 1) throw new FfdError('maxIterations', maxIt, 'must be a positive integer');
  const nStarts = options.starts ?? 4;
  if (!Number.isInteger(nStarts) || nStarts < 1) throw new FfdError('starts', nStarts, 'must be a positive integer');
  const counts = lattice.size.map((s) => {
    const c = options.samples ?? Math.max(5, 2 * (s - 1) + 1);
    if (!Number.isInteger(c) || c < 2) throw new FfdError('samples', c, 'must be an integer of at least 2');
    return c;
  });

  const u = new Float64Array(3), trial = new Float64Array(3), F = new Float64Array(3), Ft = new Float64Array(3);
  const J = new Float64Array(9), Jt = new Float64Array(9), step = new Float64Array(3);
  const outParams = new Float64Array(dim), outPoint = new Float64Array(dim);
  let outDist = Infinity, iterations = 0;
  const startList: number[] = [];
  if (options.start !== undefined) {
    const s = options.start;
    if (!s || s.length !== dim) throw new FfdError('start', s, `must be ${dim} normalised parameters`);
    for (let a = 0; a < dim; a++) if (!(s[a] >= 0 && s[a] <= 1)) throw new FfdError(`start[${a}]`, s[a], 'must be a number in [0, 1]');
    startList.push(-2);
  }
  // The coarse grid is evaluated only when the given start does not converge (the page starts from the nearest
  // drawn sample, so a pick costs the iterations only, whatever the lattice's size).
  let coarseTried = false;
  for (let si = 0; ; si++) {
    if (si === startList.length) {
      if (coarseTried) break;
      coarseTried = true;
      for (const b of nearestSamples(lattice, counts, X, nStarts)) if (b >= 0) startList.push(b);
      if (si === startList.length) break;
    }
    const s = startList[si];
    if (s === -2) for (let a = 0; a < dim; a++) u[a] = options.start![a];
    else {
      let rest = s;
      for (let a = dim - 1; a >= 0; a--) {
        u[a] = sampleAt(rest % counts[a], counts[a]);
        rest = Math.floor(rest / counts[a]);
      }
    }
    evaluateJacobian(lattice, ctrl, comps, u, 0, F, 0, J, 0);
    let r2 = dist2(F, X, dim);
    let lambda = 0;
    for (let it = 0; it < maxIt && r2 > tol * tol; it++) {
      iterations++;
      let improved = false;
      for (let tries = 0; tries < 12; tries++) {
        if (!lmStep(J, F, X, dim, lambda, step)) {
          lambda = lambda === 0 ? 1e-6 * jtjScale(J, dim) : lambda * 10;
          continue;
        }
        for (let a = 0; a < dim; a++) trial[a] = Math.min(1, Math.max(0, u[a] + step[a]));
        evaluateJacobian(lattice, ctrl, comps, trial, 0, Ft, 0, Jt, 0);
        const t2 = dist2(Ft, X, dim);
        if (t2 < r2) {
          u.set(trial);
          F.set(Ft);
          J.set(Jt);
          r2 = t2;
          lambda = lambda / 10 < 1e-12 * jtjScale(J, dim) ? 0 : lambda / 10;
          improved = true;
          break;
        }
        lambda = lambda === 0 ? 1e-6 * jtjScale(J, dim) : lambda * 10;
      }
      if (!improved) break;
    }
    const d = Math.sqrt(r2);
    if (d < outDist) {
      outDist = d;
      for (let a = 0; a < dim; a++) {
        outParams[a] = u[a];
        outPoint[a] = F[a];
      }
    }
    if (outDist <= tol) break;
  }
  const converged = outDist <= tol;
  let onBoundary = false;
  for (let a = 0; a < dim; a++) if (outParams[a] === 0 || outParams[a] === 1) onBoundary = true;
  const status: InvertStatus = converged ? 'converged' : onBoundary ? 'outside' : 'not-converged';
  return { params: outParams, point: outPoint, distance: outDist, iterations, converged, status };
}

/** Flat indices of the nStarts samples of a `counts` grid nearest to X (−1 where there are fewer). Allocates the grid. */
function nearestSamples(lattice: Lattice, counts: readonly number[], X: ArrayLike<number>, nStarts: number): Int32Array {
  const dim = lattice.dim;
  const grid = evaluateGrid(lattice, counts);
  const total = grid.length / dim;
  const best = new Int32Array(nStarts).fill(-1);
  const bestD = new Float64Array(nStarts).fill(Infinity);
  for (let i = 0; i < total; i++) {
    let d = 0;
    for (let c = 0; c < dim; c++) d += (grid[i * dim + c] - X[c]) ** 2;
    if (d < bestD[nStarts - 1]) {
      let j = nStarts - 1;
      while (j > 0 && bestD[j - 1] > d) {
        bestD[j] = bestD[j - 1];
        best[j] = best[j - 1];
        j--;
      }
      bestD[j] = d;
      best[j] = i;
    }
  }
  return best;
}

function dist2(F: Float64Array, X: ArrayLike<number>, dim: number): number {
  let s = 0;
  for (let c = 0; c < dim; c++) s += (F[c] - X[c]) ** 2;
  return s;
}

function jtjScale(J: Float64Array, dim: number): number {
  let s = 0;
  for (let i = 0; i < dim * dim; i++) s += J[i] * J[i];
  return s > 0 ? s : 1;
}

/**
 * δ from (JᵀJ + λI) δ = −Jᵀ(F − X) (λ = 0: the Newton step J δ = −(F − X)). Writes δ; false when singular.
 * Allocates nothing.
 */
function lmStep(J: Float64Array, F: Float64Array, X: ArrayLike<number>, dim: number, lambda: number, out: Float64Array): boolean {
  // A = JᵀJ + λI, g = −Jᵀ r (J row-major: J[c*dim + a] = ∂F_c/∂u_a).
  let a00 = lambda, a01 = 0, a02 = 0, a11 = lambda, a12 = 0, a22 = lambda;
  let g0 = 0, g1 = 0, g2 = 0;
  for (let c = 0; c < dim; c++) {
    const r = F[c] - X[c];
    const j0 = J[c * dim], j1 = J[c * dim + 1], j2 = dim === 3 ? J[c * dim + 2] : 0;
    a00 += j0 * j0;
    a01 += j0 * j1;
    a11 += j1 * j1;
    g0 -= j0 * r;
    g1 -= j1 * r;
    if (dim === 3) {
      a02 += j0 * j2;
      a12 += j1 * j2;
      a22 += j2 * j2;
      g2 -= j2 * r;
    }
  }
  if (dim === 2) {
    const det = a00 * a11 - a01 * a01;
    if (!(Math.abs(det) > 1e-300) || !Number.isFinite(det)) return false;
    out[0] = (g0 * a11 - g1 * a01) / det;
    out[1] = (a00 * g1 - a01 * g0) / det;
  } else {
    const c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    const det = a00 * c00 + a01 * c01 + a02 * c02;
    if (!(Math.abs(det) > 1e-300) || !Number.isFinite(det)) return false;
    const c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    out[0] = (c00 * g0 + c01 * g1 + c02 * g2) / det;
    out[1] = (c01 * g0 + c11 * g1 + c12 * g2) / det;
    out[2] = (c02 * g0 + c12 * g1 + c22 * g2) / det;
  }
  return Number.isFinite(out[0]) && Number.isFinite(out[1]) && (dim === 2 || Number.isFinite(out[2]));
}
