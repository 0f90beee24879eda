/**
 * The language of the `ffd` command (docs/architecture.md#languages): `--lang cs|en`, a global flag every command
 * takes anywhere on its line, else the locale of the shell — LC_ALL, LC_MESSAGES, LANG in POSIX's order, where the
 * first that is set and not empty decides ("C", "POSIX" and languages FFD Lab does not speak mean English). The
 * language is set before anything prints; the decimal separator of the tables and figures follows it.
 */
import { DEFAULT_LANGUAGE, isLanguage, LANGUAGES, languageOfTag, setLanguage, t, type Language } from '../i18n';
import { CliError } from './args';

/** The environment variables that name the locale of messages, the first set (and not empty) deciding. */
const LOCALE_VARIABLES = ['LC_ALL', 'LC_MESSAGES', 'LANG'] as const;

/** The language the shell's locale asks for: the first of LOCALE_VARIABLES that is set decides. */
export function languageOfEnvironment(env: Readonly<Record<string, string | undefined>>): Language {
  for (const name of LOCALE_VARIABLES) {
    const value = env[name];
    if (value) return languageOfTag(value) ?? DEFAULT_LANGUAGE;
  }
  return DEFAULT_LANGUAGE;
}

/**
 * Sets the language of the command line `argv` (its `--lang X` or `--lang=X`, else the environment's) and returns
 * the line without the flag. A `--lang` the CLI does not speak is refused in the environment's language.
 */
export function applyLanguage(argv: readonly string[], env: Readonly<Record<string, string | undefined>>): string[] {
  setLanguage(languageOfEnvironment(env));
  const rest: string[] = [];
  let chosen: string | undefined;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg !== '--lang' && !arg.startsWith('--lang=')) {
      rest.push(arg);
      continue;
    }
    if (chosen !== undefined) throw new CliError(t('cli.args.repeated', { flag: '--lang' }));
    if (arg !== '--lang') chosen = arg.slice('--lang='.length);
    else if (i + 1 < argv.length && !(argv[i + 1].startsWith('--') && argv[i + 1].length > 2)) chosen = argv[++i];
    else throw new CliError(t('cli.args.needsValue', { flag: '--lang' }));
  }
  if (chosen !== undefined) {
    if (!isLanguage(chosen)) throw new CliError(t('cli.args.choice', { flag: '--lang', allowed: LANGUAGES.join(', '), value: chosen }));
    setLanguage(chosen);
  }
  return rest;
}

/** The decimal separator of the language in effect (one home: src/i18n/figure-words.ts). */
export { decimalSeparator } from '../i18n/figure-words';
