/**
 * The first frame with an edited program is watched (gpuWatch.js): a fence tells, without
 * blocking, when it finished; then the edit is trusted (a later load runs it again) and a
 * one-frame probe says whether one of the student's loops was stopped by the guard. A frame
 * still running after `lateMs` says so where the student looks.
 */
import { createGpuWatch } from './gpuWatch.js';
import { guardedLoops, startLoopProbe } from '../scene/programs.js';
import { markUnverified } from './edits.js';
import { LOOP_CAP } from '../../gl/loopGuard.js';

/**
 * @param {{ gl: WebGL2RenderingContext, store: Storage|undefined, lateMs: number,
 *   page: () => string, lost: () => boolean, invalidate: () => void,
 *   status: import('../ui/statusLine.js').Channel, showing: () => boolean,
 *   probeFrame: (target: any) => void, lab: any }} host
 *   showing: whether the GPU channel shows something now; probeFrame: the page's frame into a target
 */
export function createEditWatch({
  gl,
  store,
  lateMs,
  page,
  lost,
  invalidate,
  status,
  showing,
  probeFrame,
  lab,
}) {
  /** Seconds as said: one decimal under 10 s (a late frame at 0.3 s is not "0 s"). */
  const seconds = (/** @type {number} */ ms) =>
    ms < 10_000 ? (ms / 1000).toFixed(1) : (ms / 1000).toFixed(0);
  const gpu = createGpuWatch(gl, {
    lateMs,
    slowMs: 200,
    invalidate: () => invalidate(),
    late: (ms) =>
      status(
        {
          pt: `O último quadro ainda não terminou após ${seconds(ms).replace('.', ',')} s: o shader editado faz trabalho demais (um laço muito longo?). Corrija o texto; se a aba travar, ao reabrir a página ela não roda esta edição sozinha.`,
          en: `The last frame has not finished after ${seconds(ms)} s: the edited shader does too much work (a loop too long?). Fix the text; if the tab freezes, reopening the page will not run this edit by itself.`,
        },
        'error',
      ),
    edited: (ms, heldMs) => {
      if (lost()) return;
      const id = page();
      markUnverified(store, id, false);
      lab.editedFrameMs = ms;
      // The longest the page went without checking the frame (frameWatch.js): near the frame's
      // time when something held the page while it ran (then "not finished" could not be said).
      lab.editedFrameHeldMs = heldMs;
      lab.editsVerified = (lab.editsVerified ?? 0) + 1;
      if (showing()) status(null); // "not finished" is no longer true
      if (!guardedLoops(gl)) return;
      // The probe frame runs like any other: read it once its fence says it finished.
      const probe = startLoopProbe(gl, probeFrame);
      if (!probe) return;
      gpu.watch(
        () => {
          if (id !== page() || lost()) return probe.cancel();
          const capped = probe.finish();
          lab.cappedPixels = capped;
          status(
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
  return gpu;
}
