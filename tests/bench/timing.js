/** The middle value of `values` (the upper of the two for an even count), from a sorted copy. */
export const middle = (/** @type {number[]} */ values) =>
  [...values].sort((a, b) => a - b)[values.length >> 1];

/** Median wall time of `fn` over `runs` runs (after `warmup` runs), in milliseconds. */
export function median(/** @type {() => void} */ fn, { runs = 7, warmup = 2 } = {}) {
  for (let i = 0; i < warmup; i++) fn();
  const t = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  return middle(t);
}
