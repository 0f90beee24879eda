import { describe, expect, it } from 'vitest';
import {
  continuityMask,
  controlCount,
  controlIndex,
  controlMultiIndex,
  createLattice,
  FfdError,
  evaluateAtNormalised,
  polygonArea,
  mapPoints,
  solveDirectManipulation,
  subdividedBox,
  meshVolume,
  type Lattice,
  type ManipOptions,
} from '../../../src/core';
import { mulberry32 } from '../../util/random-lattice';
import { applyEnergy, denseEnergy, denseMinimiser, energyOf, orthonormalRows, projectOut, Rows } from './smooth-dense';

type Con = { at: number[]; by: number[] };

/** Rows pinning every coordinate of the listed control points. */
function pinRows(R: Rows, l: Lattice, pinned: (m: number[]) => boolean): void {
  for (let i = 0; i < controlCount(l); i++) if (pinned(controlMultiIndex(l, i))) for (let a = 0; a < l.dim; a++) R.add([[i * l.dim + a, 1]]);
}

/** Checks the library's ΔP against the dense KKT minimiser and the optimality conditions. */
function checkMinimiser(l: Lattice, cons: Con[], options: ManipOptions, R: Rows, kind: 'norm' | 'membrane' | 'bending', lambda: number) {
  const r = solveDirectManipulation(l, cons, options);
  const W = denseEnergy(l, kind, lambda);
  const x = r.delta;
  const ref = denseMinimiser(W, R, l.dim);
  let diff = 0;
  for (let e = 0; e < x.length; e++) diff = Math.max(diff, Math.abs(x[e] - ref[e]));
  expect(diff).toBeLessThanOrEqual(1e-10);
  // KKT: feasible, and W x in the row space of the constraints.
  const { Q } = orthonormalRows(R);
  R.rows.forEach((row, k) => expect(Math.abs(row.reduce((s, v, e) => s + v * x[e], 0) - R.rhs[k])).toBeLessThanOrEqual(1e-10));
  const stat = projectOut(Q, applyEnergy(W, x, l.dim));
  expect(Math.max(...Array.from(stat, Math.abs))).toBeLessThanOrEqual(1e-10);
  // Random feasible perturbations raise the energy.
  const rand = mulberry32(7);
  const e0 = energyOf(W, x, l.dim);
  for (let t = 0; t < 5; t++) {
    const d = projectOut(Q, Float64Array.from(x, () => rand() - 0.5));
    const e1 = energyOf(W, x.map((v, e) => v + 1e-3 * d[e]), l.dim);
    expect(e1).toBeGreaterThan(e0);
  }
  return r;
}

const border = (l: Lattice) => (m: number[]) => m.some((v, a) => v === 0 || v === l.size[a] - 1);
const cons2: Con[] = [{ at: [0.4, 0.45], by: [0.3, -0.2] }, { at: [0.7, 0.6], by: [-0.1, 0.15] }];

describe('energies: the constrained minimisers of ‖ΔP‖²_W', () => {
  for (const kind of ['membrane', 'bending'] as const)
    for (const lambda of [1e-3, 0.5, 0])
      it(`${kind}, λ = ${lambda}, 7×6 cubic B-spline, border pinned`, () => {
        const l = createLattice({ size: [7, 6], basis: 'bspline', degree: 3 });
        const R = new Rows(controlCount(l) * 2);
        cons2.forEach((c) => R.addPoint(l, c.at, c.by));
        pinRows(R, l, border(l));
        const r = checkMinimiser(l, cons2, { energy: { kind, lambda }, pinBorder: true }, R, kind, lambda);
        expect(r.exact).toBe(true);
        expect(r.energy).toEqual({ kind, lambda });
      });

  it('membrane without pins (the default λ ties the translation null space), and bending in 3D with continuity 1', () => {
    const l = createLattice({ size: [5, 6], basis: 'bspline', degree: 2 });
    const R = new Rows(controlCount(l) * 2);
    cons2.forEach((c) => R.addPoint(l, c.at, c.by));
    checkMinimiser(l, cons2, { energy: { kind: 'membrane' } }, R, 'membrane', 1e-3);

    const l3 = createLattice({ dim: 3, size: [5, 5, 6], basis: 'bspline', degree: 2 });
    const c3: Con[] = [{ at: [0.5, 0.45, 0.5], by: [0.1, 0.2, -0.1] }];
    const R3 = new Rows(controlCount(l3) * 3);
    c3.forEach((c) => R3.addPoint(l3, c.at, c.by));
    pinRows(R3, l3, (m) => m.some((v, a) => v <= 1 || v >= l3.size[a] - 2));
    checkMinimiser(l3, c3, { energy: { kind: 'bending' }, continuity: 1 }, R3, 'bending', 1e-3);
  });

  it('norm with the other options is the same min-norm solution, through the weighted solve', () => {
    const l = createLattice({ size: [6, 6], basis: 'bspline', degree: 3 });
    const vertical: Con[] = cons2.map((c) => ({ at: c.at, by: [0, c.by[1]] }));
    const R = new Rows(controlCount(l) * 2);
    vertical.forEach((c) => R.addPoint(l, c.at, c.by));
    for (let i = 0; i < controlCount(l); i++) R.add([[i * 2, 1]]);
    const r = checkMinimiser(l, vertical, { lock: 'y' }, R, 'norm', 0);
    const plain = solveDirectManipulation(l, vertical);
    for (let e = 0; e < r.delta.length; e++) expect(Math.abs(r.delta[e] - plain.delta[e])).toBeLessThanOrEqual(1e-12);
  });

  it('λ = 0 where no pin removes the null space is refused, naming energy.lambda', () => {
    const l = createLattice({ size: [5, 5], basis: 'bspline', degree: 3 });
    expect(() => solveDirectManipulation(l, cons2, { energy: { kind: 'bending', lambda: 0 } })).toThrow(/energy\.lambda must be > 0 here/);
    expect(() => solveDirectManipulation(l, cons2, { energy: { kind: 'norm', lambda: 1 } })).toThrow(FfdError);
    expect(() => solveDirectManipulation(l, cons2, { energy: { kind: 'plate' as 'norm' } })).toThrow(/energy\.kind must be one of norm, membrane, bending/);
  });
});

describe('symmetry', () => {
  it('mirror x through the frame centre: ΔP_m(i) = R ΔP_i exactly, points on the plane stay on it, the minimiser of the tied problem', () => {
    const l = createLattice({ size: [7, 6], basis: 'bspline', degree: 3 });
    const c: Con[] = [{ at: [0.3, 0.5], by: [0.2, 0.25] }];
    const R = new Rows(controlCount(l) * 2);
    c.forEach((k) => R.addPoint(l, k.at, k.by));
    pinRows(R, l, border(l));
    for (let i = 0; i < controlCount(l); i++) {
      const [u, v] = controlMultiIndex(l, i);
      const j = controlIndex(l, 6 - u, v);
      if (u === 0 || u === 6 || v === 0 || v === 5) continue;
      if (j === i) R.add([[i * 2, 1]]);
      else if (i < j) {
        R.add([[j * 2, 1], [i * 2, 1]]);
        R.add([[j * 2 + 1, 1], [i * 2 + 1, -1]]);
      }
    }
    const r = checkMinimiser(l, c, { energy: { kind: 'bending' }, symmetry: { axis: 'x' }, pinBorder: true }, R, 'bending', 1e-3);
    for (let i = 0; i < controlCount(l); i++) {
      const [u, v] = controlMultiIndex(l, i);
      const j = controlIndex(l, 6 - u, v);
      expect(Math.abs(r.delta[j * 2] + r.delta[i * 2])).toBeLessThanOrEqual(1e-12);
      expect(Math.abs(r.delta[j * 2 + 1] - r.delta[i * 2 + 1])).toBeLessThanOrEqual(1e-12);
    }
    const p = evaluateAtNormalised({ ...l, displacements: r.displacements }, [0.7, 0.5]);
    const q = evaluateAtNormalised({ ...l, displacements: r.displacements }, [0.3, 0.5]);
    const centre = l.frame.origin[0] + l.frame.axes[0] / 2;
    expect(Math.abs(p[0] - (2 * centre - q[0]))).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(p[1] - q[1])).toBeLessThanOrEqual(1e-12);
  });

  it('an oblique plane (the diagonal of a square lattice) ties (i, j) to (j, i); 3D mirror z', () => {
    const l = createLattice({ size: [5, 5], basis: 'bspline', degree: 2 });
    const r = solveDirectManipulation(l, [{ at: [0.3, 0.6], by: [0.2, -0.1] }], { symmetry: { point: [0, 0], normal: [1, -1] } });
    for (let i = 0; i < 5; i++)
      for (let j = 0; j < 5; j++) {
        const a = controlIndex(l, i, j), b = controlIndex(l, j, i);
        expect(Math.abs(r.delta[a * 2] - r.delta[b * 2 + 1])).toBeLessThanOrEqual(1e-12);
        expect(Math.abs(r.delta[a * 2 + 1] - r.delta[b * 2])).toBeLessThanOrEqual(1e-12);
      }
    const l3 = createLattice({ dim: 3, size: [4, 4, 5] });
    const r3 = solveDirectManipulation(l3, [{ at: [0.4, 0.5, 0.2], by: [0.1, 0.1, 0.2] }], { symmetry: { axis: 'z' }, energy: { kind: 'membrane' } });
    for (let i = 0; i < controlCount(l3); i++) {
      const [u, v, w] = controlMultiIndex(l3, i);
      const j = controlIndex(l3, u, v, 4 - w);
      expect(r3.delta[j * 3 + 2] === -r3.delta[i * 3 + 2]).toBe(true);
      expect(r3.delta[j * 3] === r3.delta[i * 3]).toBe(true);
    }
  });

  it('a lattice not symmetric about the plane is refused, naming the control point without a mirror', () => {
    const l = createLattice({ size: [5, 5] });
    expect(() => solveDirectManipulation(l, cons2, { symmetry: { axis: 'x', at: 1.3 } })).toThrow(/control point \[0,0\] at \(0, 0\) has no mirror image/);
    expect(() => solveDirectManipulation(l, cons2, { symmetry: { axis: 'z' } })).toThrow(/symmetry\.axis must be one of x, y/);
  });
});

describe('continuity and locks', () => {
  it('C⁰/C¹/C² pin 1, 2, 3 rings on clamped knots and 3 on uniform cubic ones; the rings keep their displacements bit for bit', () => {
    const l = createLattice({ size: [8, 8], basis: 'bspline', degree: 3, displacements: Array.from({ length: 128 }, (_, i) => 0.01 * Math.sin(i)) });
    for (const c of [0, 1, 2] as const) {
      const mask = continuityMask(l, c);
      for (let i = 0; i < 64; i++) expect(mask[i]).toBe(controlMultiIndex(l, i).some((v) => v <= c || v >= 7 - c) ? 1 : 0);
      const r = solveDirectManipulation(l, [{ at: [0.5, 0.5], by: [0.2, 0.1] }], { continuity: c, energy: { kind: 'bending' } });
      for (let i = 0; i < 64; i++) if (mask[i]) for (let a = 0; a < 2; a++) expect(r.displacements[i * 2 + a]).toBe(l.displacements[i * 2 + a]);
    }
    const u = createLattice({ size: [9, 9], basis: 'bspline', knots: 'uniform', degree: 3 });
    for (const c of [0, 1, 2] as const) {
      const mask = continuityMask(u, c);
      for (let i = 0; i < 81; i++) expect(mask[i]).toBe(controlMultiIndex(u, i).some((v) => v <= 2 || v >= 6) ? 1 : 0);
    }
    const side = continuityMask(l, { u0: 1, v1: 0 });
    for (let i = 0; i < 64; i++) {
      const [a, b] = controlMultiIndex(l, i);
      expect(side[i]).toBe(a <= 1 || b === 7 ? 1 : 0);
    }
    expect(() => continuityMask(l, 3 as 2)).toThrow(/continuity must be 0, 1 or 2/);
    expect(() => continuityMask(l, { w0: 1 })).toThrow(/continuity must name sides among u0, u1, v0, v1/);
  });

  it('locks: locked coordinates stay exactly 0; per-point locks override the global one', () => {
    const l = createLattice({ dim: 3, size: [5, 5, 5], basis: 'bspline', degree: 2 });
    const r = solveDirectManipulation(l, [{ at: [0.5, 0.5, 0.5], by: [0.1, 0.2, 0.3] }], {
      lock: { axes: 'z', points: [{ point: [2, 2, 2], axes: 'xy' }] },
      energy: { kind: 'bending' },
    });
    const c = controlIndex(l, 2, 2, 2);
    for (let i = 0; i < 125; i++) {
      if (i === c) expect(r.delta[i * 3 + 2]).toBe(0);
      else {
        expect(r.delta[i * 3]).toBe(0);
        expect(r.delta[i * 3 + 1]).toBe(0);
      }
    }
    expect(r.delta[c * 3]).not.toBe(0);
    expect(() => solveDirectManipulation(l, cons2.map((k) => ({ at: [...k.at, 0.5], by: [...k.by, 0] })), { lock: 'q' })).toThrow(/lock must name the axes/);
  });
});

describe('linear constraints', () => {
  it('the barycentre of embedded points stays fixed to 1e-12, and is the KKT minimiser with its rows', () => {
    const l = createLattice({ size: [6, 6], basis: 'bspline', degree: 3 });
    const pts = [0.5, 0.5, 2, 1, 4, 4.5, 1.5, 3, 3.5, 3.2];
    const before = mapPoints(l, pts).points;
    const c: Con[] = [{ at: [0.3, 0.3], by: [0.3, 0.2] }];
    const r = solveDirectManipulation(l, c, { fixBarycentre: pts, energy: { kind: 'membrane' } });
    const after = mapPoints({ ...l, displacements: r.displacements }, pts).points;
    for (let a = 0; a < 2; a++) {
      let d = 0;
      for (let p = 0; p < 5; p++) d += (after[p * 2 + a] - before[p * 2 + a]) / 5;
      expect(Math.abs(d)).toBeLessThanOrEqual(1e-12);
    }
    expect(r.exact).toBe(true);
    expect(r.linear.map((x) => x.label)).toEqual(['barycentre x', 'barycentre y']);
  });

  it('area (2D) and volume (3D): the linearised row holds, the reported change is the exact one', () => {
    const l = createLattice({ size: [6, 6], basis: 'bspline', degree: 3 });
    const poly = [1, 1, 4, 1, 4, 4, 1, 4];
    const drag = [{ at: [0.2, 0.5], by: [-0.4, 0.1] }];
    const r = solveDirectManipulation(l, drag, { preserveArea: poly });
    const a0 = polygonArea(mapPoints(l, poly).points);
    const a1 = polygonArea(mapPoints({ ...l, displacements: r.displacements }, poly).points);
    expect(r.measure!.kind).toBe('area');
    expect(r.measure!.before).toBe(a0);
    expect(r.measure!.change).toBe(a1 - a0);
    expect(Math.abs(r.linear[0].residual)).toBeLessThanOrEqual(1e-12);
    const free = solveDirectManipulation(l, drag);
    const aFree = polygonArea(mapPoints({ ...l, displacements: free.displacements }, poly).points);
    expect(Math.abs(a1 - a0)).toBeLessThan(0.05 * Math.abs(aFree - a0));

    const l3 = createLattice({ dim: 3, size: [4, 4, 4], frame: { origin: [-1.5, -1.5, -1.5], axes: [[3, 0, 0], [0, 3, 0], [0, 0, 3]] } });
    const box = subdividedBox([2, 2, 2], 3);
    const r3 = solveDirectManipulation(l3, [{ at: [0.5, 0.5, 0.8], by: [0, 0, 0.3] }], { preserveVolume: box, energy: { kind: 'bending' } });
    const v1 = meshVolume({ positions: mapPoints({ ...l3, displacements: r3.displacements }, box.positions).points, indices: box.indices });
    expect(r3.measure!.after).toBe(v1);
    expect(Math.abs(r3.measure!.relative)).toBeLessThan(0.02);
    expect(() => solveDirectManipulation(l3, [{ at: [0.5, 0.5, 0.5], by: [0, 0, 0.1] }], { preserveArea: poly })).toThrow(/preserveArea needs a 2D lattice/);
  });
});
