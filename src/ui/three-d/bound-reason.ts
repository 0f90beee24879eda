/**
 * Why the displacement bound does not apply to a lattice, in the language (docs/architecture.md#languages). The
 * core's report gives the reason in English words (core/check/bound.ts); each reason it can give has a message here,
 * and the English message read as a pattern (a `{name}` matches any text) finds the reason's values — the axis, its
 * degree, the kind of its knots — which the message in the language in effect then says. A reason no pattern matches
 * is shown as the core wrote it.
 */
import type { KnotKind } from '../../core';
import { CATALOGUES, t, type MessageKey } from '../../i18n';

const REASONS: readonly MessageKey[] = [
  'three.bound.reason.bernstein',
  'three.bound.reason.nurbs',
  'three.bound.reason.degree',
  'three.bound.reason.knots',
  'three.bound.reason.grid',
];

/** The knots' kind as the reason names it, in the language. */
const KNOT_KIND: Record<KnotKind, MessageKey> = { clamped: 'three.knots.clamped', uniform: 'three.knots.uniform', explicit: 'three.knots.explicit' };

interface ReasonPattern {
  key: MessageKey;
  regex: RegExp;
  names: string[];
}

let patterns: ReasonPattern[] | null = null;

/** The English messages as whole-text patterns, built once. */
function reasonPatterns(): ReasonPattern[] {
  if (patterns) return patterns;
  patterns = REASONS.map((key) => {
    const names: string[] = [];
    const source = (CATALOGUES.en[key] as string)
      .split(/(\{[A-Za-z]+\})/)
      .map((part) => {
        const m = /^\{([A-Za-z]+)\}$/.exec(part);
        if (!m) return part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
        names.push(m[1]);
        return '(\\S+?)';
      })
      .join('');
    return { key, regex: new RegExp(`^${source}$`), names };
  });
  return patterns;
}

/** The core's reason (DisplacementBoundReport.reason) in the language in effect. */
export function boundReasonText(reason: string): string {
  for (const p of reasonPatterns()) {
    const m = p.regex.exec(reason);
    if (!m) continue;
    const params: Record<string, string | number> = {};
    p.names.forEach((name, i) => {
      const value = m[i + 1];
      if (name === 'degree') params[name] = Number(value);
      else if (name === 'knots') params[name] = value in KNOT_KIND ? t(KNOT_KIND[value as KnotKind]) : value;
      else params[name] = value;
    });
    return t(p.key, params);
  }
  return reason;
}

