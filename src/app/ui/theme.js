/**
 * Two themes for the page around the pictures: the dark one the site was made with, and a light
 * one for a projector that washes a dark page out (high contrast, the panel, the plots' axes and
 * the editor with it). The system's `prefers-color-scheme` chooses, unless the header's toggle
 * did: that choice is remembered (localStorage), as the language is. The canvases' own pictures
 * never change with the theme.
 *
 * The stylesheet holds both palettes (style.css, `light-dark()`), keyed by the root's
 * `color-scheme`: `data-theme` on <html> says which. The HTML pages set it from the stored choice
 * before the first paint (an inline script), so a light choice never flashes dark; this module
 * keeps it, and the page's JavaScript-drawn parts (plots, editor), in step.
 */
import { bindText, t } from './i18n.js';
import { el } from './dom.js';

/** @typedef {'dark'|'light'} Theme */

export const THEME_KEY = 'shading-lab:theme';
/** @type {Set<(theme: Theme) => void>} */
const listeners = new Set();
const system =
  typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: light)') : null;
/** @type {Theme|null} the toggle's remembered choice */
let chosen = null;
let started = false;

/** The theme in force: the remembered choice, else the system's. @returns {Theme} */
export function theme() {
  return chosen ?? (system?.matches ? 'light' : 'dark');
}

function apply() {
  const now = theme();
  if (document.documentElement.dataset.theme === now) return;
  document.documentElement.dataset.theme = now;
  for (const fn of listeners) fn(now);
}

/** Read the remembered choice and follow the system's while there is none (once a document). */
export function initTheme() {
  if (started) return theme();
  started = true;
  try {
    const saved = localStorage.getItem(THEME_KEY);
    chosen = saved === 'light' || saved === 'dark' ? saved : null;
  } catch {
    /* storage blocked: the system's */
  }
  system?.addEventListener('change', apply);
  // Another tab's toggle: this one follows it.
  addEventListener('storage', (e) => {
    if (e.key !== THEME_KEY) return;
    chosen = e.newValue === 'light' || e.newValue === 'dark' ? e.newValue : null;
    apply();
  });
  document.documentElement.dataset.theme = theme();
  return theme();
}

/** Choose `next` and remember it. @param {Theme} next */
export function setTheme(next) {
  chosen = next;
  try {
    localStorage.setItem(THEME_KEY, next);
  } catch {
    /* not remembered, still switched */
  }
  apply();
}

/**
 * Call `fn` on every change of theme (not now), until `signal` aborts.
 * @param {(theme: Theme) => void} fn @param {AbortSignal} [signal]
 */
export function onTheme(fn, signal) {
  listeners.add(fn);
  signal?.addEventListener('abort', () => listeners.delete(fn), { once: true });
  return () => listeners.delete(fn);
}

/**
 * The header's toggle: it names the theme it switches to, in the page's language, and says
 * whether the light theme is on (aria-pressed) for assistive technology.
 * @param {HTMLElement} header @param {(fn: () => void) => void} whenLang  the page's onLang
 */
export function createThemeToggle(header, whenLang) {
  initTheme();
  const button = el('button', { type: 'button', class: 'theme', 'data-testid': 'theme' }, header);
  bindText(button, { pt: 'Tema claro', en: 'Light theme' });
  const show = () => {
    button.setAttribute('aria-pressed', String(theme() === 'light'));
    button.title = t({
      pt: 'Tema claro, para o projetor (lembrado neste navegador)',
      en: 'Light theme, for the projector (remembered in this browser)',
    });
  };
  whenLang(show);
  onTheme(show);
  button.addEventListener('click', () => setTheme(theme() === 'light' ? 'dark' : 'light'));
  return button;
}
