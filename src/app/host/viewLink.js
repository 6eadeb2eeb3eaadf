/**
 * "Link to this view": the camera and the control panel's settings in the page's URL
 * (`#view=` + base64url of the deflated JSON { v: 1, c: [yaw, pitch, distance], p: [[property,
 * value], ...] }, the panel in its build order, as lil-gui saves it). A lecturer prepares a demo and
 * opens it in class with one link. A malformed, oversized or foreign link is refused with a
 * message, and the page opens as it would without it.
 */
import { packJson, unpackJson, refusal } from '../editor/edits.js';

const VIEW_KEY = 'view';
export const MAX_VIEW_CHARS = 8000;
const MAX_VIEW_BYTES = 64 * 1024;
const MAX_SETTINGS = 1000;

/**
 * @typedef {{ property: string, value: number|string|boolean }} Setting
 * @typedef {{ camera: { yaw: number, pitch: number, distance: number }, panel: Setting[] }} View
 */

/**
 * @param {View} view
 * @returns {string} the fragment part, without '#'
 */
export function encodeView(view) {
  const { yaw, pitch, distance } = view.camera;
  return `${VIEW_KEY}=${packJson({ v: 1, c: [yaw, pitch, distance], p: view.panel.map((s) => [s.property, s.value]) })}`;
}

/** A setting's value as lil-gui saves it: a finite number, a short string, a boolean. */
const isValue = (/** @type {unknown} */ x) =>
  (typeof x === 'number' && Number.isFinite(x)) ||
  (typeof x === 'string' && x.length <= 200) ||
  typeof x === 'boolean';

/**
 * @param {string} hash location.hash (with or without '#')
 * @returns {{ present: false } | { present: true, ok: true, view: View } |
 *   { present: true, ok: false, message: import('../ui/i18n.js').Msg }}
 */
export function decodeView(hash) {
  const data = new URLSearchParams(hash.replace(/^#/, '')).get(VIEW_KEY);
  if (data === null) return { present: false };
  const unpacked = unpackJson(data, { maxChars: MAX_VIEW_CHARS, maxBytes: MAX_VIEW_BYTES });
  if (unpacked.ok === false) {
    if (unpacked.reason === 'large') {
      return refusal(
        `The view link's settings are too large (${unpacked.bytes} bytes decoded, at most ${MAX_VIEW_BYTES}); the page opens with its own settings.`,
        `Os ajustes do link da vista são grandes demais (${unpacked.bytes} bytes decodificados, no máximo ${MAX_VIEW_BYTES}); a página abre com os seus próprios ajustes.`,
      );
    }
    return unpacked.reason === 'long'
      ? refusal(
          `The view link is too long (${data.length} characters, at most ${MAX_VIEW_CHARS}); the page opens with its own settings.`,
          `O link da vista é longo demais (${data.length} caracteres, no máximo ${MAX_VIEW_CHARS}); a página abre com os seus próprios ajustes.`,
        )
      : refusal(
          'The view link is damaged (it does not decode); the page opens with its own settings.',
          'O link da vista está danificado (não decodifica); a página abre com os seus próprios ajustes.',
        );
  }
  const o = /** @type {any} */ (unpacked.value);
  const camera = o && Array.isArray(o.c) && o.c.length === 3 ? o.c : null;
  const panel = o && Array.isArray(o.p) && o.p.length <= MAX_SETTINGS ? o.p : null;
  if (
    !o ||
    o.v !== 1 ||
    !camera ||
    !camera.every((/** @type {unknown} */ x) => typeof x === 'number' && Number.isFinite(x)) ||
    !panel ||
    !panel.every(
      (/** @type {unknown} */ s) =>
        Array.isArray(s) &&
        s.length === 2 &&
        typeof s[0] === 'string' &&
        s[0].length <= 100 &&
        isValue(s[1]),
    )
  ) {
    return refusal(
      'The view link holds no camera and settings this site understands; the page opens with its own settings.',
      'O link da vista não tem câmera e ajustes que este site entenda; a página abre com os seus próprios ajustes.',
    );
  }
  return {
    present: true,
    ok: true,
    view: {
      camera: { yaw: camera[0], pitch: camera[1], distance: camera[2] },
      panel: panel.map((/** @type {[string, number|string|boolean]} */ s) => ({
        property: s[0],
        value: s[1],
      })),
    },
  };
}
