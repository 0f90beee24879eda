/** The contract between the theory section and its panels, and the layout of a panel's blocks. */
import type { SectionHost } from '../sections/section';
import { htmlEl, type Figure } from './figure';
import { richText } from './formula';

export interface PanelContext {
  host: SectionHost;
  /** The panel's parameters from the URL (without `p`). */
  params: URLSearchParams;
  /** Writes the panel's parameters to the URL (the section adds `p=<id>`). */
  save(params: Record<string, string>): void;
  /** Presentation mode (read on every draw). */
  presentation(): boolean;
}

export interface MountedPanel {
  /** Stops timers (a playing step-through). */
  unmount(): void;
  /** The panel's figures (the section redraws them when presentation mode changes their text size). */
  figures(): readonly Figure[];
  /** The numbers the panel shows, for tests and scripts. */
  automation(): Record<string, unknown>;
}

export interface Panel {
  id: string;
  title: string;
  mount(root: HTMLElement, ctx: PanelContext): MountedPanel;
}

/**
 * A block of a panel: its heading (`$…$` typeset), the figure column and the side column (prose, controls, readout); side by side
 * on a wide screen, the figure first in one column on a narrow one (teaching.css).
 */
export function block(root: HTMLElement, title: string): { fig: HTMLElement; side: HTMLElement } {
  const section = htmlEl('section', { class: 'tp-block' }, undefined, root);
  richText(htmlEl('h2', {}, undefined, section), title);
  const row = htmlEl('div', { class: 'tp-row' }, undefined, section);
  return { fig: htmlEl('div', { class: 'tp-fig' }, undefined, row), side: htmlEl('div', { class: 'tp-side' }, undefined, row) };
}

/** Reads a list of numbers "1,2;3,4" from a parameter, or the fallback when absent or malformed. */
export function readNumbers(params: URLSearchParams, key: string, fallback: number[]): number[] {
  const s = params.get(key);
  if (!s) return fallback;
  const v = s.split(/[,;]/).map(Number);
  return v.every(Number.isFinite) && v.length === fallback.length ? v : fallback;
}

/** Reads a list of numbers of any length (at least `min`). */
export function readList(params: URLSearchParams, key: string, fallback: number[], min = 1): number[] {
  const s = params.get(key);
  if (!s) return fallback;
  const v = s.split(',').map(Number);
  return v.every(Number.isFinite) && v.length >= min ? v : fallback;
}

/** Compact number text for URLs. */
export const num = (x: number): string => String(+x.toFixed(4));
