/**
 * The morph control of the editor and the 3D view: t from 0 (undeformed) to 1 (deformed) — a play/pause button
 * (aria-pressed), a slider and the value of t. Playing runs from 0 to 1 in MORPH_MS and stops; play at t = 1 starts
 * again from 0. With prefers-reduced-motion the button does not animate: each press steps t by MORPH_STEP. The
 * control shows the t its target holds (sync) and writes the user's t back; it holds no t of its own.
 */
import { num, t } from '../i18n';
import { h } from './dom';

/** Duration of one play from 0 to 1, ms. */
export const MORPH_MS = 2000;
/** The step of a press under prefers-reduced-motion, and of the slider. */
export const MORPH_STEP = 0.25;
const SLIDER_STEP = 0.01;

/** t after `dtMs` of playing from t (clamped at 1). */
export function morphAdvance(t: number, dtMs: number): number {
  return Math.min(1, t + dtMs / MORPH_MS);
}

/** The next t of a reduced-motion step: the next multiple of MORPH_STEP above t; from 1 back to 0. */
export function morphStep(t: number): number {
  if (t >= 1) return 0;
  return Math.min(1, (Math.floor(t / MORPH_STEP + 1e-9) + 1) * MORPH_STEP);
}

export interface MorphTarget {
  get(): number;
  set(t: number): void;
}

export class MorphControl {
  readonly root: HTMLElement;
  private readonly play: HTMLButtonElement;
  private readonly slider: HTMLInputElement;
  private readonly value: HTMLOutputElement;
  private frame = 0;
  private last = 0;
  /** The t this control wrote last while playing (another writer stops the play). */
  private written = NaN;

  /**
   * `prefix` '' gives the test ids play and morph; '3d-' gives 3d-play and 3d-morph. `what` is what morphs, in the
   * page's language as "the morph of …" reads it (in Czech the genitive: „plochy“, „modelu“).
   */
  constructor(private readonly target: MorphTarget, prefix: string, what: string) {
    this.play = h('button', { type: 'button', 'aria-pressed': 'false', title: t('chrome.morph.playTitle', { what }) }, t('chrome.morph.play'));
    this.play.dataset.testid = `${prefix}play`;
    this.slider = h('input', { type: 'range', min: '0', max: '1', step: String(SLIDER_STEP), 'aria-label': t('chrome.morph.slider', { what }) });
    this.slider.dataset.testid = `${prefix}morph`;
    this.value = h('output', { class: 'morph-value', 'aria-hidden': 'true' });
    this.play.addEventListener('click', () => (this.frame ? this.pause() : this.start()));
    this.slider.addEventListener('input', () => {
      this.pause();
      target.set(Number(this.slider.value));
    });
    this.root = h('div', { class: 'morph', role: 'group', 'aria-label': t('chrome.morph.group', { what }) }, this.play, this.slider, this.value);
    this.sync();
  }

  get playing(): boolean {
    return this.frame !== 0;
  }

  /** Shows the target's t (and stops a play that someone else's t interrupted). */
  sync(): void {
    const value = this.target.get();
    if (this.frame && value !== this.written) this.pause();
    this.slider.value = String(value);
    const text = t('chrome.morph.value', { t: num(value, 2) });
    this.slider.setAttribute('aria-valuetext', text);
    this.value.textContent = text;
  }

  start(): void {
    if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
      this.target.set(morphStep(this.target.get()));
      return;
    }
    if (this.target.get() >= 1) this.write(0);
    this.last = performance.now();
    this.play.setAttribute('aria-pressed', 'true');
    this.play.textContent = t('chrome.morph.pause');
    this.frame = requestAnimationFrame((now) => this.tick(now));
  }

  pause(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.play.setAttribute('aria-pressed', 'false');
    this.play.textContent = t('chrome.morph.play');
  }

  destroy(): void {
    this.pause();
  }

  private tick(now: number): void {
    const t = morphAdvance(this.target.get(), Math.max(0, now - this.last));
    this.last = now;
    this.write(t);
    if (t >= 1) this.pause();
    else this.frame = requestAnimationFrame((n) => this.tick(n));
  }

  private write(t: number): void {
    this.written = t;
    this.target.set(t);
  }
}
