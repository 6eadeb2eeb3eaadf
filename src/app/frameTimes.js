/**
 * Frame times for a page's measurement table: `run` (one frame, forced to finish by the caller's
 * read-back: gl.finish() returns at once on SwiftShader) timed `frames` times, reported as the
 * median and the interquartile range (app/stats.js's quantiles), in milliseconds. Synchronous,
 * wall clock only; gl/frameTimer.js is the harness with interleaved rounds and timer queries.
 */
import { summarize } from './stats.js';

/** @param {() => void} run @param {number} frames */
export function timeFrames(run, frames) {
  /** @type {number[]} */
  const times = [];
  for (let k = 0; k < frames; k++) {
    const t0 = performance.now();
    run();
    times.push(performance.now() - t0);
  }
  const s = summarize(times);
  return { median: s.median, iqr: s.iqr };
}
