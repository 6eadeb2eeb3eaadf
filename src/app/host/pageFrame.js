/**
 * The frame every lecture page shares, as elements: the header (contents link, title, language
 * switch, theme toggle), the slide line, the stage (the canvas and the status line under it) and the side
 * column (the control panel and the page's text). The titles follow the page shown and the
 * language.
 */
import GUI from 'lil-gui';
import { setLang, lang, t, bindText, onLang } from '../ui/i18n.js';
import { el } from '../ui/dom.js';
import { localNumberBoxes } from '../panel/numberBoxes.js';
import { createThemeToggle } from '../ui/theme.js';
import { startOffline } from './offline.js';

/**
 * @param {HTMLElement} root
 */
export function createHeader(root) {
  const header = el('header', { class: 'bar' }, root);
  const home = el('a', { href: './', class: 'home' }, header);
  bindText(home, { pt: '← Sumário', en: '← Contents' });
  const h1 = el('h1', {}, header);
  const switcher = el('button', { type: 'button', class: 'lang', 'data-testid': 'lang' }, header);
  onLang((l) => (switcher.textContent = l === 'pt' ? 'English' : 'Português'));
  switcher.addEventListener('click', () => setLang(lang() === 'pt' ? 'en' : 'pt'));
  createThemeToggle(header, onLang);
  startOffline(header);
  return { header, h1 };
}

/**
 * @param {HTMLElement} root @param {HTMLElement} h1
 * @param {() => import('../../course.js').PageEntry} entry  the page shown
 */
export function createPageFrame(root, h1, entry) {
  const slides = el('p', { class: 'slides' }, root);
  const main = el('main', { class: 'layout' }, root);
  const stage = el('figure', { class: 'stage' }, main);
  // Named for assistive technology: the page's title (the scene the canvas shows). Focusable: the
  // arrow keys and +/- move the camera as a drag and the wheel do.
  const canvas = /** @type {HTMLCanvasElement} */ (
    el('canvas', { 'data-testid': 'canvas', role: 'img', tabindex: '0' }, stage)
  );
  const showTitles = () => {
    const e = entry();
    h1.textContent = t(e.title);
    document.title = `${t(e.title)} · Shading Lab`;
    slides.textContent = `Slides: ${t(e.slides)}`;
    canvas.setAttribute('aria-label', t(e.title));
  };
  onLang(showTitles);
  const statusEl = el('p', { class: 'status', role: 'status', 'aria-live': 'polite' }, stage);
  const aside = el('aside', { class: 'side' }, main);
  const guiHost = el('div', { class: 'gui-host' }, aside);
  const text = el('div', { class: 'text' }, aside);
  const gui = new GUI({ container: guiHost, title: 'Controls' });
  localNumberBoxes(() => gui.controllersRecursive());
  onLang(() => gui.title(t({ pt: 'Controles', en: 'Controls' })));
  return { main, stage, canvas, statusEl, aside, guiHost, text, gui, showTitles };
}
