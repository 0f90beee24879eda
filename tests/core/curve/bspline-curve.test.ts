import { describe, expect } from 'vitest';
import { test, fc } from '@fast-check/vitest';
import { FfdError } from '../../../src/core/errors';
import { clampedUniformKnots } from '../../../src/core/basis/knots';
import {
  type BSplineCurve,
  createBSplineCurve,
  curveDerivative,
  curveDomain,
  curvePoint,
  curvePointDeBoor,
  curveSize,
} from '../../../src/core/curve/bspline-curve';
import { MAX_CURVE_DIM } from '../../../src/core/limits';
import { bezierPoint, deCasteljau } from '../../../src/core/curve/bezier';
import { knotVectorArb } from '../../util/knot-arbitrary';

const SEED = 2017;
const coord = fc.double({ min: -10, max: 10, noNaN: true }).map((x) => x + 0);
const weight = fc.double({ min: 0.25, max: 4, noNaN: true });

const knotVector = knotVectorArb();

/** A random B-spline (rational or not) curve of dim 1..3 on a random knot vector. */
const curveArb = (rational: boolean | 'either' = 'either') =>
  fc
    .record({ kv: knotVector, dim: fc.integer({ min: 1, max: 3 }), r: fc.boolean() })
    .chain(({ kv, dim, r }) =>
      fc
        .record({
          points: fc.array(coord, { minLength: kv.n * dim, maxLength: kv.n * dim }),
          weights: fc.array(weight, { minLength: kv.n, maxLength: kv.n }),
        })
        .map(({ points, weights }) =>
          createBSplineCurve({
            dim,
            degree: kv.p,
            knots: kv.knots,
            points,
            weights: (rational === 'either' ? r : rational) ? weights : null,
          }),
        ),
    );

/** A curve with a parameter: random in the domain, at a domain knot, or at an end. */
const curveAndU = (rational: boolean | 'either' = 'either') =>
  curveArb(rational).chain((curve) => {
    const [a, b] = curveDomain(curve);
    const n = curveSize(curve);
    return fc
      .oneof(
        // f on a 2^-30 grid: no sub-normal offsets from a knot (A2.2 divides by span widths)
        fc.double({ min: 0, max: 1, noNaN: true }).map((f) => Math.min(b, a + (Math.round(f * 2 ** 30) / 2 ** 30) * (b - a))),
        fc.integer({ min: curve.degree, max: n }).map((i) => curve.knots[i]),
        fc.constantFrom(a, b),
      )
      .map((u) => ({ curve, u }));
  });

function scaleOf(points: ArrayLike<number>): number {
  let m = 1;
  for (let i = 0; i < points.length; i++) m = Math.max(m, Math.abs(points[i]));
  return m;
}

function thrown(fn: () => void): FfdError {
  try {
    fn();
  } catch (e) {
    expect(e).toBeInstanceOf(FfdError);
    return e as FfdError;
  }
  throw new Error('expected an FfdError, nothing was thrown');
}

const quarterCircle = (): BSplineCurve =>
  createBSplineCurve({
    dim: 2,
    degree: 2,
    knots: [0, 0, 0, 1, 1, 1],
    points: [1, 0, 1, 1, 0, 1],
    weights: [1, Math.SQRT1_2, 1],
  });

describe('createBSplineCurve', () => {
  test('defaults: clamped uniform knots, no weights; copies its inputs', () => {
    const pts = [0, 0, 1, 2, 3, 3, 4, 0, 5, 1];
    const curve = createBSplineCurve({ dim: 2, degree: 3, points: pts });
    expect(Array.from(curve.knots)).toEqual(Array.from(clampedUniformKnots(5, 3)));
    expect(curve.weights).toBeNull();
    expect(curveSize(curve)).toBe(5);
    expect(curveDomain(curve)).toEqual([0, 1]);
    pts[0] = 99;
    expect(curve.points[0]).toBe(0);
    const w = [1, 2, 3, 4, 5];
    const knots = [0, 0, 0, 0, 0.5, 1, 1, 1, 1];
    const rational = createBSplineCurve({ dim: 2, degree: 3, points: curve.points, weights: w, knots });
    w[0] = 7;
    knots[4] = 0.7;
    expect(rational.weights![0]).toBe(1);
    expect(rational.knots[4]).toBe(0.5);
    expect(rational.points).not.toBe(curve.points);
  });

  test('rejects a bad dim, point array, degree, size, knot vector or weights, naming the field', () => {
    expect(thrown(() => createBSplineCurve({ dim: 0, degree: 1, points: [0, 1] })).message).toBe(
      `dim must be an integer from 1 to ${MAX_CURVE_DIM} (got 0)`,
    );
    expect(thrown(() => createBSplineCurve({ dim: 17, degree: 1, points: [] })).field).toBe('dim');
    expect(thrown(() => createBSplineCurve({ dim: 1.5, degree: 1, points: [] })).field).toBe('dim');
    expect(thrown(() => createBSplineCurve({ dim: 2, degree: 1, points: [0, 1, 2] })).message).toBe(
      'points must hold a whole, non-zero number of points of dim = 2 coordinates (got 3)',
    );
    expect(thrown(() => createBSplineCurve({ dim: 2, degree: 1, points: [] })).field).toBe('points');
    expect(thrown(() => createBSplineCurve({ dim: 2, degree: 1, points: [0, 1, NaN, 3] })).message).toBe(
      'points[2] must be a finite number (got NaN)',
    );
    expect(thrown(() => createBSplineCurve({ dim: 1, degree: 0, points: [0, 1] })).field).toBe('degree');
    expect(thrown(() => createBSplineCurve({ dim: 1, degree: 11, points: new Array(20).fill(0) })).field).toBe('degree');
    expect(thrown(() => createBSplineCurve({ dim: 1, degree: 3, points: [0, 1, 2] })).message).toBe(
      'size must be an integer of at least degree + 1 = 4 (got 3)',
    );
    expect(thrown(() => createBSplineCurve({ dim: 1, degree: 1, points: [0, 1], knots: [0, 0, 1] })).message).toBe(
      'knots must have size + degree + 1 = 2 + 1 + 1 = 4 entries (got 3)',
    );
    expect(
      thrown(() => createBSplineCurve({ dim: 1, degree: 1, points: [0, 1, 2], knots: [0, 0, 0.6, 0.4, 1] })).rule,
    ).toBe('must be non-decreasing: 0.6 > 0.4 at index 3');
    expect(thrown(() => createBSplineCurve({ dim: 1, degree: 1, points: [0, 1], weights: [1] })).message).toBe(
      'weights must have one entry per control point (2) (got 1)',
    );
    for (const bad of [0, -1, Infinity, NaN]) {
      const e = thrown(() => createBSplineCurve({ dim: 1, degree: 1, points: [0, 1], weights: [1, bad] }));
      expect(e.field).toBe('weights[1]');
      expect(e.rule).toBe('must be a finite positive number');
    }
  });
});

describe('curvePoint (A3.1 / A4.1) ≡ curvePointDeBoor (de Boor kernel)', () => {
  test.prop([curveAndU()], { seed: SEED, numRuns: 400 })(
    'agree on random curves (B-spline and NURBS) at random u, at knots (multiple included) and at the ends',
    ({ curve, u }) => {
      const a = curvePoint(curve, u, new Float64Array(curve.dim));
      const b = curvePointDeBoor(curve, u, new Float64Array(curve.dim));
      const tol = 1e-12 * scaleOf(curve.points);
      for (let c = 0; c < curve.dim; c++) expect(Math.abs(a[c] - b[c])).toBeLessThan(tol);
    },
  );

  test('NURBS Book Ex. 2.3 knots with a double knot: C(4) is the control point P_5 exactly (de Boor)', () => {
    const curve = createBSplineCurve({
      dim: 2,
      degree: 2,
      knots: [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5],
      points: [0, 0, 1, 1, 2, 0, 3, 1, 4, 0, 5, 1, 6, 0, 7, 1],
    });
    expect(Array.from(curvePointDeBoor(curve, 4, new Float64Array(2)))).toEqual([5, 1]);
    const a = curvePoint(curve, 4, new Float64Array(2));
    expect(a[0]).toBeCloseTo(5, 14);
    expect(a[1]).toBeCloseTo(1, 14);
    // u = 2.5: N_2, N_3, N_4 = 1/8, 3/4, 1/8 → x = 2/8 + 3·3/4 + 4/8 = 3, y = 0 + 3/4 + 0
    expect(Array.from(curvePoint(curve, 2.5, new Float64Array(2)))).toEqual([3, 0.75]);
    expect(Array.from(curvePointDeBoor(curve, 2.5, new Float64Array(2)))).toEqual([3, 0.75]);
  });

  test.prop([curveAndU()], { seed: SEED, numRuns: 200 })(
    'write at outOffset, return out, correct when out aliases the control points',
    ({ curve, u }) => {
      const dim = curve.dim;
      for (const evaluate of [curvePoint, curvePointDeBoor]) {
        const expected = Array.from(evaluate(curve, u, new Float64Array(dim)));
        const out = new Float64Array(dim + 2).fill(5);
        expect(evaluate(curve, u, out, 2)).toBe(out);
        expect(Array.from(out.subarray(0, 2))).toEqual([5, 5]);
        expect(Array.from(out.subarray(2))).toEqual(expected);
        const copy = { ...curve, points: curve.points.slice() };
        evaluate(copy, u, copy.points, 0);
        expect(Array.from(copy.points.subarray(0, dim))).toEqual(expected);
      }
    },
  );

  test.prop([curveArb(), fc.double({ min: 0.01, max: 100, noNaN: true })], { seed: SEED, numRuns: 200 })(
    'parameters outside the domain are clamped to its ends',
    (curve, d) => {
      const [a, b] = curveDomain(curve);
      for (const evaluate of [curvePoint, curvePointDeBoor]) {
        expect(Array.from(evaluate(curve, a - d, new Float64Array(curve.dim)))).toEqual(
          Array.from(evaluate(curve, a, new Float64Array(curve.dim))),
        );
        expect(Array.from(evaluate(curve, b + d, new Float64Array(curve.dim)))).toEqual(
          Array.from(evaluate(curve, b, new Float64Array(curve.dim))),
        );
      }
    },
  );

  test.prop([curveAndU()], { seed: SEED, numRuns: 200 })(
    'strong convex hull: C(u) lies in the bounding box of the p+1 control points of its span',
    ({ curve, u }) => {
      const { dim, degree: p, knots } = curve;
      const n = curveSize(curve);
      const x = curvePoint(curve, u, new Float64Array(dim));
      let k = p;
      while (k < n - 1 && knots[k + 1] <= u) k++;
      if (u >= knots[n]) k = n - 1;
      while (k > p && knots[k] === knots[k + 1]) k--;
      const tol = 1e-12 * scaleOf(curve.points);
      for (let c = 0; c < dim; c++) {
        let lo = Infinity;
        let hi = -Infinity;
        for (let j = k - p; j <= k; j++) {
          lo = Math.min(lo, curve.points[j * dim + c]);
          hi = Math.max(hi, curve.points[j * dim + c]);
        }
        expect(x[c]).toBeGreaterThanOrEqual(lo - tol);
        expect(x[c]).toBeLessThanOrEqual(hi + tol);
      }
    },
  );
});

describe('special cases', () => {
  const bezierCase = fc
    .record({ dim: fc.integer({ min: 1, max: 3 }), p: fc.integer({ min: 1, max: 10 }), t: fc.double({ min: 0, max: 1, noNaN: true }) })
    .chain(({ dim, p, t }) =>
      fc.array(coord, { minLength: dim * (p + 1), maxLength: dim * (p + 1) }).map((points) => ({ dim, p, t, points })),
    );

  test.prop([bezierCase], { seed: SEED, numRuns: 200 })(
    'clamped with n = p + 1 (knots 0^(p+1) 1^(p+1)) is the Bézier curve (docs/mathematics.md#bezier-lattices-as-b-splines)',
    ({ dim, p, t, points }) => {
      const curve = createBSplineCurve({ dim, degree: p, points });
      expect(Array.from(curve.knots)).toEqual([...new Array(p + 1).fill(0), ...new Array(p + 1).fill(1)]);
      const bez = deCasteljau(Float64Array.from(points), dim, t, new Float64Array(dim));
      const sum = bezierPoint(points, dim, t, new Float64Array(dim));
      const a = curvePoint(curve, t, new Float64Array(dim));
      const b = curvePointDeBoor(curve, t, new Float64Array(dim));
      const tol = 1e-12 * scaleOf(points);
      for (let c = 0; c < dim; c++) {
        expect(Math.abs(a[c] - bez[c])).toBeLessThan(tol);
        expect(Math.abs(b[c] - bez[c])).toBeLessThan(tol);
        expect(Math.abs(sum[c] - bez[c])).toBeLessThan(tol);
      }
    },
  );

  test.prop([curveAndU(false)], { seed: SEED, numRuns: 200 })('NURBS with unit weights ≡ B-spline', ({ curve, u }) => {
    const rational = { ...curve, weights: new Float64Array(curveSize(curve)).fill(1) };
    const x = curvePoint(curve, u, new Float64Array(curve.dim));
    const y = curvePoint(rational, u, new Float64Array(curve.dim));
    const z = curvePointDeBoor(rational, u, new Float64Array(curve.dim));
    const tol = 1e-12 * scaleOf(curve.points);
    for (let c = 0; c < curve.dim; c++) {
      expect(Math.abs(x[c] - y[c])).toBeLessThan(tol);
      expect(Math.abs(x[c] - z[c])).toBeLessThan(tol);
    }
  });

  test.prop([curveAndU(true), fc.double({ min: 0.1, max: 10, noNaN: true })], { seed: SEED, numRuns: 200 })(
    'NURBS: scaling every weight by the same factor leaves the curve unchanged',
    ({ curve, u }, f) => {
      const scaled = { ...curve, weights: curve.weights!.map((w) => w * f) };
      const x = curvePoint(curve, u, new Float64Array(curve.dim));
      const y = curvePointDeBoor(scaled, u, new Float64Array(curve.dim));
      const tol = 1e-12 * scaleOf(curve.points);
      for (let c = 0; c < curve.dim; c++) expect(Math.abs(x[c] - y[c])).toBeLessThan(tol);
    },
  );

  test('NURBS quarter circle: radius 1 to 1e-14 everywhere, C(0.5) = (√2/2, √2/2)', () => {
    const curve = quarterCircle();
    const out = new Float64Array(2);
    for (let i = 0; i <= 1000; i++) {
      const u = i / 1000;
      for (const evaluate of [curvePoint, curvePointDeBoor]) {
        evaluate(curve, u, out);
        expect(Math.abs(Math.hypot(out[0], out[1]) - 1)).toBeLessThan(1e-14);
        expect(out[0]).toBeGreaterThanOrEqual(0);
        expect(out[1]).toBeGreaterThanOrEqual(0);
      }
    }
    for (const evaluate of [curvePoint, curvePointDeBoor]) {
      evaluate(curve, 0.5, out);
      expect(Math.abs(out[0] - Math.SQRT1_2)).toBeLessThan(1e-15);
      expect(Math.abs(out[1] - Math.SQRT1_2)).toBeLessThan(1e-15);
      expect(Array.from(evaluate(curve, 0, out))).toEqual([1, 0]);
      expect(Array.from(evaluate(curve, 1, out))).toEqual([0, 1]);
    }
  });

  test('NURBS quarter circle: C′(u) is tangent (C·C′ = 0), C′(0) = (0, √2), C′(1) = (−√2, 0)', () => {
    const curve = quarterCircle();
    const p = new Float64Array(2);
    const d = new Float64Array(2);
    curveDerivative(curve, 0, d);
    expect(d[0]).toBeCloseTo(0, 14);
    expect(d[1]).toBeCloseTo(Math.SQRT2, 14);
    curveDerivative(curve, 1, d);
    expect(d[0]).toBeCloseTo(-Math.SQRT2, 14);
    expect(d[1]).toBeCloseTo(0, 14);
    for (let i = 0; i <= 100; i++) {
      curvePoint(curve, i / 100, p);
      curveDerivative(curve, i / 100, d);
      expect(Math.abs(p[0] * d[0] + p[1] * d[1])).toBeLessThan(1e-14);
    }
  });

  test.prop([curveArb(), fc.boolean()], { seed: SEED, numRuns: 200 })(
    'end-point interpolation of clamped curves (exact by de Boor, to 1e-14 by A3.1/A4.1)',
    (free, rational) => {
      const n = curveSize(free);
      const curve = createBSplineCurve({
        dim: free.dim,
        degree: free.degree,
        points: free.points,
        weights: rational ? new Float64Array(n).map((_, i) => 0.5 + (i % 3)) : null,
      });
      const dim = curve.dim;
      const first = Array.from(curve.points.subarray(0, dim));
      const last = Array.from(curve.points.subarray((n - 1) * dim));
      const tol = 1e-14 * scaleOf(curve.points);
      if (!rational) {
        expect(Array.from(curvePointDeBoor(curve, 0, new Float64Array(dim)))).toEqual(first);
        expect(Array.from(curvePointDeBoor(curve, 1, new Float64Array(dim)))).toEqual(last);
      }
      for (const evaluate of [curvePoint, curvePointDeBoor]) {
        const a = evaluate(curve, 0, new Float64Array(dim));
        const b = evaluate(curve, 1, new Float64Array(dim));
        for (let c = 0; c < dim; c++) {
          expect(Math.abs(a[c] - first[c])).toBeLessThanOrEqual(tol);
          expect(Math.abs(b[c] - last[c])).toBeLessThanOrEqual(tol);
        }
      }
    },
  );

  test.prop(
    [curveAndU(), fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 12, maxLength: 12 })],
    { seed: SEED, numRuns: 200 },
  )('affine invariance: the curve of A·P + b is A·C + b (B-spline and NURBS)', ({ curve, u }, m) => {
    const dim = curve.dim;
    const apply = (x: ArrayLike<number>, off: number, out: Float64Array, outOff: number) => {
      for (let r = 0; r < dim; r++) {
        let s = m[9 + r];
        for (let c = 0; c < dim; c++) s += m[r * 3 + c] * x[off + c];
        out[outOff + r] = s;
      }
    };
    const n = curveSize(curve);
    const mapped = new Float64Array(curve.points.length);
    for (let i = 0; i < n; i++) apply(curve.points, i * dim, mapped, i * dim);
    const image = { ...curve, points: mapped };
    const tol = 1e-11 * scaleOf(curve.points);
    for (const evaluate of [curvePoint, curvePointDeBoor]) {
      const x = evaluate(curve, u, new Float64Array(dim));
      const expected = new Float64Array(dim);
      apply(x, 0, expected, 0);
      const y = evaluate(image, u, new Float64Array(dim));
      for (let c = 0; c < dim; c++) expect(Math.abs(y[c] - expected[c])).toBeLessThan(tol);
    }
  });
});

describe('curveDerivative', () => {
  const inside = curveArb().chain((curve) => {
    const { knots, degree: p } = curve;
    const spans: number[] = [];
    for (let k = p; k < curveSize(curve); k++) if (knots[k] < knots[k + 1]) spans.push(k);
    return fc
      .record({ k: fc.constantFrom(...spans), f: fc.double({ min: 0.1, max: 0.9, noNaN: true }) })
      .map(({ k, f }) => ({ curve, u: knots[k] + f * (knots[k + 1] - knots[k]) }));
  });

  test.prop([inside], { seed: SEED, numRuns: 300 })('vs central finite difference (B-spline and NURBS)', ({ curve, u }) => {
    const dim = curve.dim;
    const h = 1e-6;
    const d = curveDerivative(curve, u, new Float64Array(dim));
    const a = curvePoint(curve, u + h, new Float64Array(dim));
    const b = curvePoint(curve, u - h, new Float64Array(dim));
    for (let c = 0; c < dim; c++) {
      const fd = (a[c] - b[c]) / (2 * h);
      expect(Math.abs(d[c] - fd)).toBeLessThan(1e-5 * (scaleOf(curve.points) + Math.abs(fd)));
    }
  });

  test('clamped ends: C′(a) = p/(U[p+1]−U[1])·(P_1 − P_0); Bézier end tangent n·(P_1 − P_0)', () => {
    const curve = createBSplineCurve({ dim: 2, degree: 3, points: [0, 0, 1, 2, 3, 3, 4, 0] });
    const d = curveDerivative(curve, 0, new Float64Array(2));
    expect(d[0]).toBeCloseTo(3, 13);
    expect(d[1]).toBeCloseTo(6, 13);
    const e = curveDerivative(curve, 1, new Float64Array(3), 1);
    expect(e[0]).toBe(0);
    expect(e[1]).toBeCloseTo(3, 13);
    expect(e[2]).toBeCloseTo(-9, 13);
  });

  test('a line with Greville-placed control points has constant derivative (linear precision)', () => {
    const knots = [0, 0, 0, 0.25, 0.75, 1, 1, 1];
    const xi = [0, 0.125, 0.5, 0.875, 1];
    const curve = createBSplineCurve({ dim: 1, degree: 2, knots, points: xi.map((x) => 2 * x - 1) });
    for (const u of [0, 0.1, 0.25, 0.6, 0.75, 1]) {
      expect(curveDerivative(curve, u, new Float64Array(1))[0]).toBeCloseTo(2, 13);
      expect(curvePoint(curve, u, new Float64Array(1))[0]).toBeCloseTo(2 * u - 1, 14);
    }
  });
});
