/**
 * Whether a frame the GPU was given has finished, found without blocking the page: a fence after
 * the frame's commands, polled between tasks (WebGL 2 updates a sync object's status only between
 * tasks, and reading it never waits for the GPU). A frame still running after `lateMs` is
 * reported late (once); when it finishes, `done` is called with its time.
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ lateMs: number, done: (ms: number) => void, late: (ms: number) => void,
 *   cancelled?: () => void, pollMs?: number }} opts
 * @returns {() => void} cancels the watch (the fence is deleted)
 */
export function watchFrame(gl, { lateMs, done, late, cancelled, pollMs = 50 }) {
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  const start = performance.now();
  gl.flush();
  let reportedLate = false;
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
    const ms = performance.now() - start;
    if (!sync || gl.isContextLost()) return;
    if (gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED) {
      finished = true;
      stop();
      done(ms);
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
