/**
 * Moving through the lecture without leaving full screen: a presentation clicker sends
 * PageDown/PageUp (some send the arrows); in full screen they go to the next or previous page in
 * lecture order, in place; elsewhere they scroll as usual. The browser's back and forward buttons
 * move the same way.
 */
import { findPage, readyPages } from '../../course.js';

/**
 * @param {{ current: () => string, switchTo: (next: import('../../course.js').PageEntry, push: boolean) => void }} host
 */
export function bindPresenting({ current, switchTo }) {
  const NEXT = ['PageDown', 'ArrowRight', 'ArrowDown'];
  const PREVIOUS = ['PageUp', 'ArrowLeft', 'ArrowUp'];
  /** The ready page `step` places from this one in lecture order (none past either end). */
  const neighbour = (/** @type {number} */ step) => {
    const list = readyPages();
    return list[list.findIndex((p) => p.id === current()) + step] ?? null;
  };
  document.addEventListener(
    'keydown',
    (e) => {
      if (!document.fullscreenElement || e.ctrlKey || e.metaKey || e.altKey) return;
      const step = NEXT.includes(e.key) ? 1 : PREVIOUS.includes(e.key) ? -1 : 0;
      const target = /** @type {HTMLElement|null} */ (e.target);
      if (!step || target?.closest('input, textarea, select, [contenteditable], .cm-editor'))
        return;
      e.preventDefault();
      e.stopPropagation();
      const next = neighbour(step);
      if (next) switchTo(next, true);
    },
    { capture: true },
  );
  window.addEventListener('popstate', () => {
    const next = findPage(new URLSearchParams(location.search).get('p'));
    if (next) switchTo(next, false);
  });
}
