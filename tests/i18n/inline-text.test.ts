/**
 * No user-visible text is written inline in src/ui: every word the page shows comes from the catalogues
 * (src/i18n/messages), so the Czech page has no English left on it. A scan of every string literal of src/ui (the
 * TypeScript parser reads them, so comments never count) for text: two words or more, a capitalised word, or any
 * word where the page shows text (a child of h(), a button, title/aria-label/placeholder/alt, textContent,
 * setAttribute of those). Literals that are code, not text, are passed over by where they stand (imports, CSS
 * classes and selectors, event and key names, comparisons, data-testid, an FfdError's rule, which i18n/errors.ts
 * translates); the few left are in ALLOWED, each with its reason.
 */
import { join } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { literals, ROOT, sourceFiles, type Literal } from './source-scan';

/** Text that is the same in every language, with the reason. */
const ALLOWED: Record<string, string> = {
  'FFD Lab': 'the product name',
  Posuny: "the thesis's own name of FFD1's displacement matrix in the Matlab export (a variable name)",
  Aplus: "a key of the pseudoinverse panel's matrix tables (data-matrix), not shown",
  Bplus: "a key of the pseudoinverse panel's matrix tables (data-matrix), not shown",
  Cplus: "a key of the pseudoinverse panel's matrix tables (data-matrix), not shown",
  // renderer-choice.ts: the renderer's fixed reasons are identifiers the page compares; FIXED_REASON shows each in the
  // page's language.
  'starting the WebGPU renderer…': 'an identifier of the renderer choice (shown through the catalogue)',
  'detecting WebGPU…': 'an identifier of the renderer choice (shown through the catalogue)',
  'the GPU device was lost; rebuilding it…': 'an identifier of the renderer choice (shown through the catalogue)',
  'printing (a browser prints a WebGPU canvas blank)': 'an identifier of the renderer choice (shown through the catalogue)',
  'Canvas2D chosen (ffdLab.setRenderer)': 'an identifier of the renderer choice (shown through the catalogue)',
  'C⁺B⁺ = SVD pinv(A)': 'a formula: the Penrose check of the skeleton product against the SVD pseudoinverse',
};
/** Code that reads like words: CSS class lists, XML/SVG markup, TeX and TikZ (commands, key=value options). */
const CODE_TEXT = [/^[a-z][a-z0-9]*(-[a-z0-9]+)+( [a-z][a-z0-9]*(-[a-z0-9]+)+)*$/, /^\s*<[?!a-zA-Z/]/, /\\[a-zA-Z]+/, /^[a-z][a-z ]*(=[^,]+)?(,[a-z][a-z ]*(=[^,]+)?)+$/];
/** CSS font shorthands and family names (code that names the shipped fonts). */
const FONT = /^(\d00 1em )?"?(Atkinson Hyperlegible (Next|Mono) Variable|DejaVu Sans)"?$/;

/** Attribute and property names whose value the page shows or speaks. */
const TEXT_ATTRS = new Set(['title', 'aria-label', 'aria-description', 'aria-roledescription', 'aria-valuetext', 'placeholder', 'alt', 'text', 'textContent', 'innerText', 'ariaLabel']);
/** Attribute and property names whose value is code (classes, ids, roles, types…). */
const CODE_ATTRS = new Set([
  // label: a GPU object's debug name (the page uses no <option label>).
  'label',
  'class', 'className', 'id', 'role', 'type', 'testid', 'data-testid', 'inputmode', 'autocomplete', 'href', 'rel', 'target', 'viewBox', 'd', 'fill', 'stroke', 'font', 'lang', 'for', 'name', 'accept', 'download', 'method', 'kind', 'mode', 'transform', 'points', 'dominant-baseline', 'text-anchor', 'preserveAspectRatio', 'cursor', 'display', 'visibility', 'xmlns', 'src', 'value', 'key', 'clipPathUnits', 'filter', 'mask', 'marker-end', 'marker-start', 'stroke-dasharray', 'stroke-linecap', 'stroke-linejoin', 'font-family', 'font-weight', 'font-style', 'font-size', 'paint-order', 'vector-effect', 'shape-rendering']);
/** Calls whose string arguments are code. */
const CODE_CALLS = new Set(['querySelector', 'querySelectorAll', 'closest', 'matches', 'addEventListener', 'removeEventListener', 'dispatchEvent', 'getPropertyValue', 'setProperty', 'removeProperty', 'add', 'remove', 'toggle', 'contains', 'getItem', 'setItem', 'removeItem', 'getContext', 'createElement', 'createElementNS', 'byId', 'getElementById', 'get', 'has', 'set', 'delete', 'getAttribute', 'hasAttribute', 'removeAttribute', 'toggleAttribute', 'postMessage', 'matchMedia', 'require', 'import', 'requestAdapter', 'Error', 'FfdError', 'Blob', 'download', 'replace', 'split', 'startsWith', 'endsWith', 'includes', 'indexOf', 'padStart', 'padEnd', 'join', 'CustomEvent', 'Event', 'KeyboardEvent', 'PointerEvent', 'MouseEvent', 'assertNever']);

function calleeName(call: ts.CallExpression | ts.NewExpression): string | null {
  const e = call.expression;
  if (ts.isIdentifier(e)) return e.text;
  if (ts.isPropertyAccessExpression(e)) return e.name.text;
  return null;
}

function propertyName(name: ts.PropertyName): string | null {
  if (ts.isIdentifier(name) || ts.isStringLiteral(name) || ts.isNoSubstitutionTemplateLiteral(name)) return name.text;
  return null;
}

type Place = 'code' | 'text' | 'other';

/** Where the literal stands: code (never text), a place the page shows text, or elsewhere. */
function place(lit: Literal): Place {
  let node: ts.Node = lit.node;
  let parent = node.parent;
  // Through conditionals, parentheses, ?? and ||, template spans and + concatenations, to what takes the value.
  while (
    parent &&
    (ts.isConditionalExpression(parent) ||
      ts.isParenthesizedExpression(parent) ||
      ts.isTemplateSpan(parent) ||
      ts.isTemplateExpression(parent) ||
      ts.isAsExpression(parent) ||
      (ts.isBinaryExpression(parent) && [ts.SyntaxKind.QuestionQuestionToken, ts.SyntaxKind.BarBarToken, ts.SyntaxKind.PlusToken].includes(parent.operatorToken.kind)))
  ) {
    if (ts.isConditionalExpression(parent) && parent.condition === node) return 'code';
    node = parent;
    parent = parent.parent;
  }
  if (!parent) return 'other';
  if (ts.isImportDeclaration(parent) || ts.isExportDeclaration(parent) || ts.isImportTypeNode(parent) || ts.isLiteralTypeNode(parent) || ts.isExternalModuleReference(parent)) return 'code';
  if (ts.isElementAccessExpression(parent) || ts.isCaseClause(parent)) return 'code';
  if (ts.isBinaryExpression(parent)) {
    const k = parent.operatorToken.kind;
    if ([ts.SyntaxKind.EqualsEqualsEqualsToken, ts.SyntaxKind.ExclamationEqualsEqualsToken, ts.SyntaxKind.EqualsEqualsToken, ts.SyntaxKind.ExclamationEqualsToken, ts.SyntaxKind.InKeyword].includes(k)) return 'code';
    if (k === ts.SyntaxKind.EqualsToken && ts.isPropertyAccessExpression(parent.left)) {
      const n = parent.left.name.text;
      if (TEXT_ATTRS.has(n)) return 'text';
      return 'code';
    }
  }
  if (ts.isPropertyAssignment(parent) && parent.initializer === node) {
    const n = propertyName(parent.name);
    if (n !== null && TEXT_ATTRS.has(n)) return 'text';
    if (n !== null && (CODE_ATTRS.has(n) || n.startsWith('data-') || n.startsWith('aria-') && n !== 'aria-label')) return 'code';
    return 'other';
  }
  if (ts.isPropertyAssignment(parent) || ts.isPropertyDeclaration(parent) && parent.name === node) return 'code';
  if (ts.isCallExpression(parent) || ts.isNewExpression(parent)) {
    const name = calleeName(parent);
    const args = parent.arguments ?? ts.factory.createNodeArray();
    const i = args.indexOf(node as ts.Expression);
    if (name === 'h' || name === 's') return i === 0 ? 'code' : 'text';
    if (name === 'setAttribute') {
      if (i === 0) return 'code';
      const attr = args[0];
      return ts.isStringLiteral(attr) && TEXT_ATTRS.has(attr.text) ? 'text' : 'code';
    }
    if (name === 'button' || name === 'say' || name === 'announce' || name === 'append' || name === 'prepend' || name === 'createTextNode' || name === 'replaceChildren') return i === 0 ? 'text' : 'other';
    if (name !== null && CODE_CALLS.has(name)) return 'code';
  }
  return 'other';
}

const WORDS = /[A-Za-z]{2,}[,.:;!?'’()–—…"]*\s+[,.:;!?'’()–—…"]*[A-Za-z]{2,}/;
const CAPITALISED = /^[A-Z][a-z]{2,}\b/;
const ANY_WORD = /[A-Za-z]{2,}/;

/** Whether the literal is text the page would show, by what it reads and where it stands. */
export function isInlineText(lit: Literal): boolean {
  const text = lit.text.trim();
  if (text in ALLOWED || FONT.test(text) || CODE_TEXT.some((r) => r.test(text))) return false;
  const where = place(lit);
  if (where === 'code') return false;
  if (where === 'text') return ANY_WORD.test(text.replace(/\{\}/g, ''));
  return WORDS.test(text) || CAPITALISED.test(text);
}

describe('no user-visible text written inline in src/ui', () => {
  it('every string of src/ui that the page shows comes from a catalogue', () => {
    const found: string[] = [];
    for (const f of sourceFiles(join(ROOT, 'src/ui'))) for (const l of literals(f)) if (isInlineText(l)) found.push(`${l.file}:${l.line} ${JSON.stringify(l.text)}`);
    expect(found).toEqual([]);
  });
});
