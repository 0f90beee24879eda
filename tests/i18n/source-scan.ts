/**
 * Reading the source for the catalogue tests: every string literal of a file with where it stands (the TypeScript
 * parser, so comments and regular expressions are never mistaken for text), and every FfdError's rule.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import ts from 'typescript';

export const ROOT = resolve(__dirname, '../..');

export function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? sourceFiles(p) : p.endsWith('.ts') ? [p] : [];
  });
}

export interface Literal {
  file: string;
  line: number;
  /** The literal's text; a template's ${…} parts read as "{}". */
  text: string;
  node: ts.Node;
}

function parse(file: string): ts.SourceFile {
  return ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.ES2022, true);
}

function templateText(node: ts.TemplateExpression): string {
  return node.head.text + node.templateSpans.map((s) => `{}${s.literal.text}`).join('');
}

/** Every string and template literal of the file. */
export function literals(file: string): Literal[] {
  const src = parse(file);
  const out: Literal[] = [];
  const visit = (node: ts.Node): void => {
    let text: string | null = null;
    if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) text = node.text;
    else if (ts.isTemplateExpression(node)) text = templateText(node);
    if (text !== null) {
      out.push({ file: relative(ROOT, file), line: src.getLineAndCharacterOfPosition(node.getStart()).line + 1, text, node });
      if (ts.isTemplateExpression(node)) node.templateSpans.forEach((s) => visit(s.expression));
      return;
    }
    ts.forEachChild(node, visit);
  };
  visit(src);
  return out;
}

/** The texts an expression can have: a literal's, both branches of a conditional; null for anything else. */
function possibleTexts(node: ts.Expression): string[] | null {
  if (ts.isParenthesizedExpression(node)) return possibleTexts(node.expression);
  if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) return [node.text];
  // A ${…} becomes "1": a rule pattern's {name} matches any text.
  if (ts.isTemplateExpression(node)) return [node.head.text + node.templateSpans.map((s) => `1${s.literal.text}`).join('')];
  if (ts.isConditionalExpression(node)) {
    const a = possibleTexts(node.whenTrue);
    const b = possibleTexts(node.whenFalse);
    return a && b ? [...a, ...b] : null;
  }
  if (ts.isBinaryExpression(node) && node.operatorToken.kind === ts.SyntaxKind.PlusToken) {
    const a = possibleTexts(node.left);
    const b = possibleTexts(node.right);
    return a && b ? a.flatMap((x) => b.map((y) => x + y)) : null;
  }
  return null;
}

export interface Rule {
  file: string;
  line: number;
  /** What the rule can read (a ${…} reads "1"); null when it is computed elsewhere (passed on). */
  texts: string[] | null;
}

/**
 * The library's functions that make an FfdError of a rule handed to them, and which argument that rule is: the
 * lattice files' lineError (the rule of a bad line), the JSON reader's fail (the reason its "must be valid JSON
 * ({rule} at …)" names, translated as a rule of its own). `file` limits a method to the file that declares it.
 */
const RULE_BUILDERS: readonly { name: string; index: number; file?: string }[] = [
  { name: 'lineError', index: 4 },
  { name: 'fail', index: 0, file: 'src/core/io/json.ts' },
];

function builderIndex(call: ts.CallExpression, file: string): number | null {
  const callee = call.expression;
  const name = ts.isIdentifier(callee) ? callee.text : ts.isPropertyAccessExpression(callee) ? callee.name.text : null;
  const builder = RULE_BUILDERS.find((b) => b.name === name && (b.file === undefined || b.file === file));
  return builder && call.arguments.length > builder.index ? builder.index : null;
}

/** The rule of every `new FfdError(field, value, rule)` in the file, and of every call of a RULE_BUILDERS function. */
export function ffdErrorRules(file: string): Rule[] {
  const src = parse(file);
  const name = relative(ROOT, file);
  const out: Rule[] = [];
  const visit = (node: ts.Node): void => {
    const line = (): number => src.getLineAndCharacterOfPosition(node.getStart()).line + 1;
    if (ts.isNewExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === 'FfdError' && node.arguments && node.arguments.length === 3)
      out.push({ file: name, line: line(), texts: possibleTexts(node.arguments[2]) });
    if (ts.isCallExpression(node)) {
      const index = builderIndex(node, name);
      if (index !== null) out.push({ file: name, line: line(), texts: possibleTexts(node.arguments[index]) });
    }
    ts.forEachChild(node, visit);
  };
  visit(src);
  return out;
}
