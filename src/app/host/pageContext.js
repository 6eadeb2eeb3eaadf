/**
 * What a page module gets to build its scene, its panel and its text (the page context), made
 * afresh for every mount: whatever it binds to the language or to the DOM goes with the mount's
 * signal. The panel starts with the camera's reset; the page's parameters come from its
 * description (params.js), their URL messages go to the status line.
 */
import { t, bindText, onLang } from '../ui/i18n.js';
import { bindLecture } from '../ui/lecture.js';
import { readParams, buildPanel } from '../panel/params.js';

/**
 * @typedef {import('../ui/i18n.js').Msg} Msg
 * @typedef {object} PageContext
 * @property {import('../scene/scene.js').Scene} scene  what the page draws goes through it (no GL calls in pages)
 * @property {HTMLCanvasElement} canvas
 * @property {import('lil-gui').default} gui
 * @property {HTMLElement} text   the text column, for the page's own prose and figures
 * @property {HTMLElement} stage  the element around the canvas, for overlays (labels)
 * @property {URLSearchParams} params
 * @property {boolean} capture
 * @property {AbortSignal} signal  pass to addEventListener: the listeners go with a remount
 * @property {ReturnType<typeof import('../scene/orbit.js').createOrbit>} orbit
 * @property {() => void} invalidate
 * @property {(msg: Msg|string|null, level?: 'error'|'warn'|'info') => void} status
 * @property {(ctrl: any, m: Msg) => any} label  bilingual controller or folder name
 * @property {typeof t} t
 * @property {typeof bindText} bindText
 * @property {(parent: HTMLElement, text: import('../ui/lecture.js').LectureText,
 *   slots?: Record<string, Node>) => HTMLElement} bindLecture
 *   the page's lecture text (its Markdown, src/pages/<id>/text.<lang>.md) in a box of its own
 *   appended to `parent` (returned), in the current language, with `slots` at their placeholders
 * @property {(fn: (lang: 'pt'|'en') => void) => void} onLang  until the page unmounts
 * @property {{ set: (texts: Record<string, string>) => void, openEditor: () => void,
 *   text: (file: string) => string }} edits
 *   the student's edits of the page's files: `set` puts texts in place of them (compiled and
 *   stored as the editor does, and shown in it when open); `openEditor` opens the editor;
 *   `text`: a file's text as the student sees it (the editor's, even when it does not compile)
 * @property {(id: string) => Msg|null} titleOf  another page's title, by its id (the course's
 *   list is the host's: a page does not import it)
 * @property {(specs: ReadonlyArray<import('../panel/params.js').Param>,
 *   on?: { rebuild?: () => void, changed?: () => void }, into?: Record<string, any>) =>
 *   { values: Record<string, any> }} declare
 *   the page's parameters, described once (params.js): their values from the URL, checked, and
 *   their controls in the panel (ctx.gui); `into`: the object the values go into (the page's own
 *   state) instead of a new one
 * @typedef {{ draw: () => void, params?: object, dispose?: () => void,
 *   lessonFile?: () => string, settled?: Promise<void> }} PageView  lessonFile: the file the
 *   editor opens on; settled: async work the first picture waits for (testHooks.awaitSettled)
 * @typedef {{ mount: (ctx: PageContext) => Promise<PageView>|PageView, camera?: boolean }} PageModule
 *   camera: false for a page with no camera to move (a 2-D shader): no "camera: reset"
 */

/**
 * @param {Omit<PageContext, 'label'|'t'|'bindText'|'bindLecture'|'onLang'|'declare'> & { camera: boolean }} parts
 *   camera: the panel starts with the camera's reset
 * @param {(m: Msg) => void} paramMessage  a URL parameter not used as given
 * @returns {PageContext}
 */
export function createPageContext(parts, paramMessage) {
  const { signal, params, gui, orbit, invalidate, camera: hasCamera, ...rest } = parts;
  /** @type {PageContext} */
  const ctx = {
    ...rest,
    signal,
    params,
    gui,
    orbit,
    invalidate,
    label(ctrl, m) {
      onLang(() => (ctrl.name ? ctrl.name(t(m)) : ctrl.title(t(m))), signal);
      return ctrl;
    },
    t,
    bindText: (e, m, o) => bindText(e, m, { ...o, signal }),
    bindLecture: (e, m, slots) => bindLecture(e, m, slots, signal),
    onLang: (fn) => onLang(fn, signal),
    declare(specs, on, into) {
      const read = readParams(specs, params);
      for (const m of read.messages) paramMessage(m);
      const values = into ? Object.assign(into, read.values) : read.values;
      buildPanel(ctx, specs, values, on);
      return { values };
    },
  };
  if (hasCamera) {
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
  }
  return ctx;
}
