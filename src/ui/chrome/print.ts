/**
 * Printing: print.css lays the page out for paper (the figure and its text, black on white). A browser prints a
 * WebGPU canvas blank, so while the page prints the editor's panes draw with Canvas2D (renderer-choice.ts) — drawn
 * at once, before the print layout — and WebGPU draws them again afterwards.
 */
import type { Editor } from '../editor/editor';
import './print.css';

export function drawPanesForPrint(editor: Editor): void {
  window.addEventListener('beforeprint', () => {
    editor.layout.renderers.print(true);
    editor.loop.flush();
  });
  window.addEventListener('afterprint', () => editor.layout.renderers.print(false));
}
