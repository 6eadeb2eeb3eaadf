/**
 * One frame at a time on a GPU that is slow: a page that animates would otherwise queue frame
 * after frame behind a heavy shader, and Chromium then blocks the page's main thread until the GPU
 * catches up (the page freezes, and no message can show). A watched frame is one a fence follows
 * (src/gl/frameWatch.js); while it runs, the loop draws nothing and draws the frame it was asked
 * for when it finished. Frames are watched when they are the first with an edited program, and
 * every frame while the last watched one took longer than `slowMs`: a fast GPU costs nothing.
 *
 * Nor may the page ask the GPU anything that waits for an answer while a watched frame runs: on
 * SwiftShader that waits for the whole frame (frameWatch.js), and the page cannot say the frame is
 * late while it waits. What would (resizing the canvas, reading GL errors) is handed to
 * `whenIdle`, which runs it once no watched frame is on the GPU.
 */
import { watchFrame } from '../../gl/frameWatch.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ lateMs: number, slowMs: number, invalidate: () => void,
 *   late: (ms: number) => void, edited: (ms: number, heldMs: number) => void }} opts
 *   late: the first frame with an edited program is still running after lateMs; edited: it
 *   finished (heldMs: the longest time the page went without checking it, frameWatch.js)
 */
export function createGpuWatch(gl, { lateMs, slowMs, invalidate, late, edited }) {
  /** @type {(() => void)|null} */
  let stop = null;
  let wanted = false;
  let slow = false;
  /** What waits for the GPU to be free (whenIdle), each once. @type {Set<() => void>} */
  const waiting = new Set();
  const runWaiting = () => {
    for (const f of [...waiting]) {
      if (stop) return; // (one of them started another watched frame)
      waiting.delete(f);
      f();
    }
  };
  /**
   * @param {{ lateMs?: number, late?: (ms: number) => void,
   *   done?: (ms: number, heldMs: number) => void, cancelled?: () => void }} o
   */
  const start = (o) => {
    stop = watchFrame(gl, {
      lateMs: o.lateMs ?? Infinity,
      late: o.late ?? (() => {}),
      done(ms, heldMs) {
        stop = null;
        slow = ms > slowMs;
        o.done?.(ms, heldMs);
        if (!stop) runWaiting();
        if (wanted && !stop) {
          wanted = false;
          invalidate();
        }
      },
      cancelled() {
        stop = null;
        o.cancelled?.();
      },
    });
  };
  return {
    /** A watched frame is still on the GPU: do not draw another. */
    get busy() {
      return stop !== null;
    },
    /** A frame was asked for while one runs: it is drawn when that one finished. */
    defer() {
      wanted = true;
    },
    /** After a frame was submitted. @param {boolean} firstEdited the first with an edited program */
    after(firstEdited) {
      if (firstEdited) start({ lateMs, late, done: edited });
      else if (slow) start({});
    },
    /**
     * Watch a frame drawn outside the loop (the loop probe).
     * @param {() => void} done @param {() => void} cancelled
     */
    watch(done, cancelled) {
      start({ done, cancelled });
    },
    /**
     * Run `f` once no watched frame is on the GPU: now if none is, else when it finished (or was
     * cancelled). The same function asked again while it waits runs once.
     * @param {() => void} f
     */
    whenIdle(f) {
      if (!stop) {
        f();
        return;
      }
      waiting.add(f);
    },
    /** Forget the frame in flight (another page, a lost context). */
    cancel() {
      stop?.();
      stop = null;
      wanted = false;
      slow = false;
      runWaiting();
    },
  };
}
