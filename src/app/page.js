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
import { createScene } from './scene.js';
import { createSceneReport } from './sceneReport.js';
import { readParams, buildPanel } from './params.js';
import { langListeners } from './i18n.js';
import { createOrbit, bindOrbit } from './orbit.js';
import { initLang, setLang, lang, t, bindText, onLang } from './i18n.js';
import { findPage, readyPages } from '../pages/index.js';
import { el } from './dom.js';
import {
  presetEdits,
  takeFallbackMessage,
  forgetContext,
  currentEdits,
  guardedLoops,
  startLoopProbe,
} from './programs.js';
import {
  decodeShareLink,
  encodeShareLink,
  storedEdits,
  isUnverified,
  markUnverified,
} from './edits.js';
import { createGpuWatch } from './gpuWatch.js';
import { LOOP_CAP } from '../gl/loopGuard.js';
import { decodeView, encodeView } from './viewLink.js';
import { sources, chunks } from '../gl/shaderLib.js';

/**
 * @typedef {import('./i18n.js').Msg} Msg
 * @typedef {object} PageContext
 * @property {WebGL2RenderingContext} gl
 * @property {import('./scene.js').Scene} scene  what the page draws goes through it (no GL calls in pages)
 * @property {HTMLCanvasElement} canvas
 * @property {GUI} gui
 * @property {HTMLElement} text   the text column, for the page's own prose and figures
 * @property {HTMLElement} stage  the element around the canvas, for overlays (labels)
 * @property {URLSearchParams} params
 * @property {boolean} capture
 * @property {AbortSignal} signal  pass to addEventListener: the listeners go with a remount
 * @property {ReturnType<typeof createOrbit>} orbit
 * @property {() => void} invalidate
 * @property {(msg: Msg|string|null, level?: 'error'|'warn'|'info') => void} status
 * @property {(ctrl: any, m: Msg) => any} label  bilingual controller or folder name
 * @property {typeof t} t
 * @property {typeof bindText} bindText
 * @property {(fn: (lang: 'pt'|'en') => void) => void} onLang  until the page unmounts
 * @property {(specs: ReadonlyArray<import('./params.js').Param>,
 *   on?: { rebuild?: () => void, changed?: () => void }, into?: Record<string, any>) =>
 *   { values: Record<string, any>, panel: ReturnType<typeof buildPanel> }} declare
 *   the page's parameters, described once (params.js): their values from the URL, checked, and
 *   the panel; `into`: the object the values go into (the page's own state) instead of a new one
 * @typedef {{ draw: () => void, params?: object, dispose?: () => void,
 *   lessonFile?: () => string }} PageView  lessonFile: the file the editor opens on
 * @typedef {{ mount: (ctx: PageContext) => Promise<PageView>|PageView }} PageModule
 */

export const CAPTURE_SIZE = { width: 800, height: 450 };

/** The page's state for tests and capture (window.__lab). @type {any} */
const lab = { ready: false, frames: 0, error: null, view: null };
/** @type {any} */ (window).__lab = lab;

function fail(/** @type {string} */ message) {
  lab.error = message;
  console.error(message);
}

async function main() {
  let params = new URLSearchParams(location.search);
  const capture = params.has('capture');
  const forced = params.get('lang');
  initLang({ forced: forced === 'pt' || forced === 'en' ? forced : capture ? 'en' : null });
  if (capture) document.documentElement.classList.add('capture');

  const found = findPage(params.get('p'));
  const root = /** @type {HTMLElement} */ (document.getElementById('app'));
  const header = el('header', { class: 'bar' }, root);
  const home = el('a', { href: './', class: 'home' }, header);
  bindText(home, { pt: '← Sumário', en: '← Contents' });
  const h1 = el('h1', {}, header);
  const switcher = el('button', { type: 'button', class: 'lang', 'data-testid': 'lang' }, header);
  onLang((l) => (switcher.textContent = l === 'pt' ? 'English' : 'Português'));
  switcher.addEventListener('click', () => setLang(lang() === 'pt' ? 'en' : 'pt'));

  if (!found || !found.load) {
    const p = el('p', { class: 'status error' }, root);
    bindText(
      p,
      found
        ? { pt: 'Esta seção ainda não foi construída.', en: 'This section is not built yet.' }
        : { pt: 'Página desconhecida.', en: 'Unknown page.' },
    );
    if (capture) fail(`no page ${params.get('p')}`);
    return;
  }
  /** The page shown; full screen moves to another in place (switchTo). */
  let entry = found;
  const slides = el('p', { class: 'slides' }, root);
  const showTitles = () => {
    h1.textContent = t(entry.title);
    document.title = `${t(entry.title)} · Shading Lab`;
    slides.textContent = `Slides: ${t(entry.slides)}`;
    canvas.setAttribute('aria-label', t(entry.title));
  };

  const main = el('main', { class: 'layout' }, root);
  const stage = el('figure', { class: 'stage' }, main);
  // Named for assistive technology: the page's title (the scene the canvas shows). Focusable: the
  // arrow keys and +/- move the camera as a drag and the wheel do.
  const canvas = /** @type {HTMLCanvasElement} */ (
    el('canvas', { 'data-testid': 'canvas', role: 'img', tabindex: '0' }, stage)
  );
  onLang(showTitles);
  const statusEl = el('p', { class: 'status', role: 'status', 'aria-live': 'polite' }, stage);
  const aside = el('aside', { class: 'side' }, main);
  const guiHost = el('div', { class: 'gui-host' }, aside);
  const text = el('div', { class: 'text' }, aside);
  const gui = new GUI({ container: guiHost, title: 'Controls' });
  const sceneReport = createSceneReport(aside, () => (view ? scene.report() : null), {
    t,
    bindText,
    onLang,
  });
  aside.insertBefore(sceneReport.element, text);
  onLang(() => gui.title(t({ pt: 'Controles', en: 'Controls' })));

  // Two channels: the host's messages (context loss, share links, saved edits) stay until replaced;
  // the page's own (out-of-range parameters) may be set every frame without erasing them.
  // A third, 'gpu': what the frame watch and the loop probe found about the student's shaders.
  /** @type {Record<'host'|'page'|'gpu', { msg: Msg|string|null, level: string }>} */
  const channels = {
    host: { msg: null, level: 'info' },
    page: { msg: null, level: 'info' },
    gpu: { msg: null, level: 'info' },
  };
  let shown = '';
  const showStatus = () => {
    const parts = [channels.host, channels.gpu, channels.page].filter((c) => c.msg);
    const textNow = parts.map((c) => t(/** @type {Msg|string} */ (c.msg))).join('\n');
    const level = parts.some((c) => c.level === 'error')
      ? 'error'
      : parts.some((c) => c.level === 'warn')
        ? 'warn'
        : 'info';
    const key = `${level}|${textNow}`;
    if (key === shown) return; // called every frame: touch the DOM only on a change
    shown = key;
    statusEl.textContent = textNow;
    statusEl.className = `status ${level}`;
    statusEl.hidden = !textNow;
  };
  onLang(() => {
    shown = '';
    showStatus();
  });
  /** The host's channel. @type {PageContext['status']} */
  const status = (msg, level = 'info') => {
    channels.host.msg = msg;
    channels.host.level = level;
    showStatus();
  };
  /** The GPU channel (frame watch, loop probe). @type {PageContext['status']} */
  const gpuStatus = (msg, level = 'info') => {
    channels.gpu.msg = msg;
    channels.gpu.level = level;
    showStatus();
    editor?.notice(msg, level);
  };
  /** The page's channel. @type {PageContext['status']} */
  const pageStatus = (msg, level = 'info') => {
    if (channels.page.msg === msg && channels.page.level === level) return;
    channels.page.msg = msg;
    channels.page.level = level;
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

  const isFull = () => document.fullscreenElement === stage;
  const size = () => {
    if (capture) {
      canvas.style.width = `${CAPTURE_SIZE.width}px`;
      canvas.style.height = `${CAPTURE_SIZE.height}px`;
      canvas.width = CAPTURE_SIZE.width;
      canvas.height = CAPTURE_SIZE.height;
      return;
    }
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const aspect = CAPTURE_SIZE.width / CAPTURE_SIZE.height;
    // Full screen: the largest canvas of the page's shape that fits the screen (letterboxed).
    const w = isFull()
      ? Math.floor(Math.min(stage.clientWidth, stage.clientHeight * aspect))
      : Math.max(320, stage.clientWidth);
    const h = Math.round(w / aspect);
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  };
  size();

  const orbit = createOrbit();
  /** The next frame is the first with an edited program: the GPU watch follows it (gpuWatch.js). */
  let watchNext = false;
  /** Save the next frame as PNG ("Save image"): read right after it is drawn. */
  let saveNext = false;

  /** @type {PageView|null} */
  let view = null;
  /** The mounted page's scene (one per mount: its GPU resources go with the page). */
  let scene = createScene(gl);
  let lost = false;
  /** Set when the loop skipped a frame because a watched one was still on the GPU. */
  let skipped = false;
  const loop = createRenderLoop(
    () => {
      // (The context can be gone before its "lost" event has come: a switch to another page.)
      if (!view || lost || gl.isContextLost()) return;
      if (gpu.busy) {
        skipped = true;
        gpu.defer();
        return;
      }
      scene.begin();
      view.draw();
      scene.end();
    },
    {
      after() {
        // A frame before the page is mounted (a resize), or skipped for a busy GPU, draws
        // nothing and does not count.
        if (!view || lost || skipped || gl.isContextLost()) {
          skipped = false;
          return;
        }
        if (capture) {
          const errs = glErrors(gl);
          if (errs.length) fail(`WebGL error after frame ${lab.frames}: ${errs.join(', ')}`);
        }
        lab.frames++;
        lab.ready = true;
        sceneReport.update();
        gpu.after(watchNext);
        watchNext = false;
        if (saveNext) {
          saveNext = false;
          savePng();
        }
      },
    },
  );
  const invalidate = () => loop.invalidate();
  if (!capture) {
    bindOrbit(canvas, orbit, invalidate);
    new ResizeObserver(() => {
      size();
      invalidate();
      // The stage's height: where it sticks above the code (a narrow screen), nothing scrolled
      // into view or focused may hide under it (style.css, scroll-padding-top).
      document.documentElement.style.setProperty('--stage-h', `${stage.offsetHeight}px`);
    }).observe(stage);
  }
  // Edits: a share link wins over stored edits (and is not stored until edited further).
  const store = (() => {
    try {
      return window.localStorage;
    } catch {
      return undefined;
    }
  })();
  const share = decodeShareLink(location.hash, (f) => f in sources || f in chunks);
  if (share.present && !share.ok) status(/** @type {{ message: Msg }} */ (share).message, 'error');
  const incoming = share.present && share.ok ? share.edits : storedEdits(store, entry.id);
  // An edit whose first frame never finished (the tab froze, or was closed, while it ran) is not
  // run again by itself: the page opens with its own shaders and the editor on the student's text.
  /** @type {Record<string, string>|null} */
  let heldBack = Object.keys(incoming).length && isUnverified(store, entry.id) ? incoming : null;
  presetEdits(heldBack ? {} : incoming);
  /** Whether the edits shown came from a share link (not stored until edited further). */
  let sharedEdits = share.present && share.ok;
  // A view link (camera and panel settings) applies once, to the first mount.
  const viewLink = decodeView(location.hash);
  if (viewLink.present && !viewLink.ok)
    status(/** @type {{ message: Msg }} */ (viewLink).message, 'error');
  const linkedView = viewLink.present && viewLink.ok ? viewLink.view : null;

  /**
   * @type {{ open: () => void, refresh: () => void, destroy: () => void,
   *   notice: (m: Msg|string|null, level?: string) => void }|null}
   */
  let editor = null;
  const editButton = el('button', { type: 'button', class: 'edit', 'data-testid': 'edit' }, header);
  bindText(editButton, { pt: 'Editar shaders', en: 'Edit shaders' });
  editButton.addEventListener('click', async () => {
    if (!editor) {
      const { createEditor } = await import('./editor.js');
      editor ??= createEditor({
        gl,
        page: entry.id,
        store,
        invalidate,
        parent: main,
        shared: sharedEdits,
        held: heldBack,
        lesson: () => view?.lessonFile?.() ?? null,
        applied() {
          // A new program draws next: trust it (and store it as safe) once that frame finished.
          markUnverified(store, entry.id, true);
          watchNext = true;
        },
      });
      heldBack = null;
      lab.editor = editor;
    }
    editor.open();
  });

  /**
   * The first frame with an edited program is watched (gpuWatch.js): a fence tells, without
   * blocking, when it finished; then the edit is trusted (a later load runs it again) and a
   * one-frame probe says whether one of the student's loops was stopped by the guard. A frame
   * still running after LATE_MS says so where the student looks.
   */
  // `?lateMs=` sets it (50 ms to 60 s): a test can then see a merely slow frame reported.
  const lateParam = Number(params.get('lateMs'));
  const LATE_MS =
    Number.isFinite(lateParam) && lateParam >= 50 ? Math.min(60_000, lateParam) : 2000;
  const gpu = createGpuWatch(gl, {
    lateMs: LATE_MS,
    slowMs: 200,
    invalidate: () => invalidate(),
    late: (ms) =>
      gpuStatus(
        {
          pt: `O último quadro ainda não terminou após ${(ms / 1000).toFixed(0)} s: o shader editado faz trabalho demais (um laço muito longo?). Corrija o texto; se a aba travar, ao reabrir a página ela não roda esta edição sozinha.`,
          en: `The last frame has not finished after ${(ms / 1000).toFixed(0)} s: the edited shader does too much work (a loop too long?). Fix the text; if the tab freezes, reopening the page will not run this edit by itself.`,
        },
        'error',
      ),
    edited: () => {
      if (lost) return;
      const page = entry.id;
      markUnverified(store, page, false);
      lab.editsVerified = (lab.editsVerified ?? 0) + 1;
      if (channels.gpu.msg) gpuStatus(null); // "not finished" is no longer true
      if (!guardedLoops(gl)) return;
      // The probe frame runs like any other: read it once its fence says it finished.
      const probe = startLoopProbe(gl, (target) => scene.probe(target, () => view?.draw()));
      if (!probe) return;
      gpu.watch(
        () => {
          if (page !== entry.id || lost) return probe.cancel();
          const capped = probe.finish();
          lab.cappedPixels = capped;
          gpuStatus(
            capped
              ? {
                  pt: `Um laço do seu shader parou após ${LOOP_CAP} iterações (em ${capped} pixels): o limite evita que um laço sem fim trave a página.`,
                  en: `A loop in your shader stopped after ${LOOP_CAP} iterations (on ${capped} pixels): the cap keeps an endless loop from freezing the page.`,
                }
              : null,
            'warn',
          );
        },
        () => probe.cancel(),
      );
    },
  });

  // Full screen, for the projector: the stage (the canvas and its labels) fills the screen, with
  // the control panel floating over it, folded until opened. The button or the F key (outside
  // text fields) toggles it; Esc leaves it too.
  if (!capture && document.fullscreenEnabled) {
    const fullButton = el(
      'button',
      { type: 'button', class: 'full', 'data-testid': 'fullscreen' },
      header,
    );
    const showFull = () =>
      (fullButton.textContent = t(
        isFull()
          ? { pt: 'Sair da tela cheia', en: 'Exit full screen' }
          : { pt: 'Tela cheia (F)', en: 'Full screen (F)' },
      ));
    onLang(showFull);
    const toggleFull = () => {
      const done = isFull() ? document.exitFullscreen() : stage.requestFullscreen();
      done.catch((/** @type {Error} */ e) =>
        status(
          { pt: `Tela cheia recusada: ${e.message}`, en: `Full screen refused: ${e.message}` },
          'warn',
        ),
      );
    };
    fullButton.addEventListener('click', toggleFull);
    document.addEventListener('keydown', (e) => {
      const target = /** @type {HTMLElement|null} */ (e.target);
      if (e.key !== 'f' && e.key !== 'F') return;
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      if (target?.closest('input, textarea, select, [contenteditable], .cm-editor')) return;
      e.preventDefault();
      toggleFull();
    });
    let panelWasOpen = true;
    document.addEventListener('fullscreenchange', () => {
      const full = isFull();
      if (full && guiHost.parentElement !== stage) {
        panelWasOpen = !gui._closed;
        stage.appendChild(guiHost);
        gui.close();
      } else if (!full && guiHost.parentElement === stage) {
        aside.prepend(guiHost);
        gui.open(panelWasOpen);
      }
      showFull();
      size();
      invalidate();
    });
  }

  // "Save image (PNG)": the canvas as drawn, at its real size, named after the page.
  const saveButton = el(
    'button',
    { type: 'button', class: 'save', 'data-testid': 'save-png' },
    header,
  );
  bindText(saveButton, { pt: 'Salvar imagem (PNG)', en: 'Save image (PNG)' });
  saveButton.addEventListener('click', () => {
    saveNext = true;
    invalidate();
  });
  // In the task that drew the frame: the drawing buffer is still there (no preserveDrawingBuffer).
  const savePng = () =>
    canvas.toBlob((blob) => {
      if (!blob) {
        status(
          { pt: 'A imagem não pôde ser salva.', en: 'The image could not be saved.' },
          'error',
        );
        return;
      }
      const a = /** @type {HTMLAnchorElement} */ (
        el('a', { href: URL.createObjectURL(blob), download: `shading-lab-${entry.id}.png` })
      );
      a.click();
      lab.savedPngBytes = blob.size;
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    }, 'image/png');

  // "Link to this view": the camera, the panel and any shader edits, in one URL to open later.
  const viewButton = el(
    'button',
    { type: 'button', class: 'view-link', 'data-testid': 'view-link' },
    header,
  );
  bindText(viewButton, { pt: 'Link para esta vista', en: 'Link to this view' });
  const viewOut = /** @type {HTMLInputElement} */ (
    el(
      'input',
      { type: 'text', readonly: '', class: 'view-url', 'data-testid': 'view-url' },
      header,
    )
  );
  viewOut.hidden = true;
  viewButton.addEventListener('click', () => {
    const edits = currentEdits();
    const parts = [encodeView({ camera: orbit.state, panel: panelSettings() })];
    if (Object.keys(edits).length) parts.push(encodeShareLink(edits));
    const url = `${location.origin}${location.pathname}${location.search}#${parts.join('&')}`;
    viewOut.hidden = false;
    viewOut.value = url;
    viewOut.select();
    navigator.clipboard?.writeText(url).catch(() => {});
  });

  /** @type {Msg[]} messages about URL parameters out of range */
  const paramMessages = [];

  /**
   * The panel's settings, controller by controller in build order (lil-gui's own save format:
   * numbers as they are, colours as hex), to put back after a remount.
   */
  /** The controllers that hold a setting (not buttons), in build order. */
  const settingControllers = () =>
    gui.controllersRecursive().filter((c) => typeof c.save() !== 'function');
  const panelSettings = () =>
    settingControllers().map((c) => ({ property: c.property, value: c.save() }));
  /**
   * After a remount, give each controller that the student had changed its value back, through
   * the controller (so the page rebuilds what depends on it). A panel of another shape (the page
   * built different controllers) is left as mounted.
   * @param {{ property: string, value: unknown }[]} saved
   * @returns {boolean} false when the panel is of another shape (nothing was changed)
   */
  const restorePanel = (saved) => {
    const now = settingControllers();
    if (now.length !== saved.length) return false;
    now.forEach((c, i) => {
      const s = saved[i];
      if (s.property !== c.property) return;
      if (JSON.stringify(c.save()) === JSON.stringify(s.value)) return;
      try {
        c.load(s.value);
      } catch {
        // A controller an earlier one's change rebuilt away: the page's own value stands.
      }
    });
    return true;
  };

  /** Build the control panel and text column afresh and mount the page (again after a context loss). */
  /** @type {AbortController|null} removes the listeners of the previous mount */
  let mounted = null;
  /** @param {{ fresh?: boolean }} [opts] fresh: another page, nothing of the last one kept */
  const mountPage = async ({ fresh = false } = {}) => {
    const fromLink = mounted ? null : linkedView;
    const saved = fresh ? null : mounted ? panelSettings() : (fromLink?.panel ?? null);
    mounted?.abort();
    mounted = new AbortController();
    gui.children.slice().forEach((c) => c.destroy());
    text.replaceChildren();
    stage.querySelectorAll('.vlabel').forEach((e) => e.remove());
    view?.dispose?.();
    view = null;
    if (lost) scene.abandon();
    else scene.dispose();
    scene = createScene(gl);
    const signal = mounted.signal;
    /** @type {PageContext} */
    const ctx = {
      gl,
      scene,
      canvas,
      gui,
      text,
      stage,
      params,
      capture,
      signal: mounted.signal,
      orbit,
      invalidate,
      status: pageStatus,
      label(ctrl, m) {
        onLang(() => (ctrl.name ? ctrl.name(t(m)) : ctrl.title(t(m))), signal);
        return ctrl;
      },
      t,
      bindText: (e, m, o) => bindText(e, m, { ...o, signal }),
      onLang: (fn) => onLang(fn, signal),
      declare(specs, on, into) {
        const read = readParams(specs, params);
        for (const m of read.messages) paramMessage(m);
        const values = into ? Object.assign(into, read.values) : read.values;
        return { values, panel: buildPanel(ctx, specs, values, on) };
      },
    };
    /** A URL parameter that was not used as given: said where the student looks. @param {Msg} m */
    const paramMessage = (m) => {
      paramMessages.push(m);
      status(
        {
          pt: paramMessages.map((x) => x.pt).join('\n'),
          en: paramMessages.map((x) => x.en).join('\n'),
        },
        'warn',
      );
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
    const mod = await /** @type {NonNullable<typeof entry.load>} */ (entry.load)();
    view = await mod.default.mount(ctx);
    const fallback = takeFallbackMessage();
    if (fallback) {
      status(
        sharedEdits
          ? {
              pt: `O shader do link compartilhado não compila; mostrando a versão da aula. O texto do link está no editor:\n${fallback}`,
              en: `The shared link's shader does not compile; showing the lecture's version. The link's text is in the editor:\n${fallback}`,
            }
          : {
              pt: `Sua edição salva não compila; mostrando a versão da aula. Abra o editor:\n${fallback}`,
              en: `Your saved edit does not compile; showing the lecture's version. Open the editor:\n${fallback}`,
            },
        'warn',
      );
    }
    if (saved && !restorePanel(saved) && fromLink) {
      status(
        {
          pt: 'O link da vista é de outro painel (de outra versão da página?); a página abre com os seus próprios ajustes.',
          en: "The view link's settings are for another panel (another version of the page?); the page opens with its own settings.",
        },
        'warn',
      );
    }
    if (fromLink) orbit.set(fromLink.camera);
    if (Object.keys(currentEdits()).length) {
      markUnverified(store, entry.id, true);
      watchNext = true;
    }
    lab.view = view;
    lab.page = entry.id;
    editor?.refresh();
    invalidate();
  };

  /** Set while the context is dropped on purpose to move to another page (switchTo). */
  let switching = false;
  onContextLoss(canvas, {
    lost() {
      lost = true;
      gpu.cancel(); // its fence went with the context
      if (switching) {
        // Restoring is allowed once the event has been handled (default prevented), not inside it.
        setTimeout(() => loseExt?.restoreContext(), 0);
        return;
      }
      lab.contextLost = true;
      status(
        {
          pt: 'O contexto WebGL foi perdido (um shader travou a GPU, ou o navegador a reiniciou). Seu texto está guardado; esperando o contexto voltar…',
          en: 'The WebGL context was lost (a shader hung the GPU, or the browser reset it). Your text is kept; waiting for the context to come back…',
        },
        'error',
      );
    },
    async restored() {
      forgetContext(gl);
      if (switching) {
        try {
          await mountPage({ fresh: true });
        } catch (e) {
          status(`${/** @type {Error} */ (e).message}`, 'error');
        }
        switching = false;
        lost = false;
        invalidate();
        return;
      }
      try {
        await mountPage();
        lost = false;
        lab.contextLost = false;
        status(
          {
            pt: 'O contexto WebGL voltou; tudo foi recriado, com os seus ajustes.',
            en: 'The WebGL context is back; everything was rebuilt, with your settings.',
          },
          'warn',
        );
      } catch (e) {
        fail(`page ${entry.id} failed to remount: ${/** @type {Error} */ (e).stack || e}`);
      }
    },
  });

  // Another page in place, keeping the frame (and full screen, which a navigation would end): the
  // context is dropped and restored, so every GL object of the last page goes with it, and the
  // new page mounts as after a context loss, with its own settings and its stored edits.
  const loseExt = gl.getExtension('WEBGL_lose_context');
  /** @param {NonNullable<typeof entry>} next @param {boolean} push */
  const switchTo = (next, push) => {
    if (lost || switching || next === entry || !next.load) return;
    const query = new URLSearchParams({ p: next.id });
    if (forced === 'pt' || forced === 'en') query.set('lang', forced);
    if (!loseExt) {
      location.assign(`?${query}`); // no in-place switch here: an ordinary navigation
      return;
    }
    if (push) history.pushState(null, '', `?${query}`);
    entry = next;
    params = query;
    paramMessages.length = 0;
    status(null);
    showTitles();
    editor?.destroy();
    editor = null;
    lab.editor = null;
    gpu.cancel();
    gpuStatus(null);
    const stored = storedEdits(store, next.id);
    heldBack = Object.keys(stored).length && isUnverified(store, next.id) ? stored : null;
    presetEdits(heldBack ? {} : stored);
    sharedEdits = false;
    orbit.reset();
    switching = true;
    loseExt.loseContext();
  };
  /** The ready page `step` places from this one in lecture order (none past either end). */
  const neighbour = (/** @type {number} */ step) => {
    const list = readyPages();
    return list[list.findIndex((p) => p.id === entry.id) + step] ?? null;
  };
  if (!capture) {
    // A presentation clicker sends PageDown/PageUp (some send the arrows): in full screen they
    // move through the lecture; elsewhere they scroll as usual.
    const NEXT = ['PageDown', 'ArrowRight', 'ArrowDown'];
    const PREVIOUS = ['PageUp', 'ArrowLeft', 'ArrowUp'];
    document.addEventListener(
      'keydown',
      (e) => {
        if (!document.fullscreenElement || e.ctrlKey || e.metaKey || e.altKey) return;
        const step = NEXT.includes(e.key) ? 1 : PREVIOUS.includes(e.key) ? -1 : 0;
        const target = /** @type {HTMLElement|null} */ (e.target);
        if (!step || target?.closest('input, textarea, select, [contenteditable], .cm-editor'))
          return;
        e.preventDefault();
        e.stopPropagation();
        const next = neighbour(step);
        if (next) switchTo(next, true);
      },
      { capture: true },
    );
    window.addEventListener('popstate', () => {
      const next = findPage(new URLSearchParams(location.search).get('p'));
      if (next) switchTo(next, false);
    });
  }
  lab.switchTo = (/** @type {string} */ id) => {
    const next = findPage(id);
    if (next) switchTo(next, true);
  };

  // Test hooks first: the first frame can come as soon as the page is mounted.
  lab.orbit = orbit;
  /** Test hook: change page parameters and resolve after the next frame. */
  lab.update = (/** @type {(p: any) => void} */ fn) =>
    new Promise((resolve) => {
      fn(view?.params);
      gui.controllersRecursive().forEach((c) => c.updateDisplay());
      lab.nextFrame().then(resolve);
    });
  /** Test hook: resolves after the next frame is drawn. */
  lab.nextFrame = () =>
    new Promise((resolve) => {
      const before = lab.frames;
      invalidate();
      const wait = () => (lab.frames > before ? resolve(lab.frames) : requestAnimationFrame(wait));
      requestAnimationFrame(wait);
    });
  /** Test hook: what the mounted scene built (the report's data). */
  lab.sceneReport = () => scene.report();
  /** Test hook: live language subscriptions (they must not grow with remounts). */
  lab.langListeners = langListeners;
  /** Test hook: draw the current frame into a float target; how many pixels are NaN or infinite. */
  lab.nonFinitePixels = () =>
    countNonFinitePixels(gl, (target) => scene.probe(target, () => view?.draw()));

  try {
    await mountPage();
  } catch (e) {
    status(`${/** @type {Error} */ (e).message}`, 'error');
    fail(`page ${entry.id} failed to mount: ${/** @type {Error} */ (e).stack || e}`);
    return;
  }
  if (heldBack && !capture) {
    status(
      {
        pt: 'Suas edições não foram executadas: da última vez o primeiro quadro com elas não terminou (a aba travou?). A página mostra os shaders da aula; seu texto está no editor: corrija-o e ele volta a rodar.',
        en: "Your edits were not run: last time their first frame never finished (the tab froze?). The page shows the lecture's shaders; your text is in the editor: fix it and it runs again.",
      },
      'warn',
    );
    editButton.click();
  }
}

main().catch((e) => fail(`page host failed: ${e?.stack || e}`));
