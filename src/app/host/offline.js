/**
 * Offline, and new versions: the service worker that Workbox writes at build time (vite-plugin-pwa,
 * vite.config.js) keeps every file of the course in the browser after one visit, so that a
 * lecture hall with no network still has every page, its shaders, textures, WebAssembly, editor
 * and plots.
 *
 * A new deploy reaches a returning visitor: the browser finds the new service worker, which
 * fetches the new files beside the old ones and waits. A page that nothing has been done on yet
 * (no control moved, no key, nothing typed, not in full screen, the editor closed) takes it at
 * once (it reloads); otherwise the header says that a new version is ready, with a button, and
 * the next page load takes it before it shows anything else. The student's edits, exercise
 * progress and choices are in localStorage (`shading-lab:*`), which an update never touches.
 *
 * Not registered in capture mode (`?capture`: the screenshot suite and the grader want the files
 * as served, and a test that replaces a file's response must see its request), nor by the dev
 * server (which has no service worker).
 */
import { Workbox } from 'workbox-window';
import { bindText } from '../ui/i18n.js';
import { el } from '../ui/dom.js';

/** How often a page left open (a lecture) asks whether there is a new version. */
const CHECK_MS = 60 * 60 * 1000;

/**
 * @param {HTMLElement} header  where the notice goes
 * @returns {{ state: () => string }|null}  null when nothing is registered
 */
export function startOffline(header) {
  // Which build this page is (package.json's version and the commit): said on the page's root.
  document.documentElement.dataset.version = String(import.meta.env.VITE_SITE_VERSION ?? '');
  // import.meta.hot: the dev server, which has no service worker (a test build runs with
  // NODE_ENV=test, so import.meta.env.PROD cannot tell).
  if (import.meta.hot || !('serviceWorker' in navigator)) return null;
  if (new URLSearchParams(location.search).has('capture')) return null;
  // Beside the pages (index.html, page.html): the scope is the site's folder, wherever it is.
  const wb = new Workbox('./sw.js', { scope: './' });
  let state = 'registering';
  let touched = false;
  let taking = false;
  const touch = (/** @type {Event} */ e) => {
    // Anything done on the page's content; the header's own buttons (language, theme, this
    // notice) and scrolling are not.
    const t = /** @type {Element|null} */ (e.target);
    if (t instanceof Element && !t.closest('header')) touched = true;
  };
  for (const type of ['input', 'change', 'pointerdown', 'keydown', 'wheel'])
    addEventListener(type, touch, { capture: true, passive: true });
  const busy = () =>
    touched ||
    !!document.fullscreenElement ||
    !!document.querySelector('.layout.editing, [data-testid=editor]:not([hidden])');

  const note = el('p', { class: 'update-note', role: 'status', 'data-testid': 'update-note' });
  note.hidden = true;
  header.appendChild(note);
  const text = el('span', {}, note);
  // Bound from the start: a message said later rebinds it, so the language's listeners stay
  // as many as the page began with (scene.test counts them across a tour of every page).
  bindText(text, { pt: '', en: '' });
  const button = el('button', { type: 'button', 'data-testid': 'update-now' }, note);
  bindText(button, { pt: 'Atualizar agora', en: 'Update now' });
  button.hidden = true;

  /** Let the waiting version take over; the page reloads once it controls it. */
  const take = () => {
    taking = true;
    state = 'taking';
    wb.messageSkipWaiting();
  };
  button.addEventListener('click', take);

  wb.addEventListener('waiting', (e) => {
    state = 'waiting';
    // Found on an earlier visit: this is the next load, which takes it before anything else.
    if (e.wasWaitingBeforeRegister || !busy()) return take();
    note.hidden = false;
    button.hidden = false;
    bindText(text, {
      pt: 'Há uma nova versão do curso: ela abre na próxima vez que a página carregar. ',
      en: 'A new version of the course is ready: it opens the next time a page loads. ',
    });
  });
  wb.addEventListener('controlling', (e) => {
    if (!e.isUpdate) return;
    if (taking) {
      location.reload();
      return;
    }
    // Another tab took it: this page's code is the old one, whose files may be gone.
    state = 'replaced';
    note.hidden = false;
    button.hidden = true;
    bindText(text, {
      pt: 'Uma nova versão do curso foi aberta em outra aba: recarregue esta página (suas edições estão guardadas).',
      en: 'A new version of the course was opened in another tab: reload this page (your edits are kept).',
    });
  });
  wb.addEventListener('installed', (e) => {
    if (e.isUpdate || e.isExternal) return;
    state = 'offline-ready';
    note.hidden = false;
    bindText(text, {
      pt: 'O curso está guardado neste navegador: abre sem rede.',
      en: 'The course is kept in this browser: it opens with no network.',
    });
    setTimeout(() => {
      if (state === 'offline-ready') note.hidden = true;
    }, 10_000);
  });
  wb.register({ immediate: true })
    .then(() => {
      if (state === 'registering') state = 'registered';
    })
    .catch((/** @type {unknown} */ e) => {
      // No service worker (a private window, a host without HTTPS): the site still works online.
      state = `unregistered: ${String(e)}`;
    });
  setInterval(() => void wb.update().catch(() => {}), CHECK_MS);
  addEventListener('online', () => void wb.update().catch(() => {}));
  return { state: () => state };
}
