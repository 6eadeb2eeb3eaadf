/**
 * The edits a page opens with: a share link wins over the student's stored edits (and is not
 * stored until edited further). An edit whose first frame never finished (the tab froze, or was
 * closed, while it ran) is held back: the page opens with its own shaders and the editor on the
 * student's text. A view link (camera and panel settings) applies once, to the first mount.
 */
import { decodeShareLink, storedEdits, isUnverified } from '../editor/edits.js';
import { decodeView } from './viewLink.js';
import { presetEdits } from '../scene/programs.js';
import { sources, chunks } from '../../gl/shaderLib.js';

/**
 * @typedef {import('../ui/i18n.js').Msg} Msg
 * @typedef {{ heldBack: Record<string, string>|null, shared: boolean }} Incoming
 *   heldBack: edits not run (their first frame never finished); shared: they came from a share link
 */

/** This browser's storage for edits, or undefined where storage is blocked. */
export function editStore() {
  try {
    return window.localStorage;
  } catch {
    return undefined;
  }
}

/**
 * The edits of the first page shown, from the URL's hash or the store; set up to compile.
 * @param {{ hash: string, store: Storage|undefined, page: string,
 *   status: import('../ui/statusLine.js').Channel }} from
 */
export function firstEdits({ hash, store, page, status }) {
  const share = decodeShareLink(hash, (f) => f in sources || f in chunks);
  if (share.present && !share.ok) status(/** @type {{ message: Msg }} */ (share).message, 'error');
  const shared = share.present && share.ok;
  const incoming = shared ? share.edits : storedEdits(store, page);
  const view = decodeView(hash);
  if (view.present && !view.ok) status(/** @type {{ message: Msg }} */ (view).message, 'error');
  return {
    ...hold(store, page, incoming),
    shared,
    linkedView: view.present && view.ok ? view.view : null,
  };
}

/**
 * The stored edits of another page shown in place (no link applies there).
 * @param {Storage|undefined} store @param {string} page @returns {Incoming}
 */
export function storedEditsOf(store, page) {
  return { ...hold(store, page, storedEdits(store, page)), shared: false };
}

/** @param {Storage|undefined} store @param {string} page @param {Record<string, string>} edits */
function hold(store, page, edits) {
  const heldBack = Object.keys(edits).length && isUnverified(store, page) ? edits : null;
  presetEdits(heldBack ? {} : edits);
  return { heldBack };
}
