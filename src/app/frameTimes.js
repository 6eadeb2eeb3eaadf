/**
 * Frame times for a page's measurement table: `run` (one frame, forced to finish by the caller's
 * read-back: gl.finish() returns at once on SwiftShader) timed `frames` times, reported as the
 * median and the interquartile range (nearest-rank quartiles), in milliseconds.
 * @param {() => void} run @param {number} frames
 */
export function timeFrames(run, frames) {
  /** @type {number[]} */
  const times = [];
  for (let k = 0; k < frames; k++) {
    const t0 = performance.now();
    run();
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  const q = (/** @type {number} */ p) => times[Math.round(p * (times.length - 1))];
  return { median: q(0.5), iqr: q(0.75) - q(0.25) };
}
