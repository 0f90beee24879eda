/**
 * Reading a number the user typed into a field: the rule every numeric field of the panels applies before its own
 * (range, integer) checks. Messages read like the core's FfdError: the field, the rule, then (got the value).
 * Pure, so the messages are tested without a page.
 *
 * Accepted: optional sign (also the typographic minus U+2212 the page prints), digits with one decimal point or
 * comma, an optional exponent — "0.25", "-1,5", "−0.8", "2e-3", ".5". Surrounding spaces are ignored.
 */
import { num, t } from '../../i18n';

const NUMBER = /^[+-]?(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?$/;

export type NumberRead = { ok: true; value: number } | { ok: false; message: string };

/** The field's rule, as far as reading it needs: the examples in the message fit it. */
export interface NumberRule {
  min?: number;
  max?: number;
  integer?: boolean;
}

/**
 * Reads the typed text; refuses text that is not a number with a message whose examples fit the field: "a whole
 * number such as 4" for an integer field (4 kept within its range), no negative example where negatives are out.
 */
export function readNumberText(field: string, text: string, rule: NumberRule = {}): NumberRead {
  // The Czech page prints numbers of five digits and more with thin spaces between the thousands ("16 384").
  const typed = text.trim().replace(/\u2212/g, '-').replace(/\u202f/g, '');
  const what = t(rule.integer ? 'forms.number.whole' : 'forms.number.any');
  if (typed === '') return { ok: false, message: t('forms.number.empty', { field, what }) };
  if (!NUMBER.test(typed)) return { ok: false, message: t('forms.number.notNumber', { field, what, examples: examples(rule), text: text.trim() }) };
  const value = Number(typed.replace(',', '.'));
  if (!Number.isFinite(value)) return { ok: false, message: t('forms.number.notFinite', { field, text: text.trim() }) };
  return { ok: true, value: Object.is(value, -0) ? 0 : value };
}

/** Example values that the rule accepts, in words. */
function examples(rule: NumberRule): string {
  const within = (x: number) => Math.min(rule.max ?? x, Math.max(rule.min ?? x, x));
  if (rule.integer) return num(within(4));
  const list = (rule.min !== undefined && rule.min >= 0 ? [0.25, 1.5, 2e-3] : [0.25, -1.5, 2e-3]).filter((x) => within(x) === x);
  if (list.length === 0) return num(within(0.25));
  const [a, b, c] = list.map((x) => (x === 2e-3 ? '2e-3' : num(x)));
  return c !== undefined ? t('forms.number.examples3', { a, b, c }) : b !== undefined ? t('forms.number.examples2', { a, b }) : a;
}

/** The range rule of a field: a message naming the field, the value and the rule, or null when it holds. */
export function checkRange(field: string, value: number, rule: { min?: number; max?: number; integer?: boolean }): string | null {
  const { min, max, integer } = rule;
  const range =
    min !== undefined && max !== undefined
      ? t('forms.number.fromTo', { min, max })
      : min !== undefined
        ? t('forms.number.atLeast', { min })
        : max !== undefined
          ? t('forms.number.atMost', { max })
          : '';
  const kind = t(integer ? 'forms.number.whole' : 'forms.number.any');
  const what = range ? `${kind} ${range}` : kind;
  if ((integer && !Number.isInteger(value)) || (min !== undefined && value < min) || (max !== undefined && value > max))
    return t('forms.number.outOfRange', { field, what, value });
  return null;
}

/**
 * The value ArrowUp (+1) or ArrowDown (−1) makes of the typed text: ± step (×10 with Shift), rounded to one digit
 * below the step (so 0.1 + 0.01 reads 0.11, not 0.10999…), kept within min..max; null when the text is no number.
 */
export function steppedValue(text: string, step: number, dir: 1 | -1, shift: boolean, rule: { min?: number; max?: number } = {}): number | null {
  const r = readNumberText('', text);
  if (!r.ok) return null;
  const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  let v = Number((r.value + dir * step * (shift ? 10 : 1)).toFixed(digits + 1));
  if (rule.min !== undefined) v = Math.max(rule.min, v);
  if (rule.max !== undefined) v = Math.min(rule.max, v);
  return Object.is(v, -0) ? 0 : v;
}

/** The message of a refusal whose field shows the value in effect again (a field paired with a slider). */
export function stayingMessage(message: string, shown: string): string {
  return t('forms.number.stays', { message, shown });
}
