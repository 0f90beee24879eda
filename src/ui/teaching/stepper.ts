/**
 * Step-through of something that unfolds in steps (de Boor's levels, Boehm's insertions): a play/pause button, a
 * step slider, back and forward buttons, and a live line that says the step for screen readers. Keyboard: the
 * buttons and the slider's arrow keys; Space on the slider plays or pauses. Playing advances one step per
 * `intervalMs` and stops at the last step; play at the last step starts again from the first.
 */
import { t } from '../../i18n';
import { htmlEl } from './figure';

export interface StepperOptions {
  /** What is stepped through, for the slider's name ("de Boor levels"). */
  readonly label: string;
  /** The name of the whole group of controls ("Step through the de Boor levels"). */
  readonly group: string;
  /** The last step (steps are 0 … last). */
  last(): number;
  /** The sentence for step i (shown and announced). */
  describe(i: number): string;
  /** Called with each new step. */
  show(i: number): void;
  readonly intervalMs?: number;
  /** Prefix of the controls' data-role attributes (several steppers on one panel). */
  readonly role?: string;
}

export class Stepper {
  readonly root: HTMLElement;
  private readonly slider: HTMLInputElement;
  private readonly play: HTMLButtonElement;
  private readonly line: HTMLOutputElement;
  private timer: number | null = null;
  private step: number;
  /** The last step is shown: it stays shown when the number of steps changes. */
  private atEnd: boolean;

  constructor(parent: HTMLElement, private readonly opts: StepperOptions, initial: number) {
    const role = opts.role ?? '';
    this.root = htmlEl('div', { class: 'tp-stepper', role: 'group', 'aria-label': opts.group }, undefined, parent);
    const back = htmlEl('button', { type: 'button', 'data-role': `${role}back`, 'aria-label': t('theory.stepper.back') }, '◀', this.root);
    this.play = htmlEl('button', { type: 'button', 'data-role': `${role}play`, 'aria-pressed': 'false' }, t('theory.stepper.play'), this.root);
    const forward = htmlEl('button', { type: 'button', 'data-role': `${role}forward`, 'aria-label': t('theory.stepper.forward') }, '▶|', this.root);
    this.slider = htmlEl('input', { type: 'range', min: 0, step: 1, 'aria-label': t('theory.stepper.slider', { label: opts.label }), 'data-role': `${role}step` }, undefined, this.root);
    this.line = htmlEl('output', { 'aria-live': 'polite', 'data-role': `${role}step-text` }, '', this.root);
    this.step = initial;
    this.atEnd = initial >= opts.last();
    back.addEventListener('click', () => { this.pause(); this.go(this.step - 1); });
    forward.addEventListener('click', () => { this.pause(); this.go(this.step + 1); });
    this.play.addEventListener('click', () => (this.timer === null ? this.start() : this.pause()));
    this.slider.addEventListener('input', () => { this.pause(); this.go(Number(this.slider.value)); });
    this.slider.addEventListener('keydown', (e) => {
      if (e.key !== ' ') return;
      e.preventDefault();
      if (this.timer === null) this.start();
      else this.pause();
    });
    this.sync();
  }

  /** The step shown. */
  get value(): number {
    return this.step;
  }

  /** Whether it is playing. */
  get playing(): boolean {
    return this.timer !== null;
  }

  /** Shows step i (clamped to 0 … last). */
  go(i: number): void {
    this.step = Math.max(0, Math.min(this.opts.last(), Math.round(i)));
    this.atEnd = this.step === this.opts.last();
    this.sync();
    this.opts.show(this.step);
  }

  /** Re-reads the number of steps (after the stepped thing changed), keeping the step where it can. */
  sync(): void {
    const last = this.opts.last();
    this.step = this.atEnd ? last : Math.max(0, Math.min(last, this.step));
    this.slider.max = String(last);
    this.slider.value = String(this.step);
    this.slider.setAttribute('aria-valuetext', this.opts.describe(this.step));
    this.line.textContent = this.opts.describe(this.step);
  }

  private start(): void {
    if (this.step >= this.opts.last()) this.go(0);
    this.play.textContent = t('theory.stepper.pause');
    this.play.setAttribute('aria-pressed', 'true');
    const tick = (): void => {
      if (this.step >= this.opts.last()) { this.pause(); return; }
      this.go(this.step + 1);
      this.timer = window.setTimeout(tick, this.opts.intervalMs ?? 1100);
    };
    this.timer = window.setTimeout(tick, this.opts.intervalMs ?? 1100);
  }

  /** Stops playing (the step stays). */
  pause(): void {
    if (this.timer !== null) window.clearTimeout(this.timer);
    this.timer = null;
    this.play.textContent = t('theory.stepper.play');
    this.play.setAttribute('aria-pressed', 'false');
  }
}
