/**
 * det J on a grid in the separable order of the core's `fast` evaluator and of the GPU Jacobian pass
 * (shaders/ffd_jacobian.wgsl): the lattice in a 3-axis form (a 2D lattice gets a trivial leading axis of degree 0),
 * axes 0 and 1 collapsed once per output row into value, ∂/∂s0 and ∂/∂s1 per control column, then each point sums
 * degree + 1 terms of the last axis. NURBS: X = A/W and ∂X/∂s = (∂A/∂s − X ∂W/∂s) / W. The same det J as the
 * per-point tensor sum to ~1e-15 relative, rounded differently: the f64 reference the GPU pass is checked against.
 */
import { axisBasisTable } from '../lattice/basis-table';
import type { Lattice } from '../lattice/lattice';
import { powerOfTwoScale } from '../lattice/weights';

/** One axis of the 3-axis form: per sample its span and degree + 1 basis values and derivatives d/ds. */
interface Axis {
  readonly degree: number;
  /** Control points along the axis. */
  readonly size: number;
  /** Samples along the axis. */
  readonly count: number;
  readonly spans: Int32Array;
  readonly values: Float64Array;
  readonly derivs: Float64Array;
}

const TRIVIAL: Axis = { degree: 0, size: 1, count: 1, spans: new Int32Array([0]), values: new Float64Array([1]), derivs: new Float64Array([0]) };

function axis(lattice: Lattice, a: number, count: number): Axis {
  const t = axisBasisTable(lattice, a, count, true);
  return { degree: t.degree, size: lattice.size[a], count, spans: t.spans, values: t.values, derivs: t.derivs! };
}

/**
 * Writes det(∂X/∂s) · scale for every sample of the counts grid (validated by the caller) into out, in the order
 * of evaluateGrid. Allocates the basis tables, the homogeneous control points and one row buffer.
 */
export function separableJacobianGrid(lattice: Lattice, counts: readonly number[], scale: number, out: Float64Array | Float32Array): void {
  const dim = lattice.dim;
  const [t0, t1, t2] = dim === 2 ? [TRIVIAL, axis(lattice, 0, counts[0]), axis(lattice, 1, counts[1])] : [0, 1, 2].map((a) => axis(lattice, a, counts[a]));
  const n1 = t1.size;
  const n2 = t2.size;
  const p0 = t0.degree;
  const p1 = t1.degree;
  const p2 = t2.degree;
  // Homogeneous deformed control points (w·P, w), 4 numbers each, in the 3-axis index order.
  const count = lattice.base.length / dim;
  const h = new Float64Array(count * 4);
  const ws = lattice.weights ? powerOfTwoScale(lattice.weights) : 1;
  for (let i = 0; i < count; i++) {
    const w = lattice.weights ? lattice.weights[i] * ws : 1;
    for (let c = 0; c < dim; c++) h[i * 4 + c] = w * (lattice.base[i * dim + c] + lattice.displacements[i * dim + c]);
    h[i * 4 + 3] = w;
  }
  // One row: value, ∂/∂s0, ∂/∂s1 for every control column k (4 numbers each).
  const line = new Float64Array(n2 * 12);
  const rational = lattice.weights !== null;
  const x = new Float64Array(4);
  const dx = new Float64Array(16);
  let o = 0;
  for (let a = 0; a < t0.count; a++) {
    const i0 = t0.spans[a] - p0;
    for (let b = 0; b < t1.count; b++) {
      const j0 = t1.spans[b] - p1;
      line.fill(0);
      for (let i = 0; i <= p0; i++) {
        const ni = t0.values[a * (p0 + 1) + i];
        const di = t0.derivs[a * (p0 + 1) + i];
        for (let j = 0; j <= p1; j++) {
          const nj = t1.values[b * (p1 + 1) + j];
          const dj = t1.derivs[b * (p1 + 1) + j];
          const wv = ni * nj;
          const w0 = di * nj;
          const w1 = ni * dj;
          let src = ((i0 + i) * n1 + j0 + j) * n2 * 4;
          for (let k = 0; k < n2; k++, src += 4)
            for (let c = 0; c < 4; c++) {
              const v = h[src + c];
              line[k * 12 + c] += wv * v;
              line[k * 12 + 4 + c] += w0 * v;
              line[k * 12 + 8 + c] += w1 * v;
            }
        }
      }
      for (let c2 = 0; c2 < t2.count; c2++) {
        const k0 = t2.spans[c2] - p2;
        x.fill(0);
        dx.fill(0);
        for (let k = 0; k <= p2; k++) {
          const n = t2.values[c2 * (p2 + 1) + k];
          const d = t2.derivs[c2 * (p2 + 1) + k];
          const l = (k0 + k) * 12;
          for (let c = 0; c < 4; c++) {
            x[c] += n * line[l + c];
            dx[c] += n * line[l + 4 + c]; // ∂/∂s0
            dx[4 + c] += n * line[l + 8 + c]; // ∂/∂s1
            dx[8 + c] += d * line[l + c]; // ∂/∂s2
          }
        }
        if (rational) {
          const w = x[3];
          for (let q = 0; q < 3; q++)
            for (let c = 0; c < 3; c++) dx[q * 4 + c] = (dx[q * 4 + c] - (x[c] / w) * dx[q * 4 + 3]) / w;
        }
        let det: number;
        if (dim === 3) {
          // det[X_0 X_1 X_2] = X_0 · (X_1 × X_2)
          det =
            dx[0] * (dx[5] * dx[10] - dx[6] * dx[9]) -
            dx[1] * (dx[4] * dx[10] - dx[6] * dx[8]) +
            dx[2] * (dx[4] * dx[9] - dx[5] * dx[8]);
        } else det = dx[4] * dx[9] - dx[8] * dx[5];
        out[o++] = det * scale;
      }
    }
  }
}
