/**
 * The page host: builds the frame every lecture page shares (header, language switch, canvas,
 * status line, text column, control panel), creates the GL context and the render-on-demand loop,
 * and mounts the page module named by `?p=`.
 *
 * Capture mode (`?capture`): fixed canvas size, device pixel ratio 1, English unless `lang=` is
 * given, fixed camera, preserveDrawingBuffer; after each frame `window.__lab` says so
 * (`ready`, `frames`), GL errors are logged as console errors and any failure sets `__lab.error`.
 */
import GUI from 'lil-gui';
import { createContext, glErrors, onContextLoss } from '../gl/context.js';
import { createRenderLoop } from '../gl/loop.js';
import { countNonFinitePixels } from '../gl/framebuffers.js';
import { createOrbit, bindOrbit } from './orbit.js';
import { initLang, setLang, lang, t, bindText, onLang } from './i18n.js';
import { findPage } from '../pages/index.js';
import { el } from './dom.js';

/**
 * @typedef {import('./i18n.js').Msg} Msg
 * @typedef {object} PageContext
 * @property {WebGL2RenderingContext} gl
 * @property {HTMLCanvasElement} canvas
 * @property {GUI} gui
 * @property {HTMLElement} text   the text column, for the page's own prose and figures
 * @property {HTMLElement} stage  the element around the canvas, for overlays (labels)
 * @property {URLSearchParams} params
 * @property {boolean} capture
 * @property {ReturnType<typeof createOrbit>} orbit
 * @property {() => void} invalidate
 * @property {(msg: Msg|string|null, level?: 'error'|'warn'|'info') => void} status
 * @property {(ctrl: any, m: Msg) => any} label  bilingual controller or folder name
 * @property {typeof t} t
 * @property {typeof bindText} bindText
 * @typedef {{ draw: () => void, params?: object, dispose?: () => void }} PageView
 * @typedef {{ mount: (ctx: PageContext) => Promise<PageView>|PageView }} PageModule
 */

export const CAPTURE_SIZE = { width: 800, height: 450 };

const lab = /** @type {any} */ (
  window.__lab = {
    ready: false,
    frames: 0,
    error: null,
    view: null,
  }
);

function fail(/** @type {string} */ message) {
  lab.error = message;
  console.error(message);
}

async function main() {
  const params = new URLSearchParams(location.search);
  const capture = params.has('capture');
  const forced = params.get('lang');
  initLang({ forced: forced === 'pt' || forced === 'en' ? forced : capture ? 'en' : null });
  if (capture) document.documentElement.classList.add('capture');

  const entry = findPage(params.get('p'));
  const root = /** @type {HTMLElement} */ (document.getElementById('app'));
  const header = el('header', { class: 'bar' }, root);
  const home = el('a', { href: './', class: 'home' }, header);
  bindText(home, { pt: '← Sumário', en: '← Contents' });
  const h1 = el('h1', {}, header);
  const switcher = el('button', { type: 'button', class: 'lang', 'data-testid': 'lang' }, header);
  onLang((l) => (switcher.textContent = l === 'pt' ? 'English' : 'Português'));
  switcher.addEventListener('click', () => setLang(lang() === 'pt' ? 'en' : 'pt'));

  if (!entry || !entry.load) {
    const p = el('p', { class: 'status error' }, root);
    bindText(
      p,
      entry
        ? { pt: 'Esta seção ainda não foi construída.', en: 'This section is not built yet.' }
        : { pt: 'Página desconhecida.', en: 'Unknown page.' },
    );
    if (capture) fail(`no page ${params.get('p')}`);
    return;
  }
  bindText(h1, entry.title);
  onLang(() => (document.title = `${t(entry.title)} · Shading Lab`));
  const slides = el('p', { class: 'slides' }, root);
  bindText(slides, { pt: `Slides: ${entry.slides.pt}`, en: `Slides: ${entry.slides.en}` });

  const main = el('main', { class: 'layout' }, root);
  const stage = el('figure', { class: 'stage' }, main);
  const canvas = /** @type {HTMLCanvasElement} */ (
    el('canvas', { 'data-testid': 'canvas' }, stage)
  );
  const statusEl = el('p', { class: 'status', role: 'status', 'aria-live': 'polite' }, stage);
  const aside = el('aside', { class: 'side' }, main);
  const guiHost = el('div', { class: 'gui-host' }, aside);
  const text = el('div', { class: 'text' }, aside);
  const gui = new GUI({ container: guiHost, title: 'Controls' });
  onLang(() => gui.title(t({ pt: 'Controles', en: 'Controls' })));

  /** @type {Msg|string|null} */
  let statusMsg = null;
  let statusLevel = 'info';
  const showStatus = () => {
    statusEl.textContent = statusMsg ? t(statusMsg) : '';
    statusEl.className = `status ${statusLevel}`;
    statusEl.hidden = !statusMsg;
  };
  onLang(showStatus);
  /** @type {PageContext['status']} */
  const status = (msg, level = 'info') => {
    statusMsg = msg;
    statusLevel = level;
    showStatus();
  };

  let gl;
  try {
    gl = createContext(canvas, { preserveDrawingBuffer: capture });
  } catch (e) {
    status(String(/** @type {Error} */ (e).message), 'error');
    if (capture) fail(String(e));
    return;
  }

  const size = () => {
    if (capture) {
      canvas.style.width = `${CAPTURE_SIZE.width}px`;
      canvas.style.height = `${CAPTURE_SIZE.height}px`;
      canvas.width = CAPTURE_SIZE.width;
      canvas.height = CAPTURE_SIZE.height;
      return;
    }
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const w = Math.max(320, stage.clientWidth);
    const h = Math.round((w * CAPTURE_SIZE.height) / CAPTURE_SIZE.width);
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  };
  size();

  const orbit = createOrbit();

  /** @type {PageView|null} */
  let view = null;
  let lost = false;
  const loop = createRenderLoop(
    () => {
      if (view && !lost) view.draw();
    },
    {
      after() {
        if (capture) {
          const errs = glErrors(gl);
          if (errs.length) fail(`WebGL error after frame ${lab.frames}: ${errs.join(', ')}`);
        }
        lab.frames++;
        lab.ready = true;
      },
    },
  );
  const invalidate = () => loop.invalidate();
  if (!capture) {
    bindOrbit(canvas, orbit, invalidate);
    new ResizeObserver(() => {
      size();
      invalidate();
    }).observe(stage);
  }
  onContextLoss(canvas, {
    lost() {
      lost = true;
      status(
        {
          pt: 'O contexto WebGL foi perdido; esperando que volte…',
          en: 'The WebGL context was lost; waiting for it to come back…',
        },
        'error',
      );
    },
    restored() {
      lost = false;
      status(
        {
          pt: 'O contexto WebGL voltou. Recarregue a página se algo faltar.',
          en: 'The WebGL context is back. Reload the page if anything is missing.',
        },
        'warn',
      );
      invalidate();
    },
  });

  /** @type {PageContext} */
  const ctx = {
    gl,
    canvas,
    gui,
    text,
    stage,
    params,
    capture,
    orbit,
    invalidate,
    status,
    label(ctrl, m) {
      onLang(() => (ctrl.name ? ctrl.name(t(m)) : ctrl.title(t(m))));
      return ctrl;
    },
    t,
    bindText,
  };
  const camera = {
    reset() {
      orbit.reset();
      invalidate();
    },
  };
  ctx.label(gui.add(camera, 'reset'), {
    pt: 'câmera: reiniciar (duplo clique)',
    en: 'camera: reset (double click)',
  });
  try {
    const mod = await entry.load();
    view = await mod.default.mount(ctx);
  } catch (e) {
    status(`${/** @type {Error} */ (e).message}`, 'error');
    fail(`page ${entry.id} failed to mount: ${/** @type {Error} */ (e).stack || e}`);
    return;
  }
  lab.view = view;
  lab.orbit = orbit;
  /** Test hook: change page parameters and resolve after the next frame. */
  lab.update = (/** @type {(p: any) => void} */ fn) =>
    new Promise((resolve) => {
      fn(view?.params);
      gui.controllersRecursive().forEach((c) => c.updateDisplay());
      const before = lab.frames;
      invalidate();
      const wait = () => (lab.frames > before ? resolve(lab.frames) : requestAnimationFrame(wait));
      requestAnimationFrame(wait);
    });
  /** Test hook: draw the current frame into a float target; how many pixels are NaN or infinite. */
  lab.nonFinitePixels = () => countNonFinitePixels(gl, () => view?.draw());
  invalidate();
}

main().catch((e) => fail(`page host failed: ${e?.stack || e}`));
