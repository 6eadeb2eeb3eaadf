/**
 * The page host: builds the frame every lecture page shares (header, language switch, canvas,
 * status line, text column, control panel), creates the GL context and the render-on-demand loop,
 * and mounts the page module named by `?p=`.
 *
 * Capture mode (`?capture`): fixed canvas size, device pixel ratio 1, English unless `lang=` is
 * given, fixed camera, preserveDrawingBuffer; after each frame `window.__lab` says so
 * (`ready`, `frames`), GL errors are logged as console errors and any failure sets `__lab.error`.
 */
import { createContext, glErrors, onContextLoss } from '../../gl/context.js';
import { createRenderLoop } from '../../gl/loop.js';
import { createScene } from '../scene/scene.js';
import { createSceneReport } from '../scene/sceneReport.js';
import { createStatusLine } from '../ui/statusLine.js';
import { createPanelState } from '../panel/panelState.js';
import { createSizing, addFullScreen, renderScale } from './fullScreen.js';
import { addLinks } from './links.js';
import { HOST } from './hostMessages.js';
import { createEditorSlot } from '../editor/editorSlot.js';
import { createPageContext } from './pageContext.js';
import { editStore, firstEdits, storedEditsOf } from './incomingEdits.js';
import { createHeader, createPageFrame } from './pageFrame.js';
import { createEditWatch } from '../editor/editWatch.js';
import { bindPresenting } from './presenting.js';
import { installTestHooks, lab, fail, awaitSettled, settled } from './testHooks.js';
import { createOrbit, bindOrbit } from '../scene/orbit.js';
import { initLang, t, bindText, onLang } from '../ui/i18n.js';
import { findPage, exercisesFor } from '../../course.js';
import { exercisePageId } from '../../exercises/catalog.js';
import { el } from '../ui/dom.js';
import { claimOf, defaultNote } from '../measure/defaults.js';
import {
  takeFallbackMessage,
  forgetContext,
  currentEdits,
  currentText,
  applyEdits,
  originalText,
} from '../scene/programs.js';
import { markUnverified, storeEdit } from '../editor/edits.js';

/**
 * @typedef {import('../ui/i18n.js').Msg} Msg
 * @typedef {import('./pageContext.js').PageContext} PageContext
 * @typedef {import('./pageContext.js').PageView} PageView
 * @typedef {import('./pageContext.js').PageModule} PageModule
 */

async function main() {
  let params = new URLSearchParams(location.search);
  const capture = params.has('capture');
  const forced = params.get('lang');
  initLang({ forced: forced === 'pt' || forced === 'en' ? forced : capture ? 'en' : null });
  if (capture) document.documentElement.classList.add('capture');

  const found = findPage(params.get('p'));
  const root = /** @type {HTMLElement} */ (document.getElementById('app'));
  const { header, h1 } = createHeader(root);

  if (!found || !found.load) {
    const p = el('p', { class: 'status error' }, root);
    bindText(p, found ? HOST.notBuilt : HOST.unknownPage);
    if (capture) fail(`no page ${params.get('p')}`);
    return;
  }
  /** The page shown; full screen moves to another in place (switchTo). */
  let entry = found;
  const { main, stage, canvas, statusEl, aside, guiHost, text, gui, showTitles } = createPageFrame(
    root,
    h1,
    () => entry,
  );
  const sceneReport = createSceneReport(aside, () => (view && scene ? scene.report() : null), {
    t,
    bindText,
    onLang,
  });
  aside.insertBefore(sceneReport.element, text);

  const statusLine = createStatusLine(statusEl, {
    gpu: (msg, level) => editor.notice(msg, level),
  });
  const { channels } = statusLine;
  /** The host's channel. @type {PageContext['status']} */
  const status = statusLine.host;
  /** The GPU channel (frame watch, loop probe). @type {PageContext['status']} */
  const gpuStatus = statusLine.gpu;
  /** The page's channel. @type {PageContext['status']} */
  const pageStatus = statusLine.page;

  let gl;
  try {
    gl = createContext(canvas, { preserveDrawingBuffer: capture });
  } catch (e) {
    status(String(/** @type {Error} */ (e).message), 'error');
    if (capture) fail(String(e));
    return;
  }

  const scale = renderScale(params.get('scale'), (shown, used) =>
    status(HOST.scaleOutside(shown, used), 'warn'),
  );
  const { isFull, size } = createSizing({ canvas, stage, capture, scale });
  size();

  const orbit = createOrbit();
  /** The next frame is the first with an edited program: the GPU watch follows it (gpuWatch.js). */
  let watchNext = false;

  /** @type {PageView|null} */
  let view = null;
  /** The mounted page's scene, made by each mount (its GPU resources go with the page). */
  /** @type {import('../scene/scene.js').Scene|null} */
  let scene = null;
  let lost = false;
  /** Set when the loop skipped a frame because a watched one was still on the GPU. */
  let skipped = false;
  const loop = createRenderLoop(
    () => {
      // (The context can be gone before its "lost" event has come: a switch to another page.)
      if (!view || !scene || lost || gl.isContextLost()) return;
      if (gpu.busy) {
        skipped = true;
        gpu.defer();
        return;
      }
      scene.begin();
      try {
        view.draw();
      } catch (e) {
        // A frame that throws is said where the user looks (and fails a capture at once); it does
        // not count as drawn, and nothing it did not draw is freed.
        skipped = true;
        status(HOST.frameFailed(String(/** @type {Error} */ (e).message ?? e)), 'error');
        if (capture) fail(`page ${entry.id} frame failed: ${/** @type {Error} */ (e).stack || e}`);
        return;
      }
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
        const frame = lab.frames;
        gpu.after(watchNext);
        watchNext = false;
        // Reading GL errors waits for the frame to finish: after a watched one, once its fence
        // says so (gpuWatch.js), so the page is not held while it runs.
        if (capture) gpu.whenIdle(() => checkErrors(frame));
        lab.frames++;
        if (settled()) lab.ready = true;
        sceneReport.update();
        links.afterFrame();
      },
    },
  );
  const invalidate = () => loop.invalidate();
  /** Capture mode: a frame's GL errors fail the capture. @param {number} frame */
  const checkErrors = (frame) => {
    const errs = glErrors(gl);
    if (errs.length) fail(`WebGL error after frame ${frame}: ${errs.join(', ')}`);
  };
  /**
   * The canvas sized to its stage, and drawn. A new drawing-buffer size waits for the GPU (a
   * resize during a 13.5 s frame held the page 13.2 s): while a watched frame runs it is done
   * when that frame finished (gpuWatch.js `whenIdle`), so the page can say the frame is late.
   */
  const resize = () => {
    size();
    invalidate();
  };
  if (!capture) {
    bindOrbit(canvas, orbit, invalidate);
    new ResizeObserver(() => {
      gpu.whenIdle(resize);
      // The stage's height: where it sticks above the code (a narrow screen), nothing scrolled
      // into view or focused may hide under it (style.css, scroll-padding-top).
      document.documentElement.style.setProperty('--stage-h', `${stage.offsetHeight}px`);
    }).observe(stage);
  }
  // The edits the page opens with, and a view link (incomingEdits.js).
  const store = editStore();
  const first = firstEdits({ hash: location.hash, store, page: entry.id, status });
  let heldBack = first.heldBack;
  /** Whether the edits shown came from a share link (not stored until edited further). */
  let sharedEdits = first.shared;
  const linkedView = first.linkedView;

  const editor = createEditorSlot({
    gl,
    header,
    parent: main,
    store,
    invalidate,
    page: () => entry.id,
    shared: () => sharedEdits,
    takeHeld: () => {
      const held = heldBack;
      heldBack = null;
      return held;
    },
    lesson: () => view?.lessonFile?.() ?? null,
    applied() {
      // A new program draws next: trust it (and store it as safe) once that frame finished.
      markUnverified(store, entry.id, true);
      watchNext = true;
    },
    opened: (e) => (lab.editor = e),
  });

  // `?lateMs=` sets when a frame counts as late (50 ms to 60 s): a test can then see a merely
  // slow frame reported (editWatch.js).
  const lateParam = Number(params.get('lateMs'));
  const gpu = createEditWatch({
    gl,
    store,
    lateMs: Number.isFinite(lateParam) && lateParam >= 50 ? Math.min(60_000, lateParam) : 2000,
    page: () => entry.id,
    lost: () => lost,
    invalidate: () => invalidate(),
    status: gpuStatus,
    showing: () => !!channels.gpu.msg,
    probeFrame: (target) => scene?.probe(target, () => view?.draw()),
    lab,
  });

  if (!capture && document.fullscreenEnabled) {
    addFullScreen({
      header,
      stage,
      aside,
      guiHost,
      gui,
      isFull,
      status,
      resized: () => gpu.whenIdle(resize),
    });
  }

  const links = addLinks({
    header,
    canvas,
    page: () => entry.id,
    view: () => ({ camera: orbit.state, panel: panelSettings() }),
    askFrame: invalidate,
    status,
    saved: (bytes) => (lab.savedPngBytes = bytes),
  });

  /**
   * Put texts in place of the page's files as the student's edits (an exercise's "start again"):
   * through the editor when it is open (its text follows), else compiled and stored as it does.
   * @param {Record<string, string>} texts
   */
  const setTexts = (texts) => {
    const e = lab.editor;
    if (e) {
      for (const [f, text] of Object.entries(texts)) {
        e.setText(f, text);
        e.flush();
      }
      return;
    }
    const r = applyEdits(gl, texts);
    if (!r.ok) return;
    for (const [f, text] of Object.entries(texts))
      storeEdit(store, entry.id, f, text === originalText(f) ? null : text);
    if (r.recompiled) {
      markUnverified(store, entry.id, true);
      watchNext = true;
    }
    invalidate();
  };

  /** @type {Msg[]} messages about URL parameters out of range */
  const paramMessages = [];

  const panelState = createPanelState(gui);
  const panelSettings = panelState.save;
  const restorePanel = panelState.restore;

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
    if (lost) scene?.abandon();
    else scene?.dispose();
    scene = createScene(gl);
    const mod = await /** @type {NonNullable<typeof entry.load>} */ (entry.load)();
    const ctx = createPageContext(
      {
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
        camera: mod.default.camera !== false,
        edits: {
          set: setTexts,
          openEditor: () => lab.editor || editor.button.click(),
          // What the student sees: the editor's text for the file it shows (compiled or not).
          text: (f) => (lab.editor?.file === f ? lab.editor.text : currentText(f)),
        },
        titleOf: (id) => findPage(id)?.title ?? null,
      },
      // A URL parameter that was not used as given: said where the student looks.
      (m) => {
        paramMessages.push(m);
        status(
          {
            pt: paramMessages.map((x) => x.pt).join('\n'),
            en: paramMessages.map((x) => x.en).join('\n'),
          },
          'warn',
        );
      },
    );
    view = await mod.default.mount(ctx);
    // Whether the page opens on the cheapest setting within 1/255, or why not (app/defaults.js).
    const claim = claimOf(entry.id);
    if (claim) {
      ctx.bindText(
        el('p', { class: 'default-note', 'data-testid': 'default-note' }, text),
        defaultNote(claim),
      );
    }
    // The exercises that practise this page's slides (the Exercício-programa), linked.
    for (const ex of exercisesFor(entry.id)) {
      const line = el('p', { class: 'exercise-link', 'data-testid': 'exercise-link' }, text);
      ctx.bindText(el('span', {}, line), { pt: 'Exercício: ', en: 'Exercise: ' });
      const a = el('a', { href: `page.html?p=${encodeURIComponent(exercisePageId(ex.id))}` }, line);
      ctx.bindText(a, ex.title);
    }
    const fallback = takeFallbackMessage();
    if (fallback) {
      status(HOST.fallback(sharedEdits, fallback), 'warn');
    }
    /** @type {Msg[]} */
    const linkMessages = [];
    if (saved && !restorePanel(saved, linkMessages) && fromLink) {
      status(HOST.otherPanel, 'warn');
    }
    if (linkMessages.length)
      status(
        {
          pt: linkMessages.map((m) => m.pt).join('\n'),
          en: linkMessages.map((m) => m.en).join('\n'),
        },
        'warn',
      );
    if (fromLink) orbit.set(fromLink.camera);
    if (Object.keys(currentEdits()).length) {
      markUnverified(store, entry.id, true);
      watchNext = true;
    }
    lab.view = view;
    awaitSettled(view, invalidate);
    lab.page = entry.id;
    editor.refresh();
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
      status(HOST.contextLost, 'error');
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
        status(HOST.contextBack, 'warn');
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
    editor.destroy();
    gpu.cancel();
    gpuStatus(null);
    ({ heldBack, shared: sharedEdits } = storedEditsOf(store, next.id));
    orbit.reset();
    switching = true;
    loseExt.loseContext();
  };
  if (!capture) bindPresenting({ current: () => entry.id, switchTo });
  lab.switchTo = (/** @type {string} */ id) => {
    const next = findPage(id);
    if (next) switchTo(next, true);
  };

  // Test hooks first: the first frame can come as soon as the page is mounted.
  installTestHooks(lab, {
    gl,
    gui,
    orbit,
    invalidate,
    view: () => view,
    scene: () => {
      if (!scene) throw new Error('no page mounted yet');
      return scene;
    },
  });

  try {
    await mountPage();
  } catch (e) {
    status(`${/** @type {Error} */ (e).message}`, 'error');
    fail(`page ${entry.id} failed to mount: ${/** @type {Error} */ (e).stack || e}`);
    return;
  }
  if (heldBack && !capture) {
    status(HOST.heldBack, 'warn');
    editor.button.click();
  }
}

main().catch((e) => fail(`page host failed: ${e?.stack || e}`));
