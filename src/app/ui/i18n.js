/**
 * Two languages, Portuguese (pt-BR, the lecture's) and English. Texts are `{ pt, en }` records;
 * bound elements are re-written when the language changes. The choice is remembered.
 */

/** @typedef {'pt'|'en'} Lang */
/** @typedef {{ pt: string, en: string }} Msg */

const KEY = 'shading-lab:lang';
/** @type {Set<(lang: Lang) => void>} */
const listeners = new Set();
/** @type {Lang} */
let current = 'pt';

/**
 * @param {{ forced?: Lang|null }} [opts] capture mode fixes the language
 */
export function initLang({ forced = null } = {}) {
  if (forced) current = forced;
  else {
    let saved = null;
    try {
      saved = localStorage.getItem(KEY);
    } catch {
      /* storage blocked: keep the default */
    }
    current =
      saved === 'en' || saved === 'pt' ? saved : navigator.language?.startsWith('pt') ? 'pt' : 'en';
  }
  document.documentElement.lang = current === 'pt' ? 'pt-BR' : 'en';
  return current;
}

export function lang() {
  return current;
}

/** @param {Lang} l @param {{ remember?: boolean }} [opts] */
export function setLang(l, { remember = true } = {}) {
  current = l;
  document.documentElement.lang = l === 'pt' ? 'pt-BR' : 'en';
  if (remember) {
    try {
      localStorage.setItem(KEY, l);
    } catch {
      /* not remembered, still switched */
    }
  }
  for (const fn of listeners) fn(l);
}

/** @param {Msg|string} m */
export function t(m) {
  return typeof m === 'string' ? m : m[current];
}

/**
 * Call `fn` now and on every language change, until `signal` aborts (a page's mount: what it
 * binds goes with it).
 * @param {(lang: Lang) => void} fn @param {AbortSignal} [signal]
 */
export function onLang(fn, signal) {
  if (signal?.aborted) return () => false;
  listeners.add(fn);
  signal?.addEventListener('abort', () => listeners.delete(fn), { once: true });
  fn(current);
  return () => listeners.delete(fn);
}

/** How many language subscriptions are live (the resource test counts them). */
export const langListeners = () => listeners.size;

/**
 * Keep an element's text (or inner HTML from trusted page text) in the current language, until
 * `signal` aborts. Binding an element again replaces its earlier binding.
 * @param {HTMLElement} el @param {Msg} m @param {{ html?: boolean, signal?: AbortSignal }} [opts]
 */
export function bindText(el, m, { html = false, signal } = {}) {
  bound.get(el)?.();
  const off = onLang(() => {
    if (html) el.innerHTML = t(m);
    else el.textContent = t(m);
  }, signal);
  bound.set(el, off);
  return el;
}
/** Each bound element's release (a rebinding drops the last one). @type {WeakMap<HTMLElement, () => boolean>} */
const bound = new WeakMap();

/**
 * Numbers in text, in each language: written once in the English form ("1,234.5 ms ± 0.05"),
 * Portuguese takes the decimal comma and the thousands point ("1.234,5 ms ± 0,05"). Only a
 * separator between two digits is swapped, so words, lists ("1, 2") and code are left alone.
 * @param {string} en @returns {Msg}
 */
export function numbers(en) {
  return { pt: en.replace(/(\d)([.,])(?=\d)/g, (_, d, c) => d + (c === '.' ? ',' : '.')), en };
}

/**
 * A message whose Portuguese side writes its numbers in the English form: given the decimal
 * comma and the thousands point (numbers). @param {Msg} m @returns {Msg}
 */
export function numbersIn(m) {
  return { pt: numbers(m.pt).pt, en: m.en };
}
