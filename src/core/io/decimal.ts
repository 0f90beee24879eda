/**
 * The one strict reader of numbers in user text (CLI flags, point CSVs, grid CSVs, OBJ and ASCII STL): decimal
 * notation only — an optional sign, digits with at most one decimal point, an optional exponent ("0.25", "-1.5",
 * "2e-3", ".5", "3."). Surrounding white space is ignored. Refused, with a message saying why: "" (empty), hex,
 * binary and octal literals ("0x10", "0b11", "0o7"), "Infinity", "NaN", digit separators, and values that overflow.
 * (Number() would read "0x10" as 16 and "" as 0.)
 */
const DECIMAL = /^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/;
const INTEGER = /^[+-]?\d+$/;

/** Why the text is not a finite decimal number, or null when it is. */
export function decimalProblem(text: string): string | null {
  const t = text.trim();
  if (t === '') return 'must be a number (got an empty text)';
  if (!DECIMAL.test(t)) {
    if (/^[+-]?0[xXbBoO]/.test(t)) return 'must be a decimal number: hex, binary and octal literals are not read';
    return 'must be a decimal number such as 0.25, -1.5 or 2e-3';
  }
  if (!Number.isFinite(Number(t))) return 'must be a finite number (it overflows a double, ±1.8e308)';
  return null;
}

/** The finite decimal number the text spells (see the module doc), or NaN when it spells none. */
export function parseDecimal(text: string): number {
  const t = text.trim();
  if (!DECIMAL.test(t)) return NaN;
  const v = Number(t);
  return Number.isFinite(v) ? v : NaN;
}

/** A whole number in decimal digits (optional sign), or NaN. */
export function parseDecimalInteger(text: string): number {
  const t = text.trim();
  return INTEGER.test(t) ? Number(t) : NaN;
}
