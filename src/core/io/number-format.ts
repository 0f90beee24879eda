/**
 * Rounding and printing numbers for tables and exports.
 *
 * Exact ties (thesis table 3.1, cell u = 2/3, v = 1/2: 0.9·B1(2/3)·B1(1/2) = 0.075) come out of different
 * evaluators a few ulps apart, on either side of the tie. `roundHalfAway` first snaps the scaled value to 1e-9
 * (in units of the last kept digit), then rounds half away from zero, so every method prints the same digits.
 */

/** x rounded to `digits` decimals, ties (after snapping) away from zero. */
export function roundHalfAway(x: number, digits: number): number {
  const scale = 10 ** digits;
  const scaled = Math.abs(x) * scale;
  const snapped = Math.round(scaled * 1e9) / 1e9;
  const r = Math.floor(snapped + 0.5) / scale;
  return x < 0 && r !== 0 ? -r : r;
}

/**
 * Fixed-point text of x rounded with roundHalfAway; `trim` drops trailing zeros and a bare point as the thesis
 * prints them ("0.1", "0"); `decimal` is '.' or ','. Negative zero prints as "0".
 */
export function formatFixed(x: number, digits: number, trim = false, decimal: '.' | ',' = '.'): string {
  let s = roundHalfAway(x, digits).toFixed(digits);
  if (trim && s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (/^-0(\.0*)?$/.test(s)) s = s.slice(1);
  return decimal === ',' ? s.replace('.', ',') : s;
}

/** x rounded to `digits` significant digits (1..21), in shortest form: 0.000123456 → "0.000123", 1234567 → "1.23e+6" at 3. */
export function formatSignificant(x: number, digits: number): string {
  return formatExact(Number(x.toPrecision(digits)));
}

/** Shortest text that reads back as the same double (JSON/CSV full precision); -0 prints as 0. */
export function formatExact(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}
