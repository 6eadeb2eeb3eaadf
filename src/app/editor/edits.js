/**
 * The student's shader edits: kept per page and file in the browser's storage, and carried in a
 * share link (`#shaders=` + base64url of the deflated JSON { file: text }). A malformed or
 * oversized link is refused with a message and overwrites nothing. A byte-order mark at a text's
 * start (editors on Windows save UTF-8 with one) is dropped wherever text enters (stripBom).
 */
import { deflateSync, inflateSync, strToU8, strFromU8 } from 'fflate';

const SHARE_KEY = 'shaders';
/** Longest share fragment accepted (characters), and largest decoded text (bytes). */
export const MAX_LINK_CHARS = 60_000;
export const MAX_DECODED_BYTES = 256 * 1024;

/**
 * The text without the byte-order marks (U+FEFF) at its start: not part of the shader, and a GLSL
 * compiler reads one as a stray character on line 1 ("'?' : syntax error"). A U+FEFF elsewhere
 * is left for the compiler to point at.
 * @param {string} text
 */
export function stripBom(text) {
  return text.replace(/^\uFEFF+/, '');
}

const storageKey = (/** @type {string} */ page, /** @type {string} */ file) =>
  `shading-lab:edit:${page}:${file}`;

/** @param {Storage|undefined} store @param {string} page @returns {Record<string, string>} */
export function storedEdits(store, page) {
  /** @type {Record<string, string>} */
  const out = {};
  if (!store) return out;
  const prefix = `shading-lab:edit:${page}:`;
  for (let i = 0; i < store.length; i++) {
    const k = store.key(i);
    if (k && k.startsWith(prefix))
      out[k.slice(prefix.length)] = stripBom(/** @type {string} */ (store.getItem(k)));
  }
  return out;
}

/** @param {Storage|undefined} store @param {string} page @param {string} file @param {string|null} text */
export function storeEdit(store, page, file, text) {
  if (!store) return;
  try {
    if (text === null) store.removeItem(storageKey(page, file));
    else store.setItem(storageKey(page, file), text);
  } catch {
    /* full or blocked storage: the edit still applies, it is just not remembered */
  }
}

/**
 * An edit whose first frame has not been seen to finish: set when an edit is applied, cleared
 * when a fence says its first frame finished. Still set on the next load means the tab froze (or
 * was closed) while that frame ran, so the page must not run the edit again by itself.
 */
const unverifiedKey = (/** @type {string} */ page) => `shading-lab:unverified:${page}`;

/** @param {Storage|undefined} store @param {string} page */
export function isUnverified(store, page) {
  try {
    return store?.getItem(unverifiedKey(page)) === '1';
  } catch {
    return false;
  }
}

/** @param {Storage|undefined} store @param {string} page @param {boolean} on */
export function markUnverified(store, page, on) {
  try {
    if (on) store?.setItem(unverifiedKey(page), '1');
    else store?.removeItem(unverifiedKey(page));
  } catch {
    /* blocked storage: nothing to remember, nothing to hold back next time */
  }
}

const toBase64Url = (/** @type {Uint8Array} */ bytes) => {
  let s = '';
  for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};
const fromBase64Url = (/** @type {string} */ s) => {
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
};

/**
 * A JSON value as base64url of its deflated text: what links carry after `key=`.
 * @param {unknown} value
 */
export function packJson(value) {
  return toBase64Url(deflateSync(strToU8(JSON.stringify(value)), { level: 9 }));
}

/**
 * packJson's inverse, bounded: data longer than maxChars, or inflating past maxBytes, is refused.
 * @param {string} data
 * @param {{ maxChars: number, maxBytes: number }} limits
 * @returns {{ ok: true, value: unknown } |
 *   { ok: false, reason: 'long'|'damaged'|'json'|'large', bytes?: number }}
 */
export function unpackJson(data, { maxChars, maxBytes }) {
  if (data.length > maxChars) return { ok: false, reason: 'long' };
  let raw;
  try {
    raw = inflateSync(fromBase64Url(data), { out: undefined });
  } catch {
    return { ok: false, reason: 'damaged' };
  }
  // It decodes: too large is not damaged.
  if (raw.length > maxBytes) return { ok: false, reason: 'large', bytes: raw.length };
  const text = strFromU8(raw);
  try {
    return { ok: true, value: JSON.parse(text) };
  } catch {
    return { ok: false, reason: 'json' };
  }
}

/**
 * A link refused, with the message to show (the page then opens as without the link).
 * @param {string} en @param {string} pt
 */
export const refusal = (en, pt) => ({
  present: /** @type {const} */ (true),
  ok: /** @type {const} */ (false),
  message: { en, pt },
});

/** @param {Record<string, string>} edits @returns {string} the fragment, without '#' */
export function encodeShareLink(edits) {
  return `${SHARE_KEY}=${packJson(edits)}`;
}

/**
 * @param {string} hash location.hash (with or without '#')
 * @param {(file: string) => boolean} known  whether a file name is one of the site's shaders
 * @returns {{ present: false } | { present: true, ok: true, edits: Record<string, string> } |
 *   { present: true, ok: false, message: import('../ui/i18n.js').Msg }}
 */
export function decodeShareLink(hash, known) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const data = params.get(SHARE_KEY);
  if (data === null) return { present: false };
  const unpacked = unpackJson(data, { maxChars: MAX_LINK_CHARS, maxBytes: MAX_DECODED_BYTES });
  if (unpacked.ok === false && unpacked.reason === 'long') {
    return refusal(
      `The share link is too long (${data.length} characters, at most ${MAX_LINK_CHARS}); nothing was changed.`,
      `O link compartilhado é longo demais (${data.length} caracteres, no máximo ${MAX_LINK_CHARS}); nada foi alterado.`,
    );
  }
  if (unpacked.ok === false && unpacked.reason === 'large') {
    return refusal(
      `The share link's shaders are too large (${unpacked.bytes} bytes decoded, at most ${MAX_DECODED_BYTES}); nothing was changed.`,
      `Os shaders do link compartilhado são grandes demais (${unpacked.bytes} bytes decodificados, no máximo ${MAX_DECODED_BYTES}); nada foi alterado.`,
    );
  }
  if (unpacked.ok === false && unpacked.reason === 'damaged') {
    return refusal(
      'The share link is damaged (it does not decode); nothing was changed.',
      'O link compartilhado está danificado (não decodifica); nada foi alterado.',
    );
  }
  if (unpacked.ok === false) {
    return refusal(
      'The share link is damaged (not a list of shaders); nothing was changed.',
      'O link compartilhado está danificado (não é uma lista de shaders); nada foi alterado.',
    );
  }
  const obj = unpacked.value;
  if (!obj || typeof obj !== 'object' || Array.isArray(obj)) {
    return refusal(
      'The share link holds no shaders; nothing was changed.',
      'O link compartilhado não tem shaders; nada foi alterado.',
    );
  }
  /** @type {Record<string, string>} */
  const edits = {};
  for (const [k, v] of Object.entries(obj)) {
    if (typeof v !== 'string' || !known(k)) {
      return refusal(
        `The share link names an unknown shader "${k.slice(0, 60)}"; nothing was changed.`,
        `O link compartilhado cita um shader desconhecido "${k.slice(0, 60)}"; nada foi alterado.`,
      );
    }
    edits[k] = stripBom(v);
  }
  return { present: true, ok: true, edits };
}
