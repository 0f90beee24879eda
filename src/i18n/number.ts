/**
 * Numbers in the language's notation (docs/architecture.md#languages). English prints JavaScript's shortest
 * round-trip form ("0.25", "1e-7"); Czech writes the decimal comma and groups the thousands of numbers from five
 * digits on with a narrow no-break space ("0,25", "16 384", "−" kept as the text had it), as Czech typography does.
 * Machine formats (CSV, JSON, Matlab) never come through here: they stay language-neutral.
 */
import type { Language } from './languages';

/** U+202F NARROW NO-BREAK SPACE: the thin space between groups of thousands that never breaks a line. */
export const THIN_SPACE = '\u202f';

/** Groups the digits of an integer part in threes from the right, when it has five digits or more. */
function groupThousands(digits: string): string {
  if (digits.length < 5) return digits;
  let out = '';
  for (let i = 0; i < digits.length; i++) {
    if (i > 0 && (digits.length - i) % 3 === 0) out += THIN_SPACE;
    out += digits[i];
  }
  return out;
}

/** A list of numbers joined by ", " in which some number has a decimal point ("1.00, 2.00", "0.5, 2"). */
const DECIMAL_LIST = /[-−]?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?(?:, [-−]?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?)+/g;

/**
 * Rewrites a number already printed with a decimal point ("-12345.5", "0.25", "1.5e-7") in the language's notation.
 * In Czech a list of numbers with decimals is separated by "; " (the decimal comma would make "1,00, 2,00"
 * ambiguous), as the thesis's points [x; y] are. English text is returned as it is.
 */
export function localiseNumberText(text: string, lang: Language): string {
  if (lang === 'en') return text;
  const listed = text.replace(DECIMAL_LIST, (list) => (list.includes('.') ? list.replace(/, /g, '; ') : list));
  return listed.replace(/(\d+)(\.(\d+))?/g, (whole, int: string, _frac: string | undefined, frac: string | undefined, offset: number, all: string) => {
    // Only the mantissa's integer part is grouped: the digits after "e" are an exponent.
    const inExponent = offset > 0 && /[eE][+-]?$/.test(all.slice(0, offset));
    const head = inExponent ? int : groupThousands(int);
    return frac === undefined ? head : `${head},${frac}`;
  });
}

/** x in the language's notation: its shortest round-trip form, or `digits` decimals when given. */
export function formatNumber(x: number, lang: Language, digits?: number): string {
  const text = digits === undefined ? String(x) : x.toFixed(digits);
  return localiseNumberText(text, lang);
}

/** The separator of a list of numbers with decimals: ", " in English, "; " where the decimal mark is a comma. */
export function decimalListSeparator(lang: Language): string {
  return lang === 'cs' ? '; ' : ', ';
}

/** A control point's multi-index inside its brackets: "1,1" in English, "1; 1" in Czech (as the thesis's P[1; 1]). */
export function formatIndex(index: readonly number[], lang: Language): string {
  return index.join(lang === 'cs' ? '; ' : ',');
}

/**
 * A point in the language's notation: "(x, y)" in English; in Czech the thesis's "[x; y]", whose semicolon keeps the
 * decimal commas apart.
 */
export function formatPoint(coords: readonly string[], lang: Language): string {
  return lang === 'cs' ? `[${coords.map((c) => localiseNumberText(c, lang)).join('; ')}]` : `(${coords.join(', ')})`;
}
