/**
 * LaTeX exports: the thesis's displacement table (tables 3.1/3.2, §3.2) in its own form — an `array` of "dx;dy"
 * cells inside `equation*` — or as a `tabular` (with \hline, LaTeX base only) or booktabs table for papers, and
 * point lists as `pmatrix`/`bmatrix` (amsmath).
 *
 * Numbers are in math mode: a decimal comma is written `{,}` (a bare ',' in math mode is punctuation and gets a
 * space after it), a minus is a real minus. Rounding is `roundHalfAway`, so exact ties (the thesis's 0.075)
 * print the same digits for every evaluator. User text (captions, names) goes through `escapeLatex`.
 * Fragments need: the thesis form and the matrices \usepackage{amsmath} (`equation*`, `pmatrix`), `tabular`
 * nothing, `booktabs` \usepackage{booktabs}.
 */
import { FfdError } from '../errors';
import { MAX_NAME_CHARS } from '../limits';
import {
  countsTotal,
  formatNumber,
  joinLines,
  singleLine,
  validateDecimal,
  validateDigits,
  type DecimalSeparator,
} from './export-text';

const LATEX_SPECIALS: Record<string, string> = {
  '&': '\\&',
  '%': '\\%',
  $: '\\$',
  '#': '\\#',
  _: '\\_',
  '{': '\\{',
  '}': '\\}',
  '~': '\\textasciitilde{}',
  '^': '\\textasciicircum{}',
  '\\': '\\textbackslash{}',
  '<': '\\textless{}',
  '>': '\\textgreater{}',
  '|': '\\textbar{}',
};

/** Greek letters and a few math signs that LaTeX's UTF-8 input does not define: typeset as math. */
const GREEK = 'alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi o pi rho varsigma sigma tau upsilon phi chi psi omega'.split(' ');
const GREEK_UPPER: Record<string, string> = { Γ: 'Gamma', Δ: 'Delta', Θ: 'Theta', Λ: 'Lambda', Ξ: 'Xi', Π: 'Pi', Σ: 'Sigma', Υ: 'Upsilon', Φ: 'Phi', Ψ: 'Psi', Ω: 'Omega' };
const GREEK_LATIN: Record<string, string> = { Α: 'A', Β: 'B', Ε: 'E', Ζ: 'Z', Η: 'H', Ι: 'I', Κ: 'K', Μ: 'M', Ν: 'N', Ο: 'O', Ρ: 'P', Τ: 'T', Χ: 'X' };
const MATH_SIGNS: Record<string, string> = {
  '×': '\\times', '·': '\\cdot', '−': '-', '≤': '\\le', '≥': '\\ge', '≠': '\\ne', '≈': '\\approx', '→': '\\to',
  '←': '\\leftarrow', '∞': '\\infty', '∈': '\\in', '∑': '\\sum', '∂': '\\partial', '√': '\\surd', '⁺': '^{+}', '²': '^{2}', '³': '^{3}',
  '⁰': '^{0}', '⁴': '^{4}', '⁵': '^{5}', '⁶': '^{6}', '⁷': '^{7}', '⁸': '^{8}', '⁹': '^{9}', '⁻': '^{-}',
  '₀': '_{0}', '₁': '_{1}', '₂': '_{2}', '₃': '_{3}', '₄': '_{4}', '₅': '_{5}', '₆': '_{6}', '₇': '_{7}', '₈': '_{8}', '₉': '_{9}',
};

function unicodeToLatex(c: string): string {
  const code = c.codePointAt(0) ?? 0;
  if (code >= 0x3b1 && code <= 0x3c9) return GREEK[code - 0x3b1] === 'o' ? 'o' : `\\ensuremath{\\${GREEK[code - 0x3b1]}}`;
  if (GREEK_UPPER[c]) return `\\ensuremath{\\${GREEK_UPPER[c]}}`;
  if (GREEK_LATIN[c]) return GREEK_LATIN[c];
  return MATH_SIGNS[c] !== undefined ? `\\ensuremath{${MATH_SIGNS[c]}}` : c;
}

/**
 * Text-mode LaTeX for user text: & % $ # _ { } ~ ^ \ (and < > |, which the default OT1 fonts misprint) become
 * their commands; Greek letters, the signs × · − ≤ ≥ ≠ ≈ → ← ∞ ∈ ∑ ∂ √ and the super- and subscript digits
 * (⁰ ² ³ ⁴ … ⁹ ⁺ ⁻, ₀ … ₉; pdflatex knows ¹) become math (\ensuremath, so they work in text and math); line
 * breaks and control characters become spaces (a blank line would end a paragraph inside a caption). Other
 * Unicode passes through: pdflatex reads UTF-8 and knows Latin letters with accents (Czech included); other
 * scripts need the document's own font setup.
 */
export function escapeLatex(text: string): string {
  return escapeLatexChars(singleLine(String(text)));
}

function escapeLatexChars(text: string): string {
  return text
    .replace(/[&%$#_{}~^\\<>|]/g, (c) => LATEX_SPECIALS[c])
    .replace(/[\u0391-\u03a9\u03b1-\u03c9×·−≤≥≠≈→←∞∈∑∂√⁺²³⁰⁴-⁹⁻₀-₉]/g, unicodeToLatex);
}

/** `_x` / `^x`: x one run of letters and digits (an optional sign first) or a {braced} group. */
const SCRIPT = /([_^])(\{[^{}]*\}|[+\-−]?[A-Za-z0-9]+)/g;

/**
 * A figure label in plain notation with sub- and superscripts — `P_i^r`, `P3^1`, `B_i^3(t)`, `10^-2 ms` — as
 * LaTeX text: each run of scripts is set in math mode (`P$_{i}^{r}$`), the rest goes through escapeLatex; a `_`
 * or `^` with nothing after it is text. Line breaks become spaces.
 */
export function latexLabel(text: string): string {
  const s = singleLine(String(text));
  let out = '';
  let math = '';
  let last = 0;
  for (const m of s.matchAll(SCRIPT)) {
    if (m.index > last) {
      if (math) out += `$${math}$`;
      math = '';
      out += escapeLatexChars(s.slice(last, m.index));
    }
    const body = m[2].startsWith('{') ? m[2].slice(1, -1) : m[2];
    math += `${m[1]}{${escapeLatexChars(body)}}`;
    last = m.index + m[0].length;
  }
  if (math) out += `$${math}$`;
  return out + escapeLatexChars(s.slice(last));
}

const LABEL_KEY = new RegExp(`^[A-Za-z0-9:._/-]{1,${MAX_NAME_CHARS}}$`);

/** Throws FfdError unless key is usable in \label{…}: letters, digits and : . _ / - only. */
function validateLatexLabel(key: string, field = 'label'): void {
  if (typeof key !== 'string' || !LABEL_KEY.test(key))
    throw new FfdError(field, key, 'must be a LaTeX label key: letters, digits and : . _ / - only');
}

export interface LatexNumberOptions {
  /** Decimals (rounded half away from zero), or undefined/null for full precision. */
  readonly digits?: number | null;
  readonly decimal?: DecimalSeparator;
  /** Drop trailing zeros (the thesis prints 0.1, 0). */
  readonly trim?: boolean;
}

/** A number in math-mode LaTeX: '{,}' for a decimal comma, m·10^{e} instead of an exponent. */
export function latexNumber(x: number, options: LatexNumberOptions = {}): string {
  const s = formatNumber(x, { digits: options.digits, trim: options.trim, decimal: '.' });
  const e = s.indexOf('e');
  const mant = e < 0 ? s : s.slice(0, e);
  const m = options.decimal === ',' ? mant.replace('.', '{,}') : mant;
  return e < 0 ? m : `${m}\\cdot 10^{${Number(s.slice(e + 1))}}`;
}

export type LatexTableStyle = 'thesis' | 'tabular' | 'booktabs';
const LATEX_TABLE_STYLES: readonly LatexTableStyle[] = ['thesis', 'tabular', 'booktabs'];

export interface LatexTableOptions extends LatexNumberOptions {
  /**
   * `thesis`: `\begin{equation*}\begin{array}{c…}` with cells "dx;dy" and rows ended by `\\` (thesis §3.2;
   * amsmath);
   * `tabular`: a `tabular` with \hline rules; `booktabs`: \toprule/\midrule/\bottomrule. Default `thesis`.
   */
  readonly style?: LatexTableStyle;
  /** Index row and column (tabular/booktabs only). Default true. */
  readonly headers?: boolean;
  /** Names of the grid indices for the headers. Default a, b, c. */
  readonly indexNames?: readonly string[];
  /** Caption text (escaped). tabular/booktabs: wraps the table in a `table` float; thesis: a comment line. */
  readonly caption?: string;
  /** \label key; thesis: makes the display a numbered `equation`; tabular/booktabs: a `table` float. */
  readonly label?: string;
  /** Comment lines written first as "% …". */
  readonly comment?: string;
}

function commentLines(comment: string | undefined): string[] {
  if (comment === undefined) return [];
  return comment.split(/\r\n|\r|\n/).map((t) => `% ${singleLine(t)}`.trimEnd());
}

/**
 * The table of per-point values (typically the surface displacements, thesis tables 3.1/3.2) as LaTeX.
 * `values` is counts-product · dim numbers in the grid layout; a row of the table is one first-axis sample
 * (3D: one (a, b) pair, the a-blocks separated by a rule); a cell joins the dim components with ';'.
 * Defaults: 2 decimals, trailing zeros dropped, '.'. Allocates the string.
 */
export function exportDisplacementTableLatex(
  values: ArrayLike<number>,
  counts: readonly number[],
  dim: number,
  options: LatexTableOptions = {},
): string {
  const style = options.style ?? 'thesis';
  if (!LATEX_TABLE_STYLES.includes(style)) throw new FfdError('style', style, `must be one of ${LATEX_TABLE_STYLES.join(', ')}`);
  const digits = options.digits === undefined ? 2 : options.digits;
  validateDigits(digits);
  validateDecimal(options.decimal);
  if (options.label !== undefined) validateLatexLabel(options.label);
  const total = countsTotal(counts);
  if (dim !== counts.length) throw new FfdError('dim', dim, `must equal the number of grid axes (${counts.length})`);
  if (values.length !== total * dim) throw new FfdError('values', values.length, `must have ${total * dim} numbers`);
  const num = { digits, decimal: options.decimal, trim: options.trim ?? true };
  const cell = (i: number) => {
    let s = latexNumber(values[i * dim], num);
    for (let c = 1; c < dim; c++) s += ';' + latexNumber(values[i * dim + c], num);
    return s;
  };
  const is3d = counts.length === 3;
  const cols = counts[counts.length - 1];
  const rowsPerBlock = is3d ? counts[1] : 1;
  const names = (options.indexNames ?? ['a', 'b', 'c']).map(escapeLatex);
  const out = commentLines(options.comment);

  if (style === 'thesis') {
    if (options.caption !== undefined) out.push(...commentLines(options.caption));
    out.push(options.label !== undefined ? '\\begin{equation}' : '\\begin{equation*}');
    if (options.label !== undefined) out.push(`\\label{${options.label}}`);
    out.push(`\\begin{array}{${'c'.repeat(cols)}}`);
    let i = 0;
    for (let a = 0; a < counts[0]; a++)
      for (let r = 0; r < rowsPerBlock; r++) {
        const cells: string[] = [];
        for (let b = 0; b < cols; b++, i++) cells.push(cell(i));
        const last = a === counts[0] - 1 && r === rowsPerBlock - 1;
        const blockEnd = is3d && r === rowsPerBlock - 1 && !last;
        out.push(cells.join(' & ') + (last ? '' : blockEnd ? ' \\\\ \\hline' : ' \\\\'));
      }
    out.push('\\end{array}');
    out.push(options.label !== undefined ? '\\end{equation}' : '\\end{equation*}');
    return joinLines(out);
  }

  const headers = options.headers ?? true;
  const booktabs = style === 'booktabs';
  const rowHead = is3d ? `${names[0]},${names[1]}` : names[0];
  // booktabs convention: no space outside the first and last column (@{}).
  const body = headers ? (booktabs ? 'r' : 'r|') + 'c'.repeat(cols) : 'c'.repeat(cols);
  const head = [`$${rowHead} \\backslash ${is3d ? names[2] : names[1]}$`];
  for (let b = 0; b < cols; b++) head.push(String(b));
  const rows: (string[] | null)[] = [];
  let i = 0;
  for (let a = 0; a < counts[0]; a++) {
    if (is3d && a > 0) rows.push(null);
    for (let r = 0; r < rowsPerBlock; r++) {
      const cells: string[] = headers ? [is3d ? `${a},${r}` : String(a)] : [];
      for (let b = 0; b < cols; b++, i++) cells.push(`$${cell(i)}$`);
      rows.push(cells);
    }
  }
  out.push(
    ...latexTabularLines({
      columns: booktabs ? `@{}${body}@{}` : body,
      rules: booktabs ? 'booktabs' : 'hline',
      header: headers ? head : undefined,
      rows,
      caption: options.caption,
      label: options.label,
    }),
  );
  return joinLines(out);
}

/** A table for latexTabularLines: cells are LaTeX as given (escape text with escapeLatex first). */
export interface LatexTabular {
  /** Column specification, e.g. `rrr` or `@{}r|cc@{}`. */
  readonly columns: string;
  /** `hline`: \\hline rules (LaTeX base); `booktabs`: \\toprule, \\midrule, \\bottomrule (\\usepackage{booktabs}). */
  readonly rules: 'hline' | 'booktabs';
  /** Header row; a mid rule follows it. */
  readonly header?: readonly string[];
  /** Body rows; null draws a mid rule between two groups of rows. */
  readonly rows: readonly (readonly string[] | null)[];
  /** Caption text (escaped); with a caption or a label the tabular goes in a `table` float. */
  readonly caption?: string;
  /** \\label key (letters, digits and : . _ / - only). */
  readonly label?: string;
}

/** The lines (no line ends) of a `tabular`, in a `table` float when it has a caption or a label. Allocates. */
export function latexTabularLines(table: LatexTabular): string[] {
  if (table.label !== undefined) validateLatexLabel(table.label);
  const rule = (kind: 'top' | 'mid' | 'bottom') => (table.rules === 'booktabs' ? `\\${kind}rule` : '\\hline');
  const out: string[] = [];
  const float = table.caption !== undefined || table.label !== undefined;
  if (float) {
    out.push('\\begin{table}[htbp]', '\\centering');
    if (table.caption !== undefined) out.push(`\\caption{${escapeLatex(table.caption)}}`);
    if (table.label !== undefined) out.push(`\\label{${table.label}}`);
  }
  out.push(`\\begin{tabular}{${table.columns}}`, rule('top'));
  if (table.header) out.push(table.header.join(' & ') + ' \\\\', rule('mid'));
  for (const r of table.rows) out.push(r === null ? rule('mid') : r.join(' & ') + ' \\\\');
  out.push(rule('bottom'), '\\end{tabular}');
  if (float) out.push('\\end{table}');
  return out;
}

export type LatexMatrixEnv = 'pmatrix' | 'bmatrix';
const LATEX_MATRIX_ENVS: readonly LatexMatrixEnv[] = ['pmatrix', 'bmatrix'];

export interface LatexMatrixOptions extends LatexNumberOptions {
  /** amsmath environment: `pmatrix` ( ) or `bmatrix` [ ]. Default pmatrix. */
  readonly env?: LatexMatrixEnv;
  /**
   * Left-hand side "name =": ASCII letters and digits are set as math (P, Q1), anything else as escaped text
   * (\text{…}). Omitted: no left-hand side.
   */
  readonly name?: string;
  /** `rows`: one point per matrix row (N × cols, default); `columns`: one point per column (cols × N). */
  readonly layout?: 'rows' | 'columns';
  /** Comment lines written first as "% …". */
  readonly comment?: string;
}

/**
 * A point list (N points of `cols` coordinates, row-major) as an amsmath matrix in `equation*`. Defaults:
 * 4 decimals, trailing zeros dropped. More than 10 matrix columns (amsmath's MaxMatrixCols) writes
 * `\setcounter{MaxMatrixCols}{n}` first (a global setting). Allocates the string.
 */
export function exportMatrixLatex(values: ArrayLike<number>, cols: number, options: LatexMatrixOptions = {}): string {
  const env = options.env ?? 'pmatrix';
  if (!LATEX_MATRIX_ENVS.includes(env)) throw new FfdError('env', env, `must be one of ${LATEX_MATRIX_ENVS.join(', ')}`);
  const layout = options.layout ?? 'rows';
  if (layout !== 'rows' && layout !== 'columns') throw new FfdError('layout', layout, 'must be rows or columns');
  if (!Number.isInteger(cols) || cols < 1) throw new FfdError('cols', cols, 'must be an integer of at least 1');
  if (values.length % cols !== 0 || values.length === 0)
    throw new FfdError('values', values.length, `must be a non-zero multiple of cols (${cols})`);
  const digits = options.digits === undefined ? 4 : options.digits;
  validateDigits(digits);
  validateDecimal(options.decimal);
  const num = { digits, decimal: options.decimal, trim: options.trim ?? true };
  const n = values.length / cols;
  const [rows, width] = layout === 'rows' ? [n, cols] : [cols, n];
  const at = (r: number, c: number) => (layout === 'rows' ? values[r * cols + c] : values[c * cols + r]);
  const out = commentLines(options.comment);
  if (width > 10) out.push(`\\setcounter{MaxMatrixCols}{${width}}`);
  out.push('\\begin{equation*}');
  let lhs = '';
  if (options.name !== undefined && options.name !== '')
    lhs = (/^[A-Za-z][A-Za-z0-9]*$/.test(options.name) ? options.name : `\\text{${escapeLatex(options.name)}}`) + ' = ';
  out.push(`${lhs}\\begin{${env}}`);
  for (let r = 0; r < rows; r++) {
    const cells: string[] = [];
    for (let c = 0; c < width; c++) cells.push(latexNumber(at(r, c), num));
    out.push(cells.join(' & ') + (r < rows - 1 ? ' \\\\' : ''));
  }
  out.push(`\\end{${env}}`, '\\end{equation*}');
  return joinLines(out);
}
