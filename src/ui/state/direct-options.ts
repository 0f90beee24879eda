/**
 * The Direct mode's solve options on the page (2D and 3D): the energy, the mirror plane, the boundary continuity
 * and the axis lock (docs/mathematics.md#smooth-direct-manipulation). Plain state in the page's store, read from
 * and written to the URL here, turned into the core's ManipOptions by manipOptionsOf. DOM-free.
 */
import { ENERGY_KINDS, FfdError, type EnergyKind, type ManipOptions } from '../../core';
import { t, type MessageKey } from '../../i18n';

export type MirrorChoice = 'none' | 'x' | 'y' | 'z';
export type ContinuityChoice = 'none' | '0' | '1' | '2';
export type LockChoice = 'none' | 'x' | 'y' | 'z';

export interface DirectSolveOptions {
  energy: EnergyKind;
  symmetry: MirrorChoice;
  continuity: ContinuityChoice;
  lock: LockChoice;
}

export const MIRROR_CHOICES: readonly MirrorChoice[] = ['none', 'x', 'y', 'z'];
export const CONTINUITY_CHOICES: readonly ContinuityChoice[] = ['none', '0', '1', '2'];
export const LOCK_CHOICES: readonly LockChoice[] = ['none', 'x', 'y', 'z'];

export function defaultDirectOptions(): DirectSolveOptions {
  return { energy: 'norm', symmetry: 'none', continuity: 'none', lock: 'none' };
}

/** Each energy's name in the selector. */
const ENERGY_LABEL: Record<EnergyKind, MessageKey> = { norm: 'state.direct.energy.norm', membrane: 'state.direct.energy.membrane', bending: 'state.direct.energy.bending' };
/** What the solve minimises, per energy. */
const ENERGY_GOAL: Record<EnergyKind, MessageKey> = { norm: 'state.direct.goal.norm', membrane: 'state.direct.goal.membrane', bending: 'state.direct.goal.bending' };

/** The labels of the panel's selectors, per dimension (z only in 3D). */
export function directChoiceLabels(dim: 2 | 3): {
  energy: [EnergyKind, string][];
  symmetry: [MirrorChoice, string][];
  continuity: [ContinuityChoice, string][];
  lock: [LockChoice, string][];
} {
  const axes = (['x', 'y', 'z'] as const).slice(0, dim);
  return {
    energy: ENERGY_KINDS.map((k) => [k, t(ENERGY_LABEL[k])] as [EnergyKind, string]),
    symmetry: [['none', t('state.direct.symmetry.none')], ...axes.map((a) => [a, t('state.direct.symmetry.axis', { axis: a })] as [MirrorChoice, string])],
    continuity: [['none', t('state.direct.continuity.none')], ['0', t('state.direct.continuity.0')], ['1', t('state.direct.continuity.1')], ['2', t('state.direct.continuity.2')]],
    lock: [['none', t('state.direct.lock.none')], ...axes.map((a) => [a, t('state.direct.lock.axis', { axis: a })] as [LockChoice, string])],
  };
}

function pick<T extends string>(field: string, value: unknown, allowed: readonly T[]): T {
  if (typeof value !== 'string' || !(allowed as readonly string[]).includes(value)) throw new FfdError(field, value, `must be one of ${allowed.join(', ')}`);
  return value as T;
}

/** Reads the options of a URL object over the defaults (FfdError naming the field otherwise). */
export function directOptionsFromObject(doc: Record<string, unknown>, field: string, dim: 2 | 3): DirectSolveOptions {
  const o = defaultDirectOptions();
  const axes = dim === 2 ? (['none', 'x', 'y'] as const) : MIRROR_CHOICES;
  if (doc.energy !== undefined) o.energy = pick(`${field}.energy`, doc.energy, ENERGY_KINDS);
  if (doc.symmetry !== undefined) o.symmetry = pick(`${field}.symmetry`, doc.symmetry, axes);
  if (doc.continuity !== undefined) o.continuity = pick(`${field}.continuity`, doc.continuity, CONTINUITY_CHOICES);
  if (doc.lock !== undefined) o.lock = pick(`${field}.lock`, doc.lock, axes);
  return o;
}

/** The keys that differ from the defaults (so a plain link stays short). */
export function directOptionsToObject(o: DirectSolveOptions): Record<string, string> {
  const d = defaultDirectOptions();
  const out: Record<string, string> = {};
  for (const k of ['energy', 'symmetry', 'continuity', 'lock'] as const) if (o[k] !== d[k]) out[k] = o[k];
  return out;
}

/** The core's options for these choices. */
export function manipOptionsOf(o: DirectSolveOptions): ManipOptions {
  const m: ManipOptions = {};
  if (o.energy !== 'norm') m.energy = { kind: o.energy };
  if (o.symmetry !== 'none') m.symmetry = { axis: o.symmetry };
  if (o.continuity !== 'none') m.continuity = Number(o.continuity) as 0 | 1 | 2;
  if (o.lock !== 'none') m.lock = o.lock;
  return m;
}

/** One line for the panel: what the solve minimises and keeps. */
export function describeDirectOptions(o: DirectSolveOptions): string {
  const parts = [t(ENERGY_GOAL[o.energy])];
  if (o.symmetry !== 'none') parts.push(t('state.direct.goal.symmetry', { axis: o.symmetry }));
  if (o.continuity !== 'none') parts.push(t('state.direct.goal.continuity', { order: '⁰¹²'[Number(o.continuity)] }));
  if (o.lock !== 'none') parts.push(t('state.direct.goal.lock', { axis: o.lock }));
  return t('state.direct.solve', { parts: parts.join('; ') });
}
