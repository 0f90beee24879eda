/**
 * Matlab/Octave `.m` export (thesis §3.2): `Name = [a b c` newline `d e f];` — one matrix row per line, cells
 * separated by a space, '.' as the decimal separator. Numbers are in shortest round-trip form by default, so
 * Matlab/Octave read back exactly the doubles that were written; a negative cell is written "-0.5" right after a
 * space, which both read as a new element (never as a subtraction).
 */
import { FfdError } from '../errors';
import { formatNumber, joinLines, singleLine, validateDigits } from './export-text';

/** Words that cannot be a Matlab/Octave variable name. */
const KEYWORDS = new Set([
  'break', 'case', 'catch', 'classdef', 'continue', 'do', 'else', 'elseif', 'end', 'end_try_catch',
  'end_unwind_protect', 'endclassdef', 'endenumeration', 'endevents', 'endfor', 'endfunction', 'endif',
  'endmethods', 'endparfor', 'endproperties', 'endspmd', 'endswitch', 'endwhile', 'enumeration', 'events', 'for',
  'function', 'global', 'if', 'methods', 'otherwise', 'parfor', 'persistent', 'properties', 'return', 'spmd',
  'switch', 'try', 'until', 'unwind_protect', 'unwind_protect_cleanup', 'while',
]);

/** Throws FfdError unless name is a valid Matlab/Octave variable name (letter, then letters, digits, _; ≤ 63). */
export function validateMatlabName(name: string, field = 'name'): void {
  if (typeof name !== 'string' || !/^[A-Za-z][A-Za-z0-9_]{0,62}$/.test(name))
    throw new FfdError(field, name, 'must be a Matlab variable name: a letter, then letters, digits or _ (at most 63)');
  if (KEYWORDS.has(name)) throw new FfdError(field, name, 'must not be a Matlab/Octave keyword');
}

export interface MatlabOptions {
  /** Decimals to round to, or undefined/null for full precision (default). */
  readonly digits?: number | null;
  /** Comment lines written above the matrix as "% …" (line breaks start new comment lines). */
  readonly comment?: string;
  /**
   * `values` is one part of a longer matrix (a slab of a streamed export): `first` writes the comment and
   * `name = [` before its rows, `last` the closing `];` after them. Default: the whole matrix.
   */
  readonly part?: { readonly first: boolean; readonly last: boolean };
}

/**
 * Lines of one `.m` assignment `name = [ … ];` of a matrix with `cols` columns, row-major `values`
 * (length a multiple of cols; a point list is rows = points, cols = dim).
 */
export function* matlabLines(name: string, values: ArrayLike<number>, cols: number, options: MatlabOptions = {}): Generator<string> {
  validateMatlabName(name);
  validateDigits(options.digits);
  if (!Number.isInteger(cols) || cols < 1) throw new FfdError('cols', cols, 'must be an integer of at least 1');
  if (values.length % cols !== 0) throw new FfdError('values', values.length, `must be a multiple of cols (${cols})`);
  const first = options.part?.first ?? true;
  const last = options.part?.last ?? true;
  if (options.comment !== undefined && first)
    for (const text of options.comment.split(/\r\n|\r|\n/)) yield `% ${singleLine(text)}`.trimEnd();
  const rows = values.length / cols;
  if (rows === 0 && first && last) {
    yield `${name} = zeros(0, ${cols});`;
    return;
  }
  const num = { digits: options.digits };
  for (let r = 0; r < rows; r++) {
    let line = r === 0 && first ? `${name} = [` : '';
    for (let c = 0; c < cols; c++) line += (c > 0 ? ' ' : '') + formatNumber(values[r * cols + c], num);
    yield r === rows - 1 && last ? line + '];' : line;
  }
}

/** `matlabLines` joined. Allocates the string. */
export function exportMatlab(name: string, values: ArrayLike<number>, cols: number, options: MatlabOptions = {}): string {
  return joinLines(matlabLines(name, values, cols, options));
}
