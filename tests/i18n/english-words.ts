/**
 * A detector of English left in a Czech text: English words that are no Czech word (Czech has "a", "to", "on", "by",
 * so those are not listed), with Unicode-aware word edges ("ať" is not "at"); a word inside a hyphenated name does
 * not count. The unit tests' counterpart of e2e/languages.spec.ts's list, with the words the core's phrases use.
 */
const ENGLISH =
  /(?<![\p{L}-])(the|and|of|with|from|is|are|this|that|for|each|every|at|in|not|page|page's|section|corner|mirror|axis|across|point|points|lattice|surface|size|grid|weight|weights|knots|degree|fixed|locked|free|pinned|moves|along|holds|exact|claim|row|rows|corner)(?![\p{L}-])/giu;

/** Each English word of the text with a little context around it; empty when the text reads wholly in Czech. */
export function englishIn(text: string): string[] {
  return [...text.matchAll(ENGLISH)].map((m) => text.slice(Math.max(0, m.index - 25), m.index + m[0].length + 25));
}
