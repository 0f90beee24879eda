/**
 * Pure computations behind the theory panels (no DOM): tested in Node under tests/ui/teaching.
 */
import {
  bezierCubicBasis,
  coonsBasis,
  createBSplineCurve,
  curvePoint,
  fergusonBasis,
  uniformKnots,
} from '../../core';
import { language, localiseNumberText, t } from '../../i18n';

export type Pt = [number, number];

/** Number for labels and readouts: up to `digits` decimals (toFixed), no trailing zeros, never "-0". */
export function fmt(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  let s = x.toFixed(digits);
  if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** A number already printed with a decimal point (fmt, toFixed, toExponential) in the language in effect's notation. */
export function local(text: string): string {
  return localiseNumberText(text, language());
}

/** fmt in the language in effect's notation (decimal comma in Czech): what readouts and figure labels show. */
export function fmtText(x: number, digits = 3): string {
  return local(fmt(x, digits));
}

/** The separator of a list of numbers: ", ", or "; " where the decimal mark is a comma (src/i18n, one home). */
export { listSeparator } from '../../i18n';

/** A number printed with a decimal point, for TeX in the language's notation: Czech's decimal comma as "{,}". */
export function texNumber(text: string): string {
  return local(text).replace(/,/g, '{,}');
}

/** Which cubic of thesis §2.1.1 a 4-point polygon is read as. */
export type CubicKind = 'ferguson' | 'bezier' | 'coons' | 'bspline';

/** Samples one cubic of the 4-point polygon (pts = 4 points) at `count` + 1 parameters. */
export function sampleCubic(kind: CubicKind, pts: readonly Pt[], count = 64): Pt[] {
  const out: Pt[] = [];
  const b = new Float64Array(4);
  if (kind === 'bspline') {
    const curve = createBSplineCurve({ dim: 2, degree: 3, knots: uniformKnots(4, 3), points: pts.flat() });
    const [a, e] = [curve.knots[3], curve.knots[4]];
    const q = new Float64Array(2);
    for (let s = 0; s <= count; s++) {
      curvePoint(curve, a + ((e - a) * s) / count, q);
      out.push([q[0], q[1]]);
    }
    return out;
  }
  const basis = kind === 'ferguson' ? fergusonBasis : kind === 'bezier' ? bezierCubicBasis : coonsBasis;
  for (let s = 0; s <= count; s++) {
    basis(s / count, b);
    out.push([0, 1].map((c) => b[0] * pts[0][c] + b[1] * pts[1][c] + b[2] * pts[2][c] + b[3] * pts[3][c]) as Pt);
  }
  return out;
}

/** The "anti-centroid" where a Coons / uniform cubic B-spline span starts: (P0 + 4P1 + P2)/6 (thesis eq. 2.9 at t = 0). */
export function antiCentroid(a: Pt, b: Pt, c: Pt): Pt {
  return [(a[0] + 4 * b[0] + c[0]) / 6, (a[1] + 4 * b[1] + c[1]) / 6];
}

/** Largest distance of the points from the line through the first and last (0 for fewer than 3 points). */
function collinearity(pts: readonly Pt[]): number {
  const a = pts[0], b = pts[pts.length - 1];
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const len = Math.hypot(dx, dy);
  let m = 0;
  for (const p of pts) {
    const d = len > 0 ? Math.abs((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / len : Math.hypot(p[0] - a[0], p[1] - a[1]);
    m = Math.max(m, d);
  }
  return m;
}

/**
 * Spans of a uniform cubic B-spline over `pts` that are straight: span j (0-based) is the image of P_j … P_(j+3),
 * and it is a line segment exactly when those FOUR points are collinear (figs. 2.12, 2.13). tol in world units.
 */
export function straightSpans(pts: readonly Pt[], tol = 1e-6): number[] {
  const r: number[] = [];
  for (let j = 0; j + 3 < pts.length; j++) if (collinearity(pts.slice(j, j + 4)) <= tol) r.push(j);
  return r;
}

/** Runs of three collinear consecutive points (what looks like it should give a straight piece). */
export function collinearTriples(pts: readonly Pt[], tol = 1e-6): number[] {
  const r: number[] = [];
  for (let j = 0; j + 2 < pts.length; j++) if (collinearity(pts.slice(j, j + 3)) <= tol) r.push(j);
  return r;
}

export interface KnotContinuity {
  knot: number;
  multiplicity: number;
  /** k − s; −1 means the functions jump there. */
  order: number;
  label: string;
}

/** The continuity C^(k−s) of degree-k B-splines at each distinct knot of multiplicity s (thesis fig. 2.8). */
export function knotContinuity(knots: readonly number[], k: number): KnotContinuity[] {
  const out: KnotContinuity[] = [];
  for (let i = 0; i < knots.length; ) {
    let j = i;
    while (j < knots.length && knots[j] === knots[i]) j++;
    const s = j - i;
    const order = k - s;
    out.push({ knot: knots[i], multiplicity: s, order, label: order < 0 ? 'C^-1' : `C^${order}` });
    i = j;
  }
  return out;
}

/** Knot presets of the basis panel for m + 1 knots and degree k. */
export function knotPreset(kind: 'uniform' | 'clamped' | 'nonuniform', count: number, k: number): number[] {
  if (kind === 'uniform') return Array.from({ length: count }, (_, i) => i);
  if (kind === 'clamped') {
    const inner = Math.max(0, count - 2 * (k + 1));
    const last = inner + 1;
    return [...Array(k + 1).fill(0), ...Array.from({ length: inner }, (_, i) => i + 1), ...Array(k + 1).fill(last)].slice(0, Math.max(count, 2 * (k + 1)));
  }
  const base = [0, 0.5, 1.5, 2, 3.5, 4, 5, 5.5, 7, 8, 8.5, 10];
  return base.slice(0, count);
}

/** A number as typed in a knot list: a decimal, or a fraction p/q of decimals ("-2/3", "1/3"); NaN otherwise. */
function readNumber(text: string): number {
  const t = text.replace(/−/g, '-');
  const m = /^([+-]?\d+(?:\.\d*)?)\/(\d+(?:\.\d*)?)$/.exec(t);
  if (m) return Number(m[2]) === 0 ? NaN : Number(m[1]) / Number(m[2]);
  return t.trim() === '' ? NaN : Number(t);
}

/** Parses a knot list "0, 1/3, 2" (non-decreasing finite numbers, fractions allowed) or throws RangeError naming the rule. */
export function parseKnots(text: string): number[] {
  const words = text.split(/[\s,;]+/).filter(Boolean);
  const parts = words.map(readNumber);
  if (parts.length < 2) throw new RangeError(t('theory.knots.tooFew', { count: parts.length }));
  parts.forEach((x, i) => {
    if (!Number.isFinite(x)) throw new RangeError(t('theory.knots.notNumber', { index: i, text: words[i] }));
    if (i && x < parts[i - 1]) throw new RangeError(t('theory.knots.decreasing', { before: parts[i - 1], after: x, index: i }));
  });
  return parts;
}

/**
 * A knot in short exact form: the shortest decimal that reads back as the same double when it has at most 6
 * characters ("0.25", "-1.5"), else the fraction p/q (q ≤ 1000) whose quotient is exactly that double ("-2/3"),
 * else the shortest round-trip decimal. parseKnots reads every form back to the same number.
 */
export function exactText(x: number): string {
  const s = Object.is(x, -0) ? '0' : String(x);
  if (s.length <= 6) return s;
  const f = toFraction(x, 1000, 0);
  return f && f[0] / f[1] === x ? `${f[0]}/${f[1]}` : s;
}

/**
 * The fraction p/q (q ≤ maxDen) equal to x within tol, by continued fractions, or null when there is none.
 */
export function toFraction(x: number, maxDen = 10000, tol = 1e-9): [number, number] | null {
  if (!Number.isFinite(x)) return null;
  const sign = x < 0 ? -1 : 1;
  let v = Math.abs(x);
  let h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  for (let it = 0; it < 40; it++) {
    const a = Math.floor(v);
    const h2 = a * h1 + h0, k2 = a * k1 + k0;
    if (k2 > maxDen) break;
    h0 = h1; h1 = h2; k0 = k1; k1 = k2;
    if (Math.abs(Math.abs(x) - h1 / k1) <= tol * Math.max(1, Math.abs(x))) return [sign * h1, k1];
    const f = v - a;
    if (f < 1e-15) break;
    v = 1 / f;
  }
  return null;
}

/** "p/q", "p" or a decimal when x is not a small fraction. */
export function fractionText(x: number, maxDen = 10000): string {
  const f = toFraction(x, maxDen);
  if (!f) return x.toFixed(6).replace(/0+$/, '');
  const [p, q] = f;
  if (p === 0) return '0';
  return q === 1 ? String(p) : `${p}/${q}`;
}

/** Least common denominator of a matrix's entries (when all are small fractions), else null. */
export function commonDenominator(values: ArrayLike<number>, maxDen = 10000): number | null {
  let l = 1;
  const gcd = (a: number, b: number): number => (b ? gcd(b, a % b) : a);
  for (let i = 0; i < values.length; i++) {
    const f = toFraction(values[i], maxDen);
    if (!f) return null;
    l = (l * f[1]) / gcd(l, f[1]);
    if (l > maxDen) return null;
  }
  return l;
}

/** C(t) of the quadratic NURBS curve on 3 points and weights (clamped knots 0,0,0,1,1,1). Allocates. */
export function nurbsQuadratic(points: readonly Pt[], weights: readonly number[], t: number): Pt {
  const curve = createBSplineCurve({ dim: 2, degree: 2, points: points.flat(), weights });
  const q = new Float64Array(2);
  curvePoint(curve, t, q);
  return [q[0], q[1]];
}

/** Largest radius error | |C(t)| − 1 | over `count` + 1 samples of a NURBS curve. */
export function radiusError(points: readonly Pt[], weights: readonly number[], degree: number, count = 200): number {
  const curve = createBSplineCurve({ dim: 2, degree, points: points.flat(), weights });
  const q = new Float64Array(2);
  let m = 0;
  for (let s = 0; s <= count; s++) {
    curvePoint(curve, s / count, q);
    m = Math.max(m, Math.abs(Math.hypot(q[0], q[1]) - 1));
  }
  return m;
}

/**
 * Direct manipulation with one constraint (thesis §2.3, eq. 2.67): row b (1×N), B⁺ = bᵀ/(b·bᵀ), the min-norm
 * ΔP = B⁺ΔQ, and another exact solution ΔP + z with z = t·(e_j − B⁺b e_j) in the null space of b.
 */
export function minNormSingle(b: ArrayLike<number>, dQ: Pt, j: number, t = 1): {
  bplus: number[]; dP: Pt[]; other: Pt[]; z: number[]; normMin: number; normOther: number; residualOther: Pt;
} {
  const n = b.length;
  let bb = 0;
  for (let i = 0; i < n; i++) bb += b[i] * b[i];
  const bplus = Array.from({ length: n }, (_, i) => b[i] / bb);
  const dP: Pt[] = bplus.map((c) => [c * dQ[0], c * dQ[1]]);
  const z = Array.from({ length: n }, (_, i) => t * ((i === j ? 1 : 0) - bplus[i] * b[j]));
  const other: Pt[] = dP.map((p, i) => [p[0] + z[i], p[1] + z[i] * 0.5]);
  const norm = (v: Pt[]): number => Math.sqrt(v.reduce((s, p) => s + p[0] * p[0] + p[1] * p[1], 0));
  const res: Pt = [0, 0];
  for (let i = 0; i < n; i++) {
    res[0] += b[i] * other[i][0];
    res[1] += b[i] * other[i][1];
  }
  return { bplus, dP, other, z, normMin: norm(dP), normOther: norm(other), residualOther: [res[0] - dQ[0], res[1] - dQ[1]] };
}
