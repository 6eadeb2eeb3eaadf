/**
 * A page's measurement (read-backs: hundreds of them, a second or so) runs after its first frame
 * is shown, not before it; a capture (a fixed picture the measurement does not change) runs it
 * only when asked. It does not run on a page that went away or a context that is lost (a page
 * switch drops the context on purpose), and a failure is said in the status line instead of
 * escaping as an uncaught error.
 */

const WAITING = {
  pt: 'Medindo… (os números chegam aqui em alguns segundos; a página responde enquanto isso)',
  en: 'Measuring… (the numbers arrive here in a few seconds; the page answers meanwhile)',
};

/**
 * While a measurement runs, the still empty boxes its numbers go to say so (style.css shows
 * `data-waiting` in an empty box): headings over blank space read as a page that failed. The
 * words go when it ends, whether it filled them, failed (the status line says why) or the page
 * went. @param {import('../host/page.js').PageContext} ctx @param {readonly Element[]} boxes
 * @returns {() => void} the measurement's end
 */
export function sayMeasuring(ctx, boxes) {
  if (!boxes.length) return () => {};
  const say = () => {
    for (const b of boxes) b.setAttribute('data-waiting', ctx.t(WAITING));
  };
  let on = true;
  say();
  ctx.onLang(() => {
    if (on) say();
  });
  return () => {
    on = false;
    for (const b of boxes) b.removeAttribute('data-waiting');
  };
}

/**
 * @param {import('../host/page.js').PageContext} ctx
 * @param {() => unknown} measure  a promise it returns is awaited for its failure
 * @param {Promise<unknown>} [after]  what the measurement also waits for (a library loading)
 * @param {readonly Element[]} [boxes]  where its numbers go: they say "measuring" meanwhile
 * @returns {{ started: () => boolean, run: () => Promise<unknown>, schedule: () => void }}
 *   run: now, as the panel's button does; schedule: from the page's draw, once
 */
export function measureLater(ctx, measure, after = Promise.resolve(), boxes = []) {
  let started = false;
  const fail = (/** @type {unknown} */ e) => {
    if (ctx.signal.aborted) return;
    ctx.status(
      {
        pt: `A medição falhou: ${/** @type {Error} */ (e)?.message ?? e}`,
        en: `The measurement failed: ${/** @type {Error} */ (e)?.message ?? e}`,
      },
      'warn',
    );
  };
  const gone = () => ctx.signal.aborted || ctx.scene.lost;
  const safely = async () => {
    if (gone()) return;
    const done = sayMeasuring(ctx, boxes);
    try {
      return await measured();
    } finally {
      done();
    }
  };
  const measured = async () => {
    // It starts once the GPU has drawn what it was given (the page's first frames): its first
    // call that waits on the GPU (a target's status, a read-back) then holds the page for its
    // own work only, not for a frame drawn before it.
    await ctx.scene.gpuIdle();
    if (gone()) return;
    try {
      // An asynchronous measurement (timer queries read later) fails the same way.
      return await Promise.resolve(measure()).catch(fail);
    } catch (e) {
      fail(e);
      return undefined;
    }
  };
  return {
    started: () => started,
    /** Call from the page's draw: schedules the measurement once (not in a capture). */
    schedule() {
      if (started || ctx.capture) return;
      started = true;
      after.then(() => setTimeout(safely, 0));
    },
    /** Now, as the panel's button does; a failure is said in the status line too. */
    run() {
      started = true;
      return safely();
    },
  };
}
