/**
 * The theory section: thesis chapter 2 as live figures, one panel at a time (sub-tabs), and the timing
 * comparison of tables 3.3–3.5. URL state `t=p=<panel>&<panel parameters>`.
 */
import { t } from '../../i18n';
import type { Section } from './section';
import { theoryPanels } from '../teaching/panels';
import type { MountedPanel } from '../teaching/panel';
import '../teaching/teaching.css';

export const theorySection: Section = {
  id: 'theory',
  get title() {
    return t('theory.section.title');
  },
  mount(host) {
    const root = host.root;
    const wrap = document.createElement('div');
    wrap.className = 'tp-root';
    root.appendChild(wrap);
    const tabs = document.createElement('div');
    tabs.className = 'tp-tabs';
    tabs.setAttribute('role', 'tablist');
    tabs.setAttribute('aria-label', t('theory.section.tabs'));
    wrap.appendChild(tabs);
    const body = document.createElement('div');
    body.className = 'tp-body';
    body.setAttribute('role', 'tabpanel');
    wrap.appendChild(body);

    const initial = new URLSearchParams(host.readState() ?? '');
    let current: { id: string; mounted: MountedPanel } | null = null;
    const buttons = new Map<string, HTMLButtonElement>();

    const present = (): void => {
      wrap.classList.toggle('tp-present', host.presentation());
    };

    const open = (id: string, params: URLSearchParams, write: boolean): void => {
      const panel = theoryPanels.find((p) => p.id === id) ?? theoryPanels[0];
      current?.mounted.unmount();
      body.replaceChildren();
      for (const [pid, b] of buttons) {
        b.setAttribute('aria-selected', String(pid === panel.id));
        b.tabIndex = pid === panel.id ? 0 : -1;
      }
      present();
      const mounted = panel.mount(body, {
        host,
        params,
        presentation: () => host.presentation(),
        save: (p) => host.writeState(new URLSearchParams({ p: panel.id, ...p }).toString()),
      });
      current = { id: panel.id, mounted };
      if (write) host.writeState(new URLSearchParams({ p: panel.id }).toString());
      body.setAttribute('aria-label', panel.title);
    };

    theoryPanels.forEach((p, i) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.setAttribute('role', 'tab');
      b.dataset.panel = p.id;
      b.textContent = `${i + 1} ${p.title}`;
      b.addEventListener('click', () => {
        open(p.id, new URLSearchParams(), true);
        host.announce(t('theory.section.opened', { title: p.title }));
      });
      b.addEventListener('keydown', (e) => {
        const k = theoryPanels.findIndex((q) => q.id === current?.id);
        const d = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
        if (!d) return;
        e.preventDefault();
        const next = theoryPanels[(k + d + theoryPanels.length) % theoryPanels.length];
        open(next.id, new URLSearchParams(), true);
        buttons.get(next.id)?.focus();
      });
      buttons.set(p.id, b);
      tabs.appendChild(b);
    });

    const start = initial.get('p') ?? theoryPanels[0].id;
    initial.delete('p');
    open(start, initial, false);
    // Follow presentation mode as it is switched: the CSS scales the lines, the figures redraw their text larger.
    const stopFollowing = host.onPresentationChange(() => {
      present();
      for (const f of current?.mounted.figures() ?? []) f.refresh();
    });

    return {
      unmount() {
        stopFollowing();
        current?.mounted.unmount();
        current = null;
      },
      automation() {
        return { panel: current?.id ?? null, panels: theoryPanels.map((p) => p.id), ...(current?.mounted.automation() ?? {}) };
      },
    };
  },
};
