/**
 * The page: composes the store, the chrome (toolbar, theme, presentation, status line, the body's state for CSS),
 * the editor, the sections beside it, the URL state and the backend. It only wires them together; each part lives
 * in its own module (docs/architecture.md).
 */
import { t } from '../i18n';
import { Announcer } from './a11y/announcer';
import { mirrorBodyState } from './chrome/body-state';
import { firstRunHint } from './chrome/first-run';
import { Help } from './chrome/help';
import { Presentation } from './chrome/presentation';
import { drawPanesForPrint } from './chrome/print';
import { StatusLine } from './chrome/status-line';
import { reopenIn } from './chrome/language';
import { installTheme, setTheme } from './chrome/theme';
import { Toolbar } from './chrome/toolbar';
import { byId } from './dom';
import { Backend } from './backend';
import { Editor } from './editor/editor';
import { UrlSync } from './chrome/url-sync';
import type { Section } from './sections/section';
import { SectionSwitcher } from './sections/section-host';
import { encodeState as encodeThreeDState } from './three-d/state';
import { DEFAULT_PRESET_ID, presetById } from './state/presets';
import { Store } from './state/store';

export class App {
  readonly store: Store;
  readonly announcer = new Announcer(byId('announcer'));
  readonly status = new StatusLine(byId('status'));
  readonly backend: Backend;
  readonly editor: Editor;
  readonly sections: SectionSwitcher;
  readonly url: UrlSync;
  private readonly toolbar: Toolbar;
  private readonly presentation: Presentation;
  private readonly help = new Help();

  constructor() {
    const preset = presetById(DEFAULT_PRESET_ID)!;
    const start = preset.build();
    const store = (this.store = new Store(start.lattice, start.name, start.view));
    mirrorBodyState(store);
    installTheme(store);
    const announce = (text: string) => this.announcer.say(text);
    this.backend = new Backend(store, (state, evaluator) => {
      this.status.setBackend(state);
      this.editor.backendChanged(evaluator?.backend === 'webgpu' ? t('chrome.backend.deviceUnusable') : t('chrome.backend.noWebgpu', { reason: state.reason ?? '' }));
    });
    this.editor = new Editor({
      store,
      announcer: this.announcer,
      status: this.status,
      backend: this.backend,
      initialPreset: preset,
      // The 3D tab starts from its state: remounted, it shows the lattice (around the sphere model).
      openThreeD: (lattice) => {
        this.sections.show(null);
        this.sections.show('3d', encodeThreeDState({ model: 'sphere', wireframe: false, lattice }));
      },
    });
    drawPanesForPrint(this.editor);
    this.sections = new SectionSwitcher(byId('section-host'), store, {
      announce,
      evaluator: () => this.backend.evaluator,
      stateChanged: () => this.url.queue(),
    });
    this.url = new UrlSync(store, this.sections, {
      say: (text, kind) => this.status.say(text, kind),
      announce,
      opened: (name, lattice) => this.editor.origin.opened(name, lattice),
    }, byId<HTMLAnchorElement>('embed-open'));
    this.presentation = new Presentation(store, () => this.editor.foldable(), announce);
    this.toolbar = new Toolbar(store, {
      setMode: (m) => {
        this.sections.show(null);
        this.editor.setMode(m);
      },
      preset: (id) => this.editor.loadPreset(id),
      presetState: () => this.editor.origin.state,
      toggleTheme: () => {
        const next = store.page.theme === 'dark' ? 'light' : 'dark';
        setTheme(store, next);
        this.announcer.say(t(next === 'dark' ? 'chrome.theme.dark' : 'chrome.theme.light'));
      },
      togglePresentation: () => void this.presentation.toggle(),
      share: () => void this.url.share(),
      toggleControls: () => store.setPage({ controls: !store.page.controls }),
      help: () => this.help.open(),
      setLanguage: (lang) => void this.url.settled().then(() => reopenIn(lang, location.href)),
    });
    const hint = firstRunHint(() => this.help.open());
    if (hint) byId('plots').append(hint);
    byId('toolbar').append(this.toolbar.root);
    this.toolbar.update();
    store.subscribe((c) => {
      if (c.has('structure') || c.has('values') || c.has('view') || c.has('history')) this.url.queue();
      this.toolbar.update();
    });
  }

  /** Adds a section (theory panels, 3D mode) with its toolbar tab. Call before start(). */
  registerSection(section: Section): void {
    this.toolbar.tablist.append(this.sections.register(section));
  }

  /**
   * Opens the link's state (if any), draws the first frame, connects the backend and waits for the renderer the
   * page settles on. Resolves once the page is ready (page.ready in the store).
   */
  async start(): Promise<void> {
    const backend = this.backend.connect();
    await this.url.load(true);
    this.editor.start();
    await backend;
    await this.editor.rendererSettled();
    this.store.setPage({ ready: true });
  }

  /** Automation: loses the GPU device and resolves once the page has recovered or fallen back. */
  async loseGpu(): Promise<void> {
    await this.backend.loseGpu();
    await this.editor.rendererSettled();
  }
}
