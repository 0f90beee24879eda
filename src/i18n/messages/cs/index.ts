/**
 * Český katalog (the Czech catalogue): the keys and placeholders of the English one (../en), in the terminology of the
 * thesis *Metody FFD* (řídicí body, řídicí mřížka, hustota, bázové funkce, uzlový vektor…;
 * docs/architecture.md#languages), in the same files per key family. Plural messages have Czech's forms: `one` (1),
 * `few` (2–4), `many` (fractions), `other` (0, 5 and more).
 */
import type { Message } from '../../catalogue';
import type { MessageKey } from '../en';
import { csChrome } from './chrome';
import { csCli } from './cli';
import { csEditor } from './editor';
import { csRules } from './rules';
import { csShared } from './shared';
import { csTheory } from './theory';
import { csThree } from './three';

export const cs: Record<MessageKey, Message> = { ...csChrome, ...csRules, ...csThree, ...csTheory, ...csEditor, ...csCli, ...csShared };
