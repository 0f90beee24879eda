/**
 * Český katalog (the Czech catalogue): the keys and placeholders of messages/en.ts, in the terminology of the thesis
 * *Metody FFD* (řídicí body, řídicí mřížka, hustota, bázové funkce, uzlový vektor…; docs/architecture.md#languages).
 * Plural messages have Czech's forms: `one` (1), `few` (2–4), `many` (fractions), `other` (0, 5 and more).
 */
import type { Message } from '../catalogue';
import type { MessageKey } from './en';

export const cs: Record<MessageKey, Message> = {
  'lang.label': 'jazyk',
  'lang.title': 'jazyk stránky (zapamatuje se; zkopírovaný odkaz se otevře v něm)',
  'error.withValue': '{field} {rule} (zadáno {value})',
};
