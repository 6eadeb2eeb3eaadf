/**
 * The lecture's shader listings as printed, the compile log this browser really gives for them,
 * the printed shaders with only their compile errors mended (rendered, left) beside the corrected
 * ones (right), and each correction explained. Slides "Shaders de tonalização por vértice / por
 * fragmento".
 */
import { shaderSource, chunks } from '../gl/shaderLib.js';
import { STUDIO, copyPreset } from '../shading/presets.js';
import { sphereLightParams } from '../app/controls.js';
import { createSphereScene } from '../app/sphereScene.js';
import { el } from '../app/dom.js';
import { CORRECTIONS } from './lecture-corrections.js';

/** @param {string} src */
const numbered = (src) =>
  src
    .replace(/\n$/, '')
    .split('\n')
    .map((l, i) => `${String(i + 1).padStart(3)}  ${l}`)
    .join('\n');

/**
 * @param {HTMLElement} parent
 * @param {import('../app/page.js').PageContext} ctx
 * @param {import('../app/i18n.js').Msg} title
 * @param {string} file
 * @param {string} [log]
 */
function listing(parent, ctx, title, file, log) {
  const box = el('div', {}, parent);
  ctx.bindText(el('h3', {}, box), title);
  const name = el('code', {}, box);
  name.textContent = `shaders/${file}`;
  // Listings scroll: focusable, so a keyboard can scroll them too.
  const pre = el('pre', { class: 'listing', tabindex: '0', 'aria-label': `shaders/${file}` }, box);
  pre.textContent = numbered(
    file.startsWith('chunks/') ? chunks[file.slice(7, -5)] : shaderSource(file),
  );
  if (log !== undefined) {
    const p = el(
      'pre',
      {
        class: 'listing log',
        'data-testid': `log-${file}`,
        tabindex: '0',
        'aria-label': `log: ${file}`,
      },
      box,
    );
    if (log) p.textContent = log;
    else ctx.bindText(p, { pt: 'compila sem erros', en: 'compiled without errors' });
  }
  return box;
}

/** @type {import('../app/page.js').PageModule} */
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
      frame.programFiles('gouraud.vert', 'gouraud.frag'),
      frame.programFiles('lecture/mended-phong.vert', 'lecture/printed-phong.frag'),
      frame.programFiles('phong.vert', 'phong.frag'),
    ];

    const changed = () => ctx.invalidate();
    const light = sphereLightParams(params, { segments: 24, maxSegments: 96 });
    ctx.declare(light.params, { changed }, params);

    // Text column: the corrections, each in one or two sentences.
    const text = ctx.text;
    ctx.bindText(el('p', {}, text), {
      pt: 'Em cima, por vértice; embaixo, por fragmento. À esquerda, o shader impresso com só os erros de compilação consertados; à direita, o corrigido. A diferença é o efeito dos deslizes que sobram.',
      en: 'Top: per vertex; bottom: per fragment. Left: the printed shader with only its compile errors mended; right: the corrected one. The difference is what the remaining slips do.',
    });
    const ol = el('ol', { class: 'fixes' }, text);
    for (const c of CORRECTIONS) ctx.bindText(el('li', {}, ol), c, { html: true });

    // Listings under the figure, full width.
    const wide = el(
      'section',
      { class: 'wide listings' },
      /** @type {HTMLElement} */ (ctx.stage.parentElement),
    );
    listing(
      wide,
      ctx,
      { pt: 'Impresso: vértice (por vértice)', en: 'Printed: vertex shader (per vertex)' },
      'lecture/printed-gouraud.vert',
      logGouraud,
    );
    listing(
      wide,
      ctx,
      { pt: 'Corrigido: vértice (por vértice)', en: 'Corrected: vertex shader (per vertex)' },
      'gouraud.vert',
    );
    listing(
      wide,
      ctx,
      { pt: 'Impresso: vértice (por fragmento)', en: 'Printed: vertex shader (per fragment)' },
      'lecture/printed-phong.vert',
      logPhong,
    );
    listing(
      wide,
      ctx,
      { pt: 'Corrigido: vértice (por fragmento)', en: 'Corrected: vertex shader (per fragment)' },
      'phong.vert',
    );
    listing(
      wide,
      ctx,
      { pt: 'Impresso: fragmento (por fragmento)', en: 'Printed: fragment shader (per fragment)' },
      'lecture/printed-phong.frag',
    );
    listing(
      wide,
      ctx,
      {
        pt: 'Corrigido: fragmento (por fragmento)',
        en: 'Corrected: fragment shader (per fragment)',
      },
      'phong.frag',
    );
    listing(
      wide,
      ctx,
      {
        pt: 'Impresso: vértice, só erros de compilação consertados',
        en: 'Printed vertex shader, compile errors mended only',
      },
      'lecture/mended-gouraud.vert',
    );
    listing(
      wide,
      ctx,
      {
        pt: 'O trecho incluído: Blinn-Phong com proteções',
        en: 'The included chunk: Blinn-Phong with guards',
      },
      'chunks/blinn_phong.glsl',
    );

    const printed = { pt: 'impresso (compila)', en: 'printed (compiles)' };
    const corrected = { pt: 'corrigido', en: 'corrected' };
    const scene = createSphereScene(
      ctx,
      params,
      programs,
      2,
      2,
      [printed, corrected, printed, corrected],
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
