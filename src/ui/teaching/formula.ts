/**
 * Typeset formulas of the theory panels, linked to the figures. TeX goes through Temml (TeX → MathML Core, which
 * the browser lays out natively: no inline styles, so the page's Content-Security-Policy holds) and is set in Noto
 * Sans Math, an OpenType MATH font shipped with the page (formula.css). `\sym{key}{…}` marks a symbol: focusable,
 * and while it is hovered or focused the figures highlight their marks of `key` (Sketch.symbol), as in Pomax's
 * Primer on Bézier curves.
 */
import temml from 'temml';
import { htmlEl, type Figure } from './figure';
import './formula.css';

/** Temml's options for every formula: `\sym{key}{…}` is `\class{tp-sym-key}{…}` (\class needs trust). */
export const TEMML_OPTIONS = { trust: true, throwOnError: true, wrap: 'tex', macros: { '\\sym': '\\class{tp-sym-#1}{#2}' } } as const;
const SYM_CLASS = /(?:^|\s)tp-sym-(\S+)/;

/**
 * The formula `tex` as a <math> element (inline, or a display formula); throws the TeX error naming the formula.
 * Temml's display mode would write a style attribute, so a display formula is an inline one given display="block".
 */
export function mathElement(tex: string, display = false): Element {
  const box = document.createElement('span');
  try {
    temml.render(tex, box, { ...TEMML_OPTIONS, macros: { ...TEMML_OPTIONS.macros } });
  } catch (e) {
    throw new Error(`formula ${JSON.stringify(tex)}: ${e instanceof Error ? e.message : String(e)}`);
  }
  const math = box.firstElementChild;
  if (!math) throw new Error(`formula ${JSON.stringify(tex)} gave no MathML`);
  if (display) {
    math.setAttribute('display', 'block');
    math.classList.add('tp-display');
  }
  return math;
}

/** Appends text to an element with its `$…$` parts typeset (`$$…$$`: a display formula). */
export function richText(e: HTMLElement, text: string): void {
  text.split(/(\$\$[^$]+\$\$|\$[^$]+\$)/).forEach((part) => {
    if (part.startsWith('$$')) htmlEl('span', { class: 'tp-mathblock tp-scroll' }, undefined, e).append(mathElement(part.slice(2, -2), true));
    else if (part.startsWith('$')) e.append(mathElement(part.slice(1, -1)));
    else if (part) e.append(part);
  });
}

/** A paragraph of prose whose `$…$` parts are typeset. */
export function prose(parent: HTMLElement, text: string, cls = 'tp-note'): HTMLParagraphElement {
  const p = htmlEl('p', { class: cls }, undefined, parent);
  richText(p, text);
  return p;
}

/**
 * Makes every `\sym` in `scope` a link to the figures: focusable (Tab), hover or focus highlights the marks of its
 * key in each figure `figures()` returns (read at that moment, so figures made later are linked too).
 */
export function linkSymbols(scope: HTMLElement, figures: () => readonly Figure[]): void {
  for (const e of Array.from(scope.querySelectorAll('[class*="tp-sym-"]'))) {
    const key = SYM_CLASS.exec(e.getAttribute('class') ?? '')?.[1];
    if (!key || e.hasAttribute('data-sym')) continue;
    e.setAttribute('data-sym', key);
    e.setAttribute('tabindex', '0');
    e.classList.add('tp-sym');
    const on = (): void => { for (const f of figures()) f.highlight(key); e.classList.add('tp-sym-on'); };
    const off = (): void => { for (const f of figures()) f.highlight(null); e.classList.remove('tp-sym-on'); };
    e.addEventListener('pointerenter', on);
    e.addEventListener('pointerleave', off);
    e.addEventListener('focus', on);
    e.addEventListener('blur', off);
  }
}
