/**
 * Two listings aligned line against line, for printing them side by side: the printed shader on
 * the left, its correction on the right. Lines equal up to surrounding whitespace share a row;
 * a run of removed lines followed by a run of added ones pairs up row by row (a changed line
 * sits beside what replaced it); the rest of a run faces an empty cell.
 * Pure (no DOM): the lecture-shaders page renders the rows.
 */
import { diffArrays } from 'diff';

/**
 * @typedef {{ left: number|null, right: number|null, changed: boolean }} Row
 *   left, right: 0-based line indices into each listing (null: no line on that side)
 */

/** @param {string} src */
export const splitLines = (src) => src.replace(/\n$/, '').split('\n');

/**
 * @param {string[]} a  the printed lines @param {string[]} b  the corrected lines
 * @returns {Row[]}  every line of each side exactly once, in order
 */
export function alignLines(a, b) {
  const parts = diffArrays(a, b, { comparator: (x, y) => x.trim() === y.trim() });
  /** @type {Row[]} */
  const rows = [];
  let i = 0;
  let j = 0;
  for (let k = 0; k < parts.length; k++) {
    const p = parts[k];
    const n = p.count ?? p.value.length;
    if (!p.added && !p.removed) {
      for (let t = 0; t < n; t++) rows.push({ left: i++, right: j++, changed: false });
    } else if (p.removed) {
      const next = parts[k + 1];
      const m = next?.added ? (next.count ?? next.value.length) : 0;
      if (m) k++;
      for (let t = 0; t < Math.max(n, m); t++) {
        rows.push({ left: t < n ? i++ : null, right: t < m ? j++ : null, changed: true });
      }
    } else {
      for (let t = 0; t < n; t++) rows.push({ left: null, right: j++, changed: true });
    }
  }
  return rows;
}
