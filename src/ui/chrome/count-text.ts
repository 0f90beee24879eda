/**
 * A count of points as the status line and the backend's note print it (docs/architecture.md#languages): with the
 * thousands grouped — "16,641" in English, as the page always wrote it, "16 641" (a narrow no-break space) in Czech.
 */
import { language, num } from '../../i18n';

export function countText(n: number): string {
  return language() === 'en' ? n.toLocaleString('en') : num(n);
}
