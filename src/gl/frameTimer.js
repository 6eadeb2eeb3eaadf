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
 */

/**
 * @typedef {{ name: string, draw: () => void, finish: () => void }} Variant
 *   draw: one frame; finish: forces it to complete (a read-back of one pixel)
 * @typedef {{ wall: Record<string, number[]>, gpu: Record<string, number[]>|null,
 *   disjoint: number, resolution: number }} Timings
 *   gpu: null without the extension; disjoint: rounds dropped for a disjoint event;
 *   resolution: of performance.now() here, in ms
 */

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

/** @param {WebGL2RenderingContext} gl */
export function createFrameTimer(gl) {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  const resolution = clockResolution();
  return {
    /**
     * @param {Variant[]} variants
     * @param {{ rounds?: number, warmup?: number, poll?: () => Promise<void> }} [opts]
     *   poll: waits between checks for query results (a macrotask by default)
     * @returns {Promise<Timings>}
     */
    async time(variants, { rounds = 10, warmup = 1, poll } = {}) {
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
      if (ext) gl.getParameter(ext.GPU_DISJOINT_EXT); // clears the flag
      for (let r = 0; r < warmup + rounds; r++) {
        for (const v of variants) {
          const q = ext && r >= warmup ? gl.createQuery() : null;
          if (q && ext) gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
          const t0 = performance.now();
          v.draw();
          if (q && ext) gl.endQuery(ext.TIME_ELAPSED_EXT);
          v.finish();
          const t = performance.now() - t0;
          if (r >= warmup) {
            wall[v.name].push(t);
            queries[v.name].push(q);
          }
        }
        if (r >= warmup) roundDisjoint.push(ext ? !!gl.getParameter(ext.GPU_DISJOINT_EXT) : false);
      }
      if (!ext) return { wall, gpu: null, disjoint: 0, resolution };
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
      return { wall, gpu, disjoint: dropped / variants.length, resolution };
    },
  };
}
