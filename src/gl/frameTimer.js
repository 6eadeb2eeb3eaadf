/**
 * One frame-time harness for pages and the bench. Each variant (a function that draws one
 * frame) is timed in interleaved rounds (round r times every variant once, so drift during the
 * run hits all alike), two ways at once where the browser allows:
 * - wall clock around the frame forced to finish by a one-pixel read-back (`gl.finish()` returns
 *   at once on SwiftShader): what a frame costs the page, CPU submission included;
 * - `EXT_disjoint_timer_query_webgl2`: the GPU's own elapsed time for the frame's commands,
 *   read asynchronously after the rounds; a round during which the GPU reported a disjoint
 *   event (its clock was interrupted) is dropped.
 * The first `warmup` rounds are not kept (shader compiles, first uploads). Time statistics, and
 * which clock to believe, are app/stats.js's (believedTimes). The queries do not touch the
 * renderer's bound state.
 *
 * The rounds give the event loop back every `slice` ms (a click, a key or the page's own frame
 * runs meanwhile, so no task of the run is much longer than the slice), and before the next timed
 * frame the variant's `finish` waits for whatever the GPU was given meanwhile, so that a frame's
 * time never holds another's work. The run stops, its rounds so far kept and `stopped` set, when
 * the context is lost (even if it is restored before the run looks again: its objects went with
 * it) or `stop()` says so (the page went away).
 */

/**
 * @typedef {{ name: string, draw: () => void, finish: () => void }} Variant
 *   draw: one frame; finish: forces it to complete (a read-back of one pixel)
 * @typedef {{ wall: Record<string, number[]>, gpu: Record<string, number[]>|null,
 *   disjoint: number, resolution: number, stopped: boolean, yields: number }} Timings
 *   gpu: null without the extension (or when stopped); disjoint: rounds dropped for a disjoint
 *   event; resolution: of performance.now() here, in ms; stopped: the run ended early (context
 *   lost or stop()), the rounds timed so far in wall; yields: how often it gave the loop back
 */

/** How long the rounds run before giving the event loop back (ms): a fraction of a 200 ms task. */
export const TIMING_SLICE_MS = 50;

/**
 * Untimed frames after each yield, before the next timed one (a software renderer's worker
 * threads may sleep while the page has its turn). None by default: measured, yielding moves the
 * times by less than their spread with or without one (docs/benchmarks.md), and where a frame
 * is longer than the slice (orange's finest tessellations) every frame yields, so one untimed
 * frame each doubled the measurement's time.
 */
export const REWARM_FRAMES = 0;

const macrotask = () => new Promise((res) => setTimeout(res, 0));

/**
 * Waits, between tasks, until the GPU has done what it was given (a fence; nothing where there
 * are none), or the context is lost. @param {WebGL2RenderingContext} gl
 */
async function gpuIdle(gl) {
  const sync = gl.fenceSync ? gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0) : null;
  if (!sync) return;
  gl.flush();
  while (!gl.isContextLost() && gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED)
    await macrotask();
  if (!gl.isContextLost()) gl.deleteSync(sync);
}

/** The step of performance.now() in this browser (coarse without cross-origin isolation). */
function clockResolution() {
  let min = Infinity;
  let last = performance.now();
  for (let i = 0; i < 2000 && min > 1e-4; i++) {
    const t = performance.now();
    if (t > last) {
      min = Math.min(min, t - last);
      last = t;
    }
  }
  return Number.isFinite(min) ? min : 0.1;
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ stop?: () => boolean }} [opts]  stop: every run of this timer ends when it says so (its
 *   scene was disposed)
 */
export function createFrameTimer(gl, { stop: stopAll } = {}) {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  const resolution = clockResolution();
  return {
    /**
     * @param {Variant[]} variants
     * @param {{ rounds?: number, warmup?: number, poll?: () => Promise<void>, slice?: number,
     *   rewarm?: number, stop?: () => boolean }} [opts]
     *   poll: waits between checks for query results (a macrotask by default); slice: ms of
     *   rounds between two yields (Infinity: never yield); rewarm: untimed frames of the next
     *   variant after each yield (REWARM_FRAMES); stop: ends the run when it says so
     * @returns {Promise<Timings>}
     */
    async time(
      variants,
      { rounds = 10, warmup = 1, poll, slice = TIMING_SLICE_MS, rewarm = REWARM_FRAMES, stop } = {},
    ) {
      /** @type {Record<string, number[]>} */
      const wall = {};
      /** @type {Record<string, (WebGLQuery|null)[]>} */
      const queries = {};
      for (const v of variants) {
        wall[v.name] = [];
        queries[v.name] = [];
      }
      /** Per round: whether a disjoint event was seen by its end. */
      /** @type {boolean[]} */
      const roundDisjoint = [];
      let dead = false;
      // Latched: a context lost and restored while the run was away is still another context.
      const gone = () => (dead ||= gl.isContextLost() || !!stopAll?.() || !!stop?.());
      let yields = 0;
      let sliceStart = performance.now();
      if (ext) gl.getParameter(ext.GPU_DISJOINT_EXT); // clears the flag
      for (let r = 0; r < warmup + rounds; r++) {
        for (const v of variants) {
          if (performance.now() - sliceStart >= slice) {
            await macrotask();
            yields++;
            if (gone()) break;
            // The page may have drawn meanwhile: that work finishes before the next timed frame.
            v.finish();
            // The renderer's threads slept through the gap: a frame untimed wakes them.
            for (let w = 0; w < rewarm && !gone(); w++) {
              v.draw();
              v.finish();
            }
            sliceStart = performance.now();
          }
          if (gone()) break;
          const q = ext && r >= warmup ? gl.createQuery() : null;
          if (q && ext) gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
          const t0 = performance.now();
          v.draw();
          if (q && ext) gl.endQuery(ext.TIME_ELAPSED_EXT);
          // An untimed frame (a first draw with a new program: SwiftShader compiles it then, for
          // hundreds of ms) finishes between tasks, not inside the read-back.
          if (r < warmup) {
            await gpuIdle(gl);
            if (gone()) break;
            sliceStart = performance.now();
          }
          v.finish();
          const t = performance.now() - t0;
          if (r >= warmup) {
            wall[v.name].push(t);
            queries[v.name].push(q);
          }
        }
        if (dead) break;
        if (r >= warmup) roundDisjoint.push(ext ? !!gl.getParameter(ext.GPU_DISJOINT_EXT) : false);
      }
      if (dead) {
        // Rounds stay paired: a round cut short is dropped from every variant.
        const n = Math.min(...Object.values(wall).map((w) => w.length));
        for (const w of Object.values(wall)) w.length = n;
        if (!gl.isContextLost())
          for (const q of Object.values(queries).flat()) if (q) gl.deleteQuery(q);
        return { wall, gpu: null, disjoint: 0, resolution, stopped: true, yields };
      }
      if (!ext) return { wall, gpu: null, disjoint: 0, resolution, stopped: false, yields };
      const wait = poll ?? (() => new Promise((res) => setTimeout(res, 0)));
      const all = Object.values(queries).flat();
      for (let k = 0; k < 500; k++) {
        if (gl.isContextLost()) break;
        const last = all[all.length - 1];
        if (!last || gl.getQueryParameter(last, gl.QUERY_RESULT_AVAILABLE)) break;
        await wait();
      }
      const disjointAfter = !!gl.getParameter(ext.GPU_DISJOINT_EXT);
      /** @type {Record<string, number[]>} */
      const gpu = {};
      let dropped = 0;
      for (const v of variants) {
        gpu[v.name] = [];
        queries[v.name].forEach((q, r) => {
          const ok =
            q &&
            !gl.isContextLost() &&
            !roundDisjoint[r] &&
            !disjointAfter &&
            gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE);
          // Dropped rounds stay in as NaN, so that rounds still pair up (stats.js skips NaN).
          gpu[v.name].push(ok ? gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6 : NaN);
          if (!ok) dropped++;
          if (q) gl.deleteQuery(q);
        });
      }
      return {
        wall,
        gpu,
        disjoint: dropped / variants.length,
        resolution,
        stopped: false,
        yields,
      };
    },
  };
}
