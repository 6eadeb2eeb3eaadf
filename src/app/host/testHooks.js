/**
 * What the page host puts on `window.__lab` for tests and capture, besides its state (ready,
 * frames, error): hooks that act as a student would (change parameters, wait for a frame) and
 * read-outs of what the page built.
 */
import { langListeners } from '../ui/i18n.js';
import { countNonFinitePixels } from '../../gl/framebuffers.js';

/** The page's state for tests and capture (window.__lab). @type {any} */
export const lab = { ready: false, frames: 0, error: null, view: null };
/** @type {any} */ (window).__lab = lab;

/** The mounted page's `settled` promise while it runs (null: nothing pending). @type {Promise<void>|null} */
let pending = null;
/**
 * A page whose first picture waits on async work (an image encoded and decoded by the browser)
 * says so with `settled`: the page counts as ready (a capture is taken) only after it resolves and
 * a frame follows. A rejection fails the capture.
 * @param {{ settled?: Promise<void> }} view @param {() => void} invalidate
 */
export function awaitSettled(view, invalidate) {
  const p = view.settled ?? null;
  pending = p;
  p?.then(
    () => {
      if (pending !== p) return;
      pending = null;
      invalidate();
    },
    (e) => {
      if (pending !== p) return;
      pending = null;
      fail(`page work after mount failed: ${/** @type {Error} */ (e)?.message ?? e}`);
    },
  );
}
/** Whether the mounted page has nothing pending. */
export const settled = () => pending === null;

/** A failure a capture must not pass: on `__lab.error` and as a console error. */
export function fail(/** @type {string} */ message) {
  lab.error = message;
  console.error(message);
}

/**
 * @param {any} lab  window.__lab
 * @param {{ gl: WebGL2RenderingContext, gui: any, orbit: any, invalidate: () => void,
 *   view: () => import('./page.js').PageView|null, scene: () => import('../scene/scene.js').Scene }} host
 */
export function installTestHooks(lab, { gl, gui, orbit, invalidate, view, scene }) {
  lab.orbit = orbit;
  /** Change page parameters and resolve after the next frame. */
  lab.update = (/** @type {(p: any) => void} */ fn) =>
    new Promise((resolve) => {
      fn(view()?.params);
      gui.controllersRecursive().forEach((/** @type {any} */ c) => c.updateDisplay());
      lab.nextFrame().then(resolve);
    });
  /** Resolves after the next frame is drawn. */
  lab.nextFrame = () =>
    new Promise((resolve) => {
      const before = lab.frames;
      invalidate();
      const wait = () => (lab.frames > before ? resolve(lab.frames) : requestAnimationFrame(wait));
      requestAnimationFrame(wait);
    });
  /** What the mounted scene built (the report's data). */
  lab.sceneReport = () => scene().report();
  /** Live language subscriptions (they must not grow with remounts). */
  lab.langListeners = langListeners;
  /** Draw the current frame into a float target; how many pixels are NaN or infinite. */
  lab.nonFinitePixels = () =>
    countNonFinitePixels(gl, (target) => scene().probe(target, () => view()?.draw()));
}
