/**
 * The course index: the lecture's sections in its order, each linking to its page, or marked
 * "coming" when it is not built yet (no dead links); a reading (the assignment) is listed as it is.
 */
import { pages } from '../course.js';
import { initLang, setLang, lang, bindText, onLang } from './i18n.js';
import { el } from './dom.js';

// `?lang=pt` or `?lang=en` opens the index in that language, as it does a page.
const asked = new URLSearchParams(location.search).get('lang');
initLang({ forced: asked === 'pt' || asked === 'en' ? asked : null });
const root = /** @type {HTMLElement} */ (document.getElementById('app'));
const header = el('header', { class: 'bar' }, root);
const h1 = el('h1', {}, header);
bindText(h1, { pt: 'Shading Lab: Tonalização (Parte II)', en: 'Shading Lab: Shading (Part II)' });
const switcher = el('button', { type: 'button', class: 'lang' }, header);
onLang((l) => (switcher.textContent = l === 'pt' ? 'English' : 'Português'));
switcher.addEventListener('click', () => setLang(lang() === 'pt' ? 'en' : 'pt'));

const intro = el('p', { class: 'intro' }, root);
bindText(intro, {
  pt: 'MAC420/5744, Aula #6 (Marcel P. Jackowski). Cada seção da aula, ao vivo e editável no navegador.',
  en: 'MAC420/5744, Lecture 6 (Marcel P. Jackowski). Each section of the lecture, live and editable in the browser.',
});
const list = el('ol', { class: 'toc' }, root);
for (const p of pages) {
  const li = el('li', { 'data-page': p.id }, list);
  if (p.load) {
    const a = el('a', { href: `page.html?p=${encodeURIComponent(p.id)}` }, li);
    bindText(a, p.title);
  } else if (p.reading) {
    // A slide that is a reading (the lecture's "Tarefa"): its title and the reference, no page.
    const span = el('span', { class: 'reading-title' }, li);
    bindText(span, p.title);
  } else {
    const span = el('span', { class: 'coming-title' }, li);
    bindText(span, p.title);
    const tag = el('span', { class: 'coming' }, li);
    bindText(tag, { pt: 'em breve', en: 'coming' });
  }
  const slides = el('div', { class: 'slides' }, li);
  bindText(slides, p.slides);
  const sum = el('div', { class: 'summary' }, li);
  bindText(sum, p.summary);
}
