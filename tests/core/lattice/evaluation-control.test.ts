// The control data the evaluators read (lattice/grid.ts): evaluationControl's layout from its definition, and
// updateEvaluationControl, which writes again only the control points a step moves — the same bits as
// evaluationControl of the moved lattice, on random lattices of every basis (NURBS: homogeneous, scaled weights).
import { describe, expect, it } from 'vitest';
import { evaluationControl, updateEvaluationControl } from '../../../src/core/lattice/grid';
import { controlCount } from '../../../src/core';
import { mulberry32, randomLattice } from '../../util/random-lattice';

describe('evaluationControl', () => {
  it('polynomial bases: base + displacement per control point; NURBS: (w·P, w) with the weights scaled by one power of two', () => {
    for (let seed = 1; seed <= 30; seed++) {
      const l = randomLattice(seed);
      const dim = l.dim;
      const { ctrl, comps } = evaluationControl(l, 'deformed');
      const w = l.weights;
      expect(comps).toBe(w ? dim + 1 : dim);
      const scale = w ? ctrl[dim] / w[0] : 1;
      if (w) expect(Number.isInteger(Math.log2(scale))).toBe(true);
      for (let i = 0; i < controlCount(l); i++) {
        const wi = w ? w[i] * scale : 1;
        for (let c = 0; c < dim; c++) expect(ctrl[i * comps + c]).toBe((l.base[i * dim + c] + l.displacements[i * dim + c]) * wi);
        if (w) expect(ctrl[i * comps + dim]).toBe(wi);
      }
    }
  });

  it('polynomial bases, every output: base + ΔP, base, ΔP (an absent term adds +0), signed zeros included', () => {
    for (let seed = 1; seed <= 30; seed++) {
      const l = randomLattice(seed);
      if (l.weights) continue;
      l.base[1] = -0;
      l.displacements[0] = -0;
      l.displacements[1] = 0;
      const b = l.base;
      const d = l.displacements;
      const want = { deformed: (k: number) => b[k] + d[k], undeformed: (k: number) => b[k] + 0, displacement: (k: number) => 0 + d[k] };
      for (const output of ['deformed', 'undeformed', 'displacement'] as const) {
        const { ctrl } = evaluationControl(l, output);
        for (let k = 0; k < ctrl.length; k++) expect(Object.is(ctrl[k], want[output](k)), `seed ${seed} ${output} [${k}]`).toBe(true);
      }
    }
  });

  it('updateEvaluationControl after a step that moves a few control points: the bits of a fresh evaluationControl, every output', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const l = randomLattice(seed);
      const rand = mulberry32(seed + 1000);
      const n = controlCount(l);
      const moved = [...new Set(Array.from({ length: 3 }, () => Math.floor(rand() * n)))];
      for (const output of ['deformed', 'undeformed', 'displacement'] as const) {
        const { ctrl } = evaluationControl(l, output);
        const d = l.displacements;
        const saved = Float64Array.from(d);
        for (const i of moved) for (let c = 0; c < l.dim; c++) d[i * l.dim + c] += rand() - 0.5;
        updateEvaluationControl(l, output, ctrl, moved);
        expect(Array.from(ctrl), `seed ${seed} ${output}`).toEqual(Array.from(evaluationControl(l, output).ctrl));
        d.set(saved);
      }
    }
  });
});
