/**
 * Whether a frame the GPU was given has finished, found without blocking the page: a fence after
 * the frame's commands, polled between tasks (WebGL 2 updates a sync object's status only between
 * tasks, and reading it never waits for the GPU). A frame still running after `lateMs` is
 * reported late (once); when it finishes, `done` is called with its time.
 *
 * Nothing here waits on the GPU, but the page can still be held while the frame runs: on
 * SwiftShader the GPU process's main thread waits for the frame (the compositor's swap queued
 * behind it), and any call that needs an answer from that process blocks the page until the
 * frame ends (measured during a 14 s frame: getError 14.1 s, a canvas resize 13.2 s, a shader
 * compile 9.8 s; getSyncParameter 0 ms). So `done` is also told the longest time the page went
 * without a check: a late report missing while that gap is as long as the frame means something
 * held the page (gpuWatch.js `whenIdle` keeps the page's own such calls until the frame ended).
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ lateMs: number, done: (ms: number, heldMs: number) => void,
 *   late: (ms: number) => void, cancelled?: () => void, pollMs?: number }} opts
 *   done: the frame's time, and the longest time between two checks of its fence (from the
 *   submission to the first, then from each to the next): about `pollMs` when nothing held the page
 * @returns {() => void} cancels the watch (the fence is deleted)
 */
export function watchFrame(gl, { lateMs, done, late, cancelled, pollMs = 50 }) {
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  const start = performance.now();
  gl.flush();
  let reportedLate = false;
  let checked = start;
  let heldMs = 0;
  /** @type {ReturnType<typeof setTimeout>|null} */
  let timer = null;
  let finished = false;
  const stop = () => {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (sync && !gl.isContextLost()) gl.deleteSync(sync);
  };
  const poll = () => {
    timer = null;
    const now = performance.now();
    const ms = now - start;
    heldMs = Math.max(heldMs, now - checked);
    checked = now;
    if (!sync || gl.isContextLost()) return;
    if (gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED) {
      finished = true;
      stop();
      done(ms, heldMs);
      return;
    }
    if (!reportedLate && ms >= lateMs) {
      reportedLate = true;
      late(ms);
    }
    timer = setTimeout(poll, pollMs);
  };
  timer = setTimeout(poll, 0);
  return () => {
    if (finished) return;
    finished = true;
    stop();
    cancelled?.();
  };
}
