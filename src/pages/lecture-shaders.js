/**
 * The lecture's shader listings as printed beside their corrections, line against line with the
 * changed lines marked; the compile log this browser really gives for the printed ones; and three
 * renderings of each pair: the printed shader with only its compile errors mended (left), the
 * correction that still reads like the slide (middle), and the site's robust shaders with their
 * NaN guards and attenuation (right). Slides "Shaders de tonalização por vértice / por fragmento".
 */
import { shaderSource, chunks } from '../gl/shaderLib.js';
import { STUDIO, copyPreset } from '../shading/presets.js';
import { sphereLightParams } from '../app/panel/controls.js';
import { createSphereScene } from '../app/scene/sphereScene.js';
import { el } from '../app/ui/dom.js';
import { alignLines, splitLines } from '../app/editor/lineDiff.js';
// The page's text (what the views show, each slip in the listings and its correction): Markdown a
// language, beside this file (lecture-shaders/text.pt.md, text.en.md).
import TEXT from './lecture-shaders/text.md';

/** @param {string} file */
const source = (file) =>
  file.startsWith('chunks/') ? chunks[file.slice(7, -5)] : shaderSource(file);

/** @param {string} src */
const numbered = (src) =>
  splitLines(src)
    .map((l, i) => `${String(i + 1).padStart(3)}  ${l}`)
    .join('\n');

/**
 * One listing, numbered, in a focusable scrolling box.
 * @param {HTMLElement} parent @param {import('../app/host/page.js').PageContext} ctx
 * @param {import('../app/ui/i18n.js').Msg} title @param {string} file
 */
function listing(parent, ctx, title, file) {
  const box = el('div', {}, parent);
  ctx.bindText(el('h3', {}, box), title);
  el('code', {}, box).textContent = `shaders/${file}`;
  // Listings scroll: focusable, so a keyboard can scroll them too.
  const pre = el('pre', { class: 'listing', tabindex: '0', 'aria-label': `shaders/${file}` }, box);
  pre.textContent = numbered(source(file));
  return box;
}

/**
 * The printed listing and its correction side by side, one row per line pair; a changed row is
 * tinted and marked "≠" (not by colour alone). Under it, the compile log of the printed one.
 * @param {HTMLElement} parent @param {import('../app/host/page.js').PageContext} ctx
 * @param {import('../app/ui/i18n.js').Msg} title @param {string} printed @param {string} corrected
 * @param {string} [log]  the compile log of `printed` ('' when it compiles; absent: not shown)
 */
function pair(parent, ctx, title, printed, corrected, log) {
  const box = el('section', { class: 'pair' }, parent);
  ctx.bindText(el('h3', {}, box), title);
  const a = splitLines(source(printed));
  const b = splitLines(source(corrected));
  const scroll = el(
    'div',
    {
      class: 'diff-scroll',
      tabindex: '0',
      role: 'region',
      'aria-label': `${printed} | ${corrected}`,
    },
    box,
  );
  const table = el('table', { class: 'diff', 'data-testid': `diff-${printed}` }, scroll);
  const head = el('tr', {}, el('thead', {}, table));
  const th = (/** @type {import('../app/ui/i18n.js').Msg} */ m, /** @type {string} */ file) => {
    const cell = el('th', { colspan: '2', scope: 'col' }, head);
    ctx.bindText(el('span', {}, cell), m);
    el('code', {}, cell).textContent = ` shaders/${file}`;
  };
  el('th', { scope: 'col', class: 'mark' }, head).textContent = '';
  th({ pt: 'Impresso no slide', en: 'As printed on the slide' }, printed);
  th({ pt: 'Corrigido', en: 'Corrected' }, corrected);
  const body = el('tbody', {}, table);
  for (const r of alignLines(a, b)) {
    const tr = el('tr', r.changed ? { class: 'changed' } : {}, body);
    const mark = el('td', { class: 'mark' }, tr);
    if (r.changed) {
      mark.textContent = '≠';
      ctx.bindText(el('span', { class: 'sr-only' }, mark), {
        pt: ' linha mudada',
        en: ' changed line',
      });
    }
    for (const [k, lines, cls] of /** @type {const} */ ([
      [r.left, a, 'old'],
      [r.right, b, 'new'],
    ])) {
      el('td', { class: 'ln' }, tr).textContent = k === null ? '' : String(k + 1);
      el('td', { class: `code ${cls}` }, tr).textContent = k === null ? '' : lines[k];
    }
  }
  if (log !== undefined) {
    const p = el(
      'pre',
      {
        class: 'listing log',
        'data-testid': `log-${printed}`,
        tabindex: '0',
        'aria-label': `log: ${printed}`,
      },
      box,
    );
    if (log) p.textContent = log;
    else ctx.bindText(p, { pt: 'compila sem erros', en: 'compiled without errors' });
  }
  return box;
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene: frame } = ctx;
    const params = { ...copyPreset(STUDIO), segments: 24 };

    // What the compiler says about the listings as printed (expected to fail: not a page error).
    /** @param {string} v @param {string} f */
    const printedLog = (v, f) => {
      return frame.compileLog(v, f);
    };
    const logGouraud = printedLog('lecture/printed-gouraud.vert', 'lecture/printed-gouraud.frag');
    const logPhong = printedLog('lecture/printed-phong.vert', 'lecture/printed-phong.frag');

    const programs = [
      frame.programFiles('lecture/mended-gouraud.vert', 'lecture/printed-gouraud.frag'),
      frame.programFiles('lecture/corrected-gouraud.vert', 'lecture/corrected-gouraud.frag'),
      frame.programFiles('gouraud.vert', 'gouraud.frag'),
      frame.programFiles('lecture/mended-phong.vert', 'lecture/printed-phong.frag'),
      frame.programFiles('lecture/corrected-phong.vert', 'lecture/corrected-phong.frag'),
      frame.programFiles('phong.vert', 'phong.frag'),
    ];

    const changed = () => ctx.invalidate();
    const light = sphereLightParams(params, { segments: 24, maxSegments: 96 });
    ctx.declare(light.params, { changed }, params);

    // Text column: the corrections, each in one or two sentences; the box's class spaces the
    // list's items (style.css, .fixes li).
    ctx.bindLecture(ctx.text, TEXT).classList.add('fixes');

    // Listings under the figure, full width: each printed listing beside its correction.
    const wide = el(
      'section',
      { class: 'wide listings' },
      /** @type {HTMLElement} */ (ctx.stage.parentElement),
    );
    ctx.bindText(el('p', { class: 'legend' }, wide), {
      pt: 'Linha a linha: à esquerda o texto do slide, à direita a correção; as linhas marcadas ≠ mudaram. Embaixo de cada par, o que o compilador deste navegador diz do impresso.',
      en: "Line against line: the slide's text on the left, the correction on the right; rows marked ≠ changed. Under each pair, what this browser's compiler says of the printed one.",
    });
    pair(
      wide,
      ctx,
      { pt: 'Por vértice: vertex shader', en: 'Per vertex: vertex shader' },
      'lecture/printed-gouraud.vert',
      'lecture/corrected-gouraud.vert',
      logGouraud,
    );
    pair(
      wide,
      ctx,
      { pt: 'Por vértice: fragment shader', en: 'Per vertex: fragment shader' },
      'lecture/printed-gouraud.frag',
      'lecture/corrected-gouraud.frag',
    );
    pair(
      wide,
      ctx,
      { pt: 'Por fragmento: vertex shader', en: 'Per fragment: vertex shader' },
      'lecture/printed-phong.vert',
      'lecture/corrected-phong.vert',
      logPhong,
    );
    pair(
      wide,
      ctx,
      { pt: 'Por fragmento: fragment shader', en: 'Per fragment: fragment shader' },
      'lecture/printed-phong.frag',
      'lecture/corrected-phong.frag',
    );

    // The third column: the robust shaders the rest of the site uses, and what the left view draws.
    const more = el('details', { class: 'robust' }, wide);
    ctx.bindText(el('summary', {}, more), {
      pt: 'Terceira coluna: os shaders robustos do site, e o impresso só com a compilação consertada',
      en: "Third column: the site's robust shaders, and the printed one with its compile errors mended only",
    });
    const grid = el('div', { class: 'listing-grid' }, more);
    listing(
      grid,
      ctx,
      { pt: 'Robusto: vértice (por vértice)', en: 'Robust: vertex shader (per vertex)' },
      'gouraud.vert',
    );
    listing(
      grid,
      ctx,
      { pt: 'Robusto: vértice (por fragmento)', en: 'Robust: vertex shader (per fragment)' },
      'phong.vert',
    );
    listing(
      grid,
      ctx,
      { pt: 'Robusto: fragmento (por fragmento)', en: 'Robust: fragment shader (per fragment)' },
      'phong.frag',
    );
    listing(
      grid,
      ctx,
      {
        pt: 'O trecho incluído: Blinn-Phong com proteções',
        en: 'The included chunk: Blinn-Phong with guards',
      },
      'chunks/blinn_phong.glsl',
    );
    listing(
      grid,
      ctx,
      {
        pt: 'Impresso (por vértice), só erros de compilação consertados',
        en: 'Printed (per vertex), compile errors mended only',
      },
      'lecture/mended-gouraud.vert',
    );
    listing(
      grid,
      ctx,
      {
        pt: 'Impresso (por fragmento), só erros de compilação consertados',
        en: 'Printed (per fragment), compile errors mended only',
      },
      'lecture/mended-phong.vert',
    );

    const printed = { pt: 'impresso (compila)', en: 'printed (compiles)' };
    const corrected = { pt: 'corrigido', en: 'corrected' };
    const robust = { pt: 'robusto (site)', en: 'robust (site)' };
    const scene = createSphereScene(
      ctx,
      params,
      programs,
      3,
      2,
      [printed, corrected, robust, printed, corrected, robust],
      () => light.sync(),
    );
    return {
      params,
      draw() {
        scene.draw();
      },
    };
  },
};
