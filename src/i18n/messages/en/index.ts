/**
 * The English catalogue: the reference every other catalogue has the keys and placeholders of
 * (docs/architecture.md#languages). Keys are `area.thing`; `{name}` is a placeholder; a plural message has one string
 * per plural category (`one`, `other`) chosen by its `count`. The messages live in one file per key family (rules,
 * chrome, three, theory, editor, cli, shared); every language's catalogue has the same files with the same keys.
 */
import type { Catalogue } from '../../catalogue';
import { enChrome } from './chrome';
import { enCli } from './cli';
import { enEditor } from './editor';
import { enRules } from './rules';
import { enShared } from './shared';
import { enTheory } from './theory';
import { enThree } from './three';

export const en = { ...enChrome, ...enRules, ...enThree, ...enTheory, ...enEditor, ...enCli, ...enShared } satisfies Catalogue;

export type MessageKey = keyof typeof en;
