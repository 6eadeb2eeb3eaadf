/**
 * The status line under the canvas, fed by three channels: the host's messages (context loss,
 * share links, saved edits), which stay until replaced; the GPU's (what the frame watch and the
 * loop probe found about the student's shaders); and the page's own (out-of-range parameters),
 * which may be set every frame without erasing the others. Errors win over warnings over notes.
 */
import { onLang, t } from './i18n.js';

/**
 * @typedef {import('./i18n.js').Msg} Msg
 * @typedef {(msg: Msg|string|null, level?: 'error'|'warn'|'info') => void} Channel
 */

/**
 * @param {HTMLElement} statusEl
 * @param {{ gpu?: Channel }} [also]  also told what the GPU channel says (the editor's notice)
 */
export function createStatusLine(statusEl, also = {}) {
  /** @type {Record<'host'|'page'|'gpu', { msg: Msg|string|null, level: string }>} */
  const channels = {
    host: { msg: null, level: 'info' },
    page: { msg: null, level: 'info' },
    gpu: { msg: null, level: 'info' },
  };
  let shown = '';
  const show = () => {
    const parts = [channels.host, channels.gpu, channels.page].filter((c) => c.msg);
    const textNow = parts.map((c) => t(/** @type {Msg|string} */ (c.msg))).join('\n');
    const level = parts.some((c) => c.level === 'error')
      ? 'error'
      : parts.some((c) => c.level === 'warn')
        ? 'warn'
        : 'info';
    const key = `${level}|${textNow}`;
    if (key === shown) return; // called every frame: touch the DOM only on a change
    shown = key;
    statusEl.textContent = textNow;
    statusEl.className = `status ${level}`;
    statusEl.hidden = !textNow;
  };
  onLang(() => {
    shown = '';
    show();
  });
  /** @param {'host'|'page'|'gpu'} name @returns {Channel} */
  const channel =
    (name) =>
    (msg, level = 'info') => {
      const c = channels[name];
      if (c.msg === msg && c.level === level) return;
      c.msg = msg;
      c.level = level;
      show();
    };
  const gpu = channel('gpu');
  return {
    channels,
    host: channel('host'),
    page: channel('page'),
    /** @type {Channel} */
    gpu: (msg, level = 'info') => {
      gpu(msg, level);
      also.gpu?.(msg, level);
    },
  };
}
