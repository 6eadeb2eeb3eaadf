/**
 * The course index: the lecture's sections in its order, each linking to its page, or marked
 * "coming" when it is not built yet (no dead links); a reading (the assignment) is listed as it is.
 */
import { pages, exercisePages } from '../../course.js';
import { initLang, setLang, lang, bindText, onLang } from '../ui/i18n.js';
import { el } from '../ui/dom.js';
import { createThemeToggle } from '../ui/theme.js';
import { startOffline } from './offline.js';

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
createThemeToggle(header, onLang);
startOffline(header);

const intro = el('p', { class: 'intro' }, root);
bindText(intro, {
  pt: 'MAC420/5744, Aula #6 (Marcel P. Jackowski). Cada seção da aula, ao vivo e editável no navegador.',
  en: 'MAC420/5744, Lecture 6 (Marcel P. Jackowski). Each section of the lecture, live and editable in the browser.',
});
/**
 * One entry of a list: its title (a link to its page when it has one, a reading, or "coming"),
 * the slides it covers and its summary.
 * @param {HTMLElement} list @param {import('../../course.js').PageEntry} p
 */
function entry(list, p) {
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
  bindText(el('div', { class: 'slides' }, li), p.slides);
  bindText(el('div', { class: 'summary' }, li), p.summary);
}
const list = el('ol', { class: 'toc' }, root);
for (const p of pages) entry(list, p);

// The Exercício-programa: the exercises, in the lecture's order, each checked in the browser.
const exHead = el('h2', { class: 'exercises-title' }, root);
bindText(exHead, {
  pt: 'Exercício-programa I: exercícios que se corrigem',
  en: 'Programming exercise I: exercises that grade themselves',
});
const exIntro = el('p', { class: 'intro' }, root);
bindText(exIntro, {
  pt: 'Cada exercício dá a tarefa, um shader inicial e o botão “Verificar”: o seu programa contra a solução do site, em vistas, luzes e materiais, inclusive alguns que não são mostrados. “Exportar submissão” gera o arquivo que o professor corrige com npm run grade.',
  en: 'Each exercise gives the task, a starter shader and a “Check” button: your program against the site’s solution, over views, lights and materials, some of them not shown. “Export submission” writes the file the lecturer grades with npm run grade.',
});
const exList = el('ol', { class: 'exercises' }, root);
for (const p of exercisePages) entry(exList, p);
