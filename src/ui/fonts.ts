/**
 * The page's own fonts, bundled from npm (so that the layout, the screenshots and what a class sees are the same
 * on every machine, with no system font in the way): Atkinson Hyperlegible Next for text and Atkinson Hyperlegible
 * Mono for numbers in tables — drawn by the Braille Institute for legibility at a distance, with the Czech
 * diacritics — and DejaVu Sans for the Greek letters, arrows and mathematical signs they lack (Δ, σ, →, ≤, ⁺, ∈ …).
 */
import '@fontsource-variable/atkinson-hyperlegible-next/wght.css';
import '@fontsource-variable/atkinson-hyperlegible-mono/wght.css';
import '@fontsource/dejavu-sans/400.css';
import '@fontsource/dejavu-sans/700.css';

/** The faces the page draws with (style.css's --font-text and --font-mono). */
const FACES = [
  '400 1em "Atkinson Hyperlegible Next Variable"',
  '700 1em "Atkinson Hyperlegible Next Variable"',
  '400 1em "Atkinson Hyperlegible Mono Variable"',
  '400 1em "DejaVu Sans"',
  '700 1em "DejaVu Sans"',
];
/** Text the faces are loaded for: Latin with Czech letters, and the signs DejaVu Sans supplies. */
const SAMPLE = 'AaŘřŽž09 ΔσΣ→≤⁺∈';
/** The page starts without them after this long (a font that cannot load must not keep the page from working). */
const FONT_WAIT_MS = 5000;

/** Resolves once the page's faces are loaded (or after FONT_WAIT_MS), so that the first layout uses them. */
export async function fontsLoaded(): Promise<void> {
  if (!document.fonts?.load) return;
  const all = Promise.all(FACES.map((f) => document.fonts.load(f, SAMPLE))).then(() => undefined);
  await Promise.race([all.catch(() => undefined), new Promise<void>((res) => setTimeout(res, FONT_WAIT_MS))]);
}
