/**
 * Fold-free direct manipulation (src/core/manip/no-fold.ts, docs/mathematics.md#fold-free-direct-manipulation):
 * on drags where the plain minimum-norm step folds, the noFold step is certified injective, an independent dense
 * det J sampling finds no sample ≤ 0, and 1 % more of the step is no longer proven.
 *
 * The independent sampler is written here from the partial derivatives of the uniform cubic B-spline basis on a
 * span, t ∈ [0, 1]: N = ((1−t)³, 3t³ − 6t² + 4, −3t³ + 3t² + 3t + 1, t³)/6 (the "uniform" knots' lattice of size n
 * has n − 3 spans over the domain); it shares no code with check/certify.ts or check/jacobian*.ts.
 */
import { describe, expect, it } from 'vitest';
import {
  certifyJacobian,
  directManipulationSolver,
  controlCount,
  controlIndex,
  createLattice,
  evaluateAtNormalised,
  sampleJacobian,
  solveDirectManipulation,
  type Lattice,
  type ManipConstraint,
} from '../../../src/core';
import { jacobianDeterminantPatch } from '../../../src/core/check/jacobian-patch';
import { cellCounts, movedCells } from '../../../src/core/check/lattice-cells';
import { mulberry32, randomKnots } from '../../util/random-lattice';

function cubic(t: number, out: Float64Array, d: Float64Array): void {
  const s = 1 - t;
  out[0] = (s * s * s) / 6;
  out[1] = (3 * t * t * t - 6 * t * t + 4) / 6;
  out[2] = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6;
  out[3] = (t * t * t) / 6;
  d[0] = (-s * s) / 2;
  d[1] = (3 * t * t - 4 * t) / 2;
  d[2] = (-3 * t * t + 2 * t + 1) / 2;
  d[3] = (t * t) / 2;
}

/** Span and local parameter of sample a of n on an axis with `spans` uniform spans. */
function spanOf(a: number, n: number, spans: number): [number, number] {
  const x = (a / (n - 1)) * spans;
  const k = Math.min(spans - 1, Math.floor(x));
  return [k, x - k];
}

/** The smallest det J (w.r.t. the knot parameters) of a 2D uniform cubic lattice on an n × n grid. */
function minDet2(l: Lattice, n: number): number {
  const [n0, n1] = l.size;
  const sp0 = n0 - 3, sp1 = n1 - 3;
  const P = (i: number, j: number, c: number) => l.base[(i * n1 + j) * 2 + c] + l.displacements[(i * n1 + j) * 2 + c];
  const Nu = new Float64Array(4), Du = new Float64Array(4), Nv = new Float64Array(4), Dv = new Float64Array(4);
  const A = new Float64Array(n1 * 2), Au = new Float64Array(n1 * 2);
  const vs = Array.from({ length: n }, (_, b) => spanOf(b, n, sp1));
  let min = Infinity;
  for (let a = 0; a < n; a++) {
    const [k, t] = spanOf(a, n, sp0);
    cubic(t, Nu, Du);
    for (let j = 0; j < n1; j++)
      for (let c = 0; c < 2; c++) {
        let s = 0, su = 0;
        for (let r = 0; r < 4; r++) {
          s += Nu[r] * P(k + r, j, c);
          su += Du[r] * P(k + r, j, c);
        }
        A[j * 2 + c] = s;
        Au[j * 2 + c] = su;
      }
    for (let b = 0; b < n; b++) {
      const [m, w] = vs[b];
      cubic(w, Nv, Dv);
      let xu = 0, yu = 0, xv = 0, yv = 0;
      for (let r = 0; r < 4; r++) {
        xu += Nv[r] * Au[(m + r) * 2];
        yu += Nv[r] * Au[(m + r) * 2 + 1];
        xv += Dv[r] * A[(m + r) * 2];
        yv += Dv[r] * A[(m + r) * 2 + 1];
      }
      min = Math.min(min, xu * yv - xv * yu);
    }
  }
  return min;
}

/** The smallest det J of a 3D uniform cubic lattice on an n³ grid (the sums over the first two axes collapsed per (a, b)). */
function minDet3(l: Lattice, n: number): number {
  const [n0, n1, n2] = l.size;
  const sp = [n0 - 3, n1 - 3, n2 - 3];
  const P = (i: number, j: number, k: number, c: number) => {
    const f = ((i * n1 + j) * n2 + k) * 3 + c;
    return l.base[f] + l.displacements[f];
  };
  const N = [0, 1, 2].map(() => new Float64Array(4)), D = [0, 1, 2].map(() => new Float64Array(4));
  const samples = [0, 1, 2].map((a) => Array.from({ length: n }, (_, b) => spanOf(b, n, sp[a])));
  // S[o·9 + c·3 + col]: Σ_(r,q) of ∂_u-, ∂_v- and plain basis products times P_(·,·,o), per control layer o.
  const S = new Float64Array(n2 * 9);
  let min = Infinity;
  for (let a = 0; a < n; a++) {
    const [ka, ta] = samples[0][a];
    cubic(ta, N[0], D[0]);
    for (let b = 0; b < n; b++) {
      const [kb, tb] = samples[1][b];
      cubic(tb, N[1], D[1]);
      S.fill(0);
      for (let o = 0; o < n2; o++)
        for (let r = 0; r < 4; r++)
          for (let q = 0; q < 4; q++)
            for (let c = 0; c < 3; c++) {
              const p = P(ka + r, kb + q, o, c);
              S[o * 9 + c * 3] += D[0][r] * N[1][q] * p;
              S[o * 9 + c * 3 + 1] += N[0][r] * D[1][q] * p;
              S[o * 9 + c * 3 + 2] += N[0][r] * N[1][q] * p;
            }
      for (let e = 0; e < n; e++) {
        const [ke, te] = samples[2][e];
        cubic(te, N[2], D[2]);
        const J = [0, 0, 0, 0, 0, 0, 0, 0, 0];
        for (let o = 0; o < 4; o++)
          for (let c = 0; c < 3; c++) {
            const g = (ke + o) * 9 + c * 3;
            J[c * 3] += N[2][o] * S[g];
            J[c * 3 + 1] += N[2][o] * S[g + 1];
            J[c * 3 + 2] += D[2][o] * S[g + 2];
          }
        const det = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) + J[2] * (J[3] * J[7] - J[4] * J[6]);
        min = Math.min(min, det);
      }
    }
  }
  return min;
}

function uniformCubic(dim: 2 | 3, n: number): Lattice {
  return createLattice({ dim, size: Array(dim).fill(n), basis: 'bspline', degree: 3, knots: 'uniform' });
}

/** The lattice at fraction s of a result's delta. */
function at(l: Lattice, delta: Float64Array, s: number): Lattice {
  return { ...l, displacements: l.displacements.map((d, i) => d + s * delta[i]) };
}

const centreDrag2: ManipConstraint[] = [{ at: [0.5, 0.5], by: [1.5, 0] }];

describe('noFold on a 6×6 uniform cubic lattice, the centre dragged by 1.5 spacings', () => {
  const l = uniformCubic(2, 6); // frame 5 × 5: spacing 1

  it('the plain minimum-norm step folds (certified and sampled)', () => {
    const plain = solveDirectManipulation(l, centreDrag2);
    expect(plain.fold).toBeNull();
    const m = { ...l, displacements: plain.displacements };
    expect(certifyJacobian(m).verdict).toBe('folded');
    expect(minDet2(m, 400)).toBeLessThanOrEqual(0);
  });

  it('the noFold step is certified injective, no sample of a 2000×2000 det J grid is ≤ 0, and 1 % more is not proven', () => {
    const r = solveDirectManipulation(l, centreDrag2, { noFold: true });
    const f = r.fold!;
    expect(f.status).toBe('stopped');
    expect(f.test).toBe('certified-det-j');
    expect(f.undecided).toBe(false);
    expect(f.stop!.verdict).toBe('folded');
    expect(f.fraction).toBeGreaterThan(0.5);
    expect(f.fraction).toBeLessThan(1);
    const m = { ...l, displacements: r.displacements };
    expect(certifyJacobian(m).verdict).toBe('proven-injective-locally');
    expect(f.certified!.verdict).toBe('proven-injective-locally');
    expect(minDet2(m, 2000)).toBeGreaterThan(0);
    // Within 1 % of the largest proven step: 1.01·s is not certified, and the dense sampling folds there.
    const plain = solveDirectManipulation(l, centreDrag2);
    const beyond = at(l, plain.delta, f.fraction * 1.01);
    expect(certifyJacobian(beyond).verdict).not.toBe('proven-injective-locally');
    expect(minDet2(beyond, 2000)).toBeLessThanOrEqual(0);
  });

  it('the constraints are met at the fraction: the point moves by s·ΔQ, the residual is (1 − s)·|ΔQ|', () => {
    const r = solveDirectManipulation(l, centreDrag2, { noFold: true });
    const s = r.fold!.fraction;
    const p0 = evaluateAtNormalised(l, [0.5, 0.5]);
    const p1 = evaluateAtNormalised({ ...l, displacements: r.displacements }, [0.5, 0.5]);
    expect(p1[0] - p0[0]).toBeCloseTo(1.5 * s, 12);
    expect(p1[1] - p0[1]).toBeCloseTo(0, 12);
    expect(r.achieved[0]).toBeCloseTo(1.5 * s, 12);
    expect(r.residual).toBeCloseTo(1.5 * (1 - s), 12);
    expect(r.exact).toBe(false);
  });

  it('undecided: with no subdivision the certified test gives up earlier; the last proven step is kept and the report says so', () => {
    const r = solveDirectManipulation(l, centreDrag2, { noFold: { maxSubdivisions: 0 } });
    const f = r.fold!;
    const full = solveDirectManipulation(l, centreDrag2, { noFold: true }).fold!;
    expect(f.undecided).toBe(true);
    expect(f.stop!.verdict).toBe('undecided');
    expect(f.claim).toContain('undecided');
    expect(f.fraction).toBeLessThan(full.fraction);
    const m = { ...l, displacements: r.displacements };
    expect(certifyJacobian(m, { maxSubdivisions: 0 }).verdict).toBe('proven-injective-locally');
    expect(certifyJacobian(at(l, solveDirectManipulation(l, centreDrag2).delta, f.stop!.fraction), { maxSubdivisions: 0 }).verdict).toBe('undecided');
  });

  it('a small drag is proven whole by the displacement bound (uniform cubic) and by the certificate (Bernstein)', () => {
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.2, 0.1] }], { noFold: true });
    expect([r.fold!.status, r.fold!.test, r.fold!.fraction, r.fold!.certifications]).toEqual(['full', 'displacement-bound', 1, 0]);
    expect(r.exact).toBe(true);
    const plain = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.2, 0.1] }]);
    expect(Array.from(r.displacements)).toEqual(Array.from(plain.displacements));
    const bz = createLattice({ size: [4, 4] });
    const b = solveDirectManipulation(bz, [{ at: [0.5, 0.5], by: [0.3, 0.2] }], { noFold: true });
    expect([b.fold!.status, b.fold!.test, b.fold!.fraction]).toEqual(['full', 'certified-det-j', 1]);
  });

  it('a lattice that is folded before the step: s = 0, nothing applied, the report says why', () => {
    const disp = new Float64Array(l.displacements.length);
    disp[controlIndex(l, 2, 2) * 2] = 2.5; // [2;2] pulled past [3;2] and [4;2]: folded
    const folded = { ...l, displacements: disp };
    expect(certifyJacobian(folded).verdict).toBe('folded');
    const r = solveDirectManipulation(folded, [{ at: [0.2, 0.8], by: [0.1, 0] }], { noFold: true });
    expect(r.fold!.status).toBe('start-not-proven');
    expect(r.fold!.fraction).toBe(0);
    expect(r.fold!.claim).toMatch(/^the lattice before the step is not certified fold-free/);
    expect(Array.from(r.displacements)).toEqual(Array.from(disp));
    expect(Array.from(r.delta).every((x) => x === 0)).toBe(true);
  });

  it('rejects a malformed noFold option, naming the field', () => {
    expect(() => solveDirectManipulation(l, centreDrag2, { noFold: 'yes' as never })).toThrow(/noFold/);
  });
});

describe('noFold in 3D: a 6×6×6 uniform cubic lattice, the centre dragged by 1.5 spacings', () => {
  const l = uniformCubic(3, 6);
  const drag: ManipConstraint[] = [{ at: [0.5, 0.5, 0.5], by: [1.5, 0, 0] }];

  it('the plain step folds; the noFold step is certified, a 150³ det J sampling finds no sample ≤ 0, 1 % more is not proven', () => {
    const plain = solveDirectManipulation(l, drag);
    expect(certifyJacobian({ ...l, displacements: plain.displacements }).verdict).toBe('folded');
    const r = solveDirectManipulation(l, drag, { noFold: true });
    const f = r.fold!;
    expect(f.status).toBe('stopped');
    expect(f.fraction).toBeGreaterThan(0.3);
    const m = { ...l, displacements: r.displacements };
    expect(certifyJacobian(m).verdict).toBe('proven-injective-locally');
    expect(minDet3(m, 150)).toBeGreaterThan(0);
    const beyond = at(l, plain.delta, f.fraction * 1.01);
    expect(certifyJacobian(beyond).verdict).not.toBe('proven-injective-locally');
    expect(minDet3(beyond, 150)).toBeLessThanOrEqual(0);
    expect(minDet3({ ...l, displacements: plain.displacements }, 60)).toBeLessThanOrEqual(0);
  }, 60_000);
});

describe('noFold on a NURBS lattice (the displacement bound does not apply)', () => {
  it('a 5×5 cubic NURBS lattice with unequal weights: the plain drag folds, the noFold step is certified and unfolded on a 600×600 grid', () => {
    const size = [5, 5];
    const weights = Array.from({ length: 25 }, (_, i) => 1 + 0.5 * Math.sin(1.3 * i));
    const l = createLattice({ size, basis: 'nurbs', degree: 3, weights, frame: { origin: [0, 0], axes: [[4, 0], [0, 4]] } });
    expect(controlCount(l)).toBe(25);
    const drag: ManipConstraint[] = [{ at: [0.5, 0.5], by: [2.5, 1] }];
    const plain = solveDirectManipulation(l, drag);
    expect(certifyJacobian({ ...l, displacements: plain.displacements }).verdict).toBe('folded');
    const r = solveDirectManipulation(l, drag, { noFold: true });
    expect([r.fold!.status, r.fold!.test]).toEqual(['stopped', 'certified-det-j']);
    const m = { ...l, displacements: r.displacements };
    expect(certifyJacobian(m).verdict).toBe('proven-injective-locally');
    // The core's sampled det J (check/jacobian-grid.ts, pointwise evaluation: not the Bernstein expansion of certify).
    expect(sampleJacobian(m, { counts: [600, 600] }).foldedSamples).toBe(0);
    expect(certifyJacobian(at(l, plain.delta, r.fold!.fraction * 1.01)).verdict).not.toBe('proven-injective-locally');
  });
});

describe('noFold examines only the cells a step changes', () => {
  it('movedCells marks exactly the cells whose control net holds a moved point; the others keep their det J bit for bit', () => {
    const rand = mulberry32(5);
    for (let trial = 0; trial < 12; trial++) {
      const dim = trial % 3 === 0 ? 3 : 2;
      const degree = Array.from({ length: dim }, () => 1 + Math.floor(rand() * 3));
      const size = degree.map((p) => p + 2 + Math.floor(rand() * 3));
      const knots = size.map((n, a) => randomKnots(rand, n, degree[a]));
      const l = createLattice({ dim, size, degree, knots, basis: 'bspline' });
      const delta = new Float64Array(l.displacements.length);
      for (let m = 0; m < 2; m++) delta[Math.floor(rand() * controlCount(l)) * dim + Math.floor(rand() * dim)] = 0.3;
      const mask = movedCells(l, delta);
      const counts = cellCounts(l);
      expect(mask.length).toBe(counts.reduce((x, y) => x * y, 1));
      // Each axis's non-empty spans, found here from the knots.
      const spans = knots.map((k, a) => { const s: number[] = []; for (let i = degree[a]; i < size[a]; i++) if (k[i] < k[i + 1]) s.push(i); return s; });
      const moved = (i: number) => Array.from({ length: dim }, (_, c) => delta[i * dim + c]).some((x) => x !== 0);
      const moving = { ...l, displacements: l.displacements.map((d, i) => d + delta[i]) };
      for (let ci = 0; ci < mask.length; ci++) {
        const cell: number[] = [];
        for (let a = dim - 1, rest = ci; a >= 0; a--) { cell[a] = rest % counts[a]; rest = Math.floor(rest / counts[a]); }
        let touches = false;
        for (let i = 0; i < controlCount(l); i++) {
          if (!moved(i)) continue;
          const idx: number[] = [];
          for (let a = dim - 1, rest = i; a >= 0; a--) { idx[a] = rest % size[a]; rest = Math.floor(rest / size[a]); }
          if (idx.every((x, a) => x >= spans[a][cell[a]] - degree[a] && x <= spans[a][cell[a]])) touches = true;
        }
        expect(mask[ci], `cell ${cell}`).toBe(touches ? 1 : 0);
        if (!touches) expect(Array.from(jacobianDeterminantPatch(moving, cell).patch.c)).toEqual(Array.from(jacobianDeterminantPatch(l, cell).patch.c));
      }
    }
  });

  it('certifyJacobian with a cell mask: all cells give the full verdict; a mask without the folded cells is the caller\'s word; a wrong length is refused', () => {
    const l = uniformCubic(2, 6);
    const plain = solveDirectManipulation(l, centreDrag2);
    const folded = { ...l, displacements: plain.displacements };
    const all = new Uint8Array(cellCounts(l).reduce((x, y) => x * y, 1)).fill(1);
    const full = certifyJacobian(folded);
    const masked = certifyJacobian(folded, { cells: all });
    expect([masked.verdict, masked.cells, masked.location, masked.value]).toEqual([full.verdict, full.cells, full.location, full.value]);
    expect(certifyJacobian(folded, { cells: new Uint8Array(all.length) })).toMatchObject({ verdict: 'proven-injective-locally', cells: 0 });
    expect(() => certifyJacobian(folded, { cells: new Uint8Array(3) })).toThrow(/cells must have 9 numbers \(got 3\)/);
  });

  it('a drag\'s solver: every step equals the one-shot solve bit for bit; the start is certified once and a step examines the cells around the moved points only', () => {
    const l = uniformCubic(2, 16); // 13×13 cells
    const solver = directManipulationSolver(l, { noFold: true });
    const total = 13 * 13;
    let certified = 0, ours = 0, oneShot = 0;
    for (const by of [[0.3, 0.1], [1.2, 0.2], [1.6, -0.3], [2.2, 0.4]]) {
      const step = solver.solve([{ at: [0.5, 0.5], by }]);
      const one = solveDirectManipulation(l, [{ at: [0.5, 0.5], by }], { noFold: true });
      expect(Array.from(step.displacements)).toEqual(Array.from(one.displacements));
      expect(step.fold!.fraction).toBe(one.fold!.fraction);
      if (step.fold!.test === 'certified-det-j') {
        certified++;
        // The certificate of the applied step looked at the cells of the moved points' supports only: a cubic
        // point's 4×4 control net touches at most 7×7 cells.
        expect(step.fold!.certified!.cells).toBeLessThanOrEqual(49);
        expect(step.fold!.certified!.cells).toBeLessThan(total);
        expect(step.fold!.claim).toMatch(/cells whose control points move examined|stopped at/);
        // The whole lattice at the applied step, certified over every cell.
        expect(certifyJacobian({ ...l, displacements: step.displacements }).verdict).toBe('proven-injective-locally');
      }
      ours += step.fold!.certifications;
      oneShot += one.fold!.certifications;
    }
    expect(certified).toBeGreaterThanOrEqual(2);
    // The start's certificate is made once for the drag: at most one certificate more than the one-shot solves,
    // which certify the whole step before the start.
    expect(ours).toBeLessThanOrEqual(oneShot + 1);
  });
});
