/**
 * The English catalogue: the reference every other catalogue has the keys and placeholders of
 * (docs/architecture.md#languages). Keys are `area.thing`; `{name}` is a placeholder; a plural message has one
 * string per plural category (`one`, `other`) chosen by its `count`.
 */
import type { Catalogue } from '../catalogue';

export const en = {
  'lang.label': 'language',
  'lang.title': 'the language of the page (remembered; a copied link opens in it)',
  'error.withValue': '{field} {rule} (got {value})',
} satisfies Catalogue;

export type MessageKey = keyof typeof en;
