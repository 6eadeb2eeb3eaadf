/**
 * A page's lecture text (its Markdown, rendered at build time by src/tools/lectureText.js) kept
 * in the current language, with the page's own elements put where the text names them: each
 * `{{name}}` placeholder is replaced by `slots[name]` (a table, a plot, a measured figure), again
 * after every language switch (the elements move, they are not rebuilt). A placeholder the page
 * does not fill, or an element no placeholder asks for, is said on the console (the suite fails
 * on it) and left visible as `[name]`.
 */
import { onLang } from './i18n.js';
import './lecture.css';

/** @typedef {{ pt: string, en: string, slots?: readonly string[] }} LectureText */

/**
 * The text goes in a box of its own appended to `parent`: a language switch rewrites the box, never
 * what else is in `parent` (the page host puts the default's note and the exercise links under a
 * page's text after it mounts).
 * @param {HTMLElement} parent
 * @param {LectureText} text
 * @param {Record<string, Node>} [slots]
 * @param {AbortSignal} [signal]
 * @returns {HTMLElement} the box
 */
export function bindLecture(parent, text, slots = {}, signal) {
  const box = parent.appendChild(document.createElement('div'));
  const names = new Set(text.slots ?? []);
  for (const name of Object.keys(slots))
    if (!names.has(name))
      console.error(`lecture text: no placeholder {{${name}}} for the page's ${name}`);
  onLang((l) => {
    box.innerHTML = text[l];
    for (const ph of box.querySelectorAll('[data-slot]')) {
      const name = /** @type {HTMLElement} */ (ph).dataset.slot ?? '';
      const node = slots[name];
      if (node) ph.replaceWith(node);
      else {
        ph.textContent = `[${name}]`;
        console.error(`lecture text: the page puts nothing at {{${name}}}`);
      }
    }
  }, signal);
  return box;
}
