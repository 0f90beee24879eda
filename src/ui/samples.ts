/**
 * The sample files the site ships in public/ and the page links to for download: the thesis presets as scene
 * files (state/presets.ts, the same text Save scene writes) and a few OBJ models (the 3D section's built-ins and a
 * low-poly bunny). build/public-files.ts writes them; a test keeps the committed files equal to what it writes.
 * DOM-free (the build reads it in Node); sample-links.ts draws the links.
 */
import { t } from '../i18n';
import { PRESETS } from './state/presets';
import { BUILTIN_MODELS, type BuiltinModel } from './three-d/models';

export interface Sample {
  /** Path under public/ (and under the site's root). */
  readonly file: string;
  /** The link's text, in the page's language (read when the link is drawn). */
  readonly label: string;
}

export const SCENE_SAMPLES: readonly (Sample & { presetId: string })[] = PRESETS.map((p) => ({
  file: `scenes/${p.id}.json`,
  get label() {
    return p.label;
  },
  presetId: p.id,
}));

/** The bunny first (a model of its own), then the built-ins at the resolution the 3D section uses. */
export const MODEL_SAMPLES: readonly (Sample & { model: BuiltinModel | 'bunny' })[] = [
  {
    file: 'models/bunny.obj',
    get label() {
      return t('chrome.samples.bunny');
    },
    model: 'bunny',
  },
  ...BUILTIN_MODELS.map((m) => ({
    file: `models/${m.id}.obj`,
    get label() {
      return m.label;
    },
    model: m.id,
  })),
];
