/**
 * Command-line parsing for `ffd`: `ffd <command> [--flag value | --flag=value | --switch] …`.
 * Unknown flags, missing values and repeated single-valued flags are errors that name the flag.
 */
import { decimalProblem, parseDecimal } from '../core';
import { t } from '../i18n';
import { translateRule } from '../i18n/errors';

export class CliError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CliError';
  }
}

export interface FlagSpec {
  /** Takes a value (`--density 4`) or is a switch (`--json`). */
  value: boolean;
  /** May be given several times (`--move`). */
  repeat?: boolean;
}

export interface ParsedArgs {
  command: string | undefined;
  flags: Map<string, string[]>;
  positional: string[];
}

export function parseArgs(argv: readonly string[], specs: Record<string, FlagSpec>, command?: string): ParsedArgs {
  const flags = new Map<string, string[]>();
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--') || arg === '--') {
      if (arg !== '--') positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const name = eq > 0 ? arg.slice(2, eq) : arg.slice(2);
    const spec = specs[name];
    if (!spec) {
      const known = Object.keys(specs).map((k) => `--${k}`).join(', ');
      throw new CliError(command ? t('cli.args.unknownFor', { flag: `--${name}`, command, known }) : t('cli.args.unknown', { flag: `--${name}`, known }));
    }
    let value = '';
    if (spec.value) {
      if (eq > 0) value = arg.slice(eq + 1);
      else {
        if (i + 1 >= argv.length || (argv[i + 1].startsWith('--') && argv[i + 1].length > 2))
          throw new CliError(t('cli.args.needsValue', { flag: `--${name}` }));
        value = argv[++i];
      }
    } else if (eq > 0) throw new CliError(t('cli.args.noValue', { flag: `--${name}`, value: arg.slice(eq + 1) }));
    const list = flags.get(name) ?? [];
    if (list.length > 0 && !spec.repeat) throw new CliError(t('cli.args.repeated', { flag: `--${name}` }));
    list.push(value);
    flags.set(name, list);
  }
  return { command, flags, positional };
}

/** The single value of a flag, or undefined. */
export function flag(args: ParsedArgs, name: string): string | undefined {
  return args.flags.get(name)?.[0];
}

/** One of the allowed words, or the default; the error lists the allowed words. */
export function choice<T extends string>(args: ParsedArgs, name: string, allowed: readonly T[], fallback: T): T {
  const v = flag(args, name);
  if (v === undefined) return fallback;
  if (!(allowed as readonly string[]).includes(v))
    throw new CliError(t('cli.args.choice', { flag: `--${name}`, allowed: allowed.join(', '), value: v }));
  return v as T;
}

/** An integer flag within [min, max]. */
export function intFlag(args: ParsedArgs, name: string, fallback: number, min: number, max: number): number {
  const v = flag(args, name);
  if (v === undefined) return fallback;
  if (!/^[+]?\d+$/.test(v.trim()) || Number(v) < min || Number(v) > max)
    throw new CliError(t('cli.args.integer', { flag: `--${name}`, min, max, value: v }));
  return Number(v);
}

/** "4x4" / "4x4x4" / "2048" → list of positive integers with 1..maxParts parts. */
export function sizeList(text: string, name: string, minParts: number, maxParts: number): number[] {
  const parts = text.toLowerCase().split(/[x×,]/);
  if (parts.length < minParts || parts.length > maxParts || parts.some((p) => !/^\d+$/.test(p.trim()))) {
    const shapes = [...(minParts === 1 ? ['N'] : []), 'NxM', ...(maxParts === 3 ? ['NxMxK'] : [])];
    const either = shapes.reduce((a, b) => t('cli.args.either', { first: a, second: b }));
    throw new CliError(t('cli.args.size', { flag: `--${name}`, shapes: either, value: text }));
  }
  return parts.map(Number);
}

/** A comma-separated list of finite decimal numbers (the core's strict reader) with an exact count range. */
export function numberTuple(text: string, what: string, min: number, max: number): number[] {
  const parts = text.split(',');
  const rule = min === max ? t('cli.args.tuple', { what, count: min, value: text }) : t('cli.args.tupleRange', { what, min, max, value: text });
  if (parts.length < min || parts.length > max) throw new CliError(rule);
  const bad = parts.find((p) => decimalProblem(p) !== null);
  if (bad !== undefined) throw new CliError(t('cli.args.tupleBad', { rule, bad: bad.trim(), problem: translateRule(decimalProblem(bad)!) }));
  return parts.map(parseDecimal);
}

