/**
 * The status line: the active backend (with the reason when it is the CPU), the renderer of the canvas (with the
 * reason when it is the Canvas2D fallback), the frame time and the grid.
 */
import { num, t } from '../../i18n';
import { h } from '../dom';
import { reasonText, type RenderState } from '../renderer-choice';
import { countText } from './count-text';

export interface BackendState {
  readonly active: 'webgpu' | 'cpu';
  /** Why the CPU path is active (null on WebGPU). */
  readonly reason: string | null;
  /** Adapter "vendor / architecture" when WebGPU exists. */
  readonly adapter: string | null;
  /** What runs where, in words. */
  readonly detail: string;
}

export class StatusLine {
  readonly backend = h('span', { class: 'backend' });
  private readonly reason = h('span', { class: 'status-item reason' });
  readonly renderer = h('span', { class: 'backend' });
  private readonly renderReason = h('span', { class: 'status-item reason' });
  private renderText = '';
  private readonly timing = h('span', { class: 'timing' });
  private readonly grid = h('span', { class: 'grid' });
  private readonly message = h('span', { class: 'status-message' });

  constructor(readonly root: HTMLElement) {
    this.backend.dataset.testid = 'backend';
    this.timing.dataset.testid = 'frame-time';
    this.renderer.dataset.testid = 'renderer';
    root.replaceChildren(
      h('span', { class: 'status-key' }, `${t('chrome.status.backend')} `, this.backend),
      this.reason,
      h('span', { class: 'status-key' }, `${t('chrome.status.drawnBy')} `, this.renderer),
      this.renderReason,
      h('span', { class: 'status-item minor' }, this.timing),
      h('span', { class: 'status-item minor' }, this.grid),
      this.message,
    );
  }

  setBackend(b: BackendState): void {
    this.backend.textContent = b.active;
    this.reason.textContent = b.active === 'cpu' ? ` (${b.reason ?? t('chrome.status.cpu')})` : ` (${b.adapter ?? t('chrome.status.adapter')})`;
    this.reason.title = `${this.reason.textContent.trim()} — ${b.detail}`;
    this.backend.title = b.detail;
  }

  setRenderer(r: RenderState): void {
    const text = `${r.active}|${r.reason}`;
    if (text === this.renderText) return;
    this.renderText = text;
    this.renderer.textContent = r.active;
    const reason = r.reason === null ? null : reasonText(r.reason);
    this.renderReason.textContent = reason ? ` (${reason})` : '';
    this.renderReason.title = reason ?? '';
    this.renderer.title = t(r.active === 'webgpu' ? 'chrome.status.drawnWebgpu' : 'chrome.status.drawnCanvas2d');
  }

  /** `where`: what evaluated this frame's grid ("CPU f64", "GPU f32"). */
  setFrame(totalMs: number, computeMs: number, drawMs: number, counts: readonly number[] | null, where: string): void {
    const timing = t('chrome.status.frame', { total: num(totalMs, 1), evaluate: num(computeMs, 1), draw: num(drawMs, 1) });
    const n = counts ? counts[0] * counts[1] : 0;
    const grid = counts ? t('chrome.status.grid', { count: n, points: countText(n), nu: counts[0], nv: counts[1], where }) : '';
    // Their boxes may cut them with an ellipsis on a narrow screen: the whole text is their title.
    for (const [el, text] of [
      [this.timing, timing],
      [this.grid, grid],
    ] as const) {
      el.textContent = text;
      const box = el.parentElement!;
      if (box.title !== text) box.title = text;
    }
  }

  /**
   * While a section (3D, Theory) is shown the editor's frame time and grid are not what is on screen: hidden then
   * (the section says its own numbers); the backend and renderer stay.
   */
  sectionShown(on: boolean): void {
    this.timing.parentElement!.hidden = on;
    this.grid.parentElement!.hidden = on;
  }

  /** The transient message shown now ('' when none). */
  get said(): string {
    return this.message.textContent ?? '';
  }

  /** A transient message (errors of a file, the URL, copying the link). */
  say(text: string, kind: 'info' | 'error' = 'info'): void {
    this.message.textContent = text;
    this.message.title = text;
    this.message.dataset.kind = kind;
  }
}
