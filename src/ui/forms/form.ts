/** Form controls of the side panel: labelled fields that keep their value while the user types. */
import { h } from '../dom';
import { language, localiseNumberText } from '../../i18n';
import { checkRange, readNumberText, stayingMessage, steppedValue } from './number-text';

/** A value as a numeric field shows it: in the page's notation ("0,25" in Czech), which the field reads back. */
function fieldText(value: string): string {
  return localiseNumberText(value, language());
}

let uid = 0;
/** Each numeric field's way to drop refused or typed text (showValue, when the field's owner changes). */
const resets = new WeakMap<HTMLInputElement, () => void>();
const nextId = (p: string) => `${p}-${++uid}`;

export interface Field<T extends HTMLElement> {
  readonly row: HTMLElement;
  readonly input: T;
}

/**
 * The rule of coordinate and displacement fields (lattice units): within ±10⁶, nudged by the thesis's step 0.01.
 * Far beyond any figure, and it keeps the printed labels and the fit of the view finite.
 */
export const COORD = { min: -1e6, max: 1e6, step: 0.01 } as const;

/** A numeric field: its label row (with the message shown while the typed text is refused) and the input. */
export interface NumberField extends Field<HTMLInputElement> {
  /** The typed value, or null after showing why it is refused (the typed text stays for the user to fix). */
  read(): number | null;
}

/**
 * A labelled numeric field. `onCommit` runs on change (Enter, blur) and on ArrowUp/ArrowDown (± step, Shift ×10)
 * with the typed value; it may return a message to refuse it. Text that is not a number (readNumberText) or breaks
 * the field's `rule` is refused with a message naming the field, the value and the rule: the text stays, the model
 * is not touched, and `aria-invalid` is set. A plain text input rather than type="number", whose sanitising hides
 * the refused text (so the message could not name it) and drops it from the field.
 */
export function numberField(
  label: string,
  attrs: {
    min?: number;
    max?: number;
    integer?: boolean;
    step?: number;
    testid?: string;
    title?: string;
    /** A message line shared with other fields (it needs an id); the field's own one by default. */
    message?: HTMLElement;
    /**
     * A field paired with a slider: refused text is not left in the field (it would disagree with the slider); the
     * field shows the value in effect again and the message says what was refused and what stays.
     */
    keepsShown?: boolean;
  },
  onCommit: (value: number, input: HTMLInputElement) => string | null | void,
): NumberField {
  const id = nextId('num');
  const own = attrs.message === undefined;
  const message = attrs.message ?? h('span', { id: `${id}-msg`, class: 'field-message', role: 'alert', hidden: true });
  if (!message.id) message.id = `${id}-msg`;
  const input = h('input', {
    id,
    type: 'text',
    inputmode: attrs.min !== undefined && attrs.min >= 0 ? (attrs.integer ? 'numeric' : 'decimal') : 'text',
    spellcheck: 'false',
    autocomplete: 'off',
    'aria-describedby': message.id,
    title: attrs.title,
  });
  input.dataset.number = attrs.integer ? 'integer' : 'real';
  if (attrs.testid) input.dataset.testid = attrs.testid;
  const refuse = (text: string | null) => {
    const revert = text !== null && attrs.keepsShown === true && input.dataset.shown !== undefined;
    const shown = revert ? stayingMessage(text, input.dataset.shown!) : text;
    // A shared line is cleared only by the field that wrote it.
    if (own || text !== null || message.dataset.owner === id) {
      showMessage(message, shown);
      message.dataset.owner = text === null ? '' : id;
    }
    if (text) input.dataset.refused = '1';
    else delete input.dataset.refused;
    if (revert) {
      input.value = input.dataset.shown!;
      delete input.dataset.editing;
    }
    if (text && !revert) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };
  const read = (): number | null => {
    const r = readNumberText(label, input.value, attrs);
    const msg = r.ok ? checkRange(label, r.value, attrs) : r.message;
    if (msg || !r.ok) {
      refuse(msg);
      return null;
    }
    return r.value;
  };
  const commit = () => {
    const v = read();
    if (v === null) return;
    const msg = onCommit(v, input);
    refuse(msg || null);
    if (msg) return;
    delete input.dataset.editing;
    // The value in effect until the model's next frame shows it: a refusal typed before that frame is made
    // against this value (and says so), not the one before it.
    input.dataset.shown = fieldText(String(v));
  };
  resets.set(input, () => {
    delete input.dataset.editing;
    if (input.dataset.refused) refuse(null); // (no DOM writes on the frames with nothing to drop)
  });
  input.addEventListener('input', () => (input.dataset.editing = '1'));
  input.addEventListener('change', commit);
  input.addEventListener('keydown', (e) => {
    if ((e.key === 'ArrowUp' || e.key === 'ArrowDown') && attrs.step && !input.disabled) {
      const v = steppedValue(input.value, attrs.step, e.key === 'ArrowUp' ? 1 : -1, e.shiftKey, attrs);
      if (v === null) return;
      e.preventDefault();
      input.value = fieldText(String(v));
      commit();
    } else if (e.key === 'Escape' && (input.dataset.editing || input.dataset.refused)) {
      // Escape gives the typed text up: the field shows the model's value again.
      input.value = input.dataset.shown ?? '';
      delete input.dataset.editing;
      refuse(null);
    }
  });
  // The message sits outside the <label>, so it is the field's description, not part of its name.
  const row = h('div', { class: 'field' }, h('label', { class: 'field-label', for: id }, label), input, own ? message : null);
  return { row, input, read };
}

/**
 * Writes the model's value into a numeric field, unless the user is typing in it or it holds refused text (that
 * text is the user's until they fix it or press Escape). A committed field follows the model, e.g. on undo. The value
 * (a number as String() prints it) is shown in the page's notation ("0,25" in Czech).
 * `owner` names what the value belongs to (the selected point): when it changes, or the field is disabled, typed
 * and refused text is dropped, so it can never be applied to another point. A refusal also goes when the model's
 * value changes (Undo, a slider, another panel): the value it was refused against is gone.
 */
export function showValue(input: HTMLInputElement, model: string, owner = ''): void {
  const value = fieldText(model);
  const moved = input.dataset.refused !== undefined && input.dataset.shown !== undefined && input.dataset.shown !== value;
  input.dataset.shown = value;
  if (input.disabled || (input.dataset.owner ?? '') !== owner || moved) {
    // Another point (or none, or a field that no longer applies): what was typed for the last one is dropped.
    resets.get(input)?.();
    input.dataset.owner = owner;
  } else {
    if (input.getAttribute('aria-invalid') === 'true') return;
    if (input.dataset.editing && document.activeElement === input) return;
  }
  delete input.dataset.editing;
  if (input.value !== value) {
    // A focused field whose text is all selected (just focused, about to be typed over) stays all selected.
    const all = document.activeElement === input && input.selectionStart === 0 && input.selectionEnd === input.value.length;
    input.value = value;
    if (all) input.select();
  }
}

export function selectField(
  label: string,
  options: readonly (readonly [string, string])[],
  onChange: (value: string) => void,
  testid?: string,
): Field<HTMLSelectElement> {
  const id = nextId('sel');
  const input = h('select', { id });
  if (testid) input.dataset.testid = testid;
  for (const [value, text] of options) input.append(h('option', { value }, text));
  input.addEventListener('change', () => onChange(input.value));
  return { row: h('label', { class: 'field', for: id }, h('span', { class: 'field-label' }, label), input), input };
}

export function checkField(label: string, onChange: (on: boolean) => void, testid?: string): Field<HTMLInputElement> {
  const id = nextId('chk');
  const input = h('input', { id, type: 'checkbox' });
  if (testid) input.dataset.testid = testid;
  input.addEventListener('change', () => onChange(input.checked));
  return { row: h('label', { class: 'check', for: id }, input, h('span', {}, label)), input };
}

/** A button with text and an optional test id. */
export function button(text: string, onClick: () => void, attrs: { testid?: string; title?: string; class?: string } = {}): HTMLButtonElement {
  const b = h('button', { type: 'button', title: attrs.title, class: attrs.class });
  b.textContent = text;
  if (attrs.testid) b.dataset.testid = attrs.testid;
  b.addEventListener('click', onClick);
  return b;
}

/** A collapsible panel section. */
export function section(title: string, ...children: (Node | null)[]): HTMLDetailsElement {
  // The title is a level-2 heading (under the page's h1), so the sections are in the page's outline.
  const d = h('details', { class: 'panel-section', open: true }, h('summary', {}, h('h2', { class: 'panel-title' }, title)));
  for (const c of children) if (c) d.append(c);
  return d;
}

/** A message line for validation errors (role=alert so it is spoken when it appears). */
export function messageLine(testid?: string): HTMLParagraphElement {
  const p = h('p', { class: 'field-message', role: 'alert', hidden: true });
  if (testid) p.dataset.testid = testid;
  return p;
}

export function showMessage(p: HTMLElement, text: string | null): void {
  p.hidden = text === null;
  p.textContent = text ?? '';
}
