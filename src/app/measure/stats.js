/**
 * Numbers a page shows about time, made defensible: a median with its spread, and a cost above a
 * baseline that is never negative. Pure, no DOM, no GL (tests/unit/stats.test.js).
 *
 * - quantiles interpolate linearly between order statistics (the usual "type 7");
 * - a cost above a baseline is taken round by round (paired differences, so that drift during the
 *   run hits both alike), and is "below noise" when its median is under the noise: the larger of
 *   the differences' interquartile range and the clock's resolution. Such a cost is shown as
 *   "below noise", never as a number, so a negative cost cannot be printed.
 */
import { numbers, numbersIn } from '../ui/i18n.js';

/** @typedef {{ n: number, median: number, q1: number, q3: number, iqr: number }} Summary */
/** @typedef {Summary & { belowNoise: boolean, noise: number }} Cost */

/** @param {number[]} sorted ascending, not empty @param {number} p in [0, 1] */
export function quantile(sorted, p) {
  const h = (sorted.length - 1) * p;
  const lo = Math.floor(h);
  const hi = Math.min(sorted.length - 1, lo + 1);
  return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
}

/**
 * Median and quartiles of the finite samples (NaN for all when there are none).
 * @param {ArrayLike<number>} samples @returns {Summary}
 */
export function summarize(samples) {
  const s = Array.from(samples)
    .filter(Number.isFinite)
    .sort((a, b) => a - b);
  if (!s.length) return { n: 0, median: NaN, q1: NaN, q3: NaN, iqr: NaN };
  const q1 = quantile(s, 0.25);
  const q3 = quantile(s, 0.75);
  return { n: s.length, median: quantile(s, 0.5), q1, q3, iqr: q3 - q1 };
}

/**
 * The cost of `a` above `base`, from rounds measured in step (a[i] and base[i] in one round).
 * @param {ArrayLike<number>} a @param {ArrayLike<number>} base
 * @param {number} resolution  the clock's step (ms): no cost below it is resolvable
 * @returns {Cost}
 */
export function costAbove(a, base, resolution) {
  const n = Math.min(a.length, base.length);
  const d = [];
  for (let i = 0; i < n; i++) d.push(a[i] - base[i]);
  const s = summarize(d);
  const noise = Math.max(Number.isFinite(s.iqr) ? s.iqr : 0, resolution);
  return { ...s, noise, belowNoise: !(s.median > noise) };
}

/**
 * A time as text: "1.23 ms ± 0.05" (median ± half the IQR), to the resolution's decimals.
 * @param {Summary} s @param {number} [digits]
 */
export function formatTime(s, digits = 2) {
  if (!(s.n > 0)) return '—';
  return `${s.median.toFixed(digits)} ms ± ${(s.iqr / 2).toFixed(digits)}`;
}

/**
 * A cost as text in the page's language: a time, or "below noise" (never a negative number).
 * @param {Cost} c @param {number} [digits] @returns {import('../ui/i18n.js').Msg}
 */
export function formatCost(c, digits = 2) {
  if (!(c.n > 0)) return { pt: '—', en: '—' };
  if (c.belowNoise) {
    const n = c.noise.toFixed(digits);
    return numbersIn({ pt: `abaixo do ruído (< ${n} ms)`, en: `below noise (< ${n} ms)` });
  }
  return numbers(`+${formatTime(c, digits)}`);
}

/**
 * The least a timed frame (a target cleared, a mesh drawn) can take on any GPU, in ms. A timer
 * query that reads less did not time the frame: llvmpipe's reads 0.002 ms for frames that take
 * milliseconds by the read-back (its query ends before its rasterizer threads have drawn).
 */
export const GPU_FLOOR_MS = 0.01;

/**
 * Whether two ways of timing the same frames agree: the GPU's own elapsed time (timer query)
 * cannot exceed the wall-clock time of a frame forced to finish (read-back), which adds the CPU's
 * submission and the wait, beyond the two clocks' resolutions; nor can it be below GPU_FLOOR_MS
 * (zero, or a query that ended before the drawing did).
 * @param {Summary} gpu @param {Summary} wall @param {number} resolution
 */
export function timersAgree(gpu, wall, resolution) {
  return (
    gpu.n > 0 &&
    wall.n > 0 &&
    gpu.median >= GPU_FLOOR_MS &&
    gpu.median <= wall.median + 2 * resolution
  );
}

/**
 * Whether the timer query follows the wall clock across variants: where the read-back times of the
 * variants differ well beyond their noise, the GPU's must differ by at least a tenth as much (the
 * read-back adds about the same to every variant; a query that does not see the difference does
 * not time the drawing).
 * @param {Record<string, Summary>} gpu @param {Record<string, Summary>} wall @param {number} resolution
 */
export function timersTrack(gpu, wall, resolution) {
  const keys = Object.keys(wall).filter((k) => wall[k].n > 0 && gpu[k]?.n > 0);
  if (keys.length < 2) return true;
  const range = (/** @type {number[]} */ v) => Math.max(...v) - Math.min(...v);
  const wallRange = range(keys.map((k) => wall[k].median));
  const noise = Math.max(resolution, ...keys.map((k) => wall[k].iqr));
  if (!(wallRange > 4 * noise)) return true;
  return range(keys.map((k) => gpu[k].median)) >= 0.1 * wallRange;
}

/** The timer query's step as pages show it: nanoseconds, shown to the microsecond. */
export const GPU_RESOLUTION = 1e-3;

/**
 * The times a page reports from one harness run (gl/frameTimer.js's Timings): the GPU's own
 * where its timer query is consistent with the wall clock for every variant (timersAgree) and
 * across them (timersTrack), else the wall clock; with the resolution that goes with them and the clock's name.
 * @param {{ wall: Record<string, number[]>, gpu: Record<string, number[]>|null,
 *   resolution: number }} t
 */
export function believedTimes(t) {
  /** @param {Record<string, number[]>} r @returns {Record<string, Summary>} */
  const each = (r) => Object.fromEntries(Object.entries(r).map(([k, v]) => [k, summarize(v)]));
  const wall = each(t.wall);
  const gpu = t.gpu ? each(t.gpu) : null;
  const useGpu =
    !!gpu &&
    Object.keys(wall).every((k) => timersAgree(gpu[k], wall[k], t.resolution)) &&
    timersTrack(gpu, wall, t.resolution);
  return {
    /** Per variant, per round: what costs are taken from. */
    samples: useGpu && t.gpu ? t.gpu : t.wall,
    resolution: useGpu ? GPU_RESOLUTION : t.resolution,
    method: useGpu ? 'timer query' : 'read-back',
    useGpu,
    wall,
    gpu,
  };
}

/**
 * Which of two paired timings costs more, beyond the noise: 'a', 'b', or 'tie'.
 * @param {ArrayLike<number>} a @param {ArrayLike<number>} b @param {number} resolution
 * @returns {'a'|'b'|'tie'}
 */
export function dearer(a, b, resolution) {
  if (!costAbove(a, b, resolution).belowNoise) return 'a';
  if (!costAbove(b, a, resolution).belowNoise) return 'b';
  return 'tie';
}

/**
 * Where a sweep's verdict turns from 'a' costing more to 'b' costing more: the last x at which a
 * cost more and the first later x at which b did (null when the sweep never shows both, in
 * that order). Ties in between are where the two are within the noise.
 * @param {number[]} xs  ascending @param {('a'|'b'|'tie')[]} verdicts
 * @returns {{ lastA: number, firstB: number }|null}
 */
export function crossover(xs, verdicts) {
  let lastA = -1;
  for (let i = 0; i < xs.length; i++) {
    if (verdicts[i] === 'a') lastA = i;
    else if (verdicts[i] === 'b' && lastA >= 0) return { lastA: xs[lastA], firstB: xs[i] };
  }
  return null;
}

/**
 * The Pareto front of points by two costs to minimise (time and error): the indices of the
 * points no other point beats on both (at most equal on both, lower on one), by ascending x.
 * @param {{ x: number, y: number }[]} points @returns {number[]}
 */
export function paretoFront(points) {
  const order = points
    .map((p, i) => i)
    .filter((i) => Number.isFinite(points[i].x) && Number.isFinite(points[i].y))
    .sort((a, b) => points[a].x - points[b].x || points[a].y - points[b].y);
  /** @type {number[]} */
  const front = [];
  let best = Infinity;
  for (const i of order) {
    if (points[i].y < best) {
      front.push(i);
      best = points[i].y;
    }
  }
  return front;
}
